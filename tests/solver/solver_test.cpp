// SPDX-License-Identifier: MIT
// The SaBPI solver end to end: soundness against the independent Monte-Carlo evaluator,
// determinism, the anytime property, limits and validation.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stop_token>
#include <vector>

#include "../sanitized.hpp"
#include "door_key_automaton.hpp"
#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/benchmarks/door_key.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/single_integrator.hpp"
#include "sabpi/evaluation/monte_carlo.hpp"
#include "sabpi/expander/est_expander.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

using sabpi::ExplicitDfa;
using DoorKeySolver = sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<ExplicitDfa>>;

// Two exits, each possibly blocked (then labelled obs instead of exit): exit A (left) blocked
// with P = 0.4, exit B (right) with P = 0.3, independently; on the way, a sensor region reports A's
// state with accuracy 0.8. Task `!obs U exit`. Optimum worked by hand: observe A; P(o = blocked) =
// 0.4 * 0.8 + 0.6 * 0.2 = 0.44, then P(A blocked | blocked) = 0.32 / 0.44 > 0.3, so take B (0.7);
// after o = open (P 0.56), P(A open | open) = 0.48 / 0.56 = 0.857 > 0.7, so take A. Value 0.44 *
// 0.7 + 0.48 = 0.788. Without observing: max(0.6, 0.7) = 0.7.
using Robot = sabpi::Integrated<sabpi::SingleIntegrator<2>>;
using ForkModel = sabpi::PoHmm<Eigen::Vector2d, ExplicitDfa>;
constexpr double fork_optimum = 0.44 * 0.7 + 0.48;

sabpi::Problem<Robot, ForkModel> mini_fork() {
  auto dfa = ExplicitDfa::from_ltlf("!obs U exit");
  auto env = sabpi::Environment::independent_booleans({"a_blocked", "b_blocked"}, {0.4, 0.3});
  ForkModel model(dfa, env, sabpi::Propositions(dfa, {"obs", "exit"}));
  const sabpi::Letter exit = model.letter_of({"exit"}), obs = model.letter_of({"obs"});
  model.add_labeled_region("exit_a", sabpi::box({0, 1}, {0, 8}, {1, 9}),
                           [=](std::size_t e) { return (e & 1U) ? obs : exit; });
  model.add_labeled_region("exit_b", sabpi::box({0, 1}, {8, 8}, {9, 9}),
                           [=](std::size_t e) { return (e & 2U) ? obs : exit; });
  model.add_observation_region("sensor", sabpi::ball({0, 1}, {4.5, 5}, 1.0),
                               sabpi::boolean_sensor(env, 0, 0.8));
  sabpi::SingleIntegratorParams<2> p;
  p.position_lower = {0, 0};
  p.position_upper = {9, 9};
  return {"mini-fork", Robot(sabpi::SingleIntegrator<2>(p)), std::move(model), {4.5, 1}, {0, 0},
          {9, 9}};
}

template <class Solver>
sabpi::MonteCarloResult monte_carlo(const Solver& solver, std::size_t runs, std::uint64_t seed) {
  return sabpi::evaluate_policy(solver.problem().dynamics, solver.problem().model, solver.policy(),
                                runs, sabpi::Rng(seed));
}

}  // namespace

