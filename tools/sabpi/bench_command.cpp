// SPDX-License-Identifier: MIT
// `sabpi bench`: the experiment grid of docs/experiments.md (environments x algorithms x trials),
// one CSV row per run, shardable over machines (--shard i/n); `bench merge` joins shard CSVs and
// `bench plot` draws the figures as SVG. docs/experiments.md has the recipes and the schema.

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include <sabpi/random/rng.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "../solvers/any_solver.hpp"
#include "atomic_file.hpp"
#include "bench_files.hpp"
#include "command_registry.hpp"
#include "environments.hpp"
#include "ompl_log.hpp"
#include "problem_file.hpp"

namespace {

namespace fs = std::filesystem;
using sabpi::cli::UsageError;
using namespace sabpi::cli::bench;  // the CSV and option parsing, shared with tests/fuzz

KnownNames known_names() {
  return {sabpi::cli::environment_names(), sabpi::cli::algorithm_names()};
}

struct BenchOptions {
  std::string envs = "all";
  std::vector<std::string> problems;  // --problems FILE...: problem files instead of --envs
  std::string algorithms = "all";
  std::optional<std::uint64_t> trials;
  std::optional<double> seconds;
  std::optional<std::uint64_t> iterations;
  std::string shard;
  std::string csv;
  std::string trace;
  std::string ompl_log;  // --ompl-log PREFIX: PREFIX.<env>.log
  std::uint64_t base_seed = 1;
  bool no_bound = false;
  bool quiet = false;
};

struct MergeOptions {
  std::string out;
  std::vector<std::string> inputs;
};

struct PlotOptions {
  std::string csv;
  std::string trace;
  std::string out;
};

// ---------------------------------------------------------------------------------------------
// Numbers

// The shortest text that reads back as exactly `x`.
std::string exact(double x) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

// An integer option's check, as `plan`'s: decimal digits only, at least `min`.
CLI::Validator at_least(std::uint64_t min) {
  return CLI::Validator(
      [min](std::string& s) -> std::string {
        const auto v = parse_uint(s);
        if (!v || s[0] == '-' || *v < min)
          return "must be an integer >= " + std::to_string(min) + ", got " + s;
        return {};
      },
      "INT>=" + std::to_string(min));
}

// ---------------------------------------------------------------------------------------------
// The grid

// SplitMix64's finaliser: a bijection that mixes every input bit into every output bit.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The seed of one stream ("prior" or "planner") of a trial: a function of (base, trial) only,
// so that every algorithm and every shard of a trial sees the same instance.
std::uint64_t derived_seed(std::uint64_t base, std::uint64_t trial, std::uint64_t stream) {
  return mix(mix(base ^ stream) + 0x9e3779b97f4a7c15ULL * (trial + 1));
}
constexpr std::uint64_t prior_stream = 0x7072696f72ULL;        // "prior"
constexpr std::uint64_t planner_stream = 0x706c616e6e6572ULL;  // "planner"

std::uint64_t prior_seed_of(std::uint64_t base, std::uint64_t trial) {
  return derived_seed(base, trial, prior_stream);
}
std::uint64_t planner_seed_of(std::uint64_t base, std::uint64_t trial) {
  return derived_seed(base, trial, planner_stream);
}

struct GridRun {
  std::size_t index;  // position in the whole grid, 0-based
  std::uint64_t trial;
  std::string env;
  std::string algorithm;
};

// for trial, for env, for algorithm: the runs of the grid that `shard` keeps.
std::vector<GridRun> grid(std::uint64_t trials, const std::vector<std::string>& envs,
                          const std::vector<std::string>& algorithms, Shard shard) {
  std::vector<GridRun> runs;
  std::size_t index = 0;
  for (std::uint64_t t = 0; t < trials; ++t)
    for (const auto& e : envs)
      for (const auto& a : algorithms) {
        if (index % shard.count == shard.index - 1) runs.push_back({index, t, e, a});
        ++index;
      }
  return runs;
}

// ---------------------------------------------------------------------------------------------
// Progress on stderr: `run i/N env algorithm trial t  value v`. On a terminal the line redraws
// in place (at most 10 times a second) while a run goes on; otherwise one plain line per
// finished run, so that a Slurm log has a line per run and no carriage returns.

class RunProgress {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RunProgress(bool enabled)
      : enabled_(enabled), interactive_(::isatty(::fileno(stderr)) != 0) {}
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;
  ~RunProgress() { finish(); }

