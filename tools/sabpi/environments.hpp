// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The benchmark environments and planning algorithms of the `sabpi` tool, shared by `plan`
/// (one solve) and `bench` (the experiment grid).
///
/// An environment is a struct with a `name`, a one-line `summary`,
/// `static bool bound_is_tight(const EnvOptions&)` (whether the oracle bound is reached) and
/// `static auto problem(const EnvOptions&)`, which builds its `Problem<D, M>`; the problem
/// types differ, so dispatch by name hands the problem to a generic callable:
///
///     sabpi::cli::with_environment("fork", {.prior_seed = 7}, [&](auto problem) {
///       using P = decltype(problem);  // sabpi::Problem<D, M>
///       ...
///     });
///
/// Algorithms likewise: `with_solver_type<D, M>("rrt", f)` calls
/// `f(std::type_identity<KinodynamicRrt<D, M>>{})`. Every solver has SaBPI's interface:
/// constructor `(Problem<D, M>, SolverParams)`, `solve(Limits, progress)`, `value()` (the
/// exact success probability of its current policy), `statistics()`, `policy()`.
///
/// Adding a benchmark is one struct here and one entry in `Environments`; adding an
/// algorithm is one entry in `algorithms` and one line in `with_solver_type`.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/baselines/mcts_pw.hpp>
#include <sabpi/baselines/tree_baselines.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/priors.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/problem/problem.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "command_registry.hpp"

