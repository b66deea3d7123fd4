// SPDX-License-Identifier: MIT
// The Python module `sabpi` (docs/python.md): the benchmarks and problem files, the four
// planners, policies with their trajectories as numpy arrays, the oracle bound, Monte-Carlo
// evaluation and the LTLf translator. Everything typed lives in the sabpi_solvers library
// (tools/solvers); this file only converts between Python and its interface.
//
// Long calls (solve, evaluate) run on a worker thread with the GIL released while this
// thread waits, waking every 20 ms to let Python handle signals: Ctrl-C stops the work
// cleanly (the solver keeps its tree and best policy) and raises KeyboardInterrupt.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/core/validation.hpp>
#include <sabpi/ltlf/parser.hpp>
#include <sabpi/ltlf/to_dfa.hpp>

#include "any_solver.hpp"
#include "command_registry.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

using sabpi::solvers::AnyPolicy;
using sabpi::solvers::AnyProblem;
using sabpi::solvers::AnySolver;
// pybind11 holds no pointer to const: every method of AnyProblem is const anyway.
using ProblemPtr = std::shared_ptr<AnyProblem>;
ProblemPtr held(std::shared_ptr<const AnyProblem> p) {
  return std::const_pointer_cast<AnyProblem>(p);
}

/// The time limit of `Solver.solve` when neither `seconds` nor `iterations` is given (as
/// `sabpi plan`'s).
constexpr double default_seconds = 10.0;

/// Runs `work(stop)` on a worker thread with the GIL released; this thread checks for
/// signals every 20 ms and, once Python reports one (KeyboardInterrupt for Ctrl-C), requests
/// a stop, waits for the work to end and raises it. An exception of the work is rethrown here.
template <class Work>
void run_interruptible(Work&& work) {
  std::stop_source stop;
  std::exception_ptr failure;
  bool done = false;
  bool signalled = false;
  std::mutex mutex;
  std::condition_variable finished;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        work(stop.get_token());
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard lock(mutex);
      done = true;
      finished.notify_all();
    });
    std::unique_lock lock(mutex);
    while (!done) {
      finished.wait_for(lock, std::chrono::milliseconds(20));
      if (done || signalled) continue;
      lock.unlock();
      {
        const py::gil_scoped_acquire acquire;
        // Only the main thread runs Python's signal handlers; elsewhere this returns 0.
        if (PyErr_CheckSignals() != 0) signalled = true;  // the exception stays set
      }
      if (signalled) stop.request_stop();
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (signalled) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
}

/// A (rows x cols) float64 array copied from row-major `data`.
py::array_t<double> matrix(const std::vector<double>& data, std::size_t rows, std::size_t cols) {
  py::array_t<double> a({rows, cols});
  if (!data.empty()) std::memcpy(a.mutable_data(), data.data(), data.size() * sizeof(double));
  return a;
}

py::array_t<double> vector_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

py::dict statistics_dict(const sabpi::Statistics& s) {
  return py::dict("iterations"_a = s.iterations, "expansions"_a = s.expansions, "nodes"_a = s.nodes,
                  "actions"_a = s.actions, "beliefs"_a = s.beliefs, "bytes"_a = s.bytes,
                  "integration_steps"_a = s.integration_steps, "zero_length"_a = s.zero_length,
                  "non_finite"_a = s.non_finite, "truncated"_a = s.truncated,
                  "skipped"_a = s.skipped, "replays"_a = s.replays, "witnesses"_a = s.witnesses);
}

/// A policy with its problem (kept alive by it).
struct PyPolicy {
  std::shared_ptr<const AnyPolicy> policy;
};

/// One branch of a policy, its arrays made on first use.
struct PyBranch {
  sabpi::solvers::BranchPath path;
  int state_dim = 0, control_dim = 0;
  double dt = 0;
};

