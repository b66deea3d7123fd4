// SPDX-License-Identifier: MIT
// The Fork and Rock-Sample benchmarks and the randomised prior: geometry and labels at
// hand-picked states, the task automaton on them, and solver soundness against the
// independent Monte-Carlo evaluator.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "../sanitized.hpp"
#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/benchmarks/fork.hpp"
#include "sabpi/benchmarks/priors.hpp"
#include "sabpi/benchmarks/rock_sample.hpp"
#include "sabpi/evaluation/monte_carlo.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

using sabpi::ExplicitDfa;
using ForkSolver = sabpi::SaBPI<sabpi::ForkDynamics, sabpi::ForkModel<ExplicitDfa>>;
using RockSolver = sabpi::SaBPI<sabpi::RockSampleDynamics, sabpi::RockSampleModel<ExplicitDfa>>;
constexpr double pi = std::numbers::pi;

// Optimum of Fork with the defaults, by hand: every passage open with P 0.5; a look reports
// the truth with P 0.8. Look at one passage: reported open (P 0.5) -> P(open) = 0.8, take it;
// reported blocked -> take the other (0.5). 0.5 * 0.8 + 0.5 * 0.5 = 0.65. Looking at both
// gives E[max] = 0.75 * 0.8 + 0.25 * 0.2 = 0.65 too; no look, 0.5.
constexpr double fork_optimum = 0.65;

// Optimum of Rock-Sample over every policy of a point robot without a fuel limit (an upper
// bound for the rover): look at the rocks adaptively, then sample the best posterior.
// Worked exactly (rational arithmetic) for the prior (0.5, 0.6, 0.7), accuracy 0.8: 7/10 with
// no look, 197/250 = 0.788 with one, 413/500 = 0.826 with two, 10501/12500 = 0.84008 with
// three. E.g. one look at rock 1: reported good (P 0.56) -> 0.48 / 0.56 = 0.857, sample it;
// reported bad (P 0.44) -> sample rock 2 (0.7): 0.48 + 0.44 * 0.7 = 0.788.
constexpr double rock_optimum = 10501.0 / 12500.0;

// Limits with only an iteration cap (a designated initialiser would leave `stop` unnamed).
sabpi::Limits iterations(std::uint64_t n) {
  sabpi::Limits limits;
  limits.iterations = n;
  return limits;
}

/// At most n iterations, stopping once the value exceeds `above` (what the test claims).
sabpi::Limits iterations_until_above(std::uint64_t n, double above) {
  sabpi::Limits limits = iterations(n);
  limits.target_value = above + 1e-5;
  return limits;
}

template <class Solver>
sabpi::MonteCarloResult monte_carlo(const Solver& solver, std::size_t runs, std::uint64_t seed) {
  return sabpi::evaluate_policy(solver.problem().dynamics, solver.problem().model, solver.policy(),
                                runs, sabpi::Rng(seed));
}

template <class Solver>
void check_sound(const Solver& solver, std::uint64_t mc_seed) {
  const double v = solver.value();
  const auto mc = monte_carlo(solver, sabpi::test::monte_carlo_runs, mc_seed);
  CHECK(mc.mismatches == 0);
  CHECK(std::abs(v - mc.success_rate) <=
        4 * std::max(mc.standard_error, 1.0 / sabpi::test::monte_carlo_runs));
}

Eigen::Vector4d car(double x, double y, double theta = 0, double v = 0) {
  return {x, y, theta, v};
}

sabpi::FuelCar::State rover(double x, double y, double fuel, double theta = 0, double v = 0) {
  sabpi::FuelCar::State s;
  s << x, y, theta, v, fuel;
  return s;
}

}  // namespace

