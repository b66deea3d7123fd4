// SPDX-License-Identifier: MIT
// When solve() stops by itself: at value 1 (`target`, with no limit given), at a known optimum
// (`optimal`) and when no node can grow (`exhausted`); empty iterations do not use up an
// iteration limit.

#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/single_integrator.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

using Robot = sabpi::Integrated<sabpi::SingleIntegrator<2>>;
using Model = sabpi::PoHmm<Eigen::Vector2d, sabpi::ExplicitDfa>;

// Task `F g` in a 9 x 9 square, the goal a 2 x 2 box, nothing hidden that matters (one
// irrelevant boolean): the optimum is 1, reached by any path into the box, while the tree's
// other nodes could still improve.
sabpi::Problem<Robot, Model> reach(Eigen::Vector2d start) {
  auto dfa = sabpi::ExplicitDfa::from_ltlf("F g");
  auto env = sabpi::Environment::independent_booleans({"unused"}, {0.5});
  Model model(dfa, env, sabpi::Propositions(dfa, {"g"}));
  model.add_labeled_region("goal", sabpi::box({0, 1}, {6, 6}, {8, 8}),
                           std::vector<std::string>{"g"});
  sabpi::SingleIntegratorParams<2> p;
  p.position_lower = {0, 0};
  p.position_upper = {9, 9};
  return {"reach", Robot(sabpi::SingleIntegrator<2>(p)), std::move(model), start, {0, 0}, {9, 9}};
}

// `!g U h` where the start is already in g: every environment state is trapped at once.
sabpi::Problem<Robot, Model> doomed() {
  auto dfa = sabpi::ExplicitDfa::from_ltlf("!g U h");
  auto env = sabpi::Environment::independent_booleans({"unused"}, {0.5});
  Model model(dfa, env, sabpi::Propositions(dfa, {"g", "h"}));
  model.add_labeled_region("g", sabpi::box({0, 1}, {0, 0}, {2, 2}), std::vector<std::string>{"g"});
  model.add_labeled_region("h", sabpi::box({0, 1}, {7, 7}, {9, 9}), std::vector<std::string>{"h"});
  sabpi::SingleIntegratorParams<2> p;
  p.position_lower = {0, 0};
  p.position_upper = {9, 9};
  return {"doomed", Robot(sabpi::SingleIntegrator<2>(p)), std::move(model), {1, 1}, {0, 0}, {9, 9}};
}

using Solver = sabpi::SaBPI<Robot, Model>;

/// The RRT expander, except that it has nothing to grow in its first `Cold` iterations: they
/// are empty ones (as when the selected subtree holds no node that can grow).
template <std::uint64_t Cold>
struct ColdStartExpander : sabpi::RrtExpander<Robot> {
  using sabpi::RrtExpander<Robot>::RrtExpander;
  void clear() {
    sabpi::RrtExpander<Robot>::clear();
    ++iterations;
  }
  std::size_t size() const { return iterations <= Cold ? 0 : sabpi::RrtExpander<Robot>::size(); }
  std::uint64_t iterations = 0;
};

template <std::uint64_t Cold>
using ColdSolver =
    sabpi::SaBPI<Robot, Model, sabpi::UniformSampler<Robot>, ColdStartExpander<Cold>>;

}  // namespace