  void start(std::string prefix) {
    prefix_ = std::move(prefix);
    last_ = {};
  }
  void update(double value, double seconds) {
    if (!enabled_ || !interactive_) return;
    const Clock::time_point now = Clock::now();
    if (last_ != Clock::time_point{} && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    draw(prefix_ + "  value " + fixed(value, 6) + "  " + fixed(seconds, 1) + "s");
  }
  void done(const std::string& status) {
    if (!enabled_) return;
    const std::string text = prefix_ + "  " + status;
    if (interactive_) {
      draw(text);
    } else {
      std::fprintf(stderr, "%s\n", text.c_str());
      std::fflush(stderr);
    }
  }
  // A message on a line of its own.
  void note(const std::string& text) {
    if (interactive_ && width_ > 0) {
      std::fputc('\n', stderr);
      width_ = 0;
    }
    std::fprintf(stderr, "%s\n", text.c_str());
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && interactive_ && width_ > 0) std::fputc('\n', stderr);
    width_ = 0;
    std::fflush(stderr);
  }

 private:
  void draw(const std::string& text) {
    std::string line = '\r' + text;
    if (text.size() < width_) line.append(width_ - text.size(), ' ');
    width_ = text.size();
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
  }

  bool enabled_;
  bool interactive_;
  std::string prefix_;
  Clock::time_point last_{};
  std::size_t width_ = 0;
};

// ---------------------------------------------------------------------------------------------
// One run

struct RunResult {
  double value = 0;
  std::uint64_t iterations = 0;
  std::size_t nodes = 0;
  double seconds = 0;
  std::vector<std::pair<double, double>> trace;  // (seconds, value)
};

// The problem of a grid run's environment: a problem file loaded by --problems (its prior is
// the file's), else the built-in benchmark with the trial's prior.
std::shared_ptr<const sabpi::solvers::AnyProblem> grid_problem(const std::string& env,
                                                               std::uint64_t prior_seed) {
  if (const auto* file = sabpi::cli::BenchProblems::instance().find(env))
    return sabpi::solvers::make_problem(*file);
  return sabpi::solvers::make_benchmark(env, "", prior_seed);
}

RunResult run_one(const GridRun& run, std::uint64_t prior_seed, const sabpi::SolverParams& params,
                  const sabpi::Limits& limits, RunProgress& progress) {
  const auto solver = grid_problem(run.env, prior_seed)->make_solver(run.algorithm, params);
  RunResult r;
  double best = solver->value();
  r.trace.emplace_back(0.0, best);
  const sabpi::SolveResult result = solver->solve(limits, [&](const sabpi::Progress& p) {
    if (p.value > best) {
      best = p.value;
      r.trace.emplace_back(p.seconds, p.value);
    }
    progress.update(p.value, p.seconds);
  });
  r.value = solver->value();
  r.iterations = result.statistics.iterations;
  r.nodes = result.statistics.nodes;
  r.seconds = result.seconds;
  r.trace.emplace_back(result.seconds, r.value);  // the end of the run
  return r;
}

double oracle_bound(const std::string& env, std::uint64_t prior_seed) {
  return grid_problem(env, prior_seed)->oracle_upper_bound();
}

int run_grid(const BenchOptions& opt) {
  if (opt.csv.empty()) throw UsageError("--csv FILE is required (or: bench merge, bench plot)");
  if (!opt.trials) throw UsageError("--trials N is required");
  if (!opt.seconds && !opt.iterations)
    throw UsageError("one of --time or --iterations is required");
  const auto envs = opt.problems.empty()
                        ? select(opt.envs, sabpi::cli::environment_names(), "--envs")
                        : sabpi::cli::BenchProblems::instance().load(opt.problems);
  const auto algorithms = select(opt.algorithms, sabpi::cli::algorithm_names(), "--algorithms");
  Shard shard;
  if (!opt.shard.empty()) {
    const std::string error = shard_error(opt.shard, &shard);
    if (!error.empty()) throw UsageError("--shard: " + error);
  }
  const auto runs = grid(*opt.trials, envs, algorithms, shard);

  sabpi::Limits limits;
  if (opt.iterations) limits.iterations = *opt.iterations;
  if (opt.seconds) limits.seconds = *opt.seconds;
  limits.target_value = 1.0;  // nothing beats a sure success

  // The CSVs are rewritten in full (atomic_file.hpp) after every run: a kill loses at most the
  // run under way, and the files on disk are always complete, the old ones until the first
  // run ends. Creating the temporary files now checks the paths before any solve.
  sabpi::cli::AtomicFile(opt.csv, "CSV").discard();
  if (!opt.trace.empty()) sabpi::cli::AtomicFile(opt.trace, "trace CSV").discard();
  const auto ompl_path = [&](const std::string& env) { return opt.ompl_log + "." + env + ".log"; };
  if (!opt.ompl_log.empty())
    for (const std::string& env : envs)
      sabpi::cli::AtomicFile(ompl_path(env), "OMPL log").discard();
  OmplExperiment experiment;
  std::map<std::string, std::vector<OmplRun>> ompl_runs;  // by environment
  if (!opt.ompl_log.empty()) {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    host[sizeof host - 1] = 0;
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
    experiment = {
        "",          SABPI_VERSION,
        host,        date,
        "",          opt.base_seed,
        *opt.trials, opt.seconds ? *opt.seconds : std::numeric_limits<double>::infinity()};
    experiment.setup = "sabpi bench: " + std::to_string(*opt.trials) + " trials, " +
                       (opt.seconds ? exact(*opt.seconds) + " s" : std::string("no time limit")) +
                       ", " + (opt.iterations ? std::to_string(*opt.iterations) : "no") +
                       " iteration limit, base seed " + std::to_string(opt.base_seed) +
                       (opt.shard.empty() ? std::string() : ", shard " + opt.shard) +
                       "; value: exact success probability of the returned policy";
  }
  std::string csv = std::string(runs_header) + '\n';
  std::string trace = std::string(trace_header) + '\n';
  const std::string settings = ',' + (opt.iterations ? std::to_string(*opt.iterations) : "") + ',' +
                               std::to_string(opt.base_seed) + ',' + SABPI_VERSION;
  const std::string time_limit = opt.seconds ? exact(*opt.seconds) : "";

  // SIGINT or SIGTERM stops the run under way (not recorded: it did not get its budget) and
  // ends the grid with the finished runs written, status 130.
  const sabpi::cli::InterruptWatch watch;
  limits.stop = watch.token();

  std::map<std::pair<std::string, std::uint64_t>, double> bounds;  // (env, prior_seed)
  RunProgress progress(!opt.quiet);
  int failed = 0;
  std::size_t recorded = 0;
  for (std::size_t i = 0; i < runs.size() && !sabpi::cli::interrupted(); ++i) {
    const GridRun& run = runs[i];
    const std::uint64_t prior_seed = prior_seed_of(opt.base_seed, run.trial);
    sabpi::SolverParams params;
    params.seed = planner_seed_of(opt.base_seed, run.trial);
    progress.start("run " + std::to_string(i + 1) + "/" + std::to_string(runs.size()) + " " +
                   run.env + " " + run.algorithm + " trial " + std::to_string(run.trial));
    std::string bound;
    try {
      if (!opt.no_bound) {
        auto [it, fresh] = bounds.try_emplace({run.env, prior_seed}, 0.0);
        if (fresh) it->second = oracle_bound(run.env, prior_seed);
        bound = exact(it->second);
      }
      const RunResult r = run_one(run, prior_seed, params, limits, progress);
      if (sabpi::cli::interrupted()) {
        progress.done("interrupted (not recorded)");
        break;
      }
      csv += run.env + ',' + run.algorithm + ',' + std::to_string(run.trial) + ',' +
             std::to_string(params.seed) + ',' + std::to_string(prior_seed) + ',' + time_limit +
             ',' + exact(r.value) + ',' + bound + ',' + std::to_string(r.iterations) + ',' +
             std::to_string(r.nodes) + ',' + fixed(r.seconds, 6) + settings + '\n';
      for (const auto& [s, v] : r.trace)
        trace += run.env + ',' + run.algorithm + ',' + std::to_string(run.trial) + ',' +
                 fixed(s, 6) + ',' + exact(v) + ',' + time_limit + settings + '\n';
      sabpi::cli::write_file_atomically(opt.csv, csv, "CSV");
      if (!opt.trace.empty()) sabpi::cli::write_file_atomically(opt.trace, trace, "trace CSV");
      if (!opt.ompl_log.empty()) {
        auto& env_runs = ompl_runs[run.env];
        env_runs.push_back({run.algorithm, run.trial, params.seed, prior_seed, r.value, bound,
                            r.iterations, r.nodes, r.seconds, r.trace});
        experiment.env = run.env;
        sabpi::cli::write_file_atomically(ompl_path(run.env),
                                          ompl_log(experiment, algorithms, env_runs), "OMPL log");
      }
      ++recorded;
      progress.done("value " + fixed(r.value, 6) + "  " + fixed(r.seconds, 1) + "s");
    } catch (const UsageError&) {
      throw;
    } catch (const std::exception& e) {
      ++failed;
      progress.done("FAILED");
      progress.note("sabpi bench: error: run " + std::to_string(i + 1) + " (" + run.env + " " +
                    run.algorithm + " trial " + std::to_string(run.trial) + "): " + e.what());
    }
  }
  progress.finish();
  if (recorded == 0 && !sabpi::cli::interrupted()) {
    // No run finished (none in this shard, or all failed): the header alone, as before.
    sabpi::cli::write_file_atomically(opt.csv, csv, "CSV");
    if (!opt.trace.empty()) sabpi::cli::write_file_atomically(opt.trace, trace, "trace CSV");
  }
  if (sabpi::cli::interrupted()) {
    std::cerr << "sabpi bench: interrupted: " << recorded << " of " << runs.size() << " runs in "
              << (recorded > 0 ? opt.csv : "no file (nothing was replaced)") << '\n';
    return sabpi::cli::exit_interrupted;
  }
  if (failed > 0) {
    std::cerr << "sabpi bench: " << failed << " of " << runs.size()
              << " runs failed; their rows are missing from " << opt.csv << '\n';
    return sabpi::cli::exit_failure;
  }
  return sabpi::cli::exit_success;
}

// Whether `a` and `b` name the same file (or would, once `a` is created).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

int run_merge(const MergeOptions& opt) {
  if (opt.out.empty())
    throw UsageError(
        "the output is required: bench merge -o OUT.csv IN.csv... (an input is "
        "never taken for the output)");
  if (opt.inputs.empty()) throw UsageError("usage: sabpi bench merge -o OUT.csv IN.csv...");
  for (const std::string& in : opt.inputs)
    if (same_file(opt.out, in))
      throw UsageError("the output '" + opt.out + "' is also an input: it would be overwritten");
  const sabpi::cli::InterruptScope scope;  // a signal: nothing written, status 130
  sabpi::cli::AtomicFile out(opt.out, "merged CSV");
  std::vector<CsvFile> inputs;
  for (const std::string& in : opt.inputs) {
    if (sabpi::cli::interrupted()) break;
    inputs.push_back(read_csv(in));
  }
  if (sabpi::cli::interrupted()) {
    std::cerr << "sabpi bench merge: interrupted: '" << opt.out << "' not written\n";
    return sabpi::cli::exit_interrupted;
  }
  const Merged merged = merge_csv(inputs, known_names());
  std::string text = merged.header + '\n';
  for (const std::string* line : merged.lines) text += *line + '\n';
  out.write(text);
  if (sabpi::cli::interrupted()) {
    std::cerr << "sabpi bench merge: interrupted: '" << opt.out << "' not written\n";
    return sabpi::cli::exit_interrupted;
  }
  out.commit();
  std::cout << "merged " << merged.lines.size() << (merged.is_trace ? " trace rows" : " runs")
            << " from " << inputs.size() << " files into " << opt.out << '\n';
  return sabpi::cli::exit_success;
}

// ---------------------------------------------------------------------------------------------
// Plots (the figures themselves: bench_files.hpp)

int run_plot(const PlotOptions& opt) {
  const CsvFile runs = read_csv(opt.csv);
  if (!is_runs_header(runs.header)) throw UsageError("'" + opt.csv + "' is not a bench CSV");
  std::optional<CsvFile> trace;
  if (!opt.trace.empty()) {
    trace = read_csv(opt.trace);
    if (!is_trace_header(trace->header))
      throw UsageError("'" + opt.trace + "' is not a bench trace CSV");
  }
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  if (ec) throw std::runtime_error("cannot create '" + opt.out + "': " + ec.message());
  // Each figure is written whole (atomic_file.hpp); a signal stops before the next one.
  const sabpi::cli::InterruptScope scope;
  const EmitFigure emit = [&](const std::string& name, const std::string& svg) {
    if (sabpi::cli::interrupted()) return;
    const std::string path = (fs::path(opt.out) / name).string();
    sabpi::cli::write_file_atomically(path, svg, "figure");
    std::cout << "wrote " << path << '\n';
  };
  if (!plot_runs(runs, known_names(), emit))
    std::cout << "no ratio.svg: the upper_bound column is empty\n";
  if (trace)
    plot_trace(*trace, known_names(), emit, grid_note(runs));
  else
    std::cout << "no anytime.svg: no --trace given\n";
  if (sabpi::cli::interrupted()) {
    std::cerr << "sabpi bench plot: interrupted: the figures listed above were written\n";
    return sabpi::cli::exit_interrupted;
  }
  return sabpi::cli::exit_success;
}

}  // namespace

