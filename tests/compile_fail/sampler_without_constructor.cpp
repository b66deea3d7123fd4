// SPDX-License-Identifier: MIT
// expect-error: satisf[a-z]* .*[^a-zA-Z]Sampler<.*constructible
// A sampler with every sampling member but no `S(dynamics, lo, hi)` constructor is not a
// sabpi::Sampler: the solver fails at its constraint, and both compilers say that the
// constructibility part of the concept is what is missing, before any member of SaBPI is
// instantiated.
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/solver/sabpi.hpp>

#include <Eigen/Core>

namespace {

using Robot = sabpi::DoorKeyDynamics;

/// Everything sabpi::Sampler asks for except the constructor from (dynamics, lo, hi).
struct DefaultConstructedSampler {
  Robot::State sample_state(sabpi::Rng&) { return Robot::State::Zero(); }
  Robot::Control sample_control(sabpi::Rng&) { return Robot::Control::Zero(); }
  double sample_duration(sabpi::Rng&, double t_max) { return t_max; }
};

}  // namespace

int main() {
  sabpi::SaBPI<Robot, sabpi::DoorKeyModel<sabpi::ExplicitDfa>, DefaultConstructedSampler> solver(
      sabpi::door_key());
  return solver.value() > 0 ? 0 : 1;
}