TEST_SUITE("solver") {
  TEST_CASE("solve() stops with target at value 1 when no target is given") {
    Solver solver(reach({1, 1}), {.k = 200, .seed = 3});
    // No target_value: before, this ran every one of its iterations (or forever unlimited).
    const sabpi::SolveResult r = solver.solve({.seconds = 60, .iterations = 100000});
    CHECK(r.reason == sabpi::StopReason::target);
    CHECK(r.value >= 1.0 - 1e-9);
    CHECK(r.statistics.iterations < 100);
    // Once at 1, a further solve stops before its first iteration.
    const sabpi::SolveResult again = solver.solve({.iterations = 5});
    CHECK(again.reason == sabpi::StopReason::target);
    CHECK(again.statistics.iterations == r.statistics.iterations);
  }

  TEST_CASE("solve() reports exhausted when no node can improve") {
    Solver solver(doomed(), {.k = 50, .seed = 1});
    CHECK(solver.value() == 0.0);  // the root is trapped: accepted 0, trapped 1
    const sabpi::SolveResult r = solver.solve({.iterations = 1000});
    CHECK(r.reason == sabpi::StopReason::exhausted);
    CHECK(r.value == 0.0);
    CHECK(r.statistics.iterations == 1);  // one empty iteration finds nothing to grow
    CHECK(r.statistics.nodes == 1);
  }

  TEST_CASE("empty iterations do not use up an iteration limit; a long run of them does") {
    ColdSolver<7> cold(reach({1, 1}), {.k = 1, .seed = 3});
    const sabpi::SolveResult r = cold.solve({.iterations = 5});
    CHECK(r.reason == sabpi::StopReason::iterations);
    CHECK(r.statistics.iterations == 7 + 5);  // 7 empty ones, then the 5 of the limit
    CHECK(r.statistics.expansions > 0);
    // An expander that never finds a node: 1000 empty iterations in a row are free, then each
    // counts, so that the solve still ends.
    ColdSolver<std::numeric_limits<std::uint64_t>::max()> never(reach({1, 1}), {.k = 1});
    const sabpi::SolveResult n = never.solve({.iterations = 5});
    CHECK(n.reason == sabpi::StopReason::iterations);
    CHECK(n.statistics.iterations == 1000 + 5);
    CHECK(n.statistics.expansions == 0);
  }

  TEST_CASE("a known optimum stops the solve as optimal; bad limits are rejected by name") {
    Solver solver(doomed(), {.k = 50, .seed = 1});
    // Value 0 is this problem's optimum: nothing to do.
    const sabpi::SolveResult r = solver.solve({.iterations = 10, .optimum = 0.0});
    CHECK(r.reason == sabpi::StopReason::optimal);
    CHECK(r.statistics.iterations == 0);
    const auto field_of = [&](const sabpi::Limits& limits) {
      try {
        solver.solve(limits);
      } catch (const sabpi::ValidationError& e) {
        return e.field();
      }
      return std::string("none");
    };
    CHECK(field_of({.optimum = 1.5}) == "limits.optimum");
    CHECK(field_of({.optimum = -0.1}) == "limits.optimum");
    CHECK(field_of({.seconds = std::numeric_limits<double>::quiet_NaN()}) == "limits.seconds");
    CHECK(field_of({.target_value = std::numeric_limits<double>::quiet_NaN()}) ==
          "limits.target_value");
  }

  TEST_CASE("limit_reached: a target above 1 acts as 1, in the documented order") {
    const sabpi::Limits none{};
    const auto never = std::chrono::steady_clock::time_point::max();
    CHECK(sabpi::limit_reached(none, 0, 1.0, 1, 1, never) == sabpi::StopReason::target);
    CHECK(sabpi::limit_reached(none, 0, 0.999, 1, 1, never) == std::nullopt);
    const sabpi::Limits three{.iterations = 3, .target_value = 0.5};
    CHECK(sabpi::limit_reached(three, 3, 0.4, 1, 1, never) == sabpi::StopReason::iterations);
    CHECK(sabpi::limit_reached(three, 3, 0.5, 1, 1, never) == sabpi::StopReason::target);
    CHECK(sabpi::limit_reached(three, 2, 0.4, 1, 1, never) == std::nullopt);
    const sabpi::Limits known{.target_value = 0.9, .optimum = 0.6};
    CHECK(sabpi::limit_reached(known, 0, 0.6, 1, 1, never) == sabpi::StopReason::optimal);
    CHECK(sabpi::limit_reached(known, 0, 0.95, 1, 1, never) == sabpi::StopReason::target);
    CHECK(sabpi::limit_reached(known, 0, 0.5, 1, 1, never) == std::nullopt);
  }
}