/// A solver for Python. Python threads share it under the GIL: `solving_` and `in_progress_`
/// are read and written with the GIL held only. While one thread solves (the work running on
/// a worker thread), the solver may be read only from the progress callback, where the work
/// waits; anywhere else a read or a second solve raises RuntimeError instead of racing.
class PySolver {
 public:
  PySolver(ProblemPtr problem, std::string algorithm, const sabpi::SolverParams& params)
      : problem_(std::move(problem)),
        algorithm_(std::move(algorithm)),
        params_(params),
        solver_(problem_->make_solver(algorithm_, params_)) {}

  sabpi::SolveResult solve(std::optional<double> seconds, std::optional<std::uint64_t> iterations,
                           std::optional<double> target, std::optional<std::size_t> max_nodes,
                           std::optional<std::size_t> max_memory, bool stop_at_optimum,
                           const py::object& progress) {
    if (solving_)
      throw std::runtime_error("Solver.solve: this solver is already solving (in another thread)");
    sabpi::Limits limits;
    if (seconds) limits.seconds = *seconds;
    if (iterations) limits.iterations = *iterations;
    if (!seconds && !iterations) limits.seconds = default_seconds;
    if (target) limits.target_value = *target;
    if (stop_at_optimum) limits.optimum = problem_->optimum();
    if (max_nodes) limits.max_nodes = *max_nodes;
    if (max_memory)
      limits.max_bytes = *max_memory > (std::numeric_limits<std::size_t>::max() >> 20)
                             ? std::numeric_limits<std::size_t>::max()
                             : *max_memory << 20;
    sabpi::detail::require(!seconds || *seconds >= 0, "limits.seconds", limits.seconds,
                           "must be >= 0");
    sabpi::detail::require(!target || (*target >= 0 && *target <= 1), "limits.target_value",
                           limits.target_value, "must be a probability in [0, 1]");
    limits.validate();
    std::function<void(const sabpi::Progress&)> report;
    if (!progress.is_none()) {
      report = [this, &progress](const sabpi::Progress& p) {
        const py::gil_scoped_acquire acquire;
        in_progress_ = true;
        const Reset done{in_progress_};
        progress(p);  // an exception stops the solve and reaches the caller
      };
    }
    solving_ = true;
    const Reset done{solving_};
    sabpi::SolveResult result{};
    run_interruptible([&](std::stop_token stop) {
      limits.stop = std::move(stop);
      result = solver_->solve(limits, report);
    });
    return result;
  }

  double value() const { return readable().value(); }
  sabpi::Statistics statistics() const { return readable().statistics(); }
  PyPolicy policy() const { return {readable().policy()}; }
  const ProblemPtr& problem() const { return problem_; }
  const std::string& algorithm() const { return algorithm_; }
  const sabpi::SolverParams& params() const { return params_; }

 private:
  struct Reset {  // sets the flag back to false on scope exit (the GIL held)
    bool& flag;
    ~Reset() { flag = false; }
  };
  const AnySolver& readable() const {
    if (solving_ && !in_progress_)
      throw std::runtime_error(
          "Solver: solving in another thread; read it in the progress callback or after solve "
          "returns");
    return *solver_;
  }

  ProblemPtr problem_;
  std::string algorithm_;
  sabpi::SolverParams params_;
  std::unique_ptr<AnySolver> solver_;
  bool solving_ = false;
  bool in_progress_ = false;
};

