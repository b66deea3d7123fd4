// SPDX-License-Identifier: MIT
// expect-error: satisf[a-z]* .*BeliefModelFor
// A belief model over 3-D states for a 2-D robot: the problem fails at BeliefModelFor,
// instead of deep inside Eigen (a fixed-size conversion) or, for dynamic sizes, not at all.
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/belief/po_hmm.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/problem/problem.hpp>

#include <Eigen/Core>

int main() {
  using Model = sabpi::PoHmm<Eigen::Vector3d, sabpi::ExplicitDfa>;
  sabpi::Problem<sabpi::DoorKeyDynamics, Model>* problem = nullptr;
  return problem == nullptr ? 0 : 1;
}