TEST_SUITE("benchmarks") {
  TEST_CASE("Fork: geometry and start") {
    const auto p = sabpi::fork();
    CHECK_NOTHROW(p.validate());
    CHECK(p.start == car(5, 1, pi / 2, 0));
    const auto& d = p.dynamics;
    // Walls on y in [3, 7]: x in [0, 2], [3.5, 6.5], [8, 10]; passages between them.
    CHECK_FALSE(d.is_valid(car(1, 5)));
    CHECK_FALSE(d.is_valid(car(5, 5)));
    CHECK_FALSE(d.is_valid(car(9, 5)));
    CHECK_FALSE(d.is_valid(car(3.5, 3)));  // the block's corner is part of the wall
    CHECK(d.is_valid(car(2.75, 5)));
    CHECK(d.is_valid(car(7.25, 5)));
    CHECK(d.is_valid(car(5, 2.99)));
    CHECK(d.is_valid(car(5, 8)));
    // Car limits: workspace [0, 10]^2, |v| <= 1.
    CHECK_FALSE(d.is_valid(car(-0.01, 1)));
    CHECK_FALSE(d.is_valid(car(5, 1, 0, 1.01)));
    CHECK(d.is_valid(car(5, 1, 0, -1)));
    CHECK(d.control_lower() == Eigen::Vector2d(-1, -1));
    CHECK(d.control_upper() == Eigen::Vector2d(1, 1));
  }

  TEST_CASE("Fork: the exit is reachable only through a passage") {
    // On a 0.01 grid of the wall band y in [3, 7], every free point lies in a passage region:
    // a path from below to above the band crosses a passage, and so gets its label.
    const auto p = sabpi::fork();
    const auto left = sabpi::fork_left_passage(), right = sabpi::fork_right_passage();
    int free_points = 0;
    for (int i = 0; i <= 1000; ++i)
      for (int j = 300; j <= 700; j += 4) {
        const auto x = car(i / 100.0, j / 100.0);
        if (!p.dynamics.is_valid(x)) continue;
        ++free_points;
        REQUIRE((left.contains(x) || right.contains(x)));
      }
    CHECK(free_points > 0);
    CHECK_FALSE(sabpi::fork_exit().contains(car(5, 8.49)));
    CHECK(sabpi::fork_exit().contains(car(5, 8.5)));
  }

  TEST_CASE("Fork: labels and sensors at hand-picked states and the task on them") {
    const auto p = sabpi::fork({.left_blocked = 0.3, .right_blocked = 0.6, .accuracy = 0.9});
    const auto& m = p.model;
    REQUIRE(m.num_environments() == 4);  // bit 0 = left blocked, bit 1 = right blocked
    CHECK(m.environment().prior(0) == doctest::Approx(0.7 * 0.4));
    CHECK(m.environment().prior(1) == doctest::Approx(0.3 * 0.4));
    CHECK(m.environment().prior(3) == doctest::Approx(0.3 * 0.6));
    const sabpi::Letter obs = m.letter_of({"obs"}), exit = m.letter_of({"exit"});
    REQUIRE(obs != exit);
    const sabpi::RegionMask left = 1, right = 2, exit_region = 4;
    CHECK(m.occupancy(p.start) == 0);
    CHECK(m.occupancy(car(2.75, 5)) == left);
    CHECK(m.occupancy(car(7.25, 3)) == right);
    CHECK(m.occupancy(car(5, 9)) == exit_region);
    CHECK(m.occupancy(car(5, 8)) == 0);
    for (std::size_t e = 0; e < 4; ++e) {
      CAPTURE(e);
      CHECK(m.letter(0, e) == 0);
      CHECK(m.letter(left, e) == ((e & 1U) ? obs : 0));
      CHECK(m.letter(right, e) == ((e & 2U) ? obs : 0));
      CHECK(m.letter(exit_region, e) == exit);
    }
    // Sensors: a disc of radius 1 at (2.75, 1.75) and (7.25, 1.75), accuracy 0.9.
    CHECK(m.unvisited_observations(car(2.75, 1.75), 0) == 1);
    CHECK(m.unvisited_observations(car(7.25, 2.75), 0) == 2);
    CHECK(m.unvisited_observations(car(7.25, 2.76), 0) == 0);
    CHECK(m.unvisited_observations(car(2.75, 1.75), 1) == 0);  // already looked
    CHECK(m.unvisited_observations(p.start, 0) == 0);
    const auto& z = m.observation_regions()[0].model;  // outcome 1 = "left_blocked"
    CHECK(z(1, 1, 4) == doctest::Approx(0.9));
    CHECK(z(1, 0, 4) == doctest::Approx(0.1));
    CHECK(z(0, 2, 4) == doctest::Approx(0.9));
    // `!obs U exit`: a blocked passage traps, an open one does not, the exit accepts.
    for (std::size_t e = 0; e < 4; ++e) {
      CAPTURE(e);
      const auto q0 = m.initial_automaton_state(p.start, e);
      CHECK_FALSE(m.is_accepting(q0));
      const auto q_left = m.automaton_step(q0, left, e);
      CHECK(m.automaton().is_trap(q_left) == bool(e & 1U));
      const auto q_out = m.automaton_step(q_left, 0, e);
      CHECK(m.is_accepting(m.automaton_step(q_out, exit_region, e)) == !(e & 1U));
    }
  }

  TEST_CASE("Fork: reported values are sound (Monte-Carlo within 4 standard errors)") {
    for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(5, 2); ++seed) {
      CAPTURE(seed);
      ForkSolver solver(sabpi::fork(), {.seed = seed});
      solver.solve(iterations(25));
      CHECK(solver.value() <= fork_optimum + 1e-9);
      check_sound(solver, 300 + seed);
    }
  }

  TEST_CASE("Fork: a longer solve finds a policy that reaches the exit") {
    ForkSolver solver(sabpi::fork(), {.seed = 2});
    solver.solve(iterations_until_above(200, 0.5));
    CHECK(solver.value() > 0.5 + 1e-6);  // better than any policy that does not look
    CHECK(solver.value() <= fork_optimum + 1e-9);
    CHECK(solver.policy().num_branch_points() >= 1);
    check_sound(solver, 399);
  }

  TEST_CASE("Rock-Sample: geometry and fuel and start") {
    const auto p = sabpi::rock_sample();
    CHECK_NOTHROW(p.validate());
    CHECK(p.start == rover(1, 1, 0.5, pi / 4, 0));
    const auto& d = p.dynamics;
    CHECK(d.is_valid(rover(5, 5, 0)));
    CHECK_FALSE(d.is_valid(rover(5, 5, -1e-9)));
    CHECK_FALSE(d.is_valid(rover(10.01, 5, 0.5)));
    CHECK(d.control_upper() == Eigen::Vector2d(1, 1));
    // FuelCar's default burn, 0.01 tank/s at rest: the start's 0.5 tank lasts 50 s, i.e. 1000
    // steps of 0.05 s; the state after 999 steps is valid, two more steps are not (the 1000th
    // lands on 0 up to rounding).
    auto x = p.start;
    const Eigen::Vector2d rest(0, 0);
    for (int i = 0; i < 999; ++i) x = d.step(x, rest, 0.05);
    CHECK(x[4] == doctest::Approx(0.0005).epsilon(1e-6));
    CHECK(d.is_valid(x));
    CHECK_FALSE(d.is_valid(d.step(d.step(x, rest, 0.05), rest, 0.05)));
    // At 1 m/s the burn is 0.01 + 0.02 = 0.03 tank/s.
    auto y = rover(1, 5, 0.5, 0, 1);
    for (int i = 0; i < 20; ++i) y = d.step(y, rest, 0.05);
    CHECK(y[0] == doctest::Approx(2.0));
    CHECK(y[4] == doctest::Approx(0.47));
  }

  TEST_CASE("Rock-Sample: labels and sensors at hand-picked states and the task on them") {
    const auto p = sabpi::rock_sample({.good_prior = sabpi::rock_sample_paper_prior_b});
    const auto& m = p.model;
    REQUIRE(m.num_environments() == 8);  // bit i = rock i good
    CHECK(m.environment().prior(0b100) == doctest::Approx(0.8 * 0.6 * 0.9));
    CHECK(m.environment().prior(0b011) == doctest::Approx(0.2 * 0.4 * 0.1));
    const sabpi::Letter fuel = m.letter_of({"fuel"}), sample = m.letter_of({"sample"}),
                        good = m.letter_of({"good"});
    REQUIRE((fuel | sample | good) == (fuel ^ sample ^ good));  // three distinct bits
    // Region 0 is fuel >= 0, region 1 + i is rock i's sample disc (radius 0.5).
    CHECK(m.occupancy(p.start) == 1);
    CHECK(m.occupancy(rover(3, 7, 0.2)) == (1 | 2));
    CHECK(m.occupancy(rover(6.4, 3, 0.2)) == (1 | 4));
    CHECK(m.occupancy(rover(8, 8.51, 0.2)) == 1);
    CHECK(m.occupancy(rover(8, 8.5, 0)) == (1 | 8));
    CHECK(m.occupancy(rover(8, 8, -0.1)) == 8);  // below 0 fuel (never valid): no `fuel`
    for (std::size_t e = 0; e < 8; ++e) {
      CAPTURE(e);
      CHECK(m.letter(1, e) == fuel);
      for (std::size_t i = 0; i < 3; ++i)
        CHECK(m.letter(1 | (2U << i), e) == (fuel | sample | (((e >> i) & 1U) ? good : 0)));
    }
    // Observation discs of radius 2 around the rocks, accuracy 0.8.
    CHECK(m.unvisited_observations(rover(3, 9, 0.3), 0) == 1);
    CHECK(m.unvisited_observations(rover(3, 9.01, 0.3), 0) == 0);
    CHECK(m.unvisited_observations(rover(6, 1, 0.3), 0) == 2);
    CHECK(m.unvisited_observations(rover(8, 8, 0.3), 0b011) == 4);
    CHECK(m.unvisited_observations(p.start, 0) == 0);
    const auto& z = m.observation_regions()[2].model;  // outcome 1 = "good2"
    CHECK(z(1, 0b100, 8) == doctest::Approx(0.8));
    CHECK(z(1, 0b011, 8) == doctest::Approx(0.2));
    // `G fuel & (!sample U (sample & good))`: sampling a good rock accepts, a bad one traps.
    for (std::size_t e = 0; e < 8; ++e) {
      CAPTURE(e);
      const auto q0 = m.initial_automaton_state(p.start, e);
      CHECK_FALSE(m.is_accepting(q0));
      CHECK_FALSE(m.automaton().is_trap(q0));
      for (std::size_t i = 0; i < 3; ++i) {
        const auto q = m.automaton_step(q0, 1 | (2U << i), e);
        const bool is_good = (e >> i) & 1U;
        CHECK(m.is_accepting(q) == is_good);
        CHECK(m.automaton().is_trap(q) == !is_good);
      }
    }
    CHECK_THROWS_WITH_AS(sabpi::rock_sample({.good_prior = {0.5, 0.5}}),
                         doctest::Contains("rock_sample.rocks"), sabpi::ValidationError);
  }

  TEST_CASE("Rock-Sample: reported values are sound (Monte-Carlo within 4 standard errors)") {
    for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(5, 2); ++seed) {
      CAPTURE(seed);
      RockSolver solver(sabpi::rock_sample(), {.seed = seed});
      solver.solve(iterations(25));
      CHECK(solver.value() <= rock_optimum + 1e-9);
      check_sound(solver, 500 + seed);
    }
  }

  TEST_CASE("Rock-Sample: a longer solve samples a rock") {
    RockSolver solver(sabpi::rock_sample(), {.seed = 1});
    solver.solve(iterations_until_above(200, 0.7));
    CHECK(solver.value() > 0.7 + 1e-6);  // better than sampling blindly
    CHECK(solver.value() <= rock_optimum + 1e-9);
    check_sound(solver, 599);
  }

  TEST_CASE("random_boolean_prior: uniform from 0.05 to 0.95 and reproducible and prefix-stable") {
    const auto a = sabpi::random_boolean_prior(5, 7);
    REQUIRE(a.size() == 5);
    sabpi::Rng rng(7);
    for (double p : a) CHECK(p == 0.05 + (0.95 - 0.05) * rng.uniform01());
    CHECK(sabpi::random_boolean_prior(5, 7) == a);
    CHECK(sabpi::random_boolean_prior(5, 8) != a);
    const auto longer = sabpi::random_boolean_prior(8, 7);
    CHECK(std::equal(a.begin(), a.end(), longer.begin()));
    CHECK(sabpi::random_boolean_prior(0, 7).empty());
    // 10^5 draws: all in range, mean 0.5 and variance 0.9^2 / 12 = 0.0675 within 5 sigma.
    const auto many = sabpi::random_boolean_prior(100000, 11);
    double sum = 0, sum2 = 0;
    for (double p : many) {
      REQUIRE(p >= 0.05);
      REQUIRE(p < 0.95);
      sum += p;
      sum2 += p * p;
    }
    const double mean = sum / 1e5, var = sum2 / 1e5 - mean * mean;
    CHECK(std::abs(mean - 0.5) < 5 * std::sqrt(0.0675 / 1e5));
    CHECK(var == doctest::Approx(0.0675).epsilon(0.02));
    // A randomised prior builds a valid problem of each kind.
    CHECK_NOTHROW(sabpi::rock_sample({.good_prior = sabpi::random_boolean_prior(3, 1)}).validate());
    const auto fork_prior = sabpi::random_boolean_prior(2, 1);
    CHECK_NOTHROW(
        sabpi::fork({.left_blocked = fork_prior[0], .right_blocked = fork_prior[1]}).validate());
  }
}
