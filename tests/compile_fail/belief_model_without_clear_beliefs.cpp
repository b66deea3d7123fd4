// SPDX-License-Identifier: MIT
// expect-error: satisf[a-z]* .*BeliefModel.*clear_beliefs
// A belief model without `clear_beliefs()` (which every planner calls when a solve restarts)
// is not a sabpi::BeliefModel: naming the problem on it fails at the constraint, and both
// compilers name the missing member.
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/problem/problem.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

using sabpi::AutomatonState;
using sabpi::BeliefId;
using sabpi::RegionMask;

/// Every member of sabpi::BeliefModel except `clear_beliefs()`.
struct NoClearBeliefs {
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
  sabpi::BeliefView belief(BeliefId) const { return {0, {}, 0, 0}; }
  std::size_t num_beliefs() const { return 1; }
  std::size_t memory_bytes() const { return 0; }
  std::size_t num_environments() const { return 1; }
  std::size_t sample_environment(sabpi::Rng&) const { return 0; }
  AutomatonState initial_automaton_state(const State&, std::size_t) const { return 0; }
  AutomatonState automaton_step(AutomatonState q, RegionMask, std::size_t) const { return q; }
  RegionMask unvisited_observations(const State&, std::uint64_t) const { return 0; }
  std::uint32_t sample_observations(RegionMask, std::size_t, sabpi::Rng&) const { return 0; }
  bool is_accepting(AutomatonState) const { return false; }
};

}  // namespace

int main() {
  sabpi::Problem<sabpi::DoorKeyDynamics, NoClearBeliefs> problem{};
  return problem.name.empty() ? 0 : 1;
}
