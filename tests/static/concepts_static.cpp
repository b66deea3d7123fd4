// SPDX-License-Identifier: MIT
// Compile-only checks of the core concepts: each static_assert is a test, run by the compiler.
#include <Eigen/Core>
#include <cstddef>
#include <sabpi/concepts/concepts.hpp>

namespace {

struct MinimalAutomaton {
  sabpi::AutomatonState initial() const { return 0; }
  sabpi::AutomatonState next(sabpi::AutomatonState q, sabpi::Letter) const { return q; }
  bool is_accepting(sabpi::AutomatonState) const { return false; }
  bool is_trap(sabpi::AutomatonState) const { return false; }
  std::size_t num_states() const { return 1; }
};

// `next` callable only on a non-const object: the solver holds automata by const reference.
struct NonConstNext {
  sabpi::AutomatonState initial() const { return 0; }
  sabpi::AutomatonState next(sabpi::AutomatonState q, sabpi::Letter) { return q; }
  bool is_accepting(sabpi::AutomatonState) const { return false; }
  bool is_trap(sabpi::AutomatonState) const { return false; }
  std::size_t num_states() const { return 1; }
};

struct PointRobot {
  using State = Eigen::Vector2d;
  using Control = Eigen::Vector2d;
  State step(const State& x, const Control& u, double dt) const { return x + dt * u; }
  bool is_valid(const State&) const { return true; }
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  Control control_lower() const { return Control::Constant(-1.0); }
  Control control_upper() const { return Control::Constant(1.0); }
};

}  // namespace

static_assert(sabpi::Automaton<MinimalAutomaton>);
static_assert(!sabpi::Automaton<int>);
static_assert(!sabpi::Automaton<NonConstNext>);
static_assert(sabpi::Dynamics<PointRobot>);
static_assert(!sabpi::Dynamics<MinimalAutomaton>);
static_assert(!sabpi::IndexableDynamics<PointRobot>);  // no box_distance_bound
