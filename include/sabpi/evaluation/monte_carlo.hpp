// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// An independent check of a policy's reported value: Monte-Carlo execution in sampled true
/// environments, re-integrating the controls from the start state.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stop_token>
#include <utility>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/policy/policy.hpp"
#include "sabpi/problem/problem.hpp"
#include "sabpi/random/rng.hpp"

namespace sabpi {

struct MonteCarloResult {
  std::size_t runs = 0;
  std::size_t successes = 0;
  double success_rate = 0;
  double standard_error = 0;  ///< sqrt(p (1 - p) / runs)
  /// Runs where execution left the policy (no branch for what was observed, an invalid
  /// state): counted as failures; non-zero means the policy and the model disagree.
  std::size_t mismatches = 0;
};

/// One integration step of a Monte-Carlo run, as `evaluate_policy` reports it to an observer.
template <class State, class Control>
struct ExecutionStep {
  std::size_t run = 0;
  std::size_t env = 0;         ///< the run's true environment state
  double time = 0;             ///< seconds since the start (0: the start state, no control yet)
  const State* x = nullptr;    ///< the state reached
  const Control* u = nullptr;  ///< the control that led here (nullptr at time 0)
  RegionMask occupancy = 0;    ///< labeled regions containing x
  AutomatonState q = 0;        ///< the automaton state after x
  RegionMask observed = 0;     ///< observation regions first entered at x ...
  std::uint32_t outcome = 0;   ///< ... and the outcome code sampled there
};

/// \brief Executes `policy` `runs` times: each run samples the true environment from the
/// prior, integrates the policy's controls from its start with `dynamics` (never reading a
/// state stored in the policy), steps the automaton on the true labels, samples each
/// observation from Z(. | e), and follows the branch the observations select.
///
/// `observer(const ExecutionStep<State, Control>&)` sees the start and every integration step
/// of every run (for dense trajectories); `finished(run, success, mismatch)` each run's end.
/// A stop request on `stop` ends the evaluation before the next run: `runs` of the result
/// then counts the runs done, and the rates are over those (the runs done are the same as
/// the first ones of an uninterrupted evaluation).
template <Dynamics D, BeliefModelFor<D> M, class Observer, class Finished>
MonteCarloResult evaluate_policy(const D& dynamics, const M& model,
                                 const Policy<typename D::State, typename D::Control>& policy,
                                 std::size_t runs, Rng rng, Observer&& observer,
                                 Finished&& finished, std::stop_token stop = {}) {
  using State = typename D::State;
  MonteCarloResult result;
  for (std::size_t run = 0; run < runs; ++run, ++result.runs) {
    if (stop.stop_requested()) break;
    const std::size_t e = model.sample_environment(rng);
    State x = policy.start();
    RegionMask occupancy = model.occupancy(x);
    AutomatonState q = model.initial_automaton_state(x, e);
    std::uint64_t visited = 0;
    PolicyExecutor executor(policy);
    bool broken = false;
    double time = 0;
    observer(ExecutionStep<State, typename D::Control>{run, e, time, &x, nullptr, occupancy, q});
    while (!executor.done() && !broken) {
      const auto u = executor.control();
      bool observed = false, guard = false;
      std::uint32_t outcome = 0;
      for (std::uint32_t i = 0; i < executor.steps(); ++i) {
        x = dynamics.step(x, u, policy.dt());
        time += policy.dt();
        if (guard || !x.allFinite() || !dynamics.is_valid(x)) {
          broken = true;  // planning stops a control at its first guard, so must execution
          break;
        }
        const RegionMask now = model.occupancy(x);
        if (now != occupancy) {
          q = model.automaton_step(q, now, e);
          occupancy = now;
          guard = true;
        }
        const RegionMask fresh = model.unvisited_observations(x, visited);
        if (fresh != 0) {
          outcome = model.sample_observations(fresh, e, rng);
          visited |= fresh;
          observed = guard = true;
        }
        observer(ExecutionStep<State, typename D::Control>{run, e, time, &x, &u, occupancy, q,
                                                           fresh, fresh ? outcome : 0U});
      }
      if (!broken && !executor.advance(observed, outcome)) broken = true;
    }
    if (broken)
      ++result.mismatches;
    else if (model.is_accepting(q))
      ++result.successes;
    finished(run, !broken && model.is_accepting(q), broken);
  }
  if (result.runs > 0) {
    const double n = static_cast<double>(result.runs);
    const double p = static_cast<double>(result.successes) / n;
    result.success_rate = p;
    result.standard_error = std::sqrt(p * (1 - p) / n);
  }
  return result;
}

/// `evaluate_policy` without observers.
template <Dynamics D, BeliefModelFor<D> M>
MonteCarloResult evaluate_policy(const D& dynamics, const M& model,
                                 const Policy<typename D::State, typename D::Control>& policy,
                                 std::size_t runs, Rng rng, std::stop_token stop = {}) {
  return evaluate_policy(
      dynamics, model, policy, runs, std::move(rng), [](const auto&) {},
      [](std::size_t, bool, bool) {}, std::move(stop));
}

/// `evaluate_policy` with the dynamics and the model of `problem` (e.g. `solver.problem()`).
template <Dynamics D, BeliefModelFor<D> M>
MonteCarloResult evaluate_policy(const Problem<D, M>& problem,
                                 const Policy<typename D::State, typename D::Control>& policy,
                                 std::size_t runs, Rng rng, std::stop_token stop = {}) {
  return evaluate_policy(problem.dynamics, problem.model, policy, runs, std::move(rng),
                         std::move(stop));
}

}  // namespace sabpi
