// SPDX-License-Identifier: MIT
// `sabpi plan`: solve one benchmark instance with SaBPI and report the policy's exact value,
// optionally checked by Monte-Carlo execution, exported as JSON (docs/policy-json.md) and
// drawn as SVG pictures (policy_svg.hpp).

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/core/validation.hpp>

#include "../solvers/any_solver.hpp"
#include "atomic_file.hpp"
#include "command_registry.hpp"
#include "environments.hpp"
#include "policy_svg.hpp"
#include "problem_file.hpp"
#include "progress.hpp"

namespace {

/// The time limit when neither --iterations nor --time is given.
constexpr double default_seconds = 10.0;

struct PlanOptions {
  std::string env;
  std::string problem;       // --problem FILE (docs/problem-files.md) instead of --env
  std::string acceptance;    // --acceptance, overriding the file's
  std::string problem_hash;  // the file's content hash, written into --policy-json
  std::string algorithm = "sabpi";
  std::optional<std::uint64_t> prior_seed;  // randomised prior (docs/benchmarks.md)
  std::string prior;                        // "paper", "paper-b" or empty
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> iterations;
  std::optional<double> seconds;
  sabpi::SolverParams params;
  sabpi::MctsParams mcts;  // --mcts-* (--algorithm mcts only)
  std::string mcts_rollout, mcts_final;
  double target = 1.0;
  std::size_t evaluate = 0;  // Monte-Carlo runs; 0: no evaluation
  std::optional<std::size_t> max_nodes;
  std::optional<std::size_t> max_megabytes;
  std::string report = "text";
  std::string policy_json;
  std::string svg;       // the workspace with the policy's trajectories
  std::string svg_tree;  // the policy tree
  bool quiet = false;
};

// A ValidationError of SolverParams ("params.t_prop = ...: reason") or MctsParams
// ("mcts.k_a") in terms of the option the user typed ("--t-prop", "--mcts-k-a").
sabpi::cli::UsageError as_usage_error(const sabpi::ValidationError& e) {
  std::string option = e.field();
  if (option.rfind("params.", 0) == 0) {
    option = "--" + option.substr(7);
    std::replace(option.begin(), option.end(), '_', '-');
  } else if (option.rfind("mcts.", 0) == 0) {
    option = "--mcts-" + option.substr(5);
    std::replace(option.begin(), option.end(), '_', '-');
  }
  std::string message = e.what();
  if (message.rfind(e.field(), 0) == 0) message = option + message.substr(e.field().size());
  return sabpi::cli::UsageError(message);
}

// An integer option's check: decimal digits only. CLI11 2.1 wraps "-1" around and saturates
// an overflow in an unsigned option; both are errors here.
CLI::Validator at_least(std::uint64_t min) {
  return CLI::Validator(
      [min](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const char* end = s.data() + s.size();
        const auto [ptr, ec] = std::from_chars(s.data(), end, v);
        if (s.empty() || s[0] == '-' || ec != std::errc() || ptr != end || v < min)
          return "must be an integer >= " + std::to_string(min) + ", got " + s;
        return {};
      },
      "INT>=" + std::to_string(min));
}

std::string number(double x, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

/// Solves `problem` with the options' algorithm, prints the report, writes the policy. The
/// solvers are compiled once, for the tool and the Python module alike (tools/solvers).
int run_solver(const sabpi::solvers::AnyProblem& problem, const PlanOptions& opt) {
  // The oracle upper bound (docs/oracle.md), computed before (and not counted in) the solve.
  const double upper_bound = problem.oracle_upper_bound();
  std::unique_ptr<sabpi::solvers::AnySolver> solver;
  try {
    solver = problem.make_solver(opt.algorithm, opt.params, opt.mcts);
  } catch (const sabpi::ValidationError& e) {
    if (e.field().rfind("params.", 0) == 0 || e.field().rfind("mcts.", 0) == 0)
      throw as_usage_error(e);
    throw;  // the built-in problem itself is invalid: a bug, status 1
  }

  // Create the output files (as temporary files beside them, atomic_file.hpp) before
  // solving, so that a bad path fails in a second, not after the whole time budget, and an
  // existing file is replaced only by a complete new one.
  const auto open_output = [](std::optional<sabpi::cli::AtomicFile>& file, const std::string& path,
                              const char* what) {
    if (!path.empty()) file.emplace(path, what);
  };
  std::optional<sabpi::cli::AtomicFile> policy_file, svg_file, svg_tree_file;
  open_output(policy_file, opt.policy_json, "policy file");
  open_output(svg_file, opt.svg, "picture");
  open_output(svg_tree_file, opt.svg_tree, "picture");

  sabpi::Limits limits;
  if (opt.iterations) limits.iterations = *opt.iterations;
  if (opt.seconds) limits.seconds = *opt.seconds;
  if (!opt.iterations && !opt.seconds) limits.seconds = default_seconds;
  limits.target_value = opt.target;
  limits.optimum = problem.optimum();  // NaN unless the bound is known to be reached
  if (opt.max_nodes) limits.max_nodes = *opt.max_nodes;
  if (opt.max_megabytes)
    limits.max_bytes = *opt.max_megabytes > std::numeric_limits<std::size_t>::max() >> 20
                           ? std::numeric_limits<std::size_t>::max()
                           : *opt.max_megabytes << 20;
  // SIGINT or SIGTERM stops the solve after the current iteration, or the evaluation before
  // its next run; the policy so far is still written and reported (status 130). A second
  // signal ends the process at once, removing the unfinished files.
  const sabpi::cli::InterruptWatch watch;
  limits.stop = watch.token();

  sabpi::SolveResult result{};
  {
    sabpi::cli::ProgressLine line(!opt.quiet);
    result = solver->solve(limits, [&](const sabpi::Progress& p) {
      line.update(p.iteration, p.nodes, p.value, p.seconds);
    });
    line.finish();
  }

  const std::unique_ptr<sabpi::solvers::AnyPolicy> owned_policy = solver->policy();
  const sabpi::solvers::AnyPolicy& policy = *owned_policy;
  std::optional<sabpi::MonteCarloResult> mc;
  if (opt.evaluate > 0 && !sabpi::cli::interrupted()) {
    // A stream of its own, derived from the seed: the planner's stream is untouched.
    mc = problem.evaluate(policy, opt.evaluate, opt.seed ^ 0x6d6f6e7465636172ULL, watch.token());
  }

  std::vector<std::string> unwritten;  // files that could not be written, with the reason
  const auto write = [&](std::optional<sabpi::cli::AtomicFile>& file, const std::string& doc) {
    if (!file) return;
    try {
      file->write(doc);
      file->commit();
    } catch (const std::exception& e) {
      unwritten.emplace_back(e.what());
    }
  };
  if (policy_file) write(policy_file, policy.to_json(0));  // names the problem and its hash
  if (svg_file || svg_tree_file) {
    const auto& stats = result.statistics;
    const sabpi::cli::svg::PictureInfo info{
        opt.env + ": " + opt.algorithm + " policy, value " + number(policy.value(), 4),
        "sabpi plan --env " + opt.env + " --algorithm " + opt.algorithm + " --seed " +
            std::to_string(opt.seed) +
            (opt.prior_seed ? " --prior-seed " + std::to_string(*opt.prior_seed) : std::string()) +
            (opt.prior.empty() ? std::string() : " --prior " + opt.prior) + ": " +
            std::to_string(stats.iterations) + " iterations, " + std::to_string(stats.nodes) +
            " tree nodes, " + number(result.seconds, 3) + " s; policy " +
            std::to_string(policy.size()) + " nodes, upper bound " + number(upper_bound, 4)};
    if (svg_file) write(svg_file, policy.svg(info));
    if (svg_tree_file) write(svg_tree_file, policy.tree_svg(info));
  }

  const auto& stats = result.statistics;
  const bool interrupted = sabpi::cli::interrupted();
  const unsigned trees = opt.algorithm == "mcts" ? 1U : opt.params.resolved_trees();
  if (opt.report == "json") {
    nlohmann::ordered_json j;
    j["env"] = opt.env;
    j["algorithm"] = opt.algorithm;
    if (opt.prior_seed) j["prior_seed"] = *opt.prior_seed;
    j["seed"] = opt.seed;
    j["value"] = result.value;
    j["upper_bound"] = upper_bound;
    j["iterations"] = stats.iterations;
    j["nodes"] = stats.nodes;
    j["seconds"] = result.seconds;
    j["stop_reason"] = sabpi::to_string(result.reason);
    j["k"] = opt.params.k;
    j["c"] = opt.params.c;
    j["t_prop"] = opt.params.t_prop;
    j["dt"] = opt.params.dt;
    j["nn_approximation"] = opt.params.nn_approximation;
    j["threads"] = opt.params.resolved_threads();
    j["trees"] = trees;
    j["share_every"] = opt.params.share_every;
    if (opt.algorithm == "mcts") {
      const sabpi::MctsParams& m = opt.mcts;
      j["mcts"] = {{"k_a", m.k_a},
                   {"alpha_a", m.alpha_a},
                   {"c", m.c},
                   {"normalise_c", m.normalise_c},
                   {"rollout_depth", m.rollout_depth},
                   {"rollout", m.rollout == sabpi::MctsRollout::uniform ? "uniform" : "sticky"},
                   {"final", m.final_action == sabpi::MctsFinal::mean ? "mean" : "visits"},
                   {"simulations", m.simulations}};
    }
    j["target"] = opt.target;
    j["optimum"] = std::isnan(limits.optimum) ? nlohmann::ordered_json(nullptr)
                                              : nlohmann::ordered_json(limits.optimum);
    j["iteration_limit"] = limits.iterations == std::numeric_limits<std::uint64_t>::max()
                               ? nlohmann::ordered_json(nullptr)
                               : nlohmann::ordered_json(limits.iterations);
    j["time_limit"] = std::isfinite(limits.seconds) ? nlohmann::ordered_json(limits.seconds)
                                                    : nlohmann::ordered_json(nullptr);
    j["expansions"] = stats.expansions;
    j["actions"] = stats.actions;
    j["beliefs"] = stats.beliefs;
    j["bytes"] = stats.bytes;
    j["policy_nodes"] = policy.size();
    j["policy_branch_points"] = policy.num_branch_points();
    if (mc) {
      j["mc_runs"] = mc->runs;
      j["mc_success"] = mc->success_rate;
      j["mc_stderr"] = mc->standard_error;
      j["mc_mismatches"] = mc->mismatches;
    }
    if (interrupted) j["interrupted"] = true;
    if (!opt.policy_json.empty()) j["policy_json"] = opt.policy_json;
    if (!opt.svg.empty()) j["svg"] = opt.svg;
    if (!opt.svg_tree.empty()) j["svg_tree"] = opt.svg_tree;
    std::cout << j.dump() << '\n';
  } else {
    const auto& p = opt.params;
    const std::string trees_note =
        trees > 1 ? " over " + std::to_string(trees) + " trees" : std::string();
    std::cout << "env          " << opt.env << '\n'
              << "algorithm    " << opt.algorithm << " (seed " << opt.seed << ", k " << p.k
              << ", c " << number(p.c) << ", t_prop " << number(p.t_prop) << ", dt " << number(p.dt)
              << ", nn_approximation " << number(p.nn_approximation)
              << (p.resolved_threads() > 1 ? ", threads " + std::to_string(p.resolved_threads())
                                           : std::string())
              << (opt.algorithm != "mcts" && p.resolved_trees() > 1
                      ? ", trees " + std::to_string(p.resolved_trees())
                      : std::string())
              << ")\n";
    if (opt.algorithm == "mcts") {
      const sabpi::MctsParams& m = opt.mcts;
      std::cout << "mcts         k_a " << number(m.k_a) << ", alpha_a " << number(m.alpha_a)
                << ", c " << number(m.c) << (m.normalise_c ? " x reward range" : "") << ", rollout "
                << m.rollout_depth
                << (m.rollout == sabpi::MctsRollout::uniform ? " uniform" : " sticky") << ", final "
                << (m.final_action == sabpi::MctsFinal::mean ? "mean" : "visits")
                << ", simulations " << m.simulations << "\n";
    }
    std::cout << "value        " << number(result.value, 9)
              << " (exact success probability of the policy under the model)\n"
              << "upper bound  " << number(upper_bound, 9)
              << " (oracle: a point robot through the same regions, docs/oracle.md)\n"
              << "iterations   " << stats.iterations << trees_note << '\n'
              << "nodes        " << stats.nodes << trees_note << " (policy: " << policy.size()
              << " nodes, " << policy.num_branch_points() << " branch points)\n"
              << "seconds      " << number(result.seconds, 4) << '\n'
              << "stop reason  " << sabpi::to_string(result.reason) << '\n';
    if (mc) {
      std::cout << "monte carlo  " << number(mc->success_rate) << " +- "
                << number(mc->standard_error, 3) << " (" << mc->runs << " runs, " << mc->mismatches
                << " mismatches)\n";
    }
    if (interrupted) std::cout << "interrupted  yes (SIGINT or SIGTERM): the policy so far\n";
    if (!opt.policy_json.empty()) std::cout << "policy       " << opt.policy_json << '\n';
    if (!opt.svg.empty()) std::cout << "picture      " << opt.svg << '\n';
    if (!opt.svg_tree.empty()) std::cout << "tree         " << opt.svg_tree << '\n';
  }
  std::cout.flush();

  int status = std::cout ? sabpi::cli::exit_success : sabpi::cli::exit_failure;
  if (interrupted) status = sabpi::cli::exit_interrupted;
  for (const std::string& message : unwritten) {
    std::cerr << "sabpi plan: error: " << message << '\n';
    status = sabpi::cli::exit_failure;
  }
  if (mc && mc->mismatches > 0) {
    std::cerr << "sabpi plan: error: " << mc->mismatches << " of " << mc->runs
              << " Monte-Carlo runs left the policy (execution and model disagree)\n";
    status = sabpi::cli::exit_failure;
  }
  return status;
}

}  // namespace

SABPI_REGISTER_COMMAND(plan, [](CLI::App& parent) -> sabpi::cli::Run {
  std::string env_help = "the benchmark to solve (required unless --problem):";
  for (const sabpi::cli::NamedEntry& e : sabpi::cli::environments())
    env_help += "\n  " + std::string(e.name) + ": " + std::string(e.summary);
  auto* cmd = parent.add_subcommand(
      "plan",
      "Solve a benchmark (with SaBPI unless --algorithm says otherwise) and report the exact "
      "success probability of the policy. "
      "Progress goes to stderr, the report alone to stdout. Ctrl-C (or SIGTERM) stops the "
      "solve after the current iteration, or the evaluation before its next run, and writes "
      "and reports the policy so far, with status 130.");
  auto opt = std::make_shared<PlanOptions>();
  const sabpi::SolverParams defaults;
  const CLI::Validator finite_non_negative(
      [](std::string& s) -> std::string {
        double v = 0;
        if (!CLI::detail::lexical_cast(s, v) || !std::isfinite(v) || v < 0)
          return "must be a finite number >= 0, got " + s;
        return {};
      },
      "SECONDS>=0");

  auto* env_option = cmd->add_option("--env", opt->env, env_help)
                         ->check(CLI::IsMember(sabpi::cli::environment_names()));
  cmd->add_option("--problem", opt->problem,
                  "solve the problem this file describes instead of a built-in one "
                  "(docs/problem-files.md); required unless --env")
      ->excludes(env_option);
  cmd->add_option("--acceptance", opt->acceptance,
                  "absorbing: accepting automaton states absorb (the paper's reading, the "
                  "default); trace: a run succeeds iff its whole trace up to the stop is "
                  "accepted (docs/semantics.md); overrides a problem file's")
      ->check(CLI::IsMember({"absorbing", "trace"}));
  std::string algorithm_help = "the planner:";
  for (const sabpi::cli::NamedEntry& a : sabpi::cli::algorithms)
    algorithm_help += "\n  " + std::string(a.name) + ": " + std::string(a.summary);
  cmd->add_option("--algorithm", opt->algorithm, algorithm_help)
      ->check(CLI::IsMember(sabpi::cli::algorithm_names()))
      ->capture_default_str();
  auto* prior_seed = cmd->add_option("--prior-seed", opt->prior_seed,
                                     "randomise the prior: each hidden boolean uniform in "
                                     "[0.05, 0.95] from this seed (default: none, the fixed "
                                     "prior of --prior)")
                         ->check(at_least(0));
  cmd->add_option("--prior", opt->prior,
                  "the fixed prior. paper: the paper's (door-key 1/3 per key, fork 0.5 per "
                  "passage, rock-sample [0.5, 0.6, 0.7], fire-detection [0.35, 0.84, 0.89]); "
                  "paper-b: rock-sample's second, [0.2, 0.4, 0.9]")
      ->check(CLI::IsMember({"paper", "paper-b"}))
      ->default_str("paper")
      ->excludes(prior_seed);
  cmd->add_option("--seed", opt->seed, "seed of the planner (and of --evaluate)")
      ->check(at_least(0))
      ->capture_default_str();
  cmd->add_option("--iterations", opt->iterations,
                  "stop after this many iterations (with --time: whichever comes first; "
                  "default: no iteration limit)")
      ->check(at_least(0));
  cmd->add_option("--time", opt->seconds,
                  "stop after this many seconds (default " + number(default_seconds) +
                      " when --iterations is not given either)")
      ->check(finite_non_negative);
  cmd->add_option("--k", opt->params.k, "Explore steps per selected subtree (0 is invalid)")
      ->check(at_least(1))
      ->default_str(std::to_string(defaults.k));
  cmd->add_option("--c", opt->params.c, "UCB-ST exploration constant (finite, >= 0)")
      ->default_str(number(defaults.c));
  cmd->add_option("--t-prop", opt->params.t_prop,
                  "longest duration of one control, seconds (>= --dt)")
      ->default_str(number(defaults.t_prop));
  cmd->add_option("--dt", opt->params.dt, "integration step, seconds (> 0)")
      ->default_str(number(defaults.dt));
  cmd->add_option("--nn-approximation", opt->params.nn_approximation,
                  "the Explore step's node may be up to 1 + this times farther than the nearest "
                  "(>= 0; 0: exact nearest neighbour)")
      ->default_str(number(defaults.nn_approximation));
  cmd->add_option("--threads", opt->params.threads, "threads for the solve (0: one per core)")
      ->check(CLI::Range(0U, sabpi::SolverParams::max_threads))
      ->default_str(std::to_string(defaults.threads));
  cmd->add_option("--trees", opt->params.trees,
                  "independent trees, grown side by side, each with a seed of its own; the "
                  "best one's policy is the answer (0: one per thread). The result depends on "
                  "the seed and the tree count, not the threads. 1 with --threads 2 or more: "
                  "one tree shared by the threads (docs/parallel.md)")
      ->check(CLI::Range(0U, sabpi::SolverParams::max_threads))
      ->default_str(std::to_string(defaults.trees));
  cmd->add_option("--share-every", opt->params.share_every,
                  "with several trees: every this many of its iterations a tree grafts the best "
                  "policy the others had the time before, if better than its own (0: never)")
      ->check(at_least(0))
      ->default_str(std::to_string(defaults.share_every));
  // MCTS-PW's knobs (docs/baselines.md), named after MctsParams' fields.
  const sabpi::MctsParams mcts_defaults;
  cmd->add_option("--mcts-k-a", opt->mcts.k_a,
                  "mcts: progressive widening, at most k_a (N + 1)^alpha_a actions at a node "
                  "visited N times (> 0)")
      ->default_str(number(mcts_defaults.k_a));
  cmd->add_option("--mcts-alpha-a", opt->mcts.alpha_a, "mcts: the widening exponent, in [0, 1]")
      ->default_str(number(mcts_defaults.alpha_a));
  cmd->add_option("--mcts-c", opt->mcts.c, "mcts: UCT exploration constant (finite, >= 0)")
      ->default_str(number(mcts_defaults.c));
  cmd->add_option("--mcts-normalise-c", opt->mcts.normalise_c,
                  "mcts: scale --mcts-c by the range of the rewards seen so far (true/false)")
      ->default_str(mcts_defaults.normalise_c ? "true" : "false");
  cmd->add_option("--mcts-rollout-depth", opt->mcts.rollout_depth,
                  "mcts: controls of a rollout, each of a random duration up to --t-prop")
      ->check(at_least(0))
      ->default_str(std::to_string(mcts_defaults.rollout_depth));
  cmd->add_option("--mcts-rollout", opt->mcts_rollout,
                  "mcts: uniform: a fresh random control every step; sticky: the previous "
                  "control kept with probability 3/4")
      ->check(CLI::IsMember({"uniform", "sticky"}))
      ->default_str(mcts_defaults.rollout == sabpi::MctsRollout::uniform ? "uniform" : "sticky");
  cmd->add_option("--mcts-final", opt->mcts_final,
                  "mcts: the returned policy's action at a node: mean: the highest mean "
                  "reward; visits: the most visited")
      ->check(CLI::IsMember({"mean", "visits"}))
      ->default_str(mcts_defaults.final_action == sabpi::MctsFinal::mean ? "mean" : "visits");
  cmd->add_option("--mcts-simulations", opt->mcts.simulations,
                  "mcts: simulations per iteration (an iteration paces progress and "
                  "--iterations)")
      ->check(at_least(1))
      ->default_str(std::to_string(mcts_defaults.simulations));
  cmd->add_option("--target", opt->target,
                  "stop once the value reaches this; a built-in benchmark whose oracle bound is "
                  "known to be reached (door-key, and fork and rock-sample with the paper's "
                  "prior) also stops there, stop reason 'optimal'")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--evaluate", opt->evaluate,
                  "check the policy by this many Monte-Carlo executions; status 1 if any "
                  "leaves the policy (default: none, no check)")
      ->check(at_least(1));
  cmd->add_option("--max-nodes", opt->max_nodes,
                  "stop once the tree has this many nodes (default: no cap)")
      ->check(at_least(1));
  cmd->add_option("--max-memory", opt->max_megabytes,
                  "stop once the tree and beliefs take this many MiB (default: no cap)")
      ->check(at_least(1));
  cmd->add_option("--report", opt->report, "text: a few lines; json: one JSON object")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_option("--policy-json", opt->policy_json,
                  "write the policy to this file (docs/policy-json.md; default: none)");
  cmd->add_option("--svg", opt->svg,
                  "draw the workspace and the policy's trajectories, one colour per branch "
                  "(observation outcomes), to this SVG file; 3-D problems get a top and a side "
                  "view; at most " +
                      std::to_string(sabpi::cli::svg::max_branches) +
                      " branches, the most probable (default: none)");
  cmd->add_option("--svg-tree", opt->svg_tree,
                  "draw the policy tree (beliefs, values, outcome probabilities) to this SVG "
                  "file (default: none)");
  cmd->add_flag("--quiet,-q", opt->quiet, "no progress line on stderr (default: progress shown)");

  return [opt, cmd] {
    std::optional<sabpi::cli::ProblemFile> file;
    if (!opt->problem.empty()) {
      if (opt->prior_seed || !opt->prior.empty())
        throw sabpi::cli::UsageError(
            "plan: --prior-seed and --prior need --env (a problem "
            "file states its own prior)");
      file = sabpi::cli::load_problem_option(*cmd, opt->problem, opt->params, opt->seed,
                                             opt->acceptance);
      opt->env = file->scenario.name;
      opt->problem_hash = file->content_hash;
    } else if (opt->env.empty()) {
      throw sabpi::cli::UsageError("plan: give --env NAME or --problem FILE");
    }
    // An option the chosen environment or algorithm would ignore is an error, not a no-op.
    const auto not_for = [&](const char* option, const std::string& why) {
      if (cmd->count(option) > 0)
        throw sabpi::cli::UsageError(std::string(option) + " does not apply: " + why);
    };
    if (opt->prior == "paper-b" && opt->env != "rock-sample")
      throw sabpi::cli::UsageError(
          "--prior paper-b does not apply: only rock-sample has a "
          "second prior, " +
          opt->env + " has one");
    if (opt->algorithm == "mcts") {
      const std::string why = "--algorithm mcts grows no RRT and selects with its own UCT";
      not_for("--k", why);
      not_for("--c", why);
      not_for("--nn-approximation", why);
      not_for("--threads", "--algorithm mcts runs on one thread");
      not_for("--trees", "--algorithm mcts grows one tree");
      not_for("--share-every", "--algorithm mcts grows one tree");
    }
    if (opt->algorithm == "rrt") not_for("--c", "--algorithm rrt grows the whole tree, no bandit");
    if (opt->algorithm != "mcts")
      for (const char* option :
           {"--mcts-k-a", "--mcts-alpha-a", "--mcts-c", "--mcts-normalise-c",
            "--mcts-rollout-depth", "--mcts-rollout", "--mcts-final", "--mcts-simulations"})
        not_for(option, "MCTS-PW's knob, for --algorithm mcts only");
    opt->params.seed = opt->seed;
    if (!opt->mcts_rollout.empty())
      opt->mcts.rollout =
          opt->mcts_rollout == "sticky" ? sabpi::MctsRollout::sticky : sabpi::MctsRollout::uniform;
    if (!opt->mcts_final.empty())
      opt->mcts.final_action =
          opt->mcts_final == "visits" ? sabpi::MctsFinal::visits : sabpi::MctsFinal::mean;
    try {
      opt->params.validate();
      opt->mcts.validate();
    } catch (const sabpi::ValidationError& e) {
      throw as_usage_error(e);
    }
    // A built-in benchmark's optimum is its bound where that is known to be reached, and not
    // under `--acceptance trace` (tools/solvers/registry.cpp).
    const auto problem = file ? sabpi::solvers::make_problem(*file)
                              : sabpi::solvers::make_benchmark(
                                    opt->env, opt->prior, opt->prior_seed,
                                    opt->acceptance == "trace" ? sabpi::Acceptance::trace
                                                               : sabpi::Acceptance::absorbing);
    return run_solver(*problem, *opt);
  };
});
