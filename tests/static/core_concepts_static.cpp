// SPDX-License-Identifier: MIT
// Compile-only checks of the core concepts against the library's own models and against
// near misses, one group per concept: each static_assert is a test, run by the compiler.
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/belief/po_hmm.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/concepts/concepts.hpp>
#include <sabpi/dynamics/fuel_car.hpp>
#include <sabpi/dynamics/integrated.hpp>
#include <sabpi/dynamics/single_integrator.hpp>
#include <sabpi/dynamics/with_obstacles.hpp>
#include <sabpi/expander/est_expander.hpp>
#include <sabpi/expander/rrt_expander.hpp>
#include <sabpi/geometry/region.hpp>
#include <sabpi/sampler/uniform_sampler.hpp>
#include <sabpi/solver/sabpi.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>

#include "../solver/door_key_automaton.hpp"

namespace {

using sabpi::AutomatonState;
using sabpi::Letter;

// ---- Automaton -------------------------------------------------------------------------

struct GoodAutomaton {
  AutomatonState initial() const { return 0; }
  AutomatonState next(AutomatonState q, Letter) const { return q; }
  bool is_accepting(AutomatonState) const { return false; }
  bool is_trap(AutomatonState) const { return false; }
  std::size_t num_states() const { return 1; }
};

/// `next` returns nothing.
struct VoidNext : GoodAutomaton {
  void next(AutomatonState, Letter) const {}
};

/// `next` returns something that is no state.
struct StringNext : GoodAutomaton {
  std::string next(AutomatonState, Letter) const { return "q0"; }
};

/// No `is_trap`: the solver could not prune dead mass.
struct NoTrap {
  AutomatonState initial() const { return 0; }
  AutomatonState next(AutomatonState q, Letter) const { return q; }
  bool is_accepting(AutomatonState) const { return false; }
  std::size_t num_states() const { return 1; }
};

/// Letters of another type are fine as long as a Letter converts to them.
struct WideLetters : GoodAutomaton {
  AutomatonState next(AutomatonState q, std::uint64_t) const { return q; }
};

// ---- Dynamics --------------------------------------------------------------------------

struct PointRobot {
  using State = Eigen::Vector2d;
  using Control = Eigen::Vector2d;
  State step(const State& x, const Control& u, double dt) const { return x + dt * u; }
  bool is_valid(const State&) const { return true; }
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  Control control_lower() const { return Control::Constant(-1.0); }
  Control control_upper() const { return Control::Constant(1.0); }
};

/// `step` returns an Eigen expression, not the State itself.
struct ExpressionStep : PointRobot {
  auto step(const State& x, const Control& u, double dt) const { return x + dt * u; }
};

/// `step` returns a state of another size.
struct WrongStateStep : PointRobot {
  Eigen::Vector3d step(const State&, const Control&, double) const { return {}; }
};

/// `step` callable only on a non-const robot.
struct MutableStep : PointRobot {
  State step(const State& x, const Control&, double) { return x; }
};

/// No control box.
struct NoControlBox {
  using State = Eigen::Vector2d;
  using Control = Eigen::Vector2d;
  State step(const State& x, const Control&, double) const { return x; }
  bool is_valid(const State&) const { return true; }
  double distance(const State&, const State&) const { return 0; }
};

/// No `State` type.
struct NoStateType {
  Eigen::Vector2d step(const Eigen::Vector2d& x, const Eigen::Vector2d&, double) const { return x; }
};

struct IndexedPointRobot : PointRobot {
  double box_distance_bound(const State&, const State&, const State&) const { return 0; }
};

struct Everywhere {
  bool operator()(const Eigen::Vector2d&) const { return true; }
};

using Single2 = sabpi::Integrated<sabpi::SingleIntegrator<2>>;
using Single1 = sabpi::Integrated<sabpi::SingleIntegrator<1>, sabpi::Euler>;
using DoorKey = sabpi::DoorKeyDynamics;

// ---- Sampler ---------------------------------------------------------------------------

struct NoDuration {
  NoDuration(const DoorKey&, const Eigen::Vector2d&, const Eigen::Vector2d&) {}
  Eigen::Vector2d sample_state(sabpi::Rng&) { return {}; }
  Eigen::Vector2d sample_control(sabpi::Rng&) { return {}; }
};

struct WrongStateSampler {
  WrongStateSampler(const DoorKey&, const Eigen::Vector2d&, const Eigen::Vector2d&) {}
  Eigen::Vector3d sample_state(sabpi::Rng&) { return {}; }
  Eigen::Vector2d sample_control(sabpi::Rng&) { return {}; }
  double sample_duration(sabpi::Rng&, double t) { return t; }
};

// ---- Expander --------------------------------------------------------------------------

/// Every member, but not constructible from the dynamics.
struct DefaultOnlyExpander {
  DefaultOnlyExpander() = default;
  void clear() {}
  void add(std::uint32_t, const Eigen::Vector2d&, std::uint32_t) {}
  std::size_t size() const { return 0; }
  template <class S>
  std::uint32_t select(sabpi::Rng&, S&) {
    return 0;
  }
};

/// `select` returns no node id.
struct VoidSelectExpander {
  explicit VoidSelectExpander(const DoorKey&) {}
  void clear() {}
  void add(std::uint32_t, const Eigen::Vector2d&, std::uint32_t) {}
  std::size_t size() const { return 0; }
  template <class S>
  void select(sabpi::Rng&, S&) {}
};

using DoorKeySampler = sabpi::UniformSampler<DoorKey>;

// ---- BeliefModel -----------------------------------------------------------------------

using HandModel = sabpi::PoHmm<Eigen::Vector2d, sabpi::test::DoorKeyAutomaton>;
using DfaModel = sabpi::DoorKeyModel<sabpi::ExplicitDfa>;

/// A PO-HMM-like model whose occupancy is an `int`, not a RegionMask.
struct IntOccupancy : HandModel {
  using HandModel::HandModel;
  int occupancy(const State&) const { return 0; }
};

template <class State, class A>
concept CanBuildModel = requires {
  typename sabpi::PoHmm<State, A>;
};

template <class D, class M, class S = sabpi::UniformSampler<DoorKey>,
          class E = sabpi::RrtExpander<DoorKey>>
concept CanSolve = requires {
  typename sabpi::SaBPI<D, M, S, E>;
};

}  // namespace

