// SPDX-License-Identifier: MIT
// The oracle upper bound (docs/oracle.md): exact values on cases worked by hand,
// topology (Fork is not a teleport problem), stability under the grid resolution, and the
// bound against the values SaBPI reaches.

#include <doctest/doctest.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "../sanitized.hpp"
#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/benchmarks/door_key.hpp"
#include "sabpi/benchmarks/fire_detection.hpp"
#include "sabpi/benchmarks/fork.hpp"
#include "sabpi/benchmarks/rock_sample.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/single_integrator.hpp"
#include "sabpi/dynamics/with_obstacles.hpp"
#include "sabpi/oracle/upper_bound.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

using sabpi::ExplicitDfa;

// Modest resolutions keep the suite fast; docs/oracle.md has the figures at 200 (2-D) and 60
// (3-D), which agree with these.
constexpr sabpi::OracleParams planar{.dims = 2, .resolution = 80};
constexpr sabpi::OracleParams spatial{.dims = 3, .resolution = 30};

// The value of "look at every sensor, then commit to the variable with the best posterior":
// sum over report vectors r of max_i P(variable i true, r). With sensors free to visit and
// the commitment the only way to succeed, this is the relaxed optimum of Fork (a passage is
// open) and of Rock-Sample (a rock is good). Independent variables with prior p_i and sensor
// accuracy a: P(x_i = 1, r_i = 1) = p_i a, P(x_i = 1, r_i = 0) = p_i (1 - a),
// P(r_i = 1) = p_i a + (1 - p_i)(1 - a).
double look_all_then_commit(const std::vector<double>& p, double a) {
  const std::size_t n = p.size();
  double total = 0;
  for (std::uint32_t r = 0; r < (1U << n); ++r) {
    double best = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double joint = 1;
      for (std::size_t j = 0; j < n; ++j) {
        const bool good_report = (r >> j) & 1U;
        joint *= j == i ? p[j] * (good_report ? a : 1 - a)
                        : p[j] * (good_report ? a : 1 - a) + (1 - p[j]) * (good_report ? 1 - a : a);
      }
      best = std::max(best, joint);
    }
    total += best;
  }
  return total;
}

template <class Problem>
double sabpi_value(const Problem& problem, std::uint64_t seed, std::uint64_t iterations) {
  sabpi::SaBPI<typename Problem::DynamicsType, typename Problem::ModelType> solver(problem,
                                                                                   {.seed = seed});
  sabpi::Limits limits;
  limits.iterations = iterations;
  solver.solve(limits);
  return solver.value();
}

// Door-Key's keys and door behind a wall across the whole workspace, y in [4, 5], with one
// opening x in (gap_lo, gap_hi); thickness moves the wall's lower edge to 5 - thickness.
struct WallWithGap {
  double gap_lo = 0, gap_hi = 0, thickness = 1;
  template <class S>
  bool operator()(const S& x) const {
    if (x[1] < 5 - thickness || x[1] > 5) return true;
    return x[0] > gap_lo && x[0] < gap_hi;
  }
};
using GapDynamics =
    sabpi::WithObstacles<sabpi::Integrated<sabpi::SingleIntegrator<2>>, WallWithGap>;

sabpi::Problem<GapDynamics, sabpi::DoorKeyModel<ExplicitDfa>> door_key_behind_wall(
    WallWithGap wall) {
  auto base = sabpi::door_key();
  sabpi::SingleIntegratorParams<2> robot;
  robot.position_lower = Eigen::Vector2d(0, 0);
  robot.position_upper = Eigen::Vector2d(10, 10);
  GapDynamics dynamics(
      sabpi::Integrated<sabpi::SingleIntegrator<2>>(sabpi::SingleIntegrator<2>(robot)), wall);
  return {"door-key-behind-wall", dynamics,         std::move(base.model), base.start,
          base.sample_lower,      base.sample_upper};
}

// Fire Detection's bound, computed once (it is the slowest case).
const sabpi::OracleResult& fire_oracle() {
  static const sabpi::OracleResult r = sabpi::oracle_upper_bound(sabpi::fire_detection(), spatial);
  return r;
}

}  // namespace

