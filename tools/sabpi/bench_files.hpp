// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The text files of `sabpi bench`: reading a runs or trace CSV, merging shards, and turning
/// them into the SVG figures of `bench plot`. Apart from `bench_command.cpp`, so that a fuzz
/// target (tests/fuzz/) can drive the same code without the tool's main() or its solvers.
///
/// Every malformed input is a `UsageError` (status 2 in the tool), never a crash: a row with
/// the wrong number of fields, a missing column, a bad trial or number.

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <istream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "command_registry.hpp"
#include "svg_plot.hpp"

namespace sabpi::cli::bench {

/// The runs CSV: one row per run, its settings (time and iteration limit, base seed, the
/// tool's version) on every row so that `merge` can refuse shards of different experiments.
inline constexpr std::string_view runs_header =
    "env,algorithm,trial,seed,prior_seed,time_limit,value,upper_bound,iterations,nodes,seconds,"
    "iteration_limit,base_seed,version";
/// The runs CSV of sabpi 0.1 and earlier (no settings but time_limit): still read.
inline constexpr std::string_view runs_header_v1 =
    "env,algorithm,trial,seed,prior_seed,time_limit,value,upper_bound,iterations,nodes,seconds";
/// The settings columns that must agree over the shards of one merge (those a header has).
inline constexpr std::string_view settings_columns[] = {"time_limit", "iteration_limit",
                                                        "base_seed", "version"};

inline bool is_runs_header(std::string_view header) {
  return header == runs_header || header == runs_header_v1;
}
/// The trace CSV: one row per improvement of a run's value, with the runs CSV's settings so
/// that `merge` refuses the traces of different experiments too.
inline constexpr std::string_view trace_header =
    "env,algorithm,trial,seconds,value,time_limit,iteration_limit,base_seed,version";
/// The trace CSV of sabpi 0.1 and earlier (no settings): still read.
inline constexpr std::string_view trace_header_v1 = "env,algorithm,trial,seconds,value";

inline bool is_trace_header(std::string_view header) {
  return header == trace_header || header == trace_header_v1;
}

inline std::optional<std::uint64_t> parse_uint(std::string_view s) {
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

inline std::optional<double> parse_double(std::string_view s) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

/// Position of `name` in `names` (the canonical order), or names.size() if absent.
inline std::size_t rank_of(const std::vector<std::string>& names, std::string_view name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

/// A comma-separated list of names, or "all" (option --envs, --algorithms): the selected
/// names in canonical order; an unknown name is a UsageError.
inline std::vector<std::string> select(const std::string& list,
                                       const std::vector<std::string>& known,
                                       const std::string& option) {
  if (list == "all") return known;
  std::set<std::size_t> chosen;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    const std::size_t rank = rank_of(known, name);
    if (rank == known.size()) {
      std::string all;
      for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
      throw UsageError(option + ": unknown name '" + name + "' (known: " + all + ", or all)");
    }
    chosen.insert(rank);
    if (end == list.size()) break;
    begin = end + 1;
  }
  std::vector<std::string> out;
  for (std::size_t r : chosen) out.push_back(known[r]);
  return out;
}

struct Shard {
  std::uint64_t index = 1;  // 1-based
  std::uint64_t count = 1;
};

/// The --shard option: "i/n" with 1 <= i <= n gives "" (and `*out`), else an error message.
inline std::string shard_error(const std::string& s, Shard* out = nullptr) {
  const std::size_t slash = s.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : parse_uint(s.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_uint(s.substr(slash + 1));
  if (!i || !n || *n == 0 || *i == 0 || *i > *n)
    return "must be i/n with 1 <= i <= n (e.g. 3/8), got " + s;
  if (out != nullptr) *out = {*i, *n};
  return {};
}

/// The environments and algorithms in grid order: the sort order of rows and of figures.
struct KnownNames {
  std::vector<std::string> envs;
  std::vector<std::string> algorithms;
};

struct CsvFile {
  std::string path;
  std::string header;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> lines;  // the rows as read

  std::size_t column(std::string_view name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end())
      throw UsageError("'" + path + "' has no column '" + std::string(name) + "'");
    return static_cast<std::size_t>(it - columns.begin());
  }
};

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', begin), line.size());
    fields.push_back(line.substr(begin, end - begin));
    if (end == line.size()) return fields;
    begin = end + 1;
  }
}