SABPI_REGISTER_COMMAND(bench, [](CLI::App& parent) -> sabpi::cli::Run {
  auto* cmd = parent.add_subcommand(
      "bench",
      "Run the experiment grid (for trial, for env, for algorithm) and write one CSV row per "
      "run; every algorithm of a trial plans on the same randomised prior. --shard i/n keeps "
      "every n-th run, for job arrays; 'bench merge' joins the shards, 'bench plot' draws "
      "the figures. See docs/experiments.md.");
  auto opt = std::make_shared<BenchOptions>();
  std::string env_help = "comma-separated environments, or all:";
  for (const auto& e : sabpi::cli::environments())
    env_help += "\n  " + std::string(e.name) + ": " + std::string(e.summary);
  std::string alg_help = "comma-separated algorithms, or all:";
  for (const auto& a : sabpi::cli::algorithms)
    alg_help += "\n  " + std::string(a.name) + ": " + std::string(a.summary);
  const CLI::Validator positive_seconds(
      [](std::string& s) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(s, v) || !std::isfinite(v) || v <= 0)
          return "must be a finite number > 0, got " + s;
        return {};
      },
      "SECONDS>0");
  const CLI::Validator shard_check([](std::string& s) { return shard_error(s); }, "i/n");

  auto* envs_option = cmd->add_option("--envs", opt->envs, env_help)->capture_default_str();
  cmd->add_option("--problems", opt->problems,
                  "problem files (docs/problem-files.md) instead of --envs; a file's runs are "
                  "named by its 'name' and keep its prior in every trial (default: none, "
                  "the --envs grid)")
      ->excludes(envs_option);
  cmd->add_option("--algorithms", opt->algorithms, alg_help)->capture_default_str();
  cmd->add_option("--trials", opt->trials,
                  "number of trials, each with its randomised prior (required for the grid)")
      ->check(at_least(1));
  auto* time =
      cmd->add_option(
             "--time", opt->seconds,
             "time limit of every run, seconds (required for the grid, unless --iterations)")
          ->check(positive_seconds);
  cmd->add_option("--iterations", opt->iterations,
                  "iteration limit of every run (required for the grid, unless --time)")
      ->check(at_least(1))
      ->excludes(time);
  cmd->add_option(
         "--shard", opt->shard,
         "i/n: run only the runs whose grid index is i-1 mod n (1 <= i <= n; default: every run)")
      ->check(shard_check);
  cmd->add_option("--csv", opt->csv,
                  "write the runs here, one row per run (required for the grid)");
  cmd->add_option("--trace", opt->trace,
                  "write the anytime trace here, a row per improvement of each run's value "
                  "(default: none)");
  cmd->add_option("--base-seed", opt->base_seed,
                  "trial t's prior and planner seeds derive from (base seed, t)")
      ->check(at_least(0))
      ->capture_default_str();
  cmd->add_option("--ompl-log", opt->ompl_log,
                  "also write the runs in OMPL's benchmark log format, one file per environment, "
                  "PREFIX.<env>.log, for ompl_benchmark_statistics and Planner Arena "
                  "(docs/experiments.md; default: none)");
  cmd->add_flag("--no-bound", opt->no_bound,
                "leave upper_bound empty (skip the oracle upper bound; default: compute it)");
  cmd->add_flag("--quiet,-q", opt->quiet, "no progress lines on stderr (default: progress shown)");

  auto merge = std::make_shared<MergeOptions>();
  auto* merge_cmd = cmd->add_subcommand(
      "merge",
      "Join shard CSVs (runs or traces): -o OUT.csv IN1.csv IN2.csv ...; one header, rows in "
      "grid order (trial, env, algorithm); a run found in two inputs, shards run with "
      "different settings (limits, base seed, version) and an output that is also an input "
      "are errors");
  merge_cmd->add_option("-o,--out", merge->out, "the merged CSV (required; never an input)");
  merge_cmd->add_option("inputs", merge->inputs, "the shard CSVs")->required();

  auto plot = std::make_shared<PlotOptions>();
  auto* plot_cmd = cmd->add_subcommand(
      "plot",
      "Draw DIR/values.svg (box plot of the value per algorithm, a panel per env), "
      "DIR/ratio.svg (value / upper_bound) and, from --trace, DIR/anytime.svg");
  plot_cmd->add_option("--csv", plot->csv, "the runs CSV")->required();
  plot_cmd->add_option("--trace", plot->trace,
                       "the trace CSV (for anytime.svg; default: none, no anytime.svg)");
  plot_cmd->add_option("--out", plot->out, "the output directory")->required();

  return [opt, merge, plot, merge_cmd, plot_cmd] {
    if (merge_cmd->parsed()) return run_merge(*merge);
    if (plot_cmd->parsed()) return run_plot(*plot);
    return run_grid(*opt);
  };
});