TEST_SUITE("solver") {
  TEST_CASE("the LTLf DFA and the hand-written automaton plan Door-Key alike") {
    // Same transitions (atoms door = bit 0, correctkey = bit 1 in both), same seed: the
    // solver must build the same tree.
    auto dfa = ExplicitDfa::from_ltlf(sabpi::door_key_task);
    REQUIRE(dfa.atoms() == std::vector<std::string>{"door", "correctkey"});
    DoorKeySolver a(sabpi::door_key(), {.seed = 3});
    sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::test::DoorKeyAutomaton>> b(
        sabpi::door_key(sabpi::test::DoorKeyAutomaton{}), {.seed = 3});
    a.solve({.iterations = 20});
    b.solve({.iterations = 20});
    CHECK(a.value() == b.value());
    CHECK(a.tree().num_nodes() == b.tree().num_nodes());
  }

  TEST_CASE("Door-Key reaches the optimum 1.0 within 600 iterations") {
    // Seeds that reach it (44 of 60 seeds do; docs/semantics.md, "Known limits").
    for (std::uint64_t seed : {1, 3, 4, 5, 6, 9}) {
      if (sabpi::test::sanitized && seed > 3) break;  // two of them under the sanitizers
      CAPTURE(seed);
      DoorKeySolver solver(sabpi::door_key(), {.seed = seed});
      const auto result = solver.solve({.iterations = 600, .target_value = 1.0});
      CHECK(result.value == doctest::Approx(1.0).epsilon(1e-12));
      CHECK(result.reason == sabpi::StopReason::target);
      CHECK(solver.policy().value() == doctest::Approx(result.value).epsilon(1e-12));
    }
  }

  TEST_CASE("reported values are sound: Monte-Carlo agrees within 4 standard errors") {
    SUBCASE("Door-Key, perfect observations") {
      for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(10, 2); ++seed) {
        CAPTURE(seed);
        DoorKeySolver solver(sabpi::door_key({.key_prior = {0.5, 0.3, 0.2}}), {.seed = seed});
        solver.solve({.iterations = 15});
        const double v = solver.value();
        const auto mc = monte_carlo(solver, sabpi::test::monte_carlo_runs, 100 + seed);
        CHECK(v <= 1.0);
        CHECK(mc.mismatches == 0);
        CHECK(std::abs(v - mc.success_rate) <=
              4 * std::max(mc.standard_error, 1.0 / sabpi::test::monte_carlo_runs));
      }
    }
    SUBCASE("two exits, imperfect observations") {
      for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(10, 2); ++seed) {
        CAPTURE(seed);
        sabpi::SaBPI<Robot, ForkModel> solver(mini_fork(), {.seed = seed});
        solver.solve({.iterations = 40});
        const double v = solver.value();
        const auto mc = monte_carlo(solver, sabpi::test::monte_carlo_runs, 200 + seed);
        CHECK(v <= fork_optimum + 1e-9);
        CHECK(mc.mismatches == 0);
        CHECK(std::abs(v - mc.success_rate) <=
              4 * std::max(mc.standard_error, 1.0 / sabpi::test::monte_carlo_runs));
      }
    }
  }

  TEST_CASE("the value approaches the known optimum of the imperfect-observation problem") {
    sabpi::SaBPI<Robot, ForkModel> solver(mini_fork(), {.seed = 5});
    solver.solve({.iterations = 400, .target_value = 0.7 + 1e-5});  // stops once it is shown
    CHECK(solver.value() > 0.7 + 1e-6);  // better than any policy that does not observe
    CHECK(solver.value() <= fork_optimum + 1e-9);
    CHECK(solver.policy().num_branch_points() >= 1);
  }

  TEST_CASE("the same seed gives the same tree, policy and value") {
    auto run = [](std::uint64_t seed) {
      sabpi::SaBPI<Robot, ForkModel> solver(mini_fork(), {.seed = seed});
      solver.solve({.iterations = 30});
      return std::tuple{solver.value(), solver.tree().num_nodes(), solver.policy().size()};
    };
    CHECK(run(9) == run(9));
    CHECK(run(9) != run(10));
  }

  TEST_CASE("anytime: the value never decreases from one iteration to the next") {
    sabpi::SaBPI<Robot, ForkModel> solver(mini_fork(), {.seed = 2});
    std::vector<double> values;
    // 60 iterations under the sanitizers (29 s there for 200): the same code, fewer rises.
    const std::uint64_t iterations = sabpi::test::sanitized ? 60 : 200;
    solver.solve({.iterations = iterations},
                 [&](const sabpi::Progress& p) { values.push_back(p.value); });
    REQUIRE(values.size() == iterations);
    for (std::size_t i = 1; i < values.size(); ++i) CHECK(values[i] >= values[i - 1]);
  }

  TEST_CASE("the EST-style expander plans too, and soundly") {
    sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<ExplicitDfa>,
                 sabpi::UniformSampler<sabpi::DoorKeyDynamics>,
                 sabpi::EstExpander<sabpi::DoorKeyDynamics>>
        solver(sabpi::door_key(), {.seed = 1});
    solver.solve({.iterations = 300, .target_value = 1.0});
    const auto mc = monte_carlo(solver, sabpi::test::monte_carlo_runs, 77);
    CHECK(solver.value() > 0.0);
    CHECK(mc.mismatches == 0);
    CHECK(std::abs(solver.value() - mc.success_rate) <=
          4 * std::max(mc.standard_error, 1.0 / sabpi::test::monte_carlo_runs));
  }

  TEST_CASE("limits stop the search with the best policy so far") {
    SUBCASE("node cap") {
      DoorKeySolver solver(sabpi::door_key(), {.seed = 1});
      const auto r = solver.solve({.max_nodes = 5000});
      CHECK(r.reason == sabpi::StopReason::nodes);
      CHECK(solver.tree().num_nodes() <= 5000 + 4);
    }
    SUBCASE("stop request") {
      DoorKeySolver solver(sabpi::door_key(), {.seed = 1});
      std::stop_source source;
      source.request_stop();
      const auto r = solver.solve({.stop = source.get_token()});
      CHECK(r.reason == sabpi::StopReason::stop_request);
      CHECK(r.statistics.iterations == 0);
    }
    SUBCASE("iterations") {
      DoorKeySolver solver(sabpi::door_key(), {.seed = 1});
      const auto r = solver.solve({.iterations = 3});
      CHECK(r.reason == sabpi::StopReason::iterations);
      CHECK(r.statistics.iterations == 3);
    }
  }

  TEST_CASE("bad parameters and problems are rejected with the field named") {
    auto field_of = [](sabpi::SolverParams p) {
      try {
        DoorKeySolver solver(sabpi::door_key(), p);
      } catch (const sabpi::ValidationError& e) {
        return e.field();
      }
      return std::string("none");
    };
    CHECK(field_of({.k = 0}) == "params.k");
    CHECK(field_of({.c = -0.1}) == "params.c");
    CHECK(field_of({.dt = 0.0}) == "params.dt");
    CHECK(field_of({.t_prop = 0.01, .dt = 0.05}) == "params.t_prop");
    auto problem = sabpi::door_key();
    problem.start = {5, 4};  // inside the wall
    CHECK_THROWS_AS(DoorKeySolver(problem, {}), sabpi::ValidationError);
    CHECK_THROWS_WITH_AS(
        sabpi::door_key(sabpi::test::DoorKeyAutomaton{}, {.key_prior = {0.5, 0.6}}),
        doctest::Contains("sum(prior)"), sabpi::ValidationError);
  }
}