/// The CSV text of `in`; `path` names it in messages.
inline CsvFile parse_csv(std::istream& in, const std::string& path) {
  CsvFile f;
  f.path = path;
  std::string line;
  if (!std::getline(in, line)) throw UsageError("'" + path + "' is empty (no header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  f.header = line;
  f.columns = split(line);
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto fields = split(line);
    if (fields.size() != f.columns.size())
      throw UsageError("'" + path + "' line " + std::to_string(n) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(f.columns.size()));
    f.rows.push_back(std::move(fields));
    f.lines.push_back(line);
  }
  return f;
}

inline CsvFile read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot read '" + path + "': " + std::strerror(errno));
  return parse_csv(in, path);
}

/// The sort key of a row: (trial, env, algorithm) in grid order; unknown names after the
/// known ones, by name.
struct RowKey {
  std::uint64_t trial;
  std::size_t env_rank;
  std::string env;
  std::size_t algorithm_rank;
  std::string algorithm;
  auto tie() const { return std::tie(trial, env_rank, env, algorithm_rank, algorithm); }
  bool operator<(const RowKey& o) const { return tie() < o.tie(); }
  bool operator==(const RowKey& o) const { return tie() == o.tie(); }
  std::string str() const { return env + " " + algorithm + " trial " + std::to_string(trial); }
};

inline RowKey key_of(const CsvFile& f, const std::vector<std::string>& row, std::size_t line,
                     const KnownNames& known) {
  const std::string& env = row[f.column("env")];
  const std::string& algorithm = row[f.column("algorithm")];
  const auto trial = parse_uint(row[f.column("trial")]);
  if (!trial)
    throw UsageError("'" + f.path + "' row " + std::to_string(line + 1) + ": bad trial '" +
                     row[f.column("trial")] + "'");
  return {*trial, rank_of(known.envs, env), env, rank_of(known.algorithms, algorithm), algorithm};
}

/// Shards joined: one header, the rows in grid order (pointers into the inputs' lines).
struct Merged {
  std::string header;
  bool is_trace = false;
  std::vector<const std::string*> lines;
};

/// Joins `inputs` (at least one), which must share a runs or trace header; a run found in two
/// inputs is an error (a trace has many rows per run, all from one input).
inline Merged merge_csv(const std::vector<CsvFile>& inputs, const KnownNames& known) {
  Merged m;
  m.header = inputs.front().header;
  if (!is_runs_header(m.header) && !is_trace_header(m.header))
    throw UsageError("'" + inputs.front().path + "' is neither a bench CSV nor a trace CSV");
  m.is_trace = is_trace_header(m.header);

  struct Row {
    RowKey key;
    const std::string* line;
  };
  std::vector<Row> rows;
  std::map<RowKey, std::size_t> owner;  // key -> input file that has it
  // Per settings column: the first value seen and the file it came from.
  std::map<std::string_view, std::pair<std::string, const std::string*>> settings;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const CsvFile& f = inputs[i];
    if (f.header != m.header)
      throw UsageError("'" + f.path + "' has another header than '" + inputs.front().path + "'");
    for (std::size_t r = 0; r < f.rows.size(); ++r) {
      for (std::string_view name : settings_columns) {
        const auto c = std::find(f.columns.begin(), f.columns.end(), name);
        if (c == f.columns.end()) continue;
        const std::string& v = f.rows[r][static_cast<std::size_t>(c - f.columns.begin())];
        const auto [it, fresh] = settings.try_emplace(name, v, &f.path);
        if (!fresh && it->second.first != v)
          throw UsageError("'" + f.path + "' row " + std::to_string(r + 1) + " has " +
                           std::string(name) + " '" + v + "', '" + *it->second.second + "' has '" +
                           it->second.first +
                           "': shards of different experiments (settings must agree)");
      }
      RowKey key = key_of(f, f.rows[r], r, known);
      const auto [it, fresh] = owner.try_emplace(key, i);
      if (!fresh && (!m.is_trace || it->second != i))
        throw UsageError("duplicate run " + key.str() + " in '" + inputs[it->second].path +
                         "' and '" + f.path + "'");
      rows.push_back({std::move(key), &f.lines[r]});
    }
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& a, const Row& b) { return a.key < b.key; });
  for (const Row& r : rows) m.lines.push_back(r.line);
  return m;
}

