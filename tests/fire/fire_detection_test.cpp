// SPDX-License-Identifier: MIT
// Fire Detection (include/sabpi/benchmarks/fire_detection.hpp, docs/fire_detection.md): the
// problem validates, the labels and observation regions are where the documentation puts them,
// a hover holds, solved policies agree with the Monte-Carlo evaluator, and the growth family
// n = 1..8 builds.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "../sanitized.hpp"
#include "sabpi/benchmarks/fire_detection.hpp"
#include "sabpi/evaluation/monte_carlo.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

using sabpi::ExplicitDfa;
using sabpi::FireDetectionDynamics;
using FireModel = sabpi::FireDetectionModel<ExplicitDfa>;
using FireSolver = sabpi::SaBPI<FireDetectionDynamics, FireModel>;
using State = sabpi::Quadcopter::State;

State at(double x, double y, double z) {
  return sabpi::fire_detection_hover_state(x, y, z);
}

// A prior under which observing pays: P(no fire anywhere) = 0.8 * 0.7 * 0.9 = 0.504.
const std::vector<double> balanced_prior{0.2, 0.3, 0.1};

}  // namespace

TEST_SUITE("benchmarks") {
  TEST_CASE("Fire Detection validates and has the documented parts") {
    auto problem = sabpi::fire_detection();
    CHECK_NOTHROW(problem.validate());
    CHECK(problem.name == "fire-detection");
    const auto& m = problem.model;
    CHECK(m.automaton().atoms() == std::vector<std::string>{"obs", "a", "b", "fire"});
    CHECK(m.num_environments() == 8);
    CHECK(m.environment().variables() == std::vector<std::string>{"fire0", "fire1", "fire2"});
    // The paper's prior, independent per site: P(e = 0) = 0.65 * 0.16 * 0.11.
    CHECK(m.environment().prior(0) == doctest::Approx(0.65 * 0.16 * 0.11));
    CHECK(m.environment().prior(7) == doctest::Approx(0.35 * 0.84 * 0.89));
    REQUIRE(m.labeled_regions().size() == 2);
    CHECK(m.labeled_regions()[0].name == "exit_a");
    CHECK(m.labeled_regions()[1].name == "exit_b");
    REQUIRE(m.observation_regions().size() == 6);
    const std::vector<std::string> names{"above0", "close0", "above1",
                                         "close1", "above2", "close2"};
    for (std::size_t k = 0; k < names.size(); ++k)
      CHECK(m.observation_regions()[k].name == names[k]);
    // Sensor accuracies: Z(fire_i | fire_i) per region.
    const std::size_t all = 7;  // every site burns
    CHECK(m.observation_regions()[0].model(1, all, 8) == doctest::Approx(0.7));
    CHECK(m.observation_regions()[1].model(1, all, 8) == doctest::Approx(0.9));
    CHECK(m.observation_regions()[1].model(0, 0, 8) == doctest::Approx(0.9));
    // Sampling box: workspace, |v| <= 1, |roll|, |pitch| <= 0.2, |rates| <= 0.5.
    CHECK(problem.sample_lower.head<3>() == Eigen::Vector3d(0, 0, 0));
    CHECK(problem.sample_upper.head<3>() == Eigen::Vector3d(10, 8, 4));
    CHECK(problem.sample_upper[3] == 1.0);
    CHECK(problem.sample_upper[6] == 0.2);
    CHECK(problem.sample_upper[9] == 0.5);
    CHECK_NOTHROW(FireSolver(sabpi::fire_detection(), {}));
    CHECK_THROWS_AS(sabpi::fire_detection({.site_prior = {0.5, 1.5}}), sabpi::ValidationError);
    CHECK_THROWS_AS(sabpi::fire_detection({.site_prior = {}}), sabpi::ValidationError);
  }

  TEST_CASE("Fire Detection labels and observation regions at hand-picked states") {
    const auto problem = sabpi::fire_detection();
    const auto& m = problem.model;
    const sabpi::Letter a = m.letter_of({"a"}), b = m.letter_of({"b"}),
                        fire = m.letter_of({"fire"});
    const auto sites = sabpi::fire_detection_sites(3);
    REQUIRE(sites.size() == 3);
    CHECK(sites[0] == Eigen::Vector2d(2.5, 5.0));
    CHECK(sites[1] == Eigen::Vector2d(5.0, 5.0));
    CHECK(sites[2] == Eigen::Vector2d(7.5, 5.0));

    SUBCASE("start: hovering at (5, 1, 1.5), in no region") {
      CHECK(problem.start.head<3>() == Eigen::Vector3d(5, 1, 1.5));
      CHECK(problem.start.tail<9>().isZero());
      CHECK(m.occupancy(problem.start) == 0);
      CHECK(m.unvisited_observations(problem.start, 0) == 0);
      for (std::size_t e = 0; e < 8; ++e) CHECK(m.letter(0, e) == 0);
    }
    SUBCASE("exit A is `a`, plus `fire` iff some site burns") {
      const auto occ = m.occupancy(at(0.5, 4.0, 2.0));
      CHECK(occ == 1);
      CHECK(m.letter(occ, 0) == a);
      for (std::size_t e = 1; e < 8; ++e) CHECK(m.letter(occ, e) == (a | fire));
      CHECK(m.occupancy(at(1.0, 0.5, 0.0)) == 1);  // closed box: its corner counts
      CHECK(m.occupancy(at(1.01, 4.0, 2.0)) == 0);
      CHECK(m.occupancy(at(0.5, 7.6, 2.0)) == 0);
    }
    SUBCASE("exit B is `b`, plus `fire` iff some site burns") {
      const auto occ = m.occupancy(at(9.5, 1.0, 3.5));
      CHECK(occ == 2);
      CHECK(m.letter(occ, 0) == b);
      for (std::size_t e = 1; e < 8; ++e) CHECK(m.letter(occ, e) == (b | fire));
      CHECK(m.occupancy(at(8.99, 1.0, 3.5)) == 0);
    }
    SUBCASE("above: the dome of radius 0.8 over z = 2.5 above each site") {
      for (std::size_t i = 0; i < 3; ++i) {
        CAPTURE(i);
        const auto above = sabpi::RegionMask{1} << (2 * i);
        CHECK(m.unvisited_observations(at(sites[i].x(), sites[i].y(), 2.6), 0) == above);
        CHECK(m.unvisited_observations(at(sites[i].x() + 0.5, sites[i].y(), 3.0), 0) == above);
        CHECK(m.unvisited_observations(at(sites[i].x(), sites[i].y(), 2.4), 0) == 0);  // below cut
        CHECK(m.unvisited_observations(at(sites[i].x(), sites[i].y(), 3.31), 0) == 0);
        CHECK(m.unvisited_observations(at(sites[i].x(), sites[i].y(), 2.6), above) == 0);  // seen
        CHECK(m.occupancy(at(sites[i].x(), sites[i].y(), 2.6)) == 0);  // no label
      }
    }
    SUBCASE("close: the dome of radius 0.8 on the ground over each site") {
      for (std::size_t i = 0; i < 3; ++i) {
        CAPTURE(i);
        const auto close = sabpi::RegionMask{1} << (2 * i + 1);
        CHECK(m.unvisited_observations(at(sites[i].x(), sites[i].y(), 0.3), 0) == close);
        CHECK(m.unvisited_observations(at(sites[i].x(), sites[i].y() - 0.7, 0.2), 0) == close);
        CHECK(m.unvisited_observations(at(sites[i].x(), sites[i].y(), 0.85), 0) == 0);
        CHECK(m.unvisited_observations(at(sites[i].x() + 0.6, sites[i].y(), 0.6), 0) == 0);
      }
    }
    SUBCASE("hard trees: (3.75, 3.5) and (6.25, 3.5), radius 0.35, 3 m tall") {
      const auto trees = sabpi::fire_detection_trees(3);
      REQUIRE(trees.size() == 2);
      CHECK(trees[0].cx == 3.75);
      CHECK(trees[1].cx == 6.25);
      CHECK(trees[0].cy == 3.5);
      const auto& d = problem.dynamics;
      CHECK_FALSE(d.is_valid(at(3.75, 3.5, 1.0)));
      CHECK_FALSE(d.is_valid(at(6.25 + 0.3, 3.5, 2.9)));
      CHECK(d.is_valid(at(3.75, 3.5, 3.1)));  // over the canopy
      CHECK(d.is_valid(at(3.75 + 0.4, 3.5, 1.0)));
      CHECK(d.is_valid(at(5.0, 3.5, 1.0)));  // between the trees
    }
    SUBCASE("soft trees: valid states labelled `obs`") {
      const auto soft = sabpi::fire_detection({.hard_trees = false});
      const auto& ms = soft.model;
      REQUIRE(ms.labeled_regions().size() == 4);
      const State in_tree = at(3.75, 3.5, 1.0);
      CHECK(soft.dynamics.is_valid(in_tree));
      const auto occ = ms.occupancy(in_tree);
      CHECK(occ == 4);
      CHECK(ms.letter(occ, 3) == ms.letter_of({"obs"}));
      CHECK(ms.occupancy(at(3.75, 3.5, 3.1)) == 0);
    }
    SUBCASE("the quadcopter's limits") {
      const auto& d = problem.dynamics;
      State s = at(5, 4, 2);
      s[3] = 1.9;
      CHECK(d.is_valid(s));
      s[3] = 2.1;  // speed_max = 2 m/s
      CHECK_FALSE(d.is_valid(s));
      s = at(5, 4, 2);
      s[6] = 0.7;  // tilt_max = pi / 4
      CHECK(d.is_valid(s));
      s[6] = 0.8;
      CHECK_FALSE(d.is_valid(s));
      CHECK_FALSE(d.is_valid(at(5, 4, 4.1)));
      CHECK_FALSE(d.is_valid(at(-0.1, 4, 2)));
      CHECK(d.is_valid(at(5, 4, 0.0)));  // on the ground
    }
  }

  TEST_CASE("Fire Detection hover holds the quadcopter in place for 10 s") {
    const auto problem = sabpi::fire_detection();
    const auto u = sabpi::fire_detection_hover_control();
    CHECK(u[0] == doctest::Approx(0.468 * 9.81));
    CHECK(u[0] >= problem.dynamics.control_lower()[0]);
    CHECK(u[0] <= problem.dynamics.control_upper()[0]);
    State x = problem.start;
    for (int i = 0; i < 200; ++i) {
      x = problem.dynamics.step(x, u, 0.05);
      REQUIRE(problem.dynamics.is_valid(x));
    }
    CHECK((x - problem.start).norm() < 1e-9);
    CHECK(problem.model.occupancy(x) == 0);
  }

  TEST_CASE("Fire Detection solved values agree with Monte-Carlo within 4 standard errors") {
    // 20000 runs (2000 under the sanitizers); |value - success rate| <= 4 standard errors, and
    // no run leaves the policy.
    auto check = [](sabpi::Problem<FireDetectionDynamics, FireModel> problem, std::uint64_t seed,
                    std::uint64_t iterations) {
      CAPTURE(seed);
      FireSolver solver(std::move(problem), {.seed = seed});
      sabpi::Limits limits;
      limits.iterations = iterations;
      solver.solve(limits);
      const double v = solver.value();
      const auto mc =
          sabpi::evaluate_policy(solver.problem().dynamics, solver.problem().model, solver.policy(),
                                 sabpi::test::monte_carlo_runs, sabpi::Rng(300 + seed));
      MESSAGE("seed " << seed << ": value " << v << ", Monte-Carlo " << mc.success_rate
                      << ", branch points " << solver.policy().num_branch_points());
      CHECK(v >= 0.0);
      CHECK(v <= 1.0);
      CHECK(mc.mismatches == 0);
      CHECK(std::abs(v - mc.success_rate) <=
            4 * std::max(mc.standard_error, 1.0 / sabpi::test::monte_carlo_runs));
      return v;
    };
    SUBCASE("from the documented start, balanced prior") {
      // An exit alone is worth max(P(no fire), P(fire)) = 0.504 (B) or 0.496 (A); seeds 1-3
      // reach one after 3, 23 and 23 iterations, so at least one of 5 must within 30.
      // Five seeds: the soundness check of the benchmarks issue.
      double best = 0;
      for (std::uint64_t seed = 1; seed <= 5; ++seed)
        best =
            std::max(best, check(sabpi::fire_detection({.site_prior = balanced_prior}), seed, 30));
      CHECK(best >= 0.496 - 1e-9);
    }
    SUBCASE("from inside the above dome of site 1: a policy that branches at once") {
      auto problem = sabpi::fire_detection({.site_prior = balanced_prior});
      problem.start = at(5.0, 5.0, 2.7);
      REQUIRE(problem.model.unvisited_observations(problem.start, 0) == 4);
      check(problem, 4, 70);
    }
  }

  TEST_CASE("Fire Detection growth family n = 1..8 sites with 2^n environment states") {
    for (std::size_t n = 1; n <= 8; ++n) {
      CAPTURE(n);
      const auto problem = sabpi::fire_detection({.site_prior = std::vector<double>(n, 0.3)});
      CHECK_NOTHROW(problem.validate());
      CHECK(problem.model.num_environments() == (std::size_t{1} << n));
      CHECK(problem.model.observation_regions().size() == 2 * n);
      const auto sites = sabpi::fire_detection_sites(n);
      REQUIRE(sites.size() == n);
      // Sites inside the workspace, clear of the exits, their domes disjoint, trees clear.
      for (std::size_t i = 0; i < n; ++i) {
        CHECK(sites[i].x() - 0.8 > 1.0);
        CHECK(sites[i].x() + 0.8 < 9.0);
        for (std::size_t j = i + 1; j < n; ++j) CHECK((sites[i] - sites[j]).norm() > 1.6);
        for (const auto& t : sabpi::fire_detection_trees(n))
          CHECK((sites[i] - Eigen::Vector2d(t.cx, t.cy)).norm() > 0.8 + t.radius);
        CHECK(problem.model.occupancy(at(sites[i].x(), sites[i].y(), 0.3)) == 0);
      }
      FireSolver solver(problem, {.k = 50});
      sabpi::Limits limits;
      limits.iterations = 2;
      CHECK(solver.solve(limits).statistics.iterations == 2);
    }
    CHECK_THROWS_AS(sabpi::fire_detection({.site_prior = std::vector<double>(9, 0.3)}),
                    sabpi::ValidationError);
  }
}