/// The solver parameters: the library's defaults, then what the problem (file) fixes, then
/// the arguments given. An argument the algorithm would ignore is an error, as in `sabpi plan`.
sabpi::SolverParams solver_params(const AnyProblem& problem, const std::string& algorithm,
                                  std::optional<std::uint64_t> seed, std::optional<std::size_t> k,
                                  std::optional<double> c, std::optional<double> t_prop,
                                  std::optional<double> dt, std::optional<double> nn_approximation,
                                  std::optional<double> replay, std::optional<unsigned> threads,
                                  std::optional<unsigned> trees,
                                  std::optional<std::uint64_t> share_every) {
  const auto not_for = [&](bool given, const char* name, const char* why) {
    if (given)
      throw sabpi::cli::UsageError(std::string(name) + " does not apply: algorithm '" + algorithm +
                                   "' " + why);
  };
  if (algorithm == "mcts") {
    const char* why = "grows no RRT and selects with its own UCT";
    not_for(k.has_value(), "k", why);
    not_for(c.has_value(), "c", why);
    not_for(nn_approximation.has_value(), "nn_approximation", why);
    not_for(threads.has_value(), "threads", "runs on one thread");
    not_for(trees.has_value(), "trees", "grows one tree");
    not_for(share_every.has_value(), "share_every", "grows one tree");
  }
  if (algorithm == "rrt") not_for(c.has_value(), "c", "grows the whole tree, no bandit");
  sabpi::SolverParams p = problem.solver_params({});
  if (seed) p.seed = *seed;
  if (k) p.k = *k;
  if (c) p.c = *c;
  if (t_prop) p.t_prop = *t_prop;
  if (dt) p.dt = *dt;
  if (nn_approximation) p.nn_approximation = *nn_approximation;
  if (replay) p.replay = *replay;
  if (threads) p.threads = *threads;
  if (trees) p.trees = *trees;
  if (share_every) p.share_every = *share_every;
  return p;
}

std::string read_file(const std::filesystem::path& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    if (!std::filesystem::exists(path)) {
      py::object e =
          py::module_::import("builtins")
              .attr("FileNotFoundError")(ENOENT, std::string("no such ") + what, path.string());
      PyErr_SetObject(PyExc_FileNotFoundError, e.ptr());
      throw py::error_already_set();
    }
    throw std::runtime_error(std::string("cannot read the ") + what + " '" + path.string() +
                             "': " + std::strerror(error));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

py::dict ltlf_to_dfa(const std::string& formula, const std::string& syntax) {
  if (syntax != "standard" && syntax != "spot")
    throw sabpi::cli::UsageError("syntax: '" + syntax +
                                 "' is not a syntax: give \"standard\" or \"spot\"");
  const sabpi::ltlf::Formula parsed = sabpi::ltlf::parse(
      formula, syntax == "spot" ? sabpi::ltlf::Syntax::spot : sabpi::ltlf::Syntax::standard);
  const std::size_t atoms = sabpi::ltlf::atoms(parsed).size();
  if (atoms > 24)  // refused before translating: such a DFA may have 2^atoms states
    throw sabpi::cli::UsageError("formula: " + std::to_string(atoms) +
                                 " atoms: the transition table has 2^atoms columns, at most 24 "
                                 "atoms here");
  std::optional<sabpi::ExplicitDfa> dfa;
  {
    const py::gil_scoped_release release;
    dfa.emplace(sabpi::ltlf::to_dfa(parsed));
  }
  const std::size_t n = dfa->num_states(), letters = std::size_t{1} << atoms;
  py::array_t<std::uint32_t> next({n, letters});
  auto t = next.mutable_unchecked<2>();
  std::vector<std::size_t> accepting, trap;
  for (std::size_t q = 0; q < n; ++q) {
    const auto state = static_cast<sabpi::AutomatonState>(q);
    if (dfa->is_accepting(state)) accepting.push_back(q);
    if (dfa->is_trap(state)) trap.push_back(q);
    for (std::size_t l = 0; l < letters; ++l)
      t(q, l) = dfa->next_uncached(state, static_cast<sabpi::Letter>(l));
  }
  return py::dict("atoms"_a = dfa->atoms(), "states"_a = n, "initial"_a = dfa->initial(),
                  "accepting"_a = accepting, "trap"_a = trap, "transitions"_a = next);
}

}  // namespace

