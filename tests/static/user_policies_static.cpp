// SPDX-License-Identifier: MIT
// Compile-only checks that the Sampler, Expander and BeliefModel concepts state everything the
// library calls: a minimal user type with exactly the members of its concept instantiates
// every planner, policy extraction, the Monte-Carlo evaluator and the oracle (explicit
// instantiations below); a type missing any one member fails at the concept.
#include <sabpi/baselines/mcts_pw.hpp>
#include <sabpi/baselines/tree_baselines.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/concepts/concepts.hpp>
#include <sabpi/evaluation/monte_carlo.hpp>
#include <sabpi/expander/est_expander.hpp>
#include <sabpi/expander/rrt_expander.hpp>
#include <sabpi/oracle/upper_bound.hpp>
#include <sabpi/sampler/uniform_sampler.hpp>
#include <sabpi/solver/sabpi.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <stop_token>
#include <vector>

namespace {

using sabpi::AutomatonState;
using sabpi::BeliefId;
using sabpi::RegionMask;
using sabpi::Rng;
using Robot = sabpi::DoorKeyDynamics;
using State = Robot::State;
using Control = Robot::Control;

// ---- Sampler ---------------------------------------------------------------------------

/// Exactly the members of `Sampler`.
struct MinimalSampler {
  MinimalSampler(const Robot&, const State&, const State&) {}
  State sample_state(Rng&) { return State::Zero(); }
  Control sample_control(Rng&) { return Control::Zero(); }
  double sample_duration(Rng&, double t_max) { return t_max; }
};

/// Every sampling member, but no `S(dynamics, lo, hi)`: the planners could not build it.
struct DefaultConstructedSampler {
  State sample_state(Rng&) { return State::Zero(); }
  Control sample_control(Rng&) { return Control::Zero(); }
  double sample_duration(Rng&, double t_max) { return t_max; }
};

/// Built from the sampling box alone, without the dynamics.
struct BoxOnlySampler : DefaultConstructedSampler {
  BoxOnlySampler(const State&, const State&) {}
};

// ---- Expander --------------------------------------------------------------------------

/// Exactly the members of `Expander`: always grows node 0.
struct MinimalExpander {
  explicit MinimalExpander(const Robot&) {}
  void reset() {}
  void clear() {}
  void activate(std::uint32_t) {}
  void add(std::uint32_t, const State&, std::uint32_t) {}
  void add_local(std::uint32_t, const State&, std::uint32_t) {}
  std::size_t size() { return 1; }
  template <class S>
  std::uint32_t select(Rng&, S&) {
    return 0;
  }
  bool last_was_local() { return false; }
};

/// No `add_local` / `last_was_local`: the bandit planners mark the selected subtree's nodes.
struct NoLocalExpander {
  explicit NoLocalExpander(const Robot&) {}
  void reset() {}
  void clear() {}
  void activate(std::uint32_t) {}
  void add(std::uint32_t, const State&, std::uint32_t) {}
  std::size_t size() { return 1; }
  template <class S>
  std::uint32_t select(Rng&, S&) {
    return 0;
  }
};

// ---- BeliefModel -----------------------------------------------------------------------

/// Exactly the members of `BeliefModel`: one environment state, one belief, never accepting.
struct MinimalModel {
  using State = Eigen::Vector2d;
  RegionMask occupancy(const State&) const { return 0; }
  RegionMask pending_observations(const State&, BeliefId) const { return 0; }
  BeliefId initial_belief(const State&) { return 0; }
  BeliefId after_letter(BeliefId b, RegionMask) { return b; }
  void after_observations(BeliefId b, RegionMask, std::vector<sabpi::ObservationOutcome>& out) {
    out.assign(1, {0, 1.0, b});
  }
  double accepted_mass(BeliefId) const { return 0; }
  double trapped_mass(BeliefId) const { return 0; }
  sabpi::BeliefView belief(BeliefId) const { return {0, {&entry_, 1}, 0, 0}; }
  void clear_beliefs() {}
  std::size_t num_beliefs() const { return 1; }
  std::size_t memory_bytes() const { return sizeof entry_; }
  std::size_t num_environments() const { return 1; }
  std::size_t sample_environment(Rng&) const { return 0; }
  AutomatonState initial_automaton_state(const State&, std::size_t) const { return 0; }
  AutomatonState automaton_step(AutomatonState q, RegionMask, std::size_t) const { return q; }
  RegionMask unvisited_observations(const State&, std::uint64_t) const { return 0; }
  std::uint32_t sample_observations(RegionMask, std::size_t, Rng&) const { return 0; }
  bool is_accepting(AutomatonState) const { return false; }

