// SPDX-License-Identifier: MIT
// Continuous Rock-Sample: a car with half a tank of fuel looks at rocks, then samples a good one.
// Builds the benchmark, solves it with SaBPI for a fixed budget and seed, prints the value of
// the policy found and checks it by Monte-Carlo execution. Exits 1 if the value is not sound:
// a run that leaves the policy, a Monte-Carlo success rate more than 4 standard errors away,
// or a value above the optimum (0.84008 for the default prior, a point robot without fuel limit).
#include <sabpi/sabpi.hpp>

#include <cmath>
#include <cstdio>

int main() {
  auto solver = sabpi::make_sabpi(sabpi::rock_sample(), {.seed = 1});
  const auto result = solver.solve({.iterations = 100});
  const auto policy = solver.policy();
  const auto mc = sabpi::evaluate_policy(solver.problem(), policy, 20000, sabpi::Rng(1));
  const double optimum = 0.84008;
  std::printf("%s: value %.5f after %llu iterations, %zu nodes, %.2f s (optimum %.5f)\n",
              solver.problem().name.c_str(), result.value,
              static_cast<unsigned long long>(result.statistics.iterations),
              result.statistics.nodes, result.seconds, optimum);
  std::printf(
      "policy: %zu nodes, %zu branch points; Monte-Carlo %.5f +- %.5f over %zu runs, "
      "%zu mismatches\n",
      policy.size(), policy.num_branch_points(), mc.success_rate, mc.standard_error, mc.runs,
      mc.mismatches);
  const bool sound = mc.mismatches == 0 && result.value <= optimum + 1e-9 &&
                     std::abs(result.value - mc.success_rate) <= 4 * mc.standard_error + 1e-12;
  if (!sound) std::printf("NOT SOUND\n");
  return sound ? 0 : 1;
}
