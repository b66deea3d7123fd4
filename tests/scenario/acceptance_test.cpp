// SPDX-License-Identifier: MIT
// Acceptance semantics (sabpi::Acceptance): absorbing versus trace, on a corridor where the
// two differ, with values worked out by hand.
//
// A 2-D point robot in [0, 10] x [0, 1] starts at x = 1; the regions span the corridor's
// height, so moving right enters A1 (x in [3, 4]), then B ([5, 6]), then A2 ([7, 8]). The
// hidden boolean h (prior 0.5) makes A1 labelled `a` and B labelled `b`; A2 is always `a`.
// Task F a & G !b. No observations.
//   absorbing: with h, A1 accepts and absorbs, B no longer matters; without h, A2 accepts.
//              Going to A2 succeeds always: optimum 1.
//   trace:     with h, B breaks G !b after A1 accepted; without h, only A2 accepts. No
//              policy serves both (it cannot tell them apart): optimum 0.5 (stop in A1, or go
//              on to A2), and the absorbing optimum's policy, executed under trace, succeeds
//              iff not h: 0.5.

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "problem_file.hpp"
#include "sabpi/evaluation/monte_carlo.hpp"
#include "sabpi/oracle/upper_bound.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

using Robot = sabpi::SingleIntegrator<2>;

std::string corridor(const std::string& acceptance) {
  return R"(name: corridor
robot: {model: single_integrator, dimension: 2}
workspace: {lower: [0, 0], upper: [10, 1]}
hidden: {booleans: [{name: h, prior: 0.5}]}
regions:
  - {name: a1, shape: {box: {axes: [0], lower: [3], upper: [4]}}, label: {a: h}}
  - {name: b, shape: {box: {axes: [0], lower: [5], upper: [6]}}, label: {b: h}}
  - {name: a2, shape: {box: {axes: [0], lower: [7], upper: [8]}}, label: [a]}
task: F a & G !b
start: [1, 0.5]
sample: {lower: [0, 0], upper: [10, 1]}
acceptance: )" +
         acceptance + "\n";
}

template <class P>
auto solve(P problem, std::uint64_t iterations) {
  sabpi::SolverParams params;
  params.seed = 4;
  sabpi::SaBPI<typename P::DynamicsType, typename P::ModelType> solver(std::move(problem), params);
  sabpi::Limits limits;
  limits.iterations = iterations;
  solver.solve(limits);
  return solver.policy();
}

}  // namespace

TEST_SUITE("scenario") {
  TEST_CASE("acceptance_model_steps") {
    const auto f = sabpi::cli::parse_problem(corridor("trace"), "c.yaml");
    {
      auto p = sabpi::make_problem<Robot>(f.scenario);
      auto& m = p.model;
      CHECK(m.acceptance() == sabpi::Acceptance::trace);
      // h true (e = 1): A1 (region bit 0) accepts, then B (bit 1) leaves acceptance for good.
      const auto q0 = m.initial_automaton_state(p.start, 1);
      CHECK(!m.is_accepting(q0));
      const auto q1 = m.automaton_step(q0, 1U, 1);
      CHECK(m.is_accepting(q1));
      const auto q2 = m.automaton_step(q1, 2U, 1);
      CHECK(!m.is_accepting(q2));
      CHECK(!m.is_accepting(m.automaton_step(q2, 4U, 1)));
      m.set_acceptance(sabpi::Acceptance::absorbing);
      CHECK(m.automaton_step(q1, 2U, 1) == q1);  // absorbed
    }
  }

  TEST_CASE("acceptance_oracle_and_solver_values") {
    for (const char* mode : {"absorbing", "trace"}) {
      CAPTURE(mode);
      const double optimum = std::string(mode) == "absorbing" ? 1.0 : 0.5;
      const auto f = sabpi::cli::parse_problem(corridor(mode), "c.yaml");
      const auto p = sabpi::make_problem<Robot>(f.scenario);
      CHECK(sabpi::oracle_upper_bound(p).value == doctest::Approx(optimum));
      const auto policy = solve(p, 60);
      CHECK(policy.value() == doctest::Approx(optimum));
      const auto mc = sabpi::evaluate_policy(p, policy, 4000, sabpi::Rng(9));
      CHECK(mc.mismatches == 0);
      if (optimum == 1.0)
        CHECK(mc.success_rate == 1.0);
      else
        CHECK(std::abs(mc.success_rate - 0.5) <= 4 * mc.standard_error);
    }
  }

  TEST_CASE("acceptance_absorbing_policy_under_trace") {
    // The absorbing optimum reaches A2 through B: under trace it succeeds iff not h.
    const auto absorbing = sabpi::cli::parse_problem(corridor("absorbing"), "c.yaml");
    const auto trace = sabpi::cli::parse_problem(corridor("trace"), "c.yaml");
    const auto policy = solve(sabpi::make_problem<Robot>(absorbing.scenario), 60);
    REQUIRE(policy.value() == doctest::Approx(1.0));
    const auto mc = sabpi::evaluate_policy(sabpi::make_problem<Robot>(trace.scenario), policy, 4000,
                                           sabpi::Rng(9));
    CHECK(mc.mismatches == 0);
    CHECK(std::abs(mc.success_rate - 0.5) <= 4 * mc.standard_error);
  }
}