// Automaton
static_assert(sabpi::Automaton<GoodAutomaton>);
static_assert(sabpi::Automaton<sabpi::test::DoorKeyAutomaton>);
static_assert(sabpi::Automaton<sabpi::ExplicitDfa>);
static_assert(sabpi::Automaton<WideLetters>);
static_assert(!sabpi::Automaton<VoidNext>);
static_assert(!sabpi::Automaton<StringNext>);
static_assert(!sabpi::Automaton<NoTrap>);
static_assert(!sabpi::Automaton<int>);
static_assert(!sabpi::Automaton<PointRobot>);

// Dynamics and IndexableDynamics
static_assert(sabpi::Dynamics<PointRobot>);
static_assert(!sabpi::IndexableDynamics<PointRobot>);
static_assert(sabpi::IndexableDynamics<IndexedPointRobot>);
static_assert(sabpi::Dynamics<Single2>);
static_assert(sabpi::IndexableDynamics<Single2>);
static_assert(sabpi::IndexableDynamics<Single1>);
static_assert(sabpi::Dynamics<DoorKey>);
static_assert(sabpi::IndexableDynamics<DoorKey>);  // WithObstacles forwards the bound
static_assert(sabpi::Dynamics<sabpi::WithObstacles<PointRobot, Everywhere>>);
static_assert(!sabpi::IndexableDynamics<sabpi::WithObstacles<PointRobot, Everywhere>>);
static_assert(!sabpi::Dynamics<ExpressionStep>);
static_assert(!sabpi::Dynamics<WrongStateStep>);
static_assert(!sabpi::Dynamics<MutableStep>);
static_assert(!sabpi::Dynamics<NoControlBox>);
static_assert(!sabpi::Dynamics<NoStateType>);
static_assert(!sabpi::Dynamics<sabpi::SingleIntegrator<2>>);  // a model, not yet integrated
static_assert(!sabpi::Dynamics<int>);
static_assert(!sabpi::IndexableDynamics<int>);