/// The number in `column` of `row`.
inline double number_at(const CsvFile& f, const std::vector<std::string>& row, std::size_t column,
                        std::size_t line) {
  const auto v = parse_double(row[column]);
  // nan and inf parse, but a figure cannot place them: reject them here, with the row.
  if (!v || !std::isfinite(*v))
    throw UsageError("'" + f.path + "' row " + std::to_string(line + 1) + ": bad number '" +
                     row[column] + "' in column " + f.columns[column]);
  return *v;
}

/// How far outside [0, 1] a probability may lie by rounding. The values are exact sums of
/// products computed in floating point, and a prior whose weights were normalised may sum to
/// 1 + 2^-52: a policy that wins everywhere is then worth 1.0000000000000002.
inline constexpr double probability_rounding = 1e-9;

/// The probability in `column` of `row`: a number in [0, 1] up to `probability_rounding`,
/// clamped into [0, 1].
inline double probability_at(const CsvFile& f, const std::vector<std::string>& row,
                             std::size_t column, std::size_t line) {
  const double v = number_at(f, row, column, line);
  if (v < -probability_rounding || v > 1 + probability_rounding)
    throw UsageError("'" + f.path + "' row " + std::to_string(line + 1) + ": " + f.columns[column] +
                     " " + row[column] + " is not a probability in [0, 1]");
  return std::clamp(v, 0.0, 1.0);
}

/// A figure's input: at least one row, every env and algorithm a known one.
inline void check_rows(const CsvFile& f, const KnownNames& known) {
  if (f.rows.empty()) throw UsageError("'" + f.path + "' has no rows (only a header): no figure");
  const std::size_t env_c = f.column("env"), alg_c = f.column("algorithm");
  const auto list = [](const std::vector<std::string>& names) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    return all;
  };
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    if (rank_of(known.envs, f.rows[r][env_c]) == known.envs.size())
      throw UsageError("'" + f.path + "' row " + std::to_string(r + 1) + ": unknown env '" +
                       f.rows[r][env_c] + "' (known: " + list(known.envs) + ")");
    if (rank_of(known.algorithms, f.rows[r][alg_c]) == known.algorithms.size())
      throw UsageError("'" + f.path + "' row " + std::to_string(r + 1) + ": unknown algorithm '" +
                       f.rows[r][alg_c] + "' (known: " + list(known.algorithms) + ")");
  }
}

/// Names in grid order (known first, in canonical order; then the others by name).
inline std::vector<std::string> ordered(const std::set<std::string>& names,
                                        const std::vector<std::string>& known) {
  std::vector<std::string> out(names.begin(), names.end());
  std::stable_sort(out.begin(), out.end(), [&](const std::string& a, const std::string& b) {
    return rank_of(known, a) < rank_of(known, b);
  });
  return out;
}

/// Receives each figure: its file name ("values.svg") and its SVG text.
using EmitFigure = std::function<void(const std::string& name, const std::string& svg)>;

/// What a figure's title says about the grid: "(20 trials, 60 s per run)" from the runs CSV;
/// "iterations per run" when no run had a time limit.
inline std::string grid_note(const CsvFile& runs) {
  const std::size_t trial_c = runs.column("trial"), limit_c = runs.column("time_limit");
  std::set<std::string> trials;
  std::set<double> limits;
  for (std::size_t r = 0; r < runs.rows.size(); ++r) {
    trials.insert(runs.rows[r][trial_c]);
    if (!runs.rows[r][limit_c].empty()) limits.insert(number_at(runs, runs.rows[r], limit_c, r));
  }
  std::string note =
      "(" + std::to_string(trials.size()) + (trials.size() == 1 ? " trial" : " trials");
  if (limits.empty())
    note += ", an iteration limit per run)";
  else if (limits.size() == 1)
    note += ", " + svg::number(*limits.begin(), 3) + " s per run)";
  else
    note += ", " + svg::number(*limits.begin(), 3) + " to " + svg::number(*limits.rbegin(), 3) +
            " s per run)";
  return note;
}

