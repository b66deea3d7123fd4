// SPDX-License-Identifier: MIT
// sabpi-bench: main
// Convergence: for each problem and each seed, does SaBPI reach the optimum, and how soon?
//
// A seed "reaches" when the value gets to `--threshold` (default 0.99) times the problem's
// optimum: its closed form (Door-Key 1, Gaps `gaps_optimum`), or the oracle upper bound where
// that bound is attainable (Rock-Sample's paper prior: 0.84008, shown feasible by a hand-written
// controller, docs/benchmarks.md). For Fork and Fire Detection the target is the oracle bound of
// the trial's prior, which need not be attainable: the ratio value / bound is reported as well.
// Each run stops at --iterations or --seconds, or once the value reaches the target. --clock cpu
// counts the seconds in CPU time of the solving thread (the stop comes after the iteration
// that crosses the budget): on a loaded machine that is the comparable figure.
//
// --mode solver (default): seeds 1..N are solver seeds on the problem's default prior.
// --mode prior: seeds 1..N are prior seeds (`random_boolean_prior`, as `sabpi bench` draws
// them), every run with solver seed 1; Door-Key and Gaps keep their fixed priors.
//
// Usage: bench_convergence [--problems door-key,fork,rock-sample,fire-detection,gaps,
//                           gaps-noisy,gaps-split,gaps-split-noisy]
//                          [--seeds 60] [--first-seed 1] [--iterations 1000] [--seconds 60]
//                          [--threshold 0.99] [--mode solver|prior] [--runs] [--clock wall|cpu]
// Prints one JSON object per problem, one per line (with --runs, every seed's row too).

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/gaps.hpp>
#include <sabpi/benchmarks/priors.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/oracle/upper_bound.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "solver_bench.hpp"

namespace {

struct Settings {
  int seeds = 60;
  int first_seed = 1;
  double iterations = 1000;
  double seconds = 60;
  double threshold = 0.99;
  bool prior_mode = false;
  bool rows = false;
  bool cpu_clock = false;  ///< --seconds and seconds-to-target in CPU seconds of the solver
};

/// `make(prior_seed)` builds the instance (prior_seed 0: the default prior); `optimum(problem)`
/// is the target and whether it is known to be attainable.
template <class Make, class Optimum>
void measure(const std::string& name, Make make, Optimum optimum, const Settings& s) {
  using P = decltype(make(0));
  std::vector<double> iterations_to, seconds_to, finals, ratios;
  int reached = 0;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  double cpu_total = 0;
  std::uint64_t expansions = 0;
  for (int i = 0; i < s.seeds; ++i) {
    const auto seed = static_cast<std::uint64_t>(s.first_seed + i);
    const std::uint64_t prior_seed = s.prior_mode ? seed : 0;
    const std::uint64_t solver_seed = s.prior_mode ? 1 : seed;
    const auto [target, attainable] = optimum(make(prior_seed));
    sabpi::SaBPI<typename P::DynamicsType, typename P::ModelType> solver(make(prior_seed),
                                                                         {.seed = solver_seed});
    sabpi::Limits limits;
    std::stop_source stop;
    if (s.cpu_clock)
      limits.stop = stop.get_token();
    else
      limits.seconds = s.seconds;
    limits.iterations = static_cast<std::uint64_t>(s.iterations);
    limits.target_value = target * s.threshold;
    const double c0 = sabpi::bench::cpu_seconds();
    std::optional<std::uint64_t> hit_iteration;
    std::optional<double> hit_seconds;
    const auto r = solver.solve(limits, [&](const sabpi::Progress& p) {
      const double at = s.cpu_clock ? sabpi::bench::cpu_seconds() - c0 : p.seconds;
      if (!hit_iteration && p.value >= target * s.threshold - 1e-9) {
        hit_iteration = p.iteration;
        hit_seconds = at;
      }
      if (s.cpu_clock && at >= s.seconds) stop.request_stop();
    });
    if (!hit_iteration && r.value >= target * s.threshold - 1e-9) {  // reached at the start
      hit_iteration = 0;
      hit_seconds = 0.0;
    }
    cpu_total += sabpi::bench::cpu_seconds() - c0;
    expansions += r.statistics.expansions;
    finals.push_back(r.value);
    ratios.push_back(target > 0 ? r.value / target : 1.0);
    if (hit_iteration) {
      ++reached;
      iterations_to.push_back(static_cast<double>(*hit_iteration));
      seconds_to.push_back(*hit_seconds);
    }
    nlohmann::ordered_json row{{"seed", seed},
                               {"prior_seed", prior_seed},
                               {"solver_seed", solver_seed},
                               {"target", target},
                               {"attainable", attainable},
                               {"value", r.value},
                               {"ratio", target > 0 ? r.value / target : 1.0},
                               {"reached", hit_iteration.has_value()},
                               {"iterations", r.statistics.iterations},
                               {"nodes", r.statistics.nodes},
                               {"seconds", r.seconds},
                               {"stop_reason", sabpi::to_string(r.reason)}};
    if (hit_iteration) {
      row["iterations_to_target"] = *hit_iteration;
      row["seconds_to_target"] = *hit_seconds;
    }
    if (s.rows) std::cout << nlohmann::ordered_json{{"row", name}, {"run", row}}.dump() << '\n';
    runs.push_back(row);
  }
  const auto max_of = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  const auto min_of = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
  };
  nlohmann::ordered_json out{{"bench", "convergence"},
                             {"problem", name},
                             {"mode", s.prior_mode ? "prior" : "solver"},
                             {"seeds", s.seeds},
                             {"first_seed", s.first_seed},
                             {"threshold", s.threshold},
                             {"iteration_budget", s.iterations},
                             {"second_budget", s.seconds},
                             {"clock", s.cpu_clock ? "cpu" : "wall"},
                             {"reached", reached},
                             {"fraction_reached", static_cast<double>(reached) / s.seeds},
                             {"median_iterations_to_target", sabpi::bench::median(iterations_to)},
                             {"max_iterations_to_target", max_of(iterations_to)},
                             {"median_seconds_to_target", sabpi::bench::median(seconds_to)},
                             {"max_seconds_to_target", max_of(seconds_to)},
                             {"median_value", sabpi::bench::median(finals)},
                             {"min_value", min_of(finals)},
                             {"median_ratio", sabpi::bench::median(ratios)},
                             {"min_ratio", min_of(ratios)},
                             {"cpu_s", cpu_total},
                             {"expansions_per_cpu_s", static_cast<double>(expansions) / cpu_total}};
  std::cout << out.dump() << std::endl;
}