  sabpi::BeliefEntry entry_{0, 0, 1.0};
};

/// MinimalModel without one member each (derived types cannot remove a member, so each near
/// miss hides it behind an inaccessible one of the same name).
class NoClearBeliefs : public MinimalModel {
  void clear_beliefs();
};
class NoNumBeliefs : public MinimalModel {
  std::size_t num_beliefs() const;
};
class NoMemoryBytes : public MinimalModel {
  std::size_t memory_bytes() const;
};
class NoBeliefView : public MinimalModel {
  sabpi::BeliefView belief(BeliefId) const;
};
/// `belief(b)` returns something other than a BeliefView.
struct EntriesOnlyBelief : MinimalModel {
  const sabpi::BeliefEntry* belief(BeliefId) const { return &entry_; }
};
/// Not copyable: the oracle plans on a copy of the model.
struct MoveOnlyModel : MinimalModel {
  MoveOnlyModel() = default;
  MoveOnlyModel(MoveOnlyModel&&) = default;
  MoveOnlyModel(const MoveOnlyModel&) = delete;
};

template <class D, class M, class S = sabpi::UniformSampler<D>, class E = sabpi::RrtExpander<D>>
concept CanSolve = requires {
  typename sabpi::SaBPI<D, M, S, E>;
};

template <class M>
concept CanPose = requires {
  typename sabpi::Problem<Robot, M>;
};

}  // namespace

// The library's own policies.
static_assert(sabpi::Sampler<sabpi::UniformSampler<Robot>, Robot>);
static_assert(sabpi::Sampler<sabpi::UniformSampler<sabpi::ForkDynamics>, sabpi::ForkDynamics>);
static_assert(
    sabpi::Sampler<sabpi::UniformSampler<sabpi::RockSampleDynamics>, sabpi::RockSampleDynamics>);
static_assert(sabpi::Sampler<sabpi::UniformSampler<sabpi::FireDetectionDynamics>,
                             sabpi::FireDetectionDynamics>);
static_assert(sabpi::Expander<sabpi::RrtExpander<Robot>, Robot, MinimalSampler>);
static_assert(sabpi::Expander<sabpi::EstExpander<Robot>, Robot, MinimalSampler>);
static_assert(sabpi::BeliefModel<sabpi::DoorKeyModel<sabpi::ExplicitDfa>>);
static_assert(sabpi::BeliefModel<sabpi::ForkModel<sabpi::ExplicitDfa>>);
static_assert(sabpi::BeliefModel<sabpi::RockSampleModel<sabpi::ExplicitDfa>>);
static_assert(sabpi::BeliefModel<sabpi::FireDetectionModel<sabpi::ExplicitDfa>>);

// Minimal user policies, and near misses.
static_assert(sabpi::Sampler<MinimalSampler, Robot>);
static_assert(!sabpi::Sampler<DefaultConstructedSampler, Robot>);
static_assert(!sabpi::Sampler<BoxOnlySampler, Robot>);
static_assert(sabpi::Expander<MinimalExpander, Robot, MinimalSampler>);
static_assert(!sabpi::Expander<NoLocalExpander, Robot, MinimalSampler>);
static_assert(sabpi::BeliefModel<MinimalModel>);
static_assert(!sabpi::BeliefModel<NoClearBeliefs>);
static_assert(!sabpi::BeliefModel<NoNumBeliefs>);
static_assert(!sabpi::BeliefModel<NoMemoryBytes>);
static_assert(!sabpi::BeliefModel<NoBeliefView>);
static_assert(!sabpi::BeliefModel<EntriesOnlyBelief>);
static_assert(!sabpi::BeliefModel<MoveOnlyModel>);
static_assert(CanSolve<Robot, MinimalModel, MinimalSampler, MinimalExpander>);
static_assert(!CanSolve<Robot, MinimalModel, DefaultConstructedSampler>);
static_assert(!CanSolve<Robot, MinimalModel, MinimalSampler, NoLocalExpander>);
static_assert(!CanSolve<Robot, NoClearBeliefs>);
static_assert(CanPose<MinimalModel>);
static_assert(!CanPose<NoClearBeliefs>);
static_assert(sabpi::BeliefModelFor<MinimalModel, Robot>);
static_assert(sabpi::BeliefModel<sabpi::PoHmm<Eigen::Vector3d, sabpi::ExplicitDfa>>);
static_assert(!sabpi::BeliefModelFor<sabpi::PoHmm<Eigen::Vector3d, sabpi::ExplicitDfa>, Robot>);
static_assert(!CanPose<sabpi::PoHmm<Eigen::Vector3d, sabpi::ExplicitDfa>>);

// Whatever satisfies the concepts compiles everywhere the library uses them: every member of
// every planner, and the free functions that read a model.
template class sabpi::BeliefTreePlanner<Robot, MinimalModel, MinimalSampler, MinimalExpander,
                                        sabpi::ExpectedSuccess, sabpi::BanditSubtree>;
template class sabpi::BeliefTreePlanner<Robot, MinimalModel, MinimalSampler, MinimalExpander,
                                        sabpi::ExpectedSuccess, sabpi::WholeTree>;
template class sabpi::BeliefTreePlanner<Robot, MinimalModel, MinimalSampler, MinimalExpander,
                                        sabpi::WorstCase, sabpi::BanditSubtree>;
template class sabpi::MctsPw<Robot, MinimalModel, MinimalSampler>;
template sabpi::MonteCarloResult sabpi::evaluate_policy<Robot, MinimalModel>(
    const Robot&, const MinimalModel&, const sabpi::Policy<State, Control>&, std::size_t, Rng,
    std::stop_token);
template sabpi::OracleResult sabpi::oracle_upper_bound<sabpi::Problem<Robot, MinimalModel>>(
    const sabpi::Problem<Robot, MinimalModel>&, const sabpi::OracleParams&);
