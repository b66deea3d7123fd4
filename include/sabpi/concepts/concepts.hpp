// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The compile-time contracts between sabpi's components. A solver is a composition of
/// models of these concepts (docs/concepts.md); a wrong type fails here, with the concept's name.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sabpi/random/rng.hpp"

namespace sabpi {

/// A letter of the task's alphabet: bit k is set iff the k-th atom of the automaton holds.
using Letter = std::uint32_t;
/// A state of a deterministic automaton, dense in [0, num_states()).
using AutomatonState = std::uint32_t;

/// \brief A complete deterministic finite automaton over letters (bitmasks of atoms).
///
/// Must provide: `initial()`, `next(q, letter)` (total: defined for every state and
/// letter), `is_accepting(q)`, `is_trap(q)` (no accepting state reachable) and
/// `num_states()`, all callable on a const object.
/// The compiler cannot check: that `next` is O(1) amortised (it sits on the propagation
/// hot path), that `is_trap` really means "no accepting state is reachable", and that
/// calls on one object from several threads are safe if the type says so.
/// Satisfied by: `ExplicitDfa` (from an LTLf formula), user-written automata.
template <class A>
concept Automaton = requires(const A& a, AutomatonState q, Letter letter) {
  { a.initial() } -> std::convertible_to<AutomatonState>;
  { a.next(q, letter) } -> std::convertible_to<AutomatonState>;
  { a.is_accepting(q) } -> std::convertible_to<bool>;
  { a.is_trap(q) } -> std::convertible_to<bool>;
  { a.num_states() } -> std::convertible_to<std::size_t>;
};

/// \brief A robot's continuous dynamics, already discretised by an integrator.
///
/// Must provide: the types `State` and `Control` (fixed-size Eigen vectors), `step(x, u, dt)`
/// (one integration step of xdot = f(x, u)), `is_valid(x)` (bounds, hard obstacles,
/// velocity limits), `distance(a, b)` (the metric for nearest neighbours), and
/// `control_lower()` / `control_upper()` (the box U).
/// The compiler cannot check: that `step` is deterministic (the evaluator re-integrates the
/// policy's controls and must land on the same states), that `distance` is a metric.
/// Satisfied by: `Integrated<Model, Rk4>` for the library's models, user robots.
template <class D>
concept Dynamics = requires(const D& d, const typename D::State& x, const typename D::Control& u,
                            double dt) {
  typename D::State;
  typename D::Control;
  { d.step(x, u, dt) } -> std::same_as<typename D::State>;
  { d.is_valid(x) } -> std::convertible_to<bool>;
  { d.distance(x, x) } -> std::convertible_to<double>;
  { d.control_lower() } -> std::convertible_to<typename D::Control>;
  { d.control_upper() } -> std::convertible_to<typename D::Control>;
};

/// \brief Dynamics whose metric a spatial index can prune with.
///
/// Must provide: `box_distance_bound(q, lo, hi)`, a lower bound on `distance(q, p)` over every
/// state `p` with `lo <= p <= hi` coordinate-wise (the cell of a k-d tree). It is 0 for
/// coordinates the metric ignores, and must account for wrap-around (angles).
/// The compiler cannot check: that it is a true lower bound (a violated bound makes the
/// nearest-neighbour search return a node that is not the nearest).
/// Satisfied by: every library model; `SpatialIndex` falls back to a scan without it.
template <class D>
concept IndexableDynamics = Dynamics<D> && requires(const D& d, const typename D::State& x) {
  { d.box_distance_bound(x, x, x) } -> std::convertible_to<double>;
};

/// \brief A `Dynamics` that can tell that a state cannot move at all: optional, a planner
/// uses it to keep such states out of its nearest-neighbour contests.
///
/// Must provide: `stuck(x, dt)`, true only if every control makes the first step of length
/// dt from x invalid.
/// The compiler cannot check: that it never says true of a state some control can leave
/// (false is always safe). A planner never expands a stuck node: every Explore step from it
/// would be spent on nothing (Rock-Sample's empty tanks were 90% of its failed steps).
/// Satisfied by: `Integrated<FuelCar>` (and obstacles around it).
template <class D>
concept StuckAwareDynamics = Dynamics<D> && requires(const D& d, const typename D::State& x) {
  { d.stuck(x, 0.05) } -> std::convertible_to<bool>;
};

/// \brief Random states, controls and durations for the Explore step.
///
/// Must provide: construction as `S(dynamics, lo, hi)` from the dynamics and the problem's
/// sampling box (how every planner builds its sampler), `sample_state(rng)` (the RRT bias
/// target), `sample_control(rng)` (in the control box), `sample_duration(rng, t_max)` (in
/// (0, t_max]).
/// The compiler cannot check: that samples depend only on `rng` (determinism per seed), and
/// that they cover the spaces (asymptotic optimality needs positive density everywhere).
/// Satisfied by: `UniformSampler<D>`.
template <class S, class D>
concept Sampler = Dynamics<D> &&
    std::constructible_from<S, const D&, const typename D::State&, const typename D::State&> &&
    requires(S& s, Rng& rng, double t_max) {
  { s.sample_state(rng) } -> std::convertible_to<typename D::State>;
  { s.sample_control(rng) } -> std::convertible_to<typename D::Control>;
  { s.sample_duration(rng, t_max) } -> std::convertible_to<double>;
};

/// \brief The node-selection half of the Explore step (RRT-style, EST-style, ...).
///
/// Nodes belong to modes, dense ids of the discrete states (belief, occupied regions). Must
/// provide: construction from the dynamics; `reset()` (a new solve); `add(id, x, mode)` (a node
/// that can still improve joins `mode` for good); `clear()` and `activate(mode)` (the modes the
/// selected policy subtree reaches); `add_local(id, x, mode)` (a node of the selected subtree
/// itself); `size()` (nodes in active modes); `select(rng, sampler)` (precondition:
/// size() > 0) returning the node to expand; and `last_was_local()` (the last `select` searched
/// the subtree's own nodes). An expander with no use for the local nodes defines `add_local`
/// and `last_was_local` as no-ops. The compiler cannot check: that `select` returns a node of
/// an active mode, and that it depends only on its inputs and `rng`.
/// Satisfied by: `RrtExpander<D>`, `EstExpander<D>`.
template <class E, class D, class S>
concept Expander = Dynamics<D> && std::constructible_from<E, const D&> &&
    requires(E& e, const typename D::State& x, std::uint32_t id, Rng& rng, S& s) {
  e.reset();
  e.clear();
  e.activate(id);
  e.add(id, x, id);
  e.add_local(id, x, id);
  { e.size() } -> std::convertible_to<std::size_t>;
  { e.select(rng, s) } -> std::convertible_to<std::uint32_t>;
  { e.last_was_local() } -> std::convertible_to<bool>;
};

/// What `ParallelExpander::pick` returns: the node to expand, and whether it was a local
/// (subtree or branch) pick, as `last_was_local()` tells after a `select`.
struct ExpanderPick {
  std::uint32_t id;
  bool local;
};

/// \brief An `Expander` whose node choice can run on several threads at once: optional, the
/// planners need it for `SolverParams::threads` >= 2.
///
/// Must provide `pick(rng, sampler)` callable on a const expander with a const sampler,
/// choosing as `select` does (same draws from `rng`) without recording anything.
/// The compiler cannot check: that concurrent `pick` calls do not race (no hidden mutable
/// state), while nothing is added or activated meanwhile.
/// Satisfied by: `RrtExpander<D>`, `EstExpander<D>`.
template <class E, class S>
concept ParallelExpander = requires(const E& e, Rng& rng, const S& s) {
  { e.pick(rng, s) } -> std::same_as<ExpanderPick>;
};

/// \brief A `Sampler` whose draws can run on several threads at once (each with its own
/// generator): its three functions callable on a const sampler. Needed with `threads` >= 2.
/// The compiler cannot check: that they modify nothing shared.
/// Satisfied by: `UniformSampler<D>`.
template <class S, class D>
concept ParallelSampler = Sampler<S, D> && requires(const S& s, Rng& rng, double t_max) {
  { s.sample_state(rng) } -> std::convertible_to<typename D::State>;
  { s.sample_control(rng) } -> std::convertible_to<typename D::Control>;
  { s.sample_duration(rng, t_max) } -> std::convertible_to<double>;
};

/// \brief An `Expander` that grows whole branches of the policy tree: optional, SaBPI uses it
/// to make expansion complete per branch.
///
/// A branch is the part of the belief tree below one observation outcome (or the root) and
/// above the next observations; it is named by the node id of that outcome. Must provide:
/// `add(id, x, mode, branch)` (a node joins its mode and its branch for good),
/// `activate_branch(branch)` (every node of the branch may be picked until the next
/// `clear()`, and their modes are active) and `branch_active(branch)`.
/// The compiler cannot check: that every node of an active branch keeps a positive
/// probability of being picked (the convergence argument of docs/semantics.md rests on it).
/// Satisfied by: `RrtExpander<D>`.
template <class E, class D>
concept BranchAwareExpander = Dynamics<D> &&
    requires(E& e, const E& ce, const typename D::State& x, std::uint32_t id) {
  e.add(id, x, id, id);
  e.activate_branch(id);
  { ce.branch_active(id) } -> std::convertible_to<bool>;
};

/// A belief over (automaton state, environment state) with memory bits, interned by a
/// `BeliefModel`: equal beliefs share one id, so a flow step copies nothing.
using BeliefId = std::uint32_t;
/// A set of regions (labeled or observation regions), bit i for region i.
using RegionMask = std::uint64_t;

/// Outcome codes are below this: 31 bits, the planner's tree keeps bit 31 as the "observed"
/// flag. A model whose joint outcomes of the observation regions entered on one step could
/// need more codes must reject itself (`PoHmm::add_observation_region` does).
inline constexpr std::uint64_t max_outcome_codes = std::uint64_t{1} << 31;

/// One outcome of the observations taken at a guard: `code` identifies it during execution
/// (a mixed-radix number over the regions observed, below `max_outcome_codes`).
struct ObservationOutcome {
  std::uint32_t code;
  double probability;
  BeliefId belief;
};

/// One support point of a belief: environment state e, its automaton state q(e), P(e).
/// Given the trajectory, q is a function of e (the automaton is deterministic), so the joint
/// belief over (q, e) needs one entry per environment state in the support.
struct BeliefEntry {
  std::uint32_t env;
  AutomatonState q;
  double p;
};

/// A read-only view of one interned belief.
struct BeliefView {
  std::uint64_t memory;  ///< bit k set iff observation region k has been visited
  std::span<const BeliefEntry> entries;
  double accepted;  ///< mass on accepting automaton states
  double trapped;   ///< mass on trap states
};

/// \brief The partially observable semantics: labels, observations and the belief over the
/// joint (automaton state, environment state) (docs/semantics.md).
///
/// Must provide, for its `State`, copy construction (the oracle plans on a copy) and:
/// - `occupancy(x)`: the labeled regions containing x (a change is a letter guard);
/// - `pending_observations(x, b)`: observation regions containing x whose memory bit is 0;
/// - `initial_belief(x0)`, `after_letter(b, occupancy)` (the DFA jump for each environment
///   state), `after_observations(b, regions, out)` (the Bayes update, one outcome per
///   observation result with non-zero probability, replacing the contents of `out`);
/// - `accepted_mass(b)`, `trapped_mass(b)`;
/// - the interned beliefs: `belief(b)` (a `BeliefView`, read to extract the policy),
///   `clear_beliefs()` (a solve restarts; ids become invalid), `num_beliefs()` and
///   `memory_bytes()` (statistics and the memory limit);
/// - for execution in a true environment `e`: `num_environments()`, `sample_environment(rng)`,
///   `unvisited_observations(x, memory)` (as `pending_observations` for given memory bits),
///   `initial_automaton_state(x0, e)`, `automaton_step(q, occupancy, e)` (accepting states
///   absorb), `sample_observations(regions, e, rng)` (the same outcome codes as
///   `after_observations`), `is_accepting(q)`.
/// The compiler cannot check: that probabilities of the outcomes sum to 1, that the outcome
/// codes agree between planning and execution, that equal beliefs get equal ids.
/// Satisfied by: `PoHmm`.
template <class M>
concept BeliefModel = std::copy_constructible<M> &&
    requires(M& m, const M& cm, const typename M::State& x, BeliefId b, RegionMask regions,
             std::vector<ObservationOutcome>& out, std::size_t e, AutomatonState q, Rng& rng) {
  typename M::State;
  { cm.occupancy(x) } -> std::same_as<RegionMask>;
  { cm.pending_observations(x, b) } -> std::same_as<RegionMask>;
  { m.initial_belief(x) } -> std::same_as<BeliefId>;
  { m.after_letter(b, regions) } -> std::same_as<BeliefId>;
  m.after_observations(b, regions, out);
  { cm.accepted_mass(b) } -> std::convertible_to<double>;
  { cm.trapped_mass(b) } -> std::convertible_to<double>;
  { cm.belief(b) } -> std::same_as<BeliefView>;
  m.clear_beliefs();
  { cm.num_beliefs() } -> std::convertible_to<std::size_t>;
  { cm.memory_bytes() } -> std::convertible_to<std::size_t>;
  { cm.num_environments() } -> std::convertible_to<std::size_t>;
  { cm.sample_environment(rng) } -> std::convertible_to<std::size_t>;
  { cm.initial_automaton_state(x, e) } -> std::convertible_to<AutomatonState>;
  { cm.automaton_step(q, regions, e) } -> std::convertible_to<AutomatonState>;
  { cm.unvisited_observations(x, regions) } -> std::same_as<RegionMask>;
  { cm.sample_observations(regions, e, rng) } -> std::convertible_to<std::uint32_t>;
  { cm.is_accepting(q) } -> std::convertible_to<bool>;
};

/// \brief Optional: a `BeliefModel` that names, storing nothing, the beliefs a guard leads to
/// when they are stored already: `find_after_letter(b, occupancy, scratch)` (an optional id)
/// and `find_after_observations(b, regions, out, staged, scratch)` (false if one is missing),
/// const, safe on several threads while nothing is stored; `scratch` and `staged` are the
/// caller's working room. The parallel solver's replay plans use them to follow the outcomes a
/// replayed action will have (docs/parallel.md); without them a plan assumes the witness's.
/// Satisfied by: `PoHmm`.
template <class M>
concept BeliefLookup = BeliefModel<M> &&
    requires(const M& cm, BeliefId b, RegionMask regions, std::vector<ObservationOutcome>& out,
             std::vector<BeliefEntry>& scratch) {
  { cm.find_after_letter(b, regions, scratch) } -> std::same_as<std::optional<BeliefId>>;
  { cm.find_after_observations(b, regions, out, out, scratch) } -> std::same_as<bool>;
};

/// \brief A `BeliefModel` over the states of the robot `D`: `M::State` is `D::State`.
///
/// The solver passes the robot's states to the model; a model of another state type would
/// compile through Eigen's converting constructor and fail deep inside Eigen, or not at all
/// for dynamic sizes. `Problem<D, M>` requires it.
/// Satisfied by: `PoHmm<D::State, A, R>`.
template <class M, class D>
concept BeliefModelFor =
    BeliefModel<M> && Dynamics<D> && std::same_as<typename M::State, typename D::State>;

}  // namespace sabpi
