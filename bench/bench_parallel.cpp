// SPDX-License-Identifier: MIT
// sabpi-bench: main
// Parallel SaBPI (SolverParams::threads): Explore steps per second and time to 0.99 of the
// converged value, for 1, 2, 4, ... threads up to the machine's cores, on every benchmark,
// with the speed-up against one thread measured in the same run.
//
// Each (problem, seed, thread count) solves for --seconds of wall time (seeds are solver seeds
// on the problem's default prior). "Explore steps per second" is the solve's expansions (steps
// that added an action) over its seconds. The converged value of a problem is the highest final
// value of all its runs in this benchmark (every run is anytime, and the longest budget is the
// same for all); a run's time to 0.99 is when its value first reached 0.99 times that, from the
// progress callback, or missing when it did not within the budget. "Nodes to 0.99" is the tree's
// size at that moment: for one tree the same for the same seed and thread count whatever the
// machine's load, so it compares how fast the trees of two thread counts converge per step,
// without the timing noise (a run that did not reach counts with its final size, so the median
// stays a lower bound). For a forest it adds up all trees' nodes at the report, and the other
// trees' share of that depends on timing. The runs alternate thread counts seed by seed, so
// that a change of machine load hits all counts alike.
//
// `--trees` is SolverParams::trees: 0 (the default) grows one tree per thread (a forest,
// docs/parallel.md), 1 one tree shared by all threads. A forest has no serial part but its
// sharing rounds (a tree waits for one more than `share_every` iterations behind) and the wait
// for its slowest tree at the end of a solve that stops at a target; its `serial_work` is the
// share of the threads' time in no tree's iteration (`ForestProfile::idle_share`: those
// waits, the grafts, the progress reports, starting the threads).
//
// For one shared tree the serial fraction is measured, not assumed: the solver times the
// parallel part of its batches (picking and propagating on all threads), the serial part (joining
// the tree on one) and the index merges' preparation and an iteration's last merges. `serial_work`
// is the serial part's share of the work, the parallel part counted at its thread count: serial /
// (serial + threads x parallel), the merge time counted serial (the iteration's last merges spread
// over the threads, so this overstates it). Amdahl's bound for n threads is then 1 / (serial_work +
// (1 - serial_work) / n).
//
// `--model N,...` states what N threads would do, from measurement, on a machine with fewer
// cores: for each seed, N sharing trees are grown here on all cores, each for as many iterations
// as the seed's one-thread solve did. What each tree grafts depends on iteration counts alone,
// so these are the trees N threads would grow. The forest records each tree's work per sharing
// round (ForestProfile::rounds); the wall time on N threads is modelled from it with the rule
// that a tree at round m waits for every other tree's round m - 1, plus all the thread-seconds
// in the sharing lock (the serial part, as if it never overlapped with anything). Reported: the
// steps per second that gives against one thread's, the lock's share of the work and the share
// lost to the waits. The work is measured with this machine's cores all busy, so it includes
// their contention for the memory system, but not that of N cores.
//
// Usage: bench_parallel [--problems door-key,fork,rock-sample,fire-detection] [--seeds 3]
//                       [--seconds 5] [--threads 1,2,...]   (default: 1, 2, 4, ... up to cores)
//                       [--trees 0]   (0: one tree per thread; 1: one shared tree)
//                       [--share-every R]   (SolverParams::share_every; default its default)
//                       [--model 16,...]   (also model these tree counts; needs --threads 1,...)
// Prints one JSON object per (problem, thread count), one per line, then a Markdown table.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "solver_bench.hpp"

namespace {

struct Run {
  double seconds = 0;
  double steps_per_second = 0;
  double final_value = 0;
  double serial_work = 0;
  std::size_t final_nodes = 0;
  std::uint64_t iterations = 0;
  double schedule_efficiency = 0;  ///< a --model run: work / (trees x modelled wall)
  struct Rise {
    double seconds;
    double value;
    std::size_t nodes;
  };
  std::vector<Rise> trace;  ///< at every rise of the value
};

std::optional<std::uint64_t> share_every;  ///< --share-every, if given

/// The wall time of a forest's last solve had every tree a thread of its own, from the trees'
/// measured work per sharing round (ForestProfile::rounds) and the sharing rule: a tree at round
/// m >= 2 waits until every other tree has published round m - 1 or finished. The critical
/// section's thread-seconds are added whole, as if no thread ever overlapped with another's.
double modelled_wall(const sabpi::ForestProfile& profile) {
  const auto& work = profile.rounds;
  const std::size_t n = work.size();
  // at[i][k]: when tree i published round k (k >= 1) and could go on; done[i]: when it finished
  std::vector<std::vector<double>> at(n);
  std::vector<double> done(n, 0);
  std::size_t deepest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    at[i].assign(work[i].size(), 0);
    deepest = std::max(deepest, work[i].size());
  }
  // tree j's round r, or its end if it finished before publishing round r
  const auto available = [&](std::size_t j, std::size_t r) {
    return r < at[j].size() ? at[j][r] : done[j];
  };
  for (std::size_t k = 1; k <= deepest; ++k) {
    // the trees that finish after round k - 1 first: a later round may wait for them
    for (std::size_t i = 0; i < n; ++i)
      if (work[i].size() == k) done[i] = at[i][k - 1] + work[i][k - 1];
    for (std::size_t i = 0; i < n; ++i) {
      if (k >= work[i].size()) continue;
      double t = at[i][k - 1] + work[i][k - 1];
      if (k >= 2)
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) t = std::max(t, available(j, k - 1));
      at[i][k] = t;
    }
  }
  double wall = 0;
  for (double d : done) wall = std::max(wall, d);
  return wall + profile.serial_seconds;
}