struct Target {
  double value;
  bool attainable;
};

template <class P>
Target oracle_target(const P& problem) {
  return {sabpi::oracle_upper_bound(problem).value, false};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const sabpi::bench::Args args(argc, argv);
    const std::string problems =
        "," +
        args.str("problems",
                 "door-key,fork,rock-sample,fire-detection,gaps,gaps-noisy,gaps-split,"
                 "gaps-split-noisy") +
        ",";
    Settings s;
    s.seeds = static_cast<int>(args.num("seeds", 60));
    s.first_seed = static_cast<int>(args.num("first-seed", 1));
    s.iterations = args.num("iterations", 1000);
    s.seconds = args.num("seconds", 60);
    s.threshold = args.num("threshold", 0.99);
    s.prior_mode = args.str("mode", "solver") == "prior";
    s.rows = args.has("runs");
    s.cpu_clock = args.str("clock", "wall") == "cpu";
    const auto wants = [&](const char* e) {
      return problems.find("," + std::string(e) + ",") != std::string::npos;
    };
    if (wants("door-key"))
      measure(
          "door-key", [](std::uint64_t) { return sabpi::door_key(); },
          [](const auto&) {
            return Target{1.0, true};
          },
          s);
    if (wants("fork"))
      measure(
          "fork",
          [](std::uint64_t prior_seed) {
            sabpi::ForkParams p;
            if (prior_seed) {
              const auto prior = sabpi::random_boolean_prior(2, prior_seed);
              p.left_blocked = prior[0];
              p.right_blocked = prior[1];
            }
            return sabpi::fork(p);
          },
          [](const auto& problem) { return oracle_target(problem); }, s);
    if (wants("rock-sample"))
      measure(
          "rock-sample",
          [](std::uint64_t prior_seed) {
            sabpi::RockSampleParams p;
            if (prior_seed) p.good_prior = sabpi::random_boolean_prior(3, prior_seed);
            return sabpi::rock_sample(p);
          },
          [&](const auto& problem) {
            return s.prior_mode ? oracle_target(problem) : Target{0.84008, true};
          },
          s);
    if (wants("fire-detection"))
      measure(
          "fire-detection",
          [](std::uint64_t prior_seed) {
            sabpi::FireDetectionParams p;
            if (prior_seed) p.site_prior = sabpi::random_boolean_prior(3, prior_seed);
            return sabpi::fire_detection(p);
          },
          [](const auto& problem) { return oracle_target(problem); }, s);
    const auto gaps = [&](const char* name, sabpi::GapsParams p) {
      if (!wants(name)) return;
      const double optimum = sabpi::gaps_optimum(p);
      measure(
          name, [=](std::uint64_t) { return sabpi::gaps(p); },
          [=](const auto&) {
            return Target{optimum, true};
          },
          s);
    };
    gaps("gaps", {});
    gaps("gaps-noisy", {.accuracy = 0.7});
    gaps("gaps-split", {.sensor = sabpi::GapsSensor::per_gap});
    gaps("gaps-split-noisy", {.accuracy = 0.8, .sensor = sabpi::GapsSensor::per_gap});
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_convergence: " << e.what() << '\n';
    return 1;
  }
}