PYBIND11_MODULE(sabpi, m) {
  m.doc() =
      "sabpi: task and kinodynamic motion planning under semantic uncertainty.\n\n"
      "Plan with SaBPI (or a baseline) on a built-in benchmark or a problem file, get an\n"
      "observation-feedback policy with its exact success probability, check it by\n"
      "Monte-Carlo execution, and read its trajectories as numpy arrays. See docs/python.md.";
  m.attr("__version__") = SABPI_VERSION;

  // sabpi::ValidationError (a parameter or limit out of range, named as in C++), and the
  // tool's UsageError (unknown names, bad problem or policy documents): ValueError.
  static py::exception<sabpi::ValidationError> validation_error(m, "ValidationError",
                                                                PyExc_ValueError);
  validation_error.doc() =
      "A parameter or limit out of range; the message names the field, as in the C++ library "
      "(a ValueError).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sabpi::ValidationError& e) {
      PyErr_SetString(validation_error.ptr(), e.what());
    } catch (const sabpi::cli::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<AnyProblem, ProblemPtr>(
      m, "Problem",
      "A planning problem: a built-in benchmark (sabpi.benchmark) or a problem file's "
      "(sabpi.load_problem). Immutable.")
      .def_property_readonly("name", &AnyProblem::name)
      .def_property_readonly("state_dim", &AnyProblem::state_dim)
      .def_property_readonly("control_dim", &AnyProblem::control_dim)
      .def_property_readonly(
          "start", [](const AnyProblem& p) { return vector_array(p.start()); },
          "the start state (numpy array)")
      .def_property_readonly("workspace_axes", &AnyProblem::workspace_axes,
                             "the state coordinates that are the workspace's x, y (, z)")
      .def_property_readonly("workspace_names", &AnyProblem::workspace_names,
                             "the workspace axes' titles")
      .def_property_readonly(
          "environments",
          [](const AnyProblem& p) {
            std::vector<std::pair<std::string, double>> out;
            const auto names = p.environment_names();
            const auto prior = p.environment_prior();
            for (std::size_t e = 0; e < names.size(); ++e) out.emplace_back(names[e], prior[e]);
            return out;
          },
          "the hidden environment states: (name, prior probability)")
      .def_property_readonly("observation_regions", &AnyProblem::observation_regions)
      .def_property_readonly(
          "optimum",
          [](const AnyProblem& p) -> std::optional<double> {
            const double v = p.optimum();
            if (std::isnan(v)) return std::nullopt;
            return v;
          },
          "the optimal success probability where it is known (the oracle bound, shown "
          "reachable), else None; Solver.solve stops there")
      .def("__repr__", [](const AnyProblem& p) {
        return "<sabpi.Problem '" + p.name() + "': " + std::to_string(p.state_dim()) +
               "-D state, " + std::to_string(p.environment_names().size()) + " environment states>";
      });

  m.def(
      "benchmark",
      [](const std::string& name, const py::object& prior_arg,
         std::optional<std::uint64_t> prior_seed) {
        // None or a string (py::object: GCC 12 warns falsely on an optional<string> here).
        if (!prior_arg.is_none() && !py::isinstance<py::str>(prior_arg))
          throw py::type_error("benchmark: prior must be a string or None");
        std::string prior = prior_arg.is_none() ? "" : prior_arg.cast<std::string>();
        if (prior == "paper" && prior_seed) prior.clear();  // the default, overridden
        return held(sabpi::solvers::make_benchmark(name, prior, prior_seed));
      },
      "name"_a, "prior"_a = "paper", "prior_seed"_a = py::none(),
      "A built-in benchmark: 'door-key', 'fork', 'rock-sample' or 'fire-detection'.\n\n"
      "prior: 'paper' (the paper's fixed prior, the default), 'paper-b' (Rock-Sample's second)\n"
      "or None; prior_seed: draw each hidden boolean's prior uniformly from [0.05, 0.95] with\n"
      "this seed instead (as `sabpi plan --prior-seed`).");
  m.def("benchmarks", &sabpi::solvers::benchmark_list,
        "The built-in benchmarks: a list of (name, summary).");
  m.def(
      "load_problem",
      [](const std::filesystem::path& path) {
        return held(sabpi::solvers::load_problem(read_file(path, "problem file"), path.string()));
      },
      "path"_a,
      "The problem a problem file (YAML or JSON, docs/problem-files.md) describes. A bad file\n"
      "raises ValueError naming the file, line, column and key; a missing one FileNotFoundError.");
  m.def(
      "parse_problem",
      [](const std::string& text, const std::string& name) {
        return held(sabpi::solvers::load_problem(text, name));
      },
      "text"_a, "name"_a = "<string>",
      "The problem a problem file's text describes; `name` names it in error messages.");

  py::class_<sabpi::Progress>(m, "Progress", "What a solve reports once per iteration.")
      .def_readonly("iteration", &sabpi::Progress::iteration)
      .def_readonly("nodes", &sabpi::Progress::nodes)
      .def_readonly("value", &sabpi::Progress::value)
      .def_readonly("seconds", &sabpi::Progress::seconds)
      .def("__repr__", [](const sabpi::Progress& p) {
        return "<sabpi.Progress iteration " + std::to_string(p.iteration) + ", value " +
               std::to_string(p.value) + ">";
      });

  py::class_<sabpi::SolveResult>(m, "SolveResult", "How a call of Solver.solve ended.")
      .def_readonly("value", &sabpi::SolveResult::value,
                    "the exact success probability of the policy")
      .def_property_readonly(
          "reason",
          [](const sabpi::SolveResult& r) { return std::string(sabpi::to_string(r.reason)); },
          "why it stopped: 'target', 'optimal', 'iterations', 'time', 'nodes', 'memory', "
          "'stop_request' or 'exhausted'")
      .def_readonly("seconds", &sabpi::SolveResult::seconds)
      .def_property_readonly(
          "statistics", [](const sabpi::SolveResult& r) { return statistics_dict(r.statistics); })
      .def("__repr__", [](const sabpi::SolveResult& r) {
        return "<sabpi.SolveResult value " + std::to_string(r.value) + ", " +
               sabpi::to_string(r.reason) + ", " + std::to_string(r.statistics.iterations) +
               " iterations>";
      });

  py::class_<PyBranch>(m, "Branch",
                       "One branch of a policy: the path from the start to one of its stops.")
      .def_property_readonly(
          "probability", [](const PyBranch& b) { return b.path.probability; },
          "the product of the observation outcomes' probabilities on it")
      .def_property_readonly(
          "success", [](const PyBranch& b) { return b.path.success; },
          "P(task satisfied | this branch)")
      .def_property_readonly(
          "observations", [](const PyBranch& b) { return b.path.observations; },
          "the observations on it, 'region: outcome', in order")
      .def_property_readonly(
          "states",
          [](const PyBranch& b) {
            return matrix(b.path.states, b.path.steps + 1, static_cast<std::size_t>(b.state_dim));
          },
          "the states passed, one row per integration step, the start first: (steps + 1, "
          "state_dim)")
      .def_property_readonly(
          "controls",
          [](const PyBranch& b) {
            return matrix(b.path.controls, b.path.steps, static_cast<std::size_t>(b.control_dim));
          },
          "the control of each integration step: (steps, control_dim)")
      .def_property_readonly(
          "times",
          [](const PyBranch& b) {
            std::vector<double> t(b.path.steps + 1);
            for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) * b.dt;
            return vector_array(t);
          },
          "the time of each row of states, seconds")
      .def("__repr__", [](const PyBranch& b) {
        return "<sabpi.Branch probability " + std::to_string(b.path.probability) + ", success " +
               std::to_string(b.path.success) + ", " + std::to_string(b.path.steps) + " steps>";
      });

  py::class_<PyPolicy>(m, "Policy",
                       "An observation-feedback motion policy: a tree of controls held for a "
                       "time, branching on observation outcomes.")
      .def_property_readonly(
          "value", [](const PyPolicy& p) { return p.policy->value(); },
          "its exact success probability under the problem's model")
      .def("__len__", [](const PyPolicy& p) { return p.policy->size(); })
      .def_property_readonly("branch_points",
                             [](const PyPolicy& p) { return p.policy->num_branch_points(); })
      .def_property_readonly("problem", [](const PyPolicy& p) { return held(p.policy->problem()); })
      .def_property_readonly(
          "branches",
          [](const PyPolicy& p) {
            std::vector<PyBranch> out;
            const auto problem = p.policy->problem();
            for (auto& path : p.policy->branches())
              out.push_back(
                  {std::move(path), problem->state_dim(), problem->control_dim(), p.policy->dt()});
            return out;
          },
          "every branch, most probable first")
      .def(
          "to_json", [](const PyPolicy& p, int indent) { return p.policy->to_json(indent); },
          "indent"_a = 2, "The policy as a JSON document (docs/policy-json.md).")
      .def_static(
          "from_json",
          [](const std::string& text, const ProblemPtr& problem) {
            return PyPolicy{problem->policy_from_json(text)};
          },
          "text"_a, "problem"_a,
          "Reads a policy JSON document (Policy.to_json, `sabpi plan --policy-json`) made for\n"
          "`problem`; ValueError naming the JSON path if it is malformed or for another problem.")
      .def("__repr__", [](const PyPolicy& p) {
        return "<sabpi.Policy value " + std::to_string(p.policy->value()) + ", " +
               std::to_string(p.policy->size()) + " nodes, " +
               std::to_string(p.policy->num_branch_points()) + " branch points>";
      });

  py::class_<PySolver>(m, "Solver",
                       "An anytime planner on a problem. solve() may be called again: it goes "
                       "on growing the same tree.")
      .def(py::init([](ProblemPtr problem, const std::string& algorithm,
                       std::optional<std::uint64_t> seed, std::optional<std::size_t> k,
                       std::optional<double> c, std::optional<double> t_prop,
                       std::optional<double> dt, std::optional<double> nn_approximation,
                       std::optional<double> replay, std::optional<unsigned> threads,
                       std::optional<unsigned> trees, std::optional<std::uint64_t> share_every) {
             if (!problem) throw sabpi::cli::UsageError("problem: None is not a problem");
             auto params = solver_params(*problem, algorithm, seed, k, c, t_prop, dt,
                                         nn_approximation, replay, threads, trees, share_every);
             return std::make_unique<PySolver>(std::move(problem), algorithm, params);
           }),
           "problem"_a, "algorithm"_a = "sabpi", "seed"_a = py::none(), "k"_a = py::none(),
           "c"_a = py::none(), "t_prop"_a = py::none(), "dt"_a = py::none(),
           "nn_approximation"_a = py::none(), "replay"_a = py::none(), "threads"_a = py::none(),
           "trees"_a = py::none(), "share_every"_a = py::none(),
           "algorithm: 'sabpi' (the default), 'rrt', 'sabrs' or 'mcts'. The parameters default\n"
           "to the problem file's `solver` section, else to seed 1, k 1000, c 0.05, t_prop 1,\n"
           "dt 0.05, nn_approximation 1, replay 0.25, threads 1, trees 0, as in `sabpi plan`\n"
           "(threads: 0 one per core; trees: trees grown side by side, the best one's policy\n"
           "the answer, 0 one per thread, 1 with threads >= 2: one shared tree; share_every\n"
           "20: every 20 iterations a tree grafts the others' best policy, 0 never).")
      .def("solve", &PySolver::solve, "seconds"_a = py::none(), "iterations"_a = py::none(),
           "target"_a = py::none(), "max_nodes"_a = py::none(), "max_memory"_a = py::none(),
           "stop_at_optimum"_a = true, "progress"_a = py::none(),
           "Grows the tree until the first limit: `seconds`, `iterations` (10 seconds when\n"
           "neither is given), the value reaching `target` or the problem's known optimum\n"
           "(unless stop_at_optimum=False), `max_nodes`, `max_memory` (MiB). progress(p) is\n"
           "called once per iteration with a sabpi.Progress; an exception it raises stops the\n"
           "solve and propagates. The GIL is released meanwhile. Ctrl-C stops the solve after\n"
           "the current iteration and raises KeyboardInterrupt; the solver keeps its best\n"
           "policy. Returns a SolveResult.")
      .def_property_readonly("value", &PySolver::value,
                             "the exact success probability of the current policy")
      .def_property_readonly("statistics",
                             [](const PySolver& s) { return statistics_dict(s.statistics()); })
      .def("policy", &PySolver::policy, "The current best policy (a copy).")
      .def_property_readonly("problem", &PySolver::problem)
      .def_property_readonly("algorithm", &PySolver::algorithm)
      .def_property_readonly(
          "params",
          [](const PySolver& s) {
            const auto& p = s.params();
            return py::dict("seed"_a = p.seed, "k"_a = p.k, "c"_a = p.c, "t_prop"_a = p.t_prop,
                            "dt"_a = p.dt, "nn_approximation"_a = p.nn_approximation,
                            "replay"_a = p.replay, "threads"_a = p.threads, "trees"_a = p.trees,
                            "share_every"_a = p.share_every);
          })
      .def("__repr__", [](const PySolver& s) {
        return "<sabpi.Solver " + s.algorithm() + " on '" + s.problem()->name() + "', value " +
               std::to_string(s.value()) + ">";
      });

  m.def(
      "oracle_upper_bound", [](const ProblemPtr& problem) { return problem->oracle_upper_bound(); },
      "problem"_a,
      "An upper bound on the success probability of any policy: a point robot through the same\n"
      "regions (docs/oracle.md).");

  py::class_<sabpi::MonteCarloResult>(m, "Evaluation", "The outcome of sabpi.evaluate.")
      .def_readonly("runs", &sabpi::MonteCarloResult::runs)
      .def_readonly("successes", &sabpi::MonteCarloResult::successes)
      .def_readonly("success_rate", &sabpi::MonteCarloResult::success_rate)
      .def_readonly("standard_error", &sabpi::MonteCarloResult::standard_error)
      .def_readonly("mismatches", &sabpi::MonteCarloResult::mismatches,
                    "runs that left the policy (0 unless policy and model disagree)")
      .def("__repr__", [](const sabpi::MonteCarloResult& r) {
        return "<sabpi.Evaluation " + std::to_string(r.success_rate) + " +- " +
               std::to_string(r.standard_error) + " over " + std::to_string(r.runs) + " runs>";
      });
  m.def(
      "evaluate",
      [](const ProblemPtr& problem, const PyPolicy& policy, std::size_t runs, std::uint64_t seed) {
        sabpi::detail::require(runs > 0, "runs", runs, "must be at least 1");
        sabpi::MonteCarloResult result;
        run_interruptible([&](std::stop_token stop) {
          result = problem->evaluate(*policy.policy, runs, seed, std::move(stop));
        });
        return result;
      },
      "problem"_a, "policy"_a, "runs"_a = 10000, "seed"_a = 1,
      "Executes `policy` `runs` times on `problem` by simulation: each run draws the hidden\n"
      "environment from the prior, integrates the controls and samples the observations. The\n"
      "success rate estimates policy.value. The GIL is released; Ctrl-C raises\n"
      "KeyboardInterrupt.");

  m.def("ltlf_to_dfa", &ltlf_to_dfa, "formula"_a, "syntax"_a = "standard",
        "The minimal DFA of an LTLf formula (on non-empty traces), as a dict: atoms (bit k of\n"
        "a letter is atoms[k]), states, initial, accepting, trap (states that cannot reach an\n"
        "accepting one) and transitions[q, letter] (a numpy array). syntax: 'standard' or\n"
        "'spot' (docs/ltlf.md). A malformed formula raises ValueError with the column.");
}