template <class P>
Run run(P problem, unsigned threads, unsigned trees, std::uint64_t seed, double seconds,
        std::uint64_t iterations = 0) {
  sabpi::SolverParams params;
  if (share_every) params.share_every = *share_every;
  params.threads = threads;
  params.trees = trees;
  params.seed = seed;
  sabpi::SaBPI<typename P::DynamicsType, typename P::ModelType> solver(std::move(problem), params);
  sabpi::Limits limits;
  limits.seconds = seconds;
  if (iterations > 0) {  // a --model run: the iterations of a one-tree solve, in any time
    limits.seconds = std::numeric_limits<double>::infinity();
    limits.iterations = iterations;
  }
  Run out;
  out.trace.push_back({0, solver.value(), solver.statistics().nodes});
  const auto result = solver.solve(limits, [&](const sabpi::Progress& p) {
    if (p.value > out.trace.back().value) out.trace.push_back({p.seconds, p.value, p.nodes});
  });
  out.final_nodes = result.statistics.nodes;
  out.seconds = result.seconds;
  out.final_value = result.value;
  out.iterations = result.statistics.iterations;
  out.steps_per_second = static_cast<double>(result.statistics.expansions) / result.seconds;
  if (iterations > 0) {
    const auto& profile = solver.forest_profile();
    const double wall = modelled_wall(profile);
    out.steps_per_second = static_cast<double>(result.statistics.expansions) / wall;
    out.serial_work = profile.serial_seconds / profile.busy_seconds;
    out.schedule_efficiency = profile.busy_seconds / (static_cast<double>(trees) * wall);
  } else if (solver.num_trees() > 1) {
    out.serial_work = solver.forest_profile().idle_share();
  } else {
    const auto& profile = solver.parallel_profile();
    const double serial = profile.serial_seconds + profile.merge_seconds;
    const double work = serial + threads * profile.parallel_seconds;
    out.serial_work = work > 0 ? serial / work : 0;
  }
  return out;
}

Run run_named(const std::string& name, unsigned threads, unsigned trees, std::uint64_t seed,
              double seconds, std::uint64_t iterations = 0) {
  const auto go = [&](auto problem) {
    return run(std::move(problem), threads, trees, seed, seconds, iterations);
  };
  if (name == "door-key") return go(sabpi::door_key());
  if (name == "fork") return go(sabpi::fork());
  if (name == "rock-sample") return go(sabpi::rock_sample());
  if (name == "fire-detection") return go(sabpi::fire_detection());
  throw std::invalid_argument("unknown problem '" + name + "'");
}

