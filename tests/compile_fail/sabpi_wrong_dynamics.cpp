// SPDX-License-Identifier: MIT
// expect-error: satisf[a-z]* .*Dynamics
// A robot type without `step(x, u, dt)` is not sabpi::Dynamics: naming the solver on it fails
// at the constraint (g++ 12: "required for the satisfaction of 'Dynamics<D>'", clang++ 14:
// "does not satisfy 'Dynamics'"), before any member of SaBPI is instantiated.
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/solver/sabpi.hpp>

#include <Eigen/Core>

namespace {

/// Everything sabpi::Dynamics asks for except `step`.
struct NoStep {
  using State = Eigen::Vector2d;
  using Control = Eigen::Vector2d;
  bool is_valid(const State&) const { return true; }
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  Control control_lower() const { return Control::Constant(-1.0); }
  Control control_upper() const { return Control::Constant(1.0); }
};

}  // namespace

int main() {
  sabpi::SaBPI<NoStep, sabpi::DoorKeyModel<sabpi::ExplicitDfa>>* solver = nullptr;
  return solver == nullptr ? 0 : 1;
}
