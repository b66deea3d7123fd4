// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `sabpi bench --ompl-log PREFIX`: the grid's runs in OMPL's benchmark log format (the
/// grammar of OMPL's "How to Benchmark Planners", section "The benchmark logfile format"), so
/// that OMPL's `ompl_benchmark_statistics` and Planner Arena read them unchanged. OMPL logs one
/// experiment per file: one file per environment, `PREFIX.<env>.log`, one planner per
/// algorithm, one run per trial; the anytime value is the progress property `value`.

#include <charconv>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sabpi::cli::bench {

/// One finished run of the grid, as the OMPL log records it.
struct OmplRun {
  std::string algorithm;
  std::uint64_t trial = 0, seed = 0, prior_seed = 0;
  double value = 0;
  std::string bound;  ///< the oracle bound as text; empty when not computed (--no-bound)
  std::uint64_t iterations = 0, nodes = 0;
  double seconds = 0;
  std::vector<std::pair<double, double>> trace;  ///< (seconds, value), times non-decreasing
};

/// What the log's preamble says about the experiment.
struct OmplExperiment {
  std::string env, version, host, date, setup;
  std::uint64_t base_seed = 0, trials = 0;
  double time_limit = 0;  ///< seconds; 0 when the runs had only an iteration limit
};

namespace detail {

inline std::string real(double x) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

}  // namespace detail

/// The OMPL log of one environment's runs, grouped by algorithm in `algorithms` order.
inline std::string ompl_log(const OmplExperiment& e, const std::vector<std::string>& algorithms,
                            const std::vector<OmplRun>& runs) {
  using detail::real;
  std::map<std::string, std::vector<const OmplRun*>> by_algorithm;
  double total = 0;
  for (const OmplRun& r : runs) {
    by_algorithm[r.algorithm].push_back(&r);
    total += r.seconds;
  }
  std::string s = "sabpi version " + e.version + "\nExperiment " + e.env + "\nRunning on " +
                  e.host + "\nStarting at " + e.date + "\n<<<|\n" + e.setup + "\n|>>>\n" +
                  std::to_string(e.base_seed) + " is the random seed\n" + real(e.time_limit) +
                  " seconds per run\ninf MB per run\n" + std::to_string(e.trials) +
                  " runs per planner\n" + real(total) +
                  " seconds spent to collect the data\n0 enum types\n";
  std::size_t planners = 0;
  for (const std::string& a : algorithms) planners += by_algorithm.count(a);
  s += std::to_string(planners) + " planners\n";
  for (const std::string& a : algorithms) {
    const auto it = by_algorithm.find(a);
    if (it == by_algorithm.end()) continue;
    s += a + "\n0 common properties\n";
    s += "9 properties for each run\ntime REAL\nsolved BOOLEAN\nvalue REAL\nupper bound REAL\n"
         "iterations INTEGER\ngraph states INTEGER\ntrial INTEGER\nseed INTEGER\n"
         "prior seed INTEGER\n";
    s += std::to_string(it->second.size()) + " runs\n";
    for (const OmplRun* r : it->second) {
      s += real(r->seconds) + "; " + (r->value > 0 ? "1" : "0") + "; " + real(r->value) + "; " +
           r->bound + "; " + std::to_string(r->iterations) + "; " + std::to_string(r->nodes) +
           "; " + std::to_string(r->trial) + "; " + std::to_string(r->seed) + "; " +
           std::to_string(r->prior_seed) + "; \n";
    }
    // The anytime value. OMPL keys progress samples by (run, time): one sample per time, the
    // last value at that time.
    s += "2 progress properties for each run\ntime REAL\nvalue REAL\n" +
         std::to_string(it->second.size()) + " runs\n";
    for (const OmplRun* r : it->second) {
      for (std::size_t i = 0; i < r->trace.size(); ++i) {
        if (i + 1 < r->trace.size() && r->trace[i + 1].first == r->trace[i].first) continue;
        s += real(r->trace[i].first) + ',' + real(r->trace[i].second) + ",;";
      }
      s += '\n';
    }
    s += ".\n";
  }
  return s;
}

}  // namespace sabpi::cli::bench
