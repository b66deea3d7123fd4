// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Problems, solvers and policies behind one interface, whatever their types: `sabpi plan`,
/// `sabpi bench` and the Python module (python/) work on a problem chosen at run time without
/// compiling every solver on every problem type themselves. The typed side is
/// tools/solvers/typed_solver.hpp; each problem type's instantiation is compiled once into
/// the `sabpi_solvers` library.
///
/// Errors: `ValidationError` (a parameter or limit, named), `cli::UsageError` (an unknown name,
/// a bad problem or policy document, naming where), both with a message fit for a user.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include <sabpi/baselines/mcts_pw.hpp>
#include <sabpi/evaluation/monte_carlo.hpp>
#include <sabpi/solver/belief_tree.hpp>
#include <sabpi/solver/sabpi.hpp>
#include <sabpi/viz/policy_svg.hpp>

namespace sabpi::cli {
struct ProblemFile;
}

namespace sabpi::solvers {

/// One branch of a policy: the path from the start to one of its stops, with the states the
/// robot passes (re-integrated from the start with the problem's dynamics).
struct BranchPath {
  double probability = 0;  ///< product of the outcome probabilities along the path
  double success = 0;      ///< P(task satisfied | this branch): the stop's accepted mass
  std::vector<std::string> observations;  ///< "region: outcome", in the order taken
  std::size_t steps = 0;                  ///< integration steps along the path
  std::vector<double> states;             ///< (steps + 1) x state dimension, row-major
  std::vector<double> controls;           ///< steps x control dimension, row-major
};

class AnyProblem;

/// A policy of some problem: value, JSON, branches.
class AnyPolicy {
 public:
  virtual ~AnyPolicy() = default;
  /// The exact success probability of executing the policy under the problem's model.
  virtual double value() const = 0;
  virtual std::size_t size() const = 0;
  virtual std::size_t num_branch_points() const = 0;
  /// The policy as a "sabpi-policy" JSON document (docs/policy-json.md).
  virtual std::string to_json(int indent) const = 0;
  /// Every branch, most probable first.
  virtual std::vector<BranchPath> branches() const = 0;
  /// The pictures of `sabpi plan --svg` and `--svg-tree` (<sabpi/viz/policy_svg.hpp>).
  virtual std::string svg(const viz::PictureInfo& info) const = 0;
  virtual std::string tree_svg(const viz::PictureInfo& info) const = 0;
  /// The integration step of the controls, seconds.
  virtual double dt() const = 0;
  /// The problem the policy was made for.
  virtual std::shared_ptr<const AnyProblem> problem() const = 0;
};

/// A solver on some problem: SaBPI's interface, type-erased.
class AnySolver {
 public:
  virtual ~AnySolver() = default;
  virtual SolveResult solve(const Limits& limits, const std::function<void(const Progress&)>&) = 0;
  virtual double value() const = 0;
  virtual Statistics statistics() const = 0;
  virtual std::unique_ptr<AnyPolicy> policy() const = 0;
};

/// A planning problem: a built-in benchmark or a problem file's.
class AnyProblem {
 public:
  virtual ~AnyProblem() = default;
  /// The benchmark's name, or the problem file's `name`.
  virtual const std::string& name() const = 0;
  virtual int state_dim() const = 0;
  virtual int control_dim() const = 0;
  virtual std::vector<double> start() const = 0;
  /// The state coordinates of the workspace (x, y (, z)) and their axis titles.
  virtual std::vector<int> workspace_axes() const = 0;
  virtual std::vector<std::string> workspace_names() const = 0;
  /// The hidden environment states: names and prior probabilities.
  virtual std::vector<std::string> environment_names() const = 0;
  virtual std::vector<double> environment_prior() const = 0;
  /// The names of the observation regions.
  virtual std::vector<std::string> observation_regions() const = 0;
  /// The oracle's upper bound on the success probability of any policy (docs/oracle.md).
  virtual double oracle_upper_bound() const = 0;
  /// The optimum where it is known (the bound, shown reachable), else NaN.
  virtual double optimum() const = 0;
  /// The solver parameters the problem fixes (a problem file's `solver` section) over `base`.
  virtual SolverParams solver_params(SolverParams base) const = 0;

  /// A solver of `algorithm` ("sabpi", "rrt", "sabrs", "mcts"); `mcts` is read by "mcts"
  /// only. Throws UsageError for another name, ValidationError for bad parameters.
  virtual std::unique_ptr<AnySolver> make_solver(std::string_view algorithm,
                                                 const SolverParams& params,
                                                 const MctsParams& mcts) const = 0;
  /// The same with MCTS-PW's default knobs.
  std::unique_ptr<AnySolver> make_solver(std::string_view algorithm,
                                         const SolverParams& params) const {
    return make_solver(algorithm, params, MctsParams{});
  }
  /// Reads a policy JSON document made for this problem. Throws UsageError (naming the JSON
  /// path) for a malformed one or one made for another problem.
  virtual std::unique_ptr<AnyPolicy> policy_from_json(const std::string& text) const = 0;
  /// Executes `policy` (made for this problem) `runs` times by Monte-Carlo simulation.
  virtual MonteCarloResult evaluate(const AnyPolicy& policy, std::size_t runs, std::uint64_t seed,
                                    std::stop_token stop) const = 0;
};

/// The algorithms, in the tool's order.
inline const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names{"sabpi", "rrt", "sabrs", "mcts"};
  return names;
}

/// A built-in benchmark by name ("door-key", "fork", "rock-sample", "fire-detection"); `prior`
/// "paper", "paper-b" (Rock-Sample's second) or empty (the paper's), or a random prior from
/// `prior_seed`; `acceptance` how accepting automaton states are read (docs/semantics.md).
/// Throws UsageError for an unknown name or a prior that does not apply.
std::shared_ptr<const AnyProblem> make_benchmark(std::string_view name, const std::string& prior,
                                                 std::optional<std::uint64_t> prior_seed,
                                                 Acceptance acceptance = Acceptance::absorbing);
/// The benchmarks' names and one-line summaries, in the tool's order.
std::vector<std::pair<std::string, std::string>> benchmark_list();
/// The problem a problem file describes (docs/problem-files.md); `text` is its content,
/// `path` names it in messages. Throws UsageError with the file, line, column and key of the
/// first error.
std::shared_ptr<const AnyProblem> load_problem(const std::string& text, const std::string& path);
/// The problem of a problem file already read (tools/sabpi/problem_file.hpp).
std::shared_ptr<const AnyProblem> make_problem(const cli::ProblemFile& file);

}  // namespace sabpi::solvers