/// The first rise of run r to `target` or above, if any.
std::optional<Run::Rise> reaching(const Run& r, double target) {
  for (const Run::Rise& rise : r.trace)
    if (rise.value >= target - 1e-12) return rise;
  return std::nullopt;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

std::string fixed(double x, int digits) {
  if (std::isnan(x)) return "-";
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << x;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) try {
  const sabpi::bench::Args args(argc, argv);
  const auto problems = split(args.str("problems", "door-key,fork,rock-sample,fire-detection"));
  const auto seeds = static_cast<std::uint64_t>(args.num("seeds", 3));
  const double seconds = args.num("seconds", 5);
  const auto trees = static_cast<unsigned>(args.num("trees", 0));
  if (args.has("share-every")) share_every = static_cast<std::uint64_t>(args.num("share-every", 0));
  std::vector<unsigned> models;  // --model: tree counts to model on more threads than there are
  for (double n : args.list("model", {})) models.push_back(static_cast<unsigned>(n));
  std::vector<unsigned> thread_counts;
  if (args.has("threads")) {
    for (double t : args.list("threads", {})) thread_counts.push_back(static_cast<unsigned>(t));
  } else {
    const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
    for (unsigned t = 1; t <= cores; t *= 2) thread_counts.push_back(t);
    if (thread_counts.back() != cores) thread_counts.push_back(cores);
  }
  if (!models.empty() && thread_counts.front() != 1)
    throw std::invalid_argument("--model needs 1 as the first of --threads");
  if (!models.empty() && share_every && *share_every == 0)
    throw std::invalid_argument("--model models the sharing rounds: not with --share-every 0");
  for (unsigned n : models)
    if (n < 2) throw std::invalid_argument("--model: tree counts of 2 or more");

  std::vector<std::string> table;
  for (const std::string& name : problems) {
    std::map<unsigned, std::vector<Run>> runs;
    for (std::uint64_t seed = 1; seed <= seeds; ++seed)
      for (unsigned t : thread_counts) runs[t].push_back(run_named(name, t, trees, seed, seconds));
    double converged = 0;
    for (const auto& [t, rs] : runs)
      for (const Run& r : rs) converged = std::max(converged, r.final_value);
    const double target = 0.99 * converged;

    std::map<unsigned, double> rate, reach;
    for (const auto& [t, rs] : runs) {
      std::vector<double> rates, times, nodes, finals, serial;
      std::size_t reached = 0;
      for (const Run& r : rs) {
        rates.push_back(r.steps_per_second);
        finals.push_back(r.final_value);
        serial.push_back(r.serial_work);
        const auto at = reaching(r, target);
        // a run that did not reach counts as the budget: the median stays an upper bound then
        times.push_back(at ? at->seconds : seconds);
        nodes.push_back(static_cast<double>(at ? at->nodes : r.final_nodes));
        reached += at.has_value();
      }
      rate[t] = median(rates);
      reach[t] = median(times);
      const double s = median(serial);
      const auto amdahl = [&](double n) { return 1 / (s + (1 - s) / n); };
      nlohmann::ordered_json j;
      j["problem"] = name;
      j["threads"] = t;
      j["trees"] = trees != 0 ? trees : t;
      j["share_every"] = share_every ? *share_every : sabpi::SolverParams{}.share_every;
      j["seeds"] = seeds;
      j["seconds"] = seconds;
      j["steps_per_second"] = rate[t];
      j["speedup_steps"] = rate[t] / rate[thread_counts.front()];
      j["converged_value"] = converged;
      j["time_to_099"] = reach[t];
      j["reached_099"] = reached;
      j["speedup_time_to_099"] = reach[thread_counts.front()] / reach[t];
      j["nodes_to_099"] = median(nodes);
      j["median_final_value"] = median(finals);
      j["serial_work"] = s;
      j["amdahl_16"] = t > 1 ? amdahl(16) : std::nan("");
      std::cout << j.dump() << std::endl;
      table.push_back(
          "| " + name + " | " + std::to_string(t) + " | " + fixed(rate[t], 0) + " | " +
          fixed(rate[t] / rate[thread_counts.front()], 2) + " | " + fixed(reach[t], 3) + " (" +
          std::to_string(reached) + "/" + std::to_string(seeds) + ") | " +
          fixed(reach[thread_counts.front()] / reach[t], 2) + " | " + fixed(median(nodes), 0) +
          " | " + (t > 1 ? fixed(100 * s, 1) + " % | " + fixed(amdahl(16), 1) : "- | -") + " |");
    }
    // Modelled: n trees grown here on all cores for as many iterations each as the one-thread
    // solve of the seed did, their wall time on n threads modelled (modelled_wall).
    const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
    for (unsigned n : models) {
      std::vector<double> rates, locked, efficiency;
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        const Run& one = runs[1][seed - 1];
        const Run r =
            run_named(name, cores, n, seed, seconds, std::max<std::uint64_t>(1, one.iterations));
        rates.push_back(r.steps_per_second);
        locked.push_back(r.serial_work);
        efficiency.push_back(r.schedule_efficiency);
      }
      const double speedup = median(rates) / rate[1];
      nlohmann::ordered_json j;
      j["problem"] = name;
      j["modelled_threads"] = n;
      j["trees"] = n;
      j["seeds"] = seeds;
      j["steps_per_second"] = median(rates);
      j["speedup_steps"] = speedup;
      j["critical_section_share"] = median(locked);
      j["schedule_efficiency"] = median(efficiency);
      std::cout << j.dump() << std::endl;
      table.push_back("| " + name + " | " + std::to_string(n) + " (modelled) | " +
                      fixed(median(rates), 0) + " | " + fixed(speedup, 2) + " | - | - | - | " +
                      fixed(100 * median(locked), 3) + " % critical section, waits " +
                      fixed(100 * (1 - median(efficiency)), 1) + " % | - |");
    }
  }
  std::cout
      << "\n| problem | threads | Explore steps/s (median) | speed-up | time to 0.99 "
         "(median s, runs that reached) | speed-up | nodes to 0.99 (median) | serial share "
         "of the work | Amdahl bound at 16 threads |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : table) std::cout << row << '\n';
  return 0;
} catch (const std::exception& e) {
  std::cerr << "bench_parallel: " << e.what() << '\n';
  return 2;
}