// Sampler
static_assert(sabpi::Sampler<DoorKeySampler, DoorKey>);
static_assert(sabpi::Sampler<sabpi::UniformSampler<Single2>, Single2>);
static_assert(!sabpi::Sampler<NoDuration, DoorKey>);
// A known gap: a sampler of 3-D states passes for a 2-D robot, because Eigen's converting
// constructor is implicit, so `convertible_to` holds and the size mismatch surfaces only
// where the conversion is instantiated. (Dynamics::step uses same_as and catches it.)
static_assert(sabpi::Sampler<WrongStateSampler, DoorKey>);
static_assert(!sabpi::Sampler<DoorKeySampler, int>);

// Expander
static_assert(sabpi::Expander<sabpi::RrtExpander<DoorKey>, DoorKey, DoorKeySampler>);
static_assert(sabpi::Expander<sabpi::EstExpander<DoorKey>, DoorKey, DoorKeySampler>);
static_assert(
    sabpi::Expander<sabpi::RrtExpander<Single2>, Single2, sabpi::UniformSampler<Single2>>);
static_assert(!sabpi::Expander<sabpi::RrtExpander<Single2>, DoorKey, DoorKeySampler>);
static_assert(!sabpi::Expander<DefaultOnlyExpander, DoorKey, DoorKeySampler>);
static_assert(!sabpi::Expander<VoidSelectExpander, DoorKey, DoorKeySampler>);
static_assert(!sabpi::Expander<sabpi::RrtExpander<DoorKey>, int, DoorKeySampler>);

// BeliefModel
static_assert(sabpi::BeliefModel<HandModel>);
static_assert(sabpi::BeliefModel<DfaModel>);
static_assert(sabpi::BeliefModel<sabpi::PoHmm<Eigen::Matrix<double, 5, 1>, GoodAutomaton>>);
static_assert(!sabpi::BeliefModel<const HandModel>);  // interning needs a mutable model
static_assert(!sabpi::BeliefModel<IntOccupancy>);
static_assert(!sabpi::BeliefModel<int>);
static_assert(CanBuildModel<Eigen::Vector2d, GoodAutomaton>);
static_assert(!CanBuildModel<Eigen::Vector2d, VoidNext>);

// RegionOver
static_assert(sabpi::RegionOver<sabpi::Region, Eigen::Vector2d>);
static_assert(sabpi::RegionOver<sabpi::HalfBall, Eigen::Vector3d>);
static_assert(!sabpi::RegionOver<GoodAutomaton, Eigen::Vector2d>);

// The solver composes exactly the models of its concepts.
static_assert(CanSolve<DoorKey, HandModel>);
static_assert(CanSolve<DoorKey, DfaModel, DoorKeySampler, sabpi::EstExpander<DoorKey>>);
static_assert(!CanSolve<DoorKey, int>);
static_assert(!CanSolve<DoorKey, const HandModel>);
static_assert(!CanSolve<DoorKey, HandModel, NoDuration>);
static_assert(!CanSolve<DoorKey, HandModel, DoorKeySampler, DefaultOnlyExpander>);
static_assert(!CanSolve<NoControlBox, HandModel>);

// StuckAwareDynamics: FuelCar says when its tank cannot pay for a step; Integrated and
// WithObstacles forward it, and models without a stuck test do not grow one.
namespace stuck_aware {
using Fuel = sabpi::Integrated<sabpi::FuelCar>;
struct Anywhere {
  bool operator()(const sabpi::FuelCar::State&) const { return true; }
};
static_assert(sabpi::StuckAwareDynamics<Fuel>);
static_assert(sabpi::StuckAwareDynamics<sabpi::WithObstacles<Fuel, Anywhere>>);
static_assert(!sabpi::StuckAwareDynamics<sabpi::Integrated<sabpi::SingleIntegrator<2>>>);
}  // namespace stuck_aware
