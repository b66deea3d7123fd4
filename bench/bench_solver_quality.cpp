// SPDX-License-Identifier: MIT
// sabpi-bench: main
// Quality per second (issue #7, item 5): SaBPI's value after 1, 2, 5 and 10 s on the four
// benchmarks with the paper's priors, median over seeds, beside the oracle upper bound.
//
// One run of --seconds (wall) per (env, seed); the progress callback logs (wall s, CPU s,
// value) after every iteration, and the value at checkpoint t is the value of the last
// iteration that ended by t (what the anytime solver held at t; a run stopped at t by its own
// time limit could also keep the part of the iteration it was in, so this is a lower bound by
// at most one iteration). A run stops early once the value reaches 1. The CPU seconds used by
// each checkpoint are reported too: under load a wall second is less than a CPU second.
// (`sabpi bench` randomises the prior of every trial, hence its own loop here.)
//
// --clock cpu measures the budget and the checkpoints in CPU seconds of the solving thread
// instead (the stop is requested after the iteration that crosses --seconds): on a loaded
// machine that is the comparable figure.
//
// Usage: bench_solver_quality [--envs door-key,fork,rock-sample,fire-detection]
//                             [--seeds 5] [--seconds 10] [--checkpoints 1,2,5,10]
//                             [--clock wall|cpu]
// Prints one JSON object per environment, one per line.

#include <cstdint>
#include <iostream>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/oracle/upper_bound.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "solver_bench.hpp"

namespace {

struct Sample {
  double wall, cpu, value;
};

template <class Make>
void measure(const std::string& env, Make make, double known_bound, int seeds, double seconds,
             const std::vector<double>& checkpoints, bool cpu_clock) {
  using P = decltype(make());
  const double bound = sabpi::oracle_upper_bound(make()).value;
  std::vector<std::vector<double>> values(checkpoints.size()), cpus(checkpoints.size()),
      walls(checkpoints.size());
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (int seed = 1; seed <= seeds; ++seed) {
    sabpi::SaBPI<typename P::DynamicsType, typename P::ModelType> solver(
        make(), {.seed = static_cast<std::uint64_t>(seed)});
    std::vector<Sample> trace{{0.0, 0.0, solver.value()}};
    const double c0 = sabpi::bench::cpu_seconds();
    std::stop_source stop;
    sabpi::Limits limits;
    limits.target_value = 1.0;
    if (cpu_clock)
      limits.stop = stop.get_token();
    else
      limits.seconds = seconds;
    const auto r = solver.solve(limits, [&](const sabpi::Progress& p) {
      trace.push_back({p.seconds, sabpi::bench::cpu_seconds() - c0, p.value});
      if (cpu_clock && trace.back().cpu >= seconds) stop.request_stop();
    });
    nlohmann::ordered_json at = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < checkpoints.size(); ++k) {
      Sample last = trace.front();
      for (const Sample& s : trace)
        if ((cpu_clock ? s.cpu : s.wall) <= checkpoints[k]) last = s;
      const double v = last.value;
      values[k].push_back(v);
      cpus[k].push_back(last.cpu);
      walls[k].push_back(last.wall);
      at.push_back(v);
    }
    runs.push_back({{"seed", seed},
                    {"values", at},
                    {"final", r.value},
                    {"seconds", r.seconds},
                    {"cpu_s", sabpi::bench::cpu_seconds() - c0},
                    {"iterations", r.statistics.iterations},
                    {"nodes", r.statistics.nodes},
                    {"stop_reason", sabpi::to_string(r.reason)}});
  }
  nlohmann::ordered_json cps = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < checkpoints.size(); ++k) {
    const auto [lo, hi] = std::minmax_element(values[k].begin(), values[k].end());
    cps.push_back(
        {{"seconds", checkpoints[k]},
         {"median", sabpi::bench::median(values[k])},
         {"min", *lo},
         {"max", *hi},
         {"median_ratio_to_bound", bound > 0 ? sabpi::bench::median(values[k]) / bound : 0.0},
         {"median_cpu_s", sabpi::bench::median(cpus[k])},
         {"median_wall_s", sabpi::bench::median(walls[k])}});
  }
  std::cout << nlohmann::ordered_json{{"bench", "solver_quality"},
                                      {"env", env},
                                      {"seeds", seeds},
                                      {"clock", cpu_clock ? "cpu" : "wall"},
                                      {"oracle_bound", bound},
                                      {"known_bound", known_bound},
                                      {"checkpoints", cps},
                                      {"runs", runs}}
                   .dump()
            << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const sabpi::bench::Args args(argc, argv);
    const std::string envs =
        "," + args.str("envs", "door-key,fork,rock-sample,fire-detection") + ",";
    const int seeds = static_cast<int>(args.num("seeds", 5));
    const double seconds = args.num("seconds", 10);
    const auto checkpoints = args.list("checkpoints", {1, 2, 5, 10});
    const bool cpu = args.str("clock", "wall") == "cpu";
    const auto wants = [&](const char* e) {
      return envs.find("," + std::string(e) + ",") != std::string::npos;
    };
    if (wants("door-key"))
      measure(
          "door-key", [] { return sabpi::door_key(); }, 1.0, seeds, seconds, checkpoints, cpu);
    if (wants("fork"))
      measure(
          "fork", [] { return sabpi::fork(); }, 0.65, seeds, seconds, checkpoints, cpu);
    if (wants("rock-sample"))
      measure(
          "rock-sample", [] { return sabpi::rock_sample(); }, 0.84008, seeds, seconds, checkpoints,
          cpu);
    if (wants("fire-detection"))
      measure(
          "fire-detection", [] { return sabpi::fire_detection(); }, 0.98923, seeds, seconds,
          checkpoints, cpu);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_solver_quality: " << e.what() << '\n';
    return 1;
  }
}
