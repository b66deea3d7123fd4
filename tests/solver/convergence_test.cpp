// SPDX-License-Identifier: MIT
// Convergence: SaBPI reaches the closed-form optimum on every seed of observe-then-choose
// problems (Gaps: perfect and noisy sensors, one sensor with an outcome per gap and one
// boolean sensor per gap entered on the same step) and of Door-Key, within an iteration budget;
// and the returned value stays the exact success probability of the returned policy.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../sanitized.hpp"
#include "sabpi/benchmarks/door_key.hpp"
#include "sabpi/benchmarks/gaps.hpp"
#include "sabpi/evaluation/monte_carlo.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

using GapsSolver = sabpi::SaBPI<sabpi::GapsDynamics, sabpi::GapsModel<sabpi::ExplicitDfa>>;

// The AddressSanitizer build (quality.sanitizers) checks memory safety on the first seeds only:
// it runs about ten times slower, and the convergence claim is the Release build's to check.
constexpr int seeds_checked = sabpi::test::sanitized ? 2 : 20;

/// Solves `params` with seeds 1..seeds; every seed must reach the optimum within `iterations`.
void every_seed_reaches(const sabpi::GapsParams& params, double optimum, int seeds,
                        std::uint64_t iterations) {
  for (int seed = 1; seed <= seeds; ++seed) {
    CAPTURE(seed);
    GapsSolver solver(sabpi::gaps(params), {.seed = static_cast<std::uint64_t>(seed)});
    const auto r = solver.solve({.iterations = iterations, .target_value = optimum});
    CHECK(r.value == doctest::Approx(optimum).epsilon(1e-9));
    CHECK(r.reason == sabpi::StopReason::target);
    CHECK(solver.policy().value() == doctest::Approx(r.value).epsilon(1e-12));
  }
}

}  // namespace

TEST_SUITE("solver") {
  TEST_CASE("Gaps: the closed-form optimum, worked by hand") {
    // Prior (0.5, 0.25, 0.25) over the open gap; blind, the best gap is gap 0: 0.5.
    CHECK(sabpi::gaps_optimum({}) == doctest::Approx(1.0));
    // One sensor naming the open gap right with P 0.7, else one of the other two (0.15 each):
    // report 0 -> gap 0 (0.5 * 0.7 = 0.35 against 0.25 * 0.15); report 1 -> gap 1 (0.25 * 0.7 =
    // 0.175 against 0.5 * 0.15 = 0.075); report 2 likewise: 0.35 + 2 * 0.175 = 0.7.
    CHECK(sabpi::gaps_optimum({.accuracy = 0.7}) == doctest::Approx(0.7));
    // Three boolean sensors "gap i open?", each right with P 0.8: over the 8 joint reports,
    // sum of max_i P(report, gap i open) = 0.752 (e.g. report "only gap 0 open": 0.5 * 0.512).
    CHECK(sabpi::gaps_optimum({.accuracy = 0.8, .sensor = sabpi::GapsSensor::per_gap}) ==
          doctest::Approx(0.752));
    // Useless sensor: the blind value.
    CHECK(sabpi::gaps_optimum({.open_prior = {0.6, 0.4}, .accuracy = 0.5}) == doctest::Approx(0.6));
    CHECK_THROWS_AS(sabpi::gaps_optimum({.open_prior = {1.0}}), sabpi::ValidationError);
  }

  TEST_CASE("Gaps, perfect sensor: every seed of 20 reaches 1 (blind: 0.5)") {
    every_seed_reaches({}, 1.0, seeds_checked, 300);
  }

  TEST_CASE("Gaps, noisy sensor: every seed of 20 reaches the optimum 0.7 (blind: 0.5)") {
    every_seed_reaches({.accuracy = 0.7}, 0.7, seeds_checked, 600);
  }

  TEST_CASE("Gaps, three sensors entered on one step: every seed of 20 reaches 1") {
    every_seed_reaches({.sensor = sabpi::GapsSensor::per_gap}, 1.0, seeds_checked, 300);
  }

  TEST_CASE("Gaps, three noisy sensors entered on one step: every seed of 20 reaches 0.752") {
    // Seed 14 is the slowest: 1040 iterations (6.2 million nodes, 17 s); the others need at
    // most 298.
    every_seed_reaches({.accuracy = 0.8, .sensor = sabpi::GapsSensor::per_gap}, 0.752,
                       seeds_checked, 1200);
  }

  TEST_CASE("Gaps: the converged policy's value is what executing it gives") {
    GapsSolver solver(sabpi::gaps({.accuracy = 0.7}), {.seed = 3});
    // 0.7 is this problem's optimum (docs/semantics.md): the solve stops there, "optimal".
    const auto r = solver.solve({.iterations = 600, .optimum = 0.7});
    REQUIRE(r.value == doctest::Approx(0.7));
    CHECK(r.reason == sabpi::StopReason::optimal);
    const auto mc = sabpi::evaluate_policy(solver.problem().dynamics, solver.problem().model,
                                           solver.policy(), 20000, sabpi::Rng(11));
    CHECK(mc.mismatches == 0);
    CHECK(std::abs(mc.success_rate - 0.7) < 4 * mc.standard_error + 1e-9);
  }

  TEST_CASE("Door-Key: the seeds that stalled at 2/3 before branch expansion reach 1") {
    // Seeds 2, 8, 10, 14, 16 and 20 stayed at 2/3 for 1000 iterations with per-mode trees
    // grown from the selected chain only.
    using DoorKeySolver =
        sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>>;
    const std::vector<std::uint64_t> stalled = {2, 8, 10, 14, 16, 20};
    for (std::uint64_t seed : stalled) {
      if (sabpi::test::sanitized && seed > 8) break;  // two of them under the sanitizers
      CAPTURE(seed);
      DoorKeySolver solver(sabpi::door_key(), {.seed = seed});
      const auto r = solver.solve({.iterations = 1000, .target_value = 1.0});
      CHECK(r.value == doctest::Approx(1.0));
    }
  }

  TEST_CASE("replay = 0 is the plain Explore step; replay outside [0, 1] is refused") {
    GapsSolver plain(sabpi::gaps(), {.seed = 1, .replay = 0});
    plain.solve({.iterations = 20});
    CHECK(plain.statistics().replays == 0);
    GapsSolver replaying(sabpi::gaps(), {.seed = 1});
    replaying.solve({.iterations = 20});
    CHECK(replaying.statistics().replays > 0);
    CHECK_THROWS_AS(GapsSolver(sabpi::gaps(), {.replay = 1.5}), sabpi::ValidationError);
    CHECK_THROWS_AS(GapsSolver(sabpi::gaps(), {.replay = -0.1}), sabpi::ValidationError);
  }
}
