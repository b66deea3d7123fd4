// SPDX-License-Identifier: MIT
// sabpi-bench: main
// How far past `Limits::seconds` a time-limited solve returns: SaBPI solves on the benchmark
// environments, and the distribution of the overshoot (wall time of `solve` minus the limit)
// against the 50 ms target of docs/reliability.md, with the longest single iteration seen
// (the gap between two progress reports: wall time, and the thread's CPU time, which waiting
// for a core does not inflate) and the tree size at its end.
//
//     bench_time_limit [solves per environment and limit, default 5] [limits in s, default
//                      0.05 0.5 2 10 60]
//
// SABPI_BENCH_ENVS (comma-separated, default rock-sample,fire-detection; "all": the four)
// chooses the environments. The 60 s limit takes 5 x 2 x 60 s = 10 minutes.
//
// The overshoot is measured around the call, so it includes the last iteration's overrun
// (the solver checks its deadline between Explore steps) and the return. Each solve also
// reports its thread's CPU time: on a loaded machine wall time exceeds CPU time, and the
// overshoot then includes time the thread spent waiting for a core.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/solver/sabpi.hpp>

namespace {

constexpr double target_ms = 50.0;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Sample {
  double overshoot_ms;  // wall time of solve() minus the limit
  double wait_ms;       // wall time minus the thread's CPU time
};

// The q-quantile of sorted values, nearest rank.
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(rank, sorted.size() - 1)];
}

struct Summary {
  std::size_t timed = 0;  // solves that stopped on the time limit
  std::size_t other = 0;  // solves that stopped for another reason (target, exhausted)
  std::vector<double> overshoot;
  std::vector<double> wait;
  double longest_iteration_ms = 0;   // the longest gap between two progress reports
  double longest_cpu_ms = 0;         // the most thread CPU time between two progress reports
  std::size_t longest_at_nodes = 0;  // the tree's size after that iteration
  std::size_t max_nodes = 0;
};

void print_row(const char* name, double limit, Summary s) {
  std::sort(s.overshoot.begin(), s.overshoot.end());
  std::sort(s.wait.begin(), s.wait.end());
  std::printf("%-15s %7s %6zu %6zu %10.2f %10.2f %10.2f %10.2f %12.2f %10zu %10zu %10.2f\n", name,
              limit > 0 ? std::to_string(limit).substr(0, 5).c_str() : "-", s.timed, s.other,
              quantile(s.overshoot, 0.5), quantile(s.overshoot, 0.99),
              s.overshoot.empty() ? 0.0 : s.overshoot.back(), quantile(s.wait, 0.5),
              s.longest_iteration_ms, s.longest_at_nodes, s.max_nodes, s.longest_cpu_ms);
  std::fflush(stdout);
}

template <class Problem>
Summary measure(const Problem& problem, double limit, int solves) {
  Summary s;
  for (int i = 0; i < solves; ++i) {
    sabpi::SolverParams params;
    params.seed = static_cast<std::uint64_t>(i) + 1;
    sabpi::SaBPI<typename Problem::DynamicsType, typename Problem::ModelType> solver(problem,
                                                                                     params);
    const double cpu0 = thread_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    auto last = t0;
    double last_cpu = cpu0;
    const sabpi::SolveResult r =
        solver.solve(sabpi::Limits{.seconds = limit}, [&](const sabpi::Progress& p) {
          const auto now = std::chrono::steady_clock::now();
          const double gap = std::chrono::duration<double, std::milli>(now - last).count();
          last = now;
          const double cpu_now = thread_cpu_seconds();
          s.longest_cpu_ms = std::max(s.longest_cpu_ms, (cpu_now - last_cpu) * 1e3);
          last_cpu = cpu_now;
          if (gap > s.longest_iteration_ms) {
            s.longest_iteration_ms = gap;
            s.longest_at_nodes = p.nodes;
          }
        });
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.max_nodes = std::max(s.max_nodes, r.statistics.nodes);
    const double cpu = thread_cpu_seconds() - cpu0;
    if (r.reason != sabpi::StopReason::time) {
      ++s.other;
      continue;
    }
    ++s.timed;
    s.overshoot.push_back((wall - limit) * 1e3);
    s.wait.push_back((wall - cpu) * 1e3);
  }
  return s;
}

void append(Summary& all, const Summary& s) {
  all.timed += s.timed;
  all.other += s.other;
  all.overshoot.insert(all.overshoot.end(), s.overshoot.begin(), s.overshoot.end());
  all.wait.insert(all.wait.end(), s.wait.begin(), s.wait.end());
  all.longest_cpu_ms = std::max(all.longest_cpu_ms, s.longest_cpu_ms);
  if (s.longest_iteration_ms > all.longest_iteration_ms) {
    all.longest_iteration_ms = s.longest_iteration_ms;
    all.longest_at_nodes = s.longest_at_nodes;
  }
  all.max_nodes = std::max(all.max_nodes, s.max_nodes);
}

}  // namespace

int main(int argc, char** argv) {
  const int solves = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::vector<double> limits;
  for (int i = 2; i < argc; ++i) limits.push_back(std::atof(argv[i]));
  if (limits.empty()) limits = {0.05, 0.5, 2, 10, 60};
  const char* envs_given = std::getenv("SABPI_BENCH_ENVS");
  const std::string envs = envs_given != nullptr && *envs_given != '\0'
                               ? std::string(envs_given)
                               : std::string("rock-sample,fire-detection");
  const auto wanted = [&](const std::string& name) {
    return envs == "all" || ("," + envs + ",").find("," + name + ",") != std::string::npos;
  };

  std::string load = "?";
  if (std::ifstream in("/proc/loadavg"); in) std::getline(in, load);
  std::printf("SaBPI solves with Limits{.seconds}: %d per environment and limit; load average %s\n",
              solves, load.c_str());
  std::printf("%-15s %7s %6s %6s %10s %10s %10s %10s %12s %10s %10s %10s\n", "environment",
              "limit s", "timed", "other", "median ms", "p99 ms", "max ms", "wait ms",
              "longest it ms", "at nodes", "max nodes", "it cpu ms");

  const auto door_key =
      sabpi::door_key(sabpi::ExplicitDfa::from_ltlf(sabpi::door_key_task), sabpi::DoorKeyParams{});
  const auto fork = sabpi::fork();
  const auto rock_sample = sabpi::rock_sample(sabpi::RockSampleParams{});
  const auto fire_detection = sabpi::fire_detection(sabpi::FireDetectionParams{});

  Summary all;
  for (double limit : limits) {
    const auto row = [&](const char* name, const auto& problem) {
      if (!wanted(name)) return;
      const Summary s = measure(problem, limit, solves);
      print_row(name, limit, s);
      append(all, s);
    };
    row("door-key", door_key);
    row("fork", fork);
    row("rock-sample", rock_sample);
    row("fire-detection", fire_detection);
  }
  print_row("all", 0, all);
  std::sort(all.overshoot.begin(), all.overshoot.end());
  const double worst = all.overshoot.empty() ? 0.0 : all.overshoot.back();
  std::printf("target: overshoot < %.0f ms: %s (max %.2f ms over %zu time-limited solves)\n",
              target_ms, worst < target_ms ? "met" : "MISSED", worst, all.timed);
  return 0;
}
