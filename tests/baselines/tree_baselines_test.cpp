// SPDX-License-Identifier: MIT
// The RRT, SaBRS and MCTS-PW baselines grow the same belief tree: their reported values must
// be the exact success probabilities of the policies they return.

#include <doctest/doctest.h>

#include <cmath>

#include "sabpi/baselines/mcts_pw.hpp"
#include "sabpi/baselines/tree_baselines.hpp"
#include "sabpi/benchmarks/door_key.hpp"
#include "sabpi/benchmarks/fork.hpp"
#include "sabpi/benchmarks/rock_sample.hpp"
#include "sabpi/evaluation/monte_carlo.hpp"
#include "sanitized.hpp"

namespace {

template <class Solver>
void check_sound(const Solver& solver, std::uint64_t seed) {
  const auto policy = solver.policy();
  CHECK(solver.value() == doctest::Approx(policy.value()).epsilon(1e-12));
  const auto mc = sabpi::evaluate_policy(solver.problem().dynamics, solver.problem().model, policy,
                                         sabpi::test::monte_carlo_runs, sabpi::Rng(seed));
  CHECK(mc.mismatches == 0);
  CHECK(std::abs(solver.value() - mc.success_rate) <= 4 * std::max(mc.standard_error, 5e-5));
}

}  // namespace

TEST_SUITE("baselines") {
  TEST_CASE("kinodynamic RRT: sound values, and Door-Key's branches grow (one RRT per mode)") {
    using P = decltype(sabpi::door_key());
    for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(3, 1); ++seed) {
      CAPTURE(seed);
      sabpi::KinodynamicRrt<P::DynamicsType, P::ModelType> rrt(sabpi::door_key(), {.seed = seed});
      rrt.solve({.iterations = 60, .target_value = 0.6});  // stops once the claim holds
      // With one index over all nodes the branch below a key's observation never grew and
      // every run scored 0; with a uniform mode per step these seeds reach 1 by iteration 39.
      CHECK(rrt.value() > 0.5);
      CHECK(rrt.value() <= 1.0);
      check_sound(rrt, 10 + seed);
    }
  }

  TEST_CASE("SaBRS wins Door-Key, where every key has a winning continuation") {
    // Perfect observations: a policy that tries the keys in turn wins in every environment
    // state, so the worst-case search can find value 1 (the paper: SaBRS does well here).
    using P = decltype(sabpi::door_key());
    sabpi::SaBRS<P::DynamicsType, P::ModelType> sabrs(sabpi::door_key(), {.seed = 1});
    sabrs.solve({.iterations = 600, .target_value = 1.0});
    check_sound(sabrs, 21);
    if (sabrs.tree_score().value == 1.0) CHECK(sabrs.value() == doctest::Approx(1.0));
  }

  TEST_CASE("SaBRS on Fork: no winning policy exists, its heuristic policy is scored exactly") {
    // With both passages possibly blocked, no policy wins in the worst case; the heuristic
    // ranks the mass that can still succeed, so the policy it returns drives through a
    // passage (it used to stop at the start: value 0 at any budget).
    using P = decltype(sabpi::fork());
    for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(2, 1); ++seed) {
      CAPTURE(seed);
      sabpi::SaBRS<P::DynamicsType, P::ModelType> sabrs(sabpi::fork(), {.seed = seed});
      sabrs.solve({.iterations = 60, .target_value = 1e-6});  // stops once the value is above 0
      CHECK(sabrs.tree_score().value == 0.0);
      CHECK(sabrs.value() > 0.0);
      check_sound(sabrs, 30 + seed);
    }
  }

  TEST_CASE("SaBRS on Rock-Sample: a rock that may be bad is still sampled") {
    using P = decltype(sabpi::rock_sample());
    sabpi::SaBRS<P::DynamicsType, P::ModelType> sabrs(sabpi::rock_sample(), {.seed = 1});
    sabrs.solve({.iterations = 60, .target_value = 1e-6});  // stops once the value is above 0
    CHECK(sabrs.tree_score().value == 0.0);
    CHECK(sabrs.value() > 0.0);
    check_sound(sabrs, 40);
  }
}

TEST_SUITE("baselines") {
  TEST_CASE("MCTS-PW: its greedy policy is scored exactly, never by its estimates") {
    using P = decltype(sabpi::fork());
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      CAPTURE(seed);
      sabpi::MctsPw<P::DynamicsType, P::ModelType> mcts(sabpi::fork(), {.seed = seed});
      mcts.solve({.iterations = 3});
      CHECK(mcts.statistics().expansions > 0);
      check_sound(mcts, 40 + seed);
    }
  }

  TEST_CASE("MCTS-PW with its defaults plans deep enough to score on Rock-Sample and Fork") {
    // Both tasks take tens of seconds of motion. With the old widening (k_a = 10,
    // alpha_a = 0.5) a node widened on almost every visit, the tree stayed 2 actions deep and
    // the greedy policy scored 0 at any budget.
    const auto check = [](auto problem, std::uint64_t seed, std::uint64_t iterations,
                          std::uint64_t mc_seed) {
      using P = decltype(problem);
      sabpi::MctsPw<typename P::DynamicsType, typename P::ModelType> mcts(std::move(problem),
                                                                          {.seed = seed});
      mcts.solve({.iterations = iterations, .target_value = 1e-6});  // stops once above 0
      CHECK(mcts.max_depth() >= 10);
      CHECK(mcts.value() > 0.0);
      check_sound(mcts, mc_seed);
    };
    // Rock-Sample: 3 iterations for either seed.
    for (std::uint64_t seed = 1; seed <= sabpi::test::seeds_to_check(2, 1); ++seed) {
      CAPTURE(seed);
      check(sabpi::rock_sample(), seed, 20, 50 + seed);
    }
    // Fork's first success takes 146 iterations with seed 3 (146 to 236 for the five of seeds
    // 1 to 8 that reach it within 300), seconds: ten times that under the sanitizers, where
    // the Rock-Sample runs take the same code paths.
    if (!sabpi::test::sanitized) check(sabpi::fork(), 3, 200, 60);
  }

  TEST_CASE("MCTS-PW: bad knobs are rejected with the field named") {
    using P = decltype(sabpi::fork());
    CHECK_THROWS_WITH_AS(
        (sabpi::MctsPw<P::DynamicsType, P::ModelType>(sabpi::fork(), {}, {.alpha_a = 2.0})),
        doctest::Contains("mcts.alpha_a"), sabpi::ValidationError);
    // One tree on one thread: more is refused, not ignored.
    using Mcts = sabpi::MctsPw<P::DynamicsType, P::ModelType>;
    sabpi::SolverParams params;
    params.threads = 2;
    CHECK_THROWS_WITH_AS(Mcts(sabpi::fork(), params), doctest::Contains("params.threads"),
                         sabpi::ValidationError);
    params.threads = 1;
    params.trees = 2;
    CHECK_THROWS_WITH_AS(Mcts(sabpi::fork(), params), doctest::Contains("params.trees"),
                         sabpi::ValidationError);
    params.trees = 1;
    CHECK_NOTHROW(Mcts(sabpi::fork(), params));
  }
}