namespace sabpi::cli {

/// What an environment's problem depends on besides its name.
struct EnvOptions {
  /// Randomise the prior (docs/benchmarks.md): each hidden boolean uniform in [0.05, 0.95] from
  /// this.
  std::optional<std::uint64_t> prior_seed;
  /// "paper", "paper-b" (Rock-Sample's second prior) or empty: the paper's fixed prior.
  std::string prior;
  /// How accepting automaton states are read (docs/semantics.md); `apply_acceptance` sets it.
  Acceptance acceptance = Acceptance::absorbing;
};

/// Applies `o.acceptance` to a problem built from `o`.
template <class P>
void apply_acceptance(P& problem, const EnvOptions& o) {
  if (o.acceptance != Acceptance::absorbing) problem.model.set_acceptance(o.acceptance);
}

/// The minimal DFA of a benchmark's LTLf task.
inline ExplicitDfa benchmark_task(const char* formula) {
  return ExplicitDfa::from_ltlf(formula);
}

/// The prior of n hidden booleans: randomised from the prior seed, else `fallback`.
inline std::vector<double> boolean_prior(const EnvOptions& o, std::size_t n,
                                         const std::vector<double>& fallback) {
  return o.prior_seed ? random_boolean_prior(n, *o.prior_seed) : fallback;
}

struct DoorKeyEnv {
  static constexpr std::string_view name = "door-key";
  static constexpr std::string_view summary =
      "2-D single integrator, 3 keys, (!door U correctkey) & F door";
  static auto problem(const EnvOptions& o) {
    DoorKeyParams params;
    if (o.prior_seed) {  // which key is correct: normalised random weights
      params.key_prior = random_boolean_prior(3, *o.prior_seed);
      double sum = 0;
      for (double p : params.key_prior) sum += p;
      for (double& p : params.key_prior) p /= sum;
    }
    return door_key(benchmark_task(door_key_task), params);
  }
  /// Perfect observations: trying the keys in turn always succeeds, the bound's 1.
  static bool bound_is_tight(const EnvOptions&) { return true; }
};

struct ForkEnv {
  static constexpr std::string_view name = "fork";
  static constexpr std::string_view summary =
      "2nd-order car, two passages possibly blocked, !obs U exit";
  static auto problem(const EnvOptions& o) {
    ForkParams params;
    const auto prior = boolean_prior(o, 2, {params.left_blocked, params.right_blocked});
    params.left_blocked = prior[0];
    params.right_blocked = prior[1];
    return sabpi::fork(params);
  }
  /// The paper's prior: SaBPI reaches the bound, 0.65 (docs/benchmarks.md).
  static bool bound_is_tight(const EnvOptions& o) { return !o.prior_seed; }
};

struct RockSampleEnv {
  static constexpr std::string_view name = "rock-sample";
  static constexpr std::string_view summary =
      "car with fuel, 3 rocks, G fuel & (!sample U (sample & good))";
  static auto problem(const EnvOptions& o) {
    RockSampleParams params;
    params.good_prior = boolean_prior(
        o, 3, o.prior == "paper-b" ? rock_sample_paper_prior_b : rock_sample_paper_prior_a);
    return rock_sample(params);
  }
  /// The paper's first prior: SaBPI reaches the bound, 0.84008 (docs/benchmarks.md).
  static bool bound_is_tight(const EnvOptions& o) { return !o.prior_seed && o.prior != "paper-b"; }
};

struct FireDetectionEnv {
  static constexpr std::string_view name = "fire-detection";
  static constexpr std::string_view summary =
      "12-state quadcopter, 3 fire sites, G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))";
  static auto problem(const EnvOptions& o) {
    FireDetectionParams params;
    params.site_prior =
        boolean_prior(o, params.site_prior.size(),
                      {fire_detection_paper_prior.begin(), fire_detection_paper_prior.end()});
    return fire_detection(params);
  }
  /// Not known: the best values found stay a few percent below the bound.
  static bool bound_is_tight(const EnvOptions&) { return false; }
};

/// Every environment, in the order of --help and of the bench grid.
using Environments = std::tuple<DoorKeyEnv, ForkEnv, RockSampleEnv, FireDetectionEnv>;

/// A name and its one-line description.
struct NamedEntry {
  std::string_view name;
  std::string_view summary;
};

/// The environments' names and summaries, in `Environments` order.
inline std::vector<NamedEntry> environments() {
  return std::apply(
      [](auto... env) {
        return std::vector<NamedEntry>{{env.name, env.summary}...};
      },
      Environments{});
}

inline std::vector<std::string> environment_names() {
  std::vector<std::string> names;
  for (const NamedEntry& e : environments()) names.emplace_back(e.name);
  return names;
}

/// \brief Builds the problem of the environment `name` and returns `f(problem)`.
/// Throws UsageError for an unknown name. `f` must return the same type for every problem.
template <std::size_t I = 0, class F>
auto with_environment(std::string_view name, const EnvOptions& o, F&& f) {
  using Env = std::tuple_element_t<I, Environments>;
  if (name == Env::name) return f(Env::problem(o));
  if constexpr (I + 1 < std::tuple_size_v<Environments>) {
    return with_environment<I + 1>(name, o, std::forward<F>(f));
  } else {
    throw UsageError("unknown environment '" + std::string(name) + "'");
  }
}

/// Whether the oracle's upper bound of environment `name` (docs/oracle.md) is its optimum: a
/// policy has been shown to reach it, so that a solve may stop there (`Limits::optimum`).
/// False for an unknown name.
inline bool bound_is_tight(std::string_view name, const EnvOptions& o) {
  return std::apply(
      [&](auto... env) { return ((name == env.name && env.bound_is_tight(o)) || ...); },
      Environments{});
}

/// The algorithms, in the order of --help and of the bench grid.
inline constexpr std::array algorithms{
    NamedEntry{"sabpi", "SaBPI, the paper's"},
    NamedEntry{"rrt", "kinodynamic RRT on the belief tree"},
    NamedEntry{"sabrs", "worst-case SaBRS"},
    NamedEntry{"mcts", "MCTS with progressive widening, its greedy policy scored exactly"},
};

inline std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const NamedEntry& a : algorithms) names.emplace_back(a.name);
  return names;
}

/// \brief Returns `f(std::type_identity<Solver>{})` for the solver class of `algorithm` on
/// problems of type `Problem<D, M>`. Throws UsageError for an unknown name.
template <class D, class M, class F>
auto with_solver_type(std::string_view algorithm, F&& f) {
  if (algorithm == "sabpi") return f(std::type_identity<SaBPI<D, M>>{});
  if (algorithm == "rrt") return f(std::type_identity<KinodynamicRrt<D, M>>{});
  if (algorithm == "sabrs") return f(std::type_identity<SaBRS<D, M>>{});
  if (algorithm == "mcts") return f(std::type_identity<MctsPw<D, M>>{});
  throw UsageError("unknown algorithm '" + std::string(algorithm) + "'");
}

}  // namespace sabpi::cli