TEST_SUITE("oracle") {
  TEST_CASE("door-key bound is 1") {
    // Perfect looks at each key, one after another, then the door: 1.
    const auto r = sabpi::oracle_upper_bound(sabpi::door_key(), planar);
    CHECK(r.converged);
    CHECK(r.value == doctest::Approx(1.0).epsilon(1e-12));
    // The free space, three keys, the door.
    CHECK(r.cells == 5);
    const auto skewed =
        sabpi::oracle_upper_bound(sabpi::door_key({.key_prior = {0.1, 0.2, 0.7}}), planar);
    CHECK(skewed.value == doctest::Approx(1.0).epsilon(1e-12));
  }

  TEST_CASE("fork default is the hand-worked 0.65") {
    // Priors: each passage blocked with P 0.5; accuracy 0.8. The looks are free in the
    // relaxation, so look at both, then take the passage with the best posterior of "open".
    // P(L open, report open) = 0.5 * 0.8 = 0.4, P(L open, report blocked) = 0.1, each report
    // P 0.5; the same on the right. Reports (o, o): max(0.4 * 0.5, 0.5 * 0.4) = 0.2;
    // (o, b): max(0.4 * 0.5, 0.5 * 0.1) = 0.2; (b, o): 0.2; (b, b): max(0.05, 0.05) = 0.05.
    // Sum 0.65 = 13/20, as docs/benchmarks.md (one look, then the other passage if reported
    // blocked: 0.5 * 0.8 + 0.5 * 0.5). No look: 0.5.
    const auto r = sabpi::oracle_upper_bound(sabpi::fork(), planar);
    CHECK(r.converged);
    CHECK(r.value == doctest::Approx(0.65).epsilon(1e-12));
    CHECK(r.value == doctest::Approx(look_all_then_commit({0.5, 0.5}, 0.8)).epsilon(1e-12));
    // The teleport check: a bound that ignores the order of regions would reach the exit
    // without entering a passage and report 1. Respecting topology, it is far below.
    CHECK(r.value < 0.99);
  }

  TEST_CASE("fork with other priors and accuracy") {
    // P(left blocked) 0.3, P(right blocked) 0.6, accuracy 0.9: P(open) 0.7 and 0.4.
    // Left: P(open, report o) = 0.63, P(open, report b) = 0.07, P(report o) = 0.66, P(b) = 0.34.
    // Right: P(open, o) = 0.36, P(open, b) = 0.04, P(o) = 0.42, P(b) = 0.58.
    // (o, o): max(0.63 * 0.42, 0.66 * 0.36) = max(0.2646, 0.2376) = 0.2646
    // (o, b): max(0.63 * 0.58, 0.66 * 0.04) = 0.3654
    // (b, o): max(0.07 * 0.42, 0.34 * 0.36) = 0.1224
    // (b, b): max(0.07 * 0.58, 0.34 * 0.04) = 0.0406
    // Sum 0.793 (no look: 0.7; look left only: 0.63 + 0.136 = 0.766).
    const auto r = sabpi::oracle_upper_bound(
        sabpi::fork({.left_blocked = 0.3, .right_blocked = 0.6, .accuracy = 0.9}), planar);
    CHECK(r.converged);
    CHECK(r.value == doctest::Approx(0.793).epsilon(1e-12));
    CHECK(r.value == doctest::Approx(look_all_then_commit({0.7, 0.4}, 0.9)).epsilon(1e-12));
  }

  TEST_CASE("fork cell graph respects topology") {
    // Cells: free space below the walls, two sensor discs, two passages, free space above the
    // walls, the exit strip: 7. Every path from the start to the exit crosses a passage cell.
    // Edges: below-left sensor, below-right sensor, below-left passage, below-right passage,
    // left passage-above, right passage-above, above-exit: 7 at a grid step of 0.1 m. (At
    // 0.125 m, resolution 80, the 0.25 m gap between a sensor disc and its passage is two
    // voxels, and the conservative adjacency also links each disc to its passage: 9 edges,
    // harmless here, since the cell in between carries no label.)
    const auto g = sabpi::oracle_cell_graph(sabpi::fork(), {.resolution = 100});
    CHECK(g.cells.size() == 7);
    CHECK(g.edges() == 7);
    CHECK(sabpi::oracle_cell_graph(sabpi::fork(), planar).edges() == 9);
    const auto& model = sabpi::fork().model;
    const sabpi::RegionMask passages = 0b011, exit = 0b100;  // labeled regions 0, 1 and 2
    REQUIRE(model.labeled_regions().size() == 3);
    std::vector<bool> seen(g.cells.size(), false);
    std::vector<std::size_t> frontier{g.start};
    seen[g.start] = true;
    bool reached_exit = false;
    for (std::size_t i = 0; i < frontier.size(); ++i)
      for (std::size_t next : g.adjacent[frontier[i]]) {
        if (seen[next] || (g.cells[next].occupancy & passages)) continue;
        seen[next] = true;
        reached_exit = reached_exit || (g.cells[next].occupancy & exit);
        frontier.push_back(next);
      }
    CHECK_FALSE(reached_exit);
    CHECK(g.cells[g.start].occupancy == 0);
  }

  TEST_CASE("the bound does not depend on the resolution") {
    for (int res : {40, 100}) {
      CAPTURE(res);
      CHECK(sabpi::oracle_upper_bound(sabpi::fork(), {.resolution = res}).value ==
            doctest::Approx(0.65).epsilon(1e-12));
      CHECK(sabpi::oracle_upper_bound(sabpi::door_key(), {.resolution = res}).value ==
            doctest::Approx(1.0).epsilon(1e-12));
    }
  }

  TEST_CASE("rock-sample with one rock is its prior") {
    // The only way to succeed is to sample the rock; a look cannot offer an alternative, so
    // the optimum samples it whatever the report: P(good) = 0.6.
    const auto r = sabpi::oracle_upper_bound(
        sabpi::rock_sample({.good_prior = {0.6}, .rocks = {{6.0, 3.0}}}), planar);
    CHECK(r.converged);
    CHECK(r.value == doctest::Approx(0.6).epsilon(1e-12));
    // Free space, the sensor disc, the sample disc inside it.
    CHECK(r.cells == 3);
  }

  TEST_CASE("rock-sample with two rocks looks at both") {
    // Priors 0.5 and 0.6, accuracy 0.8. Rock 0: P(good, report g) = 0.4, P(good, b) = 0.1,
    // P(g) = P(b) = 0.5. Rock 1: P(good, g) = 0.48, P(good, b) = 0.12, P(g) = 0.56,
    // P(b) = 0.44. Look at both, sample the best posterior:
    // (g, g): max(0.4 * 0.56, 0.5 * 0.48) = max(0.224, 0.24) = 0.24
    // (g, b): max(0.4 * 0.44, 0.5 * 0.12) = max(0.176, 0.06) = 0.176
    // (b, g): max(0.1 * 0.56, 0.5 * 0.48) = 0.24
    // (b, b): max(0.1 * 0.44, 0.5 * 0.12) = max(0.044, 0.06) = 0.06
    // Sum 0.716 = 179/250 (no look: 0.6; one look at either rock: 0.7).
    const auto r = sabpi::oracle_upper_bound(
        sabpi::rock_sample({.good_prior = {0.5, 0.6}, .rocks = {{3.0, 7.0}, {6.0, 3.0}}}), planar);
    CHECK(r.converged);
    CHECK(r.value == doctest::Approx(0.716).epsilon(1e-12));
    CHECK(r.value == doctest::Approx(look_all_then_commit({0.5, 0.6}, 0.8)).epsilon(1e-12));
  }

  TEST_CASE("rock-sample paper priors") {
    // Three rocks, docs/benchmarks.md: 10501/12500 = 0.84008 (prior a), 113/125 = 0.904 (b).
    const auto merged = sabpi::oracle_upper_bound(sabpi::rock_sample(), planar);
    CHECK(merged.value == doctest::Approx(10501.0 / 12500.0).epsilon(1e-12));
    // Beliefs equal up to rounding merged (the default) or not: the same value, fewer states.
    sabpi::OracleParams exact = planar;
    exact.merge_rounding = false;
    const auto separate = sabpi::oracle_upper_bound(sabpi::rock_sample(), exact);
    CHECK(separate.value == doctest::Approx(merged.value).epsilon(1e-14));
    CHECK(separate.states > merged.states);
    CHECK(sabpi::oracle_upper_bound(
              sabpi::rock_sample({.good_prior = sabpi::rock_sample_paper_prior_b}), planar)
              .value == doctest::Approx(113.0 / 125.0).epsilon(1e-12));
  }

  TEST_CASE("fire detection looks at every site") {
    // Six free looks (above 0.7, close 0.9 at each of three sites, prior 0.35, 0.84, 0.89),
    // then exit A if P(some fire | reports) >= P(none | reports), else B:
    // sum over the 64 report vectors of max(P(fire, r), P(no fire, r)) = 0.9892334448
    // (exact rational arithmetic; no look, exit A: 1 - 0.65 * 0.16 * 0.11 = 0.98856).
    const auto& r = fire_oracle();
    CHECK(r.converged);
    CHECK(r.value == doctest::Approx(0.9892334448).epsilon(1e-9));
    CHECK(r.value > 1 - 0.65 * 0.16 * 0.11 + 1e-4);
    // With the default parameters the workspace dimension comes from the quadcopter (3) and
    // the resolution is 64 per axis. A 2-D slice at the start's height would miss every dome:
    // 0.98856, below the bound (and not a bound).
    const auto by_default = sabpi::oracle_upper_bound(sabpi::fire_detection());
    CHECK(by_default.dims == 3);
    CHECK(by_default.resolution == 64);
    CHECK(by_default.value == doctest::Approx(0.9892334448).epsilon(1e-9));
    CHECK(sabpi::oracle_upper_bound(sabpi::fire_detection(), {.dims = 2, .resolution = 40}).value ==
          doctest::Approx(1 - 0.65 * 0.16 * 0.11).epsilon(1e-12));
    CHECK(sabpi::oracle_upper_bound(sabpi::fork(), {.resolution = 40}).dims == 2);
  }

  TEST_CASE("a custom embedding") {
    // Fuel is dropped by the relaxation: a full tank instead of the start's half changes
    // nothing.
    const auto problem =
        sabpi::rock_sample({.good_prior = {0.5, 0.6}, .rocks = {{3.0, 7.0}, {6.0, 3.0}}});
    auto full_tank = [&](const Eigen::VectorXd& p) {
      auto x = problem.start;
      x.head<2>() = p;
      x[4] = 1.0;
      return x;
    };
    CHECK(sabpi::oracle_upper_bound(problem, full_tank, planar).value ==
          doctest::Approx(0.716).epsilon(1e-12));
    CHECK_THROWS_AS(sabpi::oracle_upper_bound(problem, {.dims = 4}), sabpi::ValidationError);
  }

  TEST_CASE("the stated limit: features thinner than the grid step") {
    // The keys lie behind a wall, the start and the door in front of it. Without a way to a
    // key the task fails (the door before the correct key traps): bound 0; through any
    // opening: 1.
    const auto wide = door_key_behind_wall({.gap_lo = 4.5, .gap_hi = 5.5});
    CHECK(sabpi::oracle_upper_bound(wide, {.resolution = 40}).value ==
          doctest::Approx(1.0).epsilon(1e-12));
    // A 3 cm opening, x in (5, 5.03): at 100 voxels per axis (step 0.1 m) no sample point
    // falls in it and the bound misses the connection (0, below the true relaxed value 1);
    // at 500 (step 0.02 m) the corner column x = 5.02 lies in it and the bound is 1.
    const auto narrow = door_key_behind_wall({.gap_lo = 5.0, .gap_hi = 5.03});
    CHECK(sabpi::oracle_upper_bound(narrow, {.resolution = 100}).value == 0.0);
    CHECK(sabpi::oracle_upper_bound(narrow, {.resolution = 500}).value ==
          doctest::Approx(1.0).epsilon(1e-12));
    // A closed wall: 1 m thick it separates the keys (0); 1 cm thick, y in [4.99, 5], it holds
    // no whole layer of sample points, the voxels on both sides count as free and connect
    // through it: the bound leaks (1 instead of 0), higher and still sound.
    CHECK(sabpi::oracle_upper_bound(door_key_behind_wall({}), {.resolution = 40}).value == 0.0);
    const auto thin = door_key_behind_wall({.thickness = 0.01});
    CHECK(sabpi::oracle_upper_bound(thin, {.resolution = 100}).value ==
          doctest::Approx(1.0).epsilon(1e-12));
  }

  TEST_CASE("no sabpi value exceeds the bound") {
    const auto door = sabpi::door_key();
    const auto fork = sabpi::fork();
    const auto rock = sabpi::rock_sample();
    const double door_bound = sabpi::oracle_upper_bound(door, planar).value;
    const double fork_bound = sabpi::oracle_upper_bound(fork, planar).value;
    const double rock_bound = sabpi::oracle_upper_bound(rock, planar).value;
    // 30 iterations under the sanitizers (the bound holds at any budget; 43 s there for 100).
    const std::uint64_t iterations = sabpi::test::sanitized ? 30 : 100;
    for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(3, 1); ++seed) {
      CAPTURE(seed);
      CHECK(sabpi_value(door, seed, iterations) <= door_bound + 1e-9);
      CHECK(sabpi_value(fork, seed, iterations) <= fork_bound + 1e-9);
      CHECK(sabpi_value(rock, seed, iterations) <= rock_bound + 1e-9);
    }
    // Fire Detection: 15 iterations per seed (its 12-state quadcopter is slower to grow).
    const auto fire = sabpi::fire_detection();
    const double fire_bound = fire_oracle().value;
    for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(3, 1); ++seed) {
      CAPTURE(seed);
      CHECK(sabpi_value(fire, seed, 15) <= fire_bound + 1e-9);
    }
  }
}

