// SPDX-License-Identifier: MIT
#pragma once
// What the solver benchmarks (bench_solver_*.cpp) share: clocks, /proc/self/status, a
// `--name value` argument reader, medians, and the nearest-neighbour sweep over a tree's states.
// Not a library header: it lives beside the benchmarks and is included by path.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/expander/rrt_expander.hpp>
#include <sabpi/random/rng.hpp>
#include <sabpi/spatial/brute_force_index.hpp>
#include <sabpi/spatial/spatial_index.hpp>

namespace sabpi::bench {

/// CPU time of the calling thread, seconds (the solve is single-threaded).
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Monotonic wall time, seconds.
inline double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A field of /proc/self/status in bytes ("VmHWM", "VmRSS"); 0 when missing.
inline std::size_t proc_status_bytes(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field + ":") {
      std::size_t kb = 0;
      in >> kb;
      return kb * 1024;
    }
    std::getline(in, key);
  }
  return 0;
}

/// `--name value` pairs (and `--flag` alone, value "1"); unknown names are the caller's check.
class Args {
 public:
  Args(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      if (a.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument " + a);
      a = a.substr(2);
      if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
        values_[a] = argv[++i];
      else
        values_[a] = "1";
    }
  }
  bool has(const std::string& k) const { return values_.count(k) != 0; }
  std::string str(const std::string& k, const std::string& fallback) const {
    const auto it = values_.find(k);
    return it == values_.end() ? fallback : it->second;
  }
  double num(const std::string& k, double fallback) const {
    const auto it = values_.find(k);
    return it == values_.end() ? fallback : std::stod(it->second);
  }
  /// A comma-separated list of numbers.
  std::vector<double> list(const std::string& k, std::vector<double> fallback) const {
    const auto it = values_.find(k);
    if (it == values_.end()) return fallback;
    std::vector<double> out;
    std::string s = it->second;
    for (std::size_t p = 0; p <= s.size();) {
      const std::size_t q = std::min(s.find(',', p), s.size());
      if (q > p) out.push_back(std::stod(s.substr(p, q - p)));
      p = q + 1;
    }
    return out;
  }

 private:
  std::map<std::string, std::string> values_;
};

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// \brief Nearest-neighbour cost against the number of indexed points, on real tree states.
///
/// For each size n in `sizes` (at most states.size()), the first n states are inserted one by
/// one into a `SpatialIndex` under the dynamics' metric (as the RRT expander does), then
/// `queries` targets drawn by `sampler` are answered; the same for a linear scan while
/// n <= `scan_max`. Reports ns per query and the ratio to the smallest size, which for a
/// sub-linear index grows much slower than n.
template <class D, class Sampler, class State>
nlohmann::ordered_json nearest_neighbour_sweep(const D& dynamics, const Sampler& sampler,
                                               const std::vector<State>& states,
                                               const std::vector<std::size_t>& sizes,
                                               std::size_t queries, std::size_t scan_max) {
  using Metric = DynamicsMetric<D>;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  Rng rng(12345);
  std::vector<State> targets(queries);
  for (auto& t : targets) t = sampler.sample_state(rng);
  double first_index_ns = 0, first_scan_ns = 0;
  std::size_t first_n = 0;
  for (std::size_t n : sizes) {
    if (n > states.size()) break;
    SpatialIndex<State, Metric> index(Metric{&dynamics});
    const double b0 = cpu_seconds();
    for (std::size_t i = 0; i < n; ++i) index.insert(states[i], static_cast<std::uint32_t>(i));
    const double build_s = cpu_seconds() - b0;
    std::uint64_t sink = 0;
    const double q0 = cpu_seconds();
    for (const auto& t : targets) sink += index.nearest(t);
    const double index_ns = 1e9 * (cpu_seconds() - q0) / static_cast<double>(queries);
    nlohmann::ordered_json row{
        {"points", n},
        {"index_ns_per_query", index_ns},
        {"index_insert_ns_per_point", 1e9 * build_s / static_cast<double>(n)},
        {"trees", index.num_trees()}};
    if (first_n == 0) {
      first_n = n;
      first_index_ns = index_ns;
    }
    row["index_cost_ratio"] = index_ns / first_index_ns;
    row["points_ratio"] = static_cast<double>(n) / static_cast<double>(first_n);
    if (n <= scan_max) {
      BruteForceIndex<State, Metric> scan(Metric{&dynamics});
      for (std::size_t i = 0; i < n; ++i) scan.insert(states[i], static_cast<std::uint32_t>(i));
      const std::size_t q = std::max<std::size_t>(1, std::min(queries, 2'000'000'000 / (n * 50)));
      std::uint64_t check = 0, agree = 0;
      const double s0 = cpu_seconds();
      for (std::size_t i = 0; i < q; ++i) check += scan.nearest(targets[i]);
      const double scan_ns = 1e9 * (cpu_seconds() - s0) / static_cast<double>(q);
      for (std::size_t i = 0; i < std::min<std::size_t>(q, 200); ++i)
        agree += scan.nearest(targets[i]) == index.nearest(targets[i]);
      if (first_scan_ns == 0) first_scan_ns = scan_ns;
      row["scan_ns_per_query"] = scan_ns;
      row["scan_cost_ratio"] = scan_ns / first_scan_ns;
      row["speedup_over_scan"] = scan_ns / index_ns;
      row["agree_with_scan"] = static_cast<double>(agree) / std::min<double>(q, 200);
      sink += check;
    }
    row["sink"] = sink % 2;  // keeps the queries observable
    rows.push_back(row);
  }
  return rows;
}

}  // namespace sabpi::bench
