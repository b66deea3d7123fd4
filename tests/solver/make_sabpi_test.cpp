// SPDX-License-Identifier: MIT
// make_sabpi deduces the solver type and gives the solver that the spelled-out type gives;
// evaluate_policy(problem, ...) is evaluate_policy(problem.dynamics, problem.model, ...).
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/evaluation/monte_carlo.hpp>
#include <sabpi/solver/make_sabpi.hpp>
#include <sabpi/solver/sabpi.hpp>

#include <doctest/doctest.h>

#include <cstdint>
#include <type_traits>
#include <utility>

namespace {

using Spelled = sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>>;

/// A solver returned through a function of the user's own: guaranteed elision all the way.
auto build(std::uint64_t seed) {
  auto problem = sabpi::door_key();
  return sabpi::make_sabpi(std::move(problem), {.seed = seed});
}

}  // namespace

TEST_SUITE("solver") {
  TEST_CASE("make_sabpi: the spelled-out solver, deduced") {
    static_assert(std::is_same_v<decltype(sabpi::make_sabpi(sabpi::door_key())), Spelled>);
    static_assert(std::is_same_v<sabpi::SaBPIFor<decltype(sabpi::door_key())>, Spelled>);
    static_assert(!std::is_move_constructible_v<Spelled>);  // hence the prvalue

    const sabpi::Limits limits{.iterations = 20};
    Spelled spelled(sabpi::door_key(), {.seed = 3});
    auto problem = sabpi::door_key();
    auto deduced = sabpi::make_sabpi(std::move(problem), {.seed = 3});
    auto returned = build(3);
    const auto a = spelled.solve(limits), b = deduced.solve(limits), c = returned.solve(limits);
    CHECK(a.value > 0);
    CHECK(b.value == a.value);
    CHECK(c.value == a.value);
    CHECK(b.statistics.nodes == a.statistics.nodes);
    CHECK(c.statistics.nodes == a.statistics.nodes);
    CHECK(deduced.params().seed == 3);

    const auto policy = deduced.policy();
    const auto via_problem = sabpi::evaluate_policy(deduced.problem(), policy, 2000, sabpi::Rng(5));
    const auto via_parts = sabpi::evaluate_policy(
        deduced.problem().dynamics, deduced.problem().model, policy, 2000, sabpi::Rng(5));
    CHECK(via_problem.successes == via_parts.successes);
    CHECK(via_problem.mismatches == 0);
  }

  TEST_CASE("make_sabpi validates like the constructor") {
    CHECK_THROWS_AS(sabpi::make_sabpi(sabpi::door_key(), {.dt = 0}), sabpi::ValidationError);
  }
}