/// values.svg and, if the upper_bound column has any value, ratio.svg from the runs CSV;
/// returns whether it drew ratio.svg.
inline bool plot_runs(const CsvFile& f, const KnownNames& known, const EmitFigure& emit) {
  const std::size_t env_c = f.column("env"), alg_c = f.column("algorithm"),
                    value_c = f.column("value"), bound_c = f.column("upper_bound");
  check_rows(f, known);
  std::set<std::string> env_set, alg_set;
  for (const auto& row : f.rows) {
    env_set.insert(row[env_c]);
    alg_set.insert(row[alg_c]);
  }
  const auto envs = ordered(env_set, known.envs);
  const auto algorithms = ordered(alg_set, known.algorithms);
  std::map<std::pair<std::string, std::string>, std::vector<double>> values, ratios;
  bool any_bound = false;
  double max_ratio = 1;
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    const auto& row = f.rows[r];
    const double v = probability_at(f, row, value_c, r);
    values[{row[env_c], row[alg_c]}].push_back(v);
    if (row[bound_c].empty()) continue;
    const double b = probability_at(f, row, bound_c, r);
    any_bound = true;
    if (b > 0) {
      ratios[{row[env_c], row[alg_c]}].push_back(v / b);
      max_ratio = std::max(max_ratio, v / b);
    }
  }
  const auto panels = [&](auto& by_cell) {
    std::vector<svg::BoxPanel> out;
    for (const auto& e : envs) {
      svg::BoxPanel p{e, {}};
      for (const auto& a : algorithms)
        p.groups.push_back({a, svg::color(rank_of(known.algorithms, a)), by_cell[{e, a}]});
      out.push_back(std::move(p));
    }
    return out;
  };
  const std::string note = " " + grid_note(f);
  emit("values.svg", svg::box_figure("Success probability of the returned policy" + note,
                                     panels(values), "exact success probability", 0, 1));
  if (any_bound) {
    emit("ratio.svg", svg::box_figure("Value over the oracle upper bound" + note, panels(ratios),
                                      "value / upper bound", 0, std::ceil(max_ratio * 10) / 10));
  }
  return any_bound;
}

/// anytime.svg from the trace CSV: per (env, algorithm) the median over runs of the best value
/// so far, with the interquartile band, against time. `note` ends the title (grid_note).
inline void plot_trace(const CsvFile& f, const KnownNames& known, const EmitFigure& emit,
                       const std::string& note = {}) {
  const std::size_t env_c = f.column("env"), alg_c = f.column("algorithm"),
                    trial_c = f.column("trial"), s_c = f.column("seconds"),
                    value_c = f.column("value");
  check_rows(f, known);
  using Curve = std::vector<std::pair<double, double>>;
  std::map<std::pair<std::string, std::string>, std::map<std::string, Curve>> curves;
  std::set<std::string> env_set, alg_set;
  for (std::size_t r = 0; r < f.rows.size(); ++r) {
    const auto& row = f.rows[r];
    env_set.insert(row[env_c]);
    alg_set.insert(row[alg_c]);
    curves[{row[env_c], row[alg_c]}][row[trial_c]].emplace_back(number_at(f, row, s_c, r),
                                                                probability_at(f, row, value_c, r));
  }
  const auto envs = ordered(env_set, known.envs);
  const auto algorithms = ordered(alg_set, known.algorithms);
  std::vector<svg::LinePanel> panels;
  for (const auto& e : envs) {
    double end = 0;
    for (const auto& a : algorithms)
      for (const auto& [trial, curve] : curves[{e, a}])
        for (const auto& pt : curve) end = std::max(end, pt.first);
    if (!(end > 0)) end = 1e-3;
    constexpr int samples = 200;
    svg::LinePanel panel{e, {}};
    for (const auto& a : algorithms) {
      auto& runs = curves[{e, a}];
      if (runs.empty()) continue;
      for (auto& [trial, curve] : runs) std::stable_sort(curve.begin(), curve.end());
      svg::Series s{a, svg::color(rank_of(known.algorithms, a)), {}, {}, {}};
      for (int k = 0; k <= samples; ++k) {
        const double t = end * k / samples;
        std::vector<double> at;  // each run's best value by time t (its last value after it ends)
        for (const auto& [trial, curve] : runs) {
          double v = curve.front().second;
          for (const auto& [s_, v_] : curve)
            if (s_ <= t) v = std::max(v, v_);
          at.push_back(v);
        }
        std::sort(at.begin(), at.end());
        s.points.emplace_back(t, svg::quantile(at, 0.5));
        s.band_low.emplace_back(t, svg::quantile(at, 0.25));
        s.band_high.emplace_back(t, svg::quantile(at, 0.75));
      }
      panel.series.push_back(std::move(s));
    }
    panels.push_back(std::move(panel));
  }
  emit("anytime.svg", svg::line_figure("Anytime value: median over trials (band: quartiles)" +
                                           (note.empty() ? std::string() : " " + note),
                                       panels, "seconds", "success probability", 0, 1));
}

}  // namespace sabpi::cli::bench