// The figures of docs/oracle.md, at the default resolutions (200 in 2-D, 64 in 3-D). Skipped
// by default; run with
//   build/tests/test_oracle -tc="oracle figures" --no-skip
TEST_CASE("oracle figures" * doctest::skip()) {
  auto row = [](const char* name, const auto& problem, sabpi::OracleParams params) {
    const auto r = sabpi::oracle_upper_bound(problem, params);
    std::printf("| %s | %d | %.10g | %zu | %zu | %zu | %zu | %zu | %.3f |\n", name, r.resolution,
                r.value, r.cells, r.edges, r.states, r.beliefs, r.iterations, r.seconds);
    CHECK(r.converged);
  };
  std::printf(
      "| problem | voxels/axis | bound | cells | edges | states | beliefs | sweeps | s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  row("Door-Key", sabpi::door_key(), {});
  row("Fork", sabpi::fork(), {});
  row("Fork 0.3/0.6/0.9", sabpi::fork({.left_blocked = 0.3, .right_blocked = 0.6, .accuracy = 0.9}),
      {});
  row("Rock-Sample a", sabpi::rock_sample(), {});
  row("Rock-Sample b", sabpi::rock_sample({.good_prior = sabpi::rock_sample_paper_prior_b}), {});
  row("Rock-Sample 1 rock", sabpi::rock_sample({.good_prior = {0.6}, .rocks = {{6.0, 3.0}}}), {});
  row("Rock-Sample 2 rocks",
      sabpi::rock_sample({.good_prior = {0.5, 0.6}, .rocks = {{3.0, 7.0}, {6.0, 3.0}}}), {});
  row("Fire Detection", sabpi::fire_detection(), {.dims = 3});
  row("Fire Detection, tree labels", sabpi::fire_detection({.hard_trees = false}), {.dims = 3});
}
