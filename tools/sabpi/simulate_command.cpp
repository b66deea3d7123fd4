// SPDX-License-Identifier: MIT
// `sabpi simulate`: executes a saved policy (docs/policy-json.md) on the problem file it was
// made for, from observations only, against hidden states sampled from the prior; reports the
// success rate beside the policy's stored value and writes dense trajectories as CSV.

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <sabpi/evaluation/monte_carlo.hpp>
#include <sabpi/random/rng.hpp>
#include <sabpi/scenario/scenario.hpp>

#include "command_registry.hpp"
#include "policy_file.hpp"
#include "problem_file.hpp"

namespace {

struct SimulateOptions {
  std::string problem;
  std::string policy;
  std::uint64_t runs = 1000;
  std::uint64_t seed = 1;
  std::string trajectory;
  std::string acceptance;
};

std::string number(double x, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

/// The propositions of `letter`, separated by spaces.
template <class M>
std::string letter_text(const M& model, sabpi::Letter letter) {
  std::string out;
  for (const auto& name : model.propositions().names()) {
    const sabpi::Letter bit = model.letter_of({name});
    if (bit != 0 && (letter & bit) == bit) out += (out.empty() ? "" : " ") + name;
  }
  return out;
}

/// The observations packed in `outcome` over the regions `fresh`, as "region=outcome ...".
template <class M>
std::string observation_text(const M& model, sabpi::RegionMask fresh, std::uint32_t outcome) {
  std::string out;
  const auto& regions = model.observation_regions();
  for (std::size_t k = 0; k < regions.size(); ++k) {
    if (!((fresh >> k) & 1U)) continue;
    const auto& names = regions[k].model.outcome_names;
    const auto radix = static_cast<std::uint32_t>(names.size());
    out += (out.empty() ? "" : " ") + regions[k].name + "=" + names[outcome % radix];
    outcome /= radix;
  }
  return out;
}

template <class P>
int simulate(const P& problem, const sabpi::cli::ProblemFile& file, const SimulateOptions& opt) {
  using State = typename P::State;
  using Control = typename P::Control;
  const auto same_problem = [&](const std::string& name, const std::string& hash) {
    if (name == file.scenario.name && hash == file.content_hash) return;
    throw sabpi::cli::PolicyFileError(
        opt.policy + ": made for the problem '" + (name.empty() ? std::string("(unnamed)") : name) +
        "' (content hash " + (hash.empty() ? std::string("none: a built-in --env problem") : hash) +
        "), not for " + file.path + " ('" + file.scenario.name + "', content hash " +
        file.content_hash + "); plan it again with --problem " + file.path);
  };
  const auto loaded =
      sabpi::cli::read_policy_file<State, Control>(opt.policy, problem.model, same_problem);
  const auto& policy = loaded.policy;
  if (!problem.dynamics.is_valid(policy.start()))
    throw sabpi::cli::PolicyFileError(opt.policy + ": start: not a valid state of the problem");

  std::ofstream csv;
  if (!opt.trajectory.empty()) {
    csv.open(opt.trajectory, std::ios::out | std::ios::trunc);
    if (!csv)
      throw std::runtime_error("cannot write the trajectory file '" + opt.trajectory +
                               "': " + std::strerror(errno));
    csv << std::setprecision(17) << "run,env,time";
    for (int i = 0; i < State::RowsAtCompileTime; ++i) csv << ",x" << i;
    for (int i = 0; i < Control::RowsAtCompileTime; ++i) csv << ",u" << i;
    csv << ",letter,observations,accepting\n";
  }
  const auto& model = problem.model;
  const auto observer = [&](const sabpi::ExecutionStep<State, Control>& s) {
    if (!csv.is_open()) return;
    csv << s.run << ',' << model.environment().name(s.env) << ',' << s.time;
    for (int i = 0; i < State::RowsAtCompileTime; ++i) csv << ',' << (*s.x)[i];
    for (int i = 0; i < Control::RowsAtCompileTime; ++i) csv << ',' << (s.u ? (*s.u)[i] : 0.0);
    csv << ",\"" << letter_text(model, model.letter(s.occupancy, s.env)) << "\",\""
        << observation_text(model, s.observed, s.outcome) << "\","
        << (model.is_accepting(s.q) ? 1 : 0) << '\n';
  };
  const sabpi::MonteCarloResult mc =
      sabpi::evaluate_policy(problem.dynamics, model, policy, static_cast<std::size_t>(opt.runs),
                             sabpi::Rng(opt.seed), observer, [](std::size_t, bool, bool) {});
  bool written = true;
  if (csv.is_open()) {
    csv.close();
    written = !csv.fail();
  }

  std::cout << "problem      " << file.scenario.name << " (" << file.path << ")\n"
            << "policy       " << opt.policy << " (" << policy.size() << " nodes, "
            << policy.num_branch_points() << " branch points)\n"
            << "stored value " << number(loaded.stored_value, 9)
            << " (exact success probability when planned)\n"
            << "value        " << number(policy.value(), 9)
            << " (recomputed from the file's leaves)\n"
            << "simulated    " << number(mc.success_rate) << " +- " << number(mc.standard_error, 3)
            << " (" << mc.runs << " runs, seed " << opt.seed << ", " << mc.mismatches
            << " mismatches)\n";
  if (!opt.trajectory.empty()) std::cout << "trajectory   " << opt.trajectory << '\n';
  std::cout.flush();
  int status = std::cout ? sabpi::cli::exit_success : sabpi::cli::exit_failure;
  if (!written) {
    std::cerr << "sabpi simulate: error: could not write the trajectory file '" << opt.trajectory
              << "'\n";
    status = sabpi::cli::exit_failure;
  }
  if (mc.mismatches > 0) {
    std::cerr << "sabpi simulate: error: " << mc.mismatches << " of " << mc.runs
              << " runs left the policy (execution and model disagree)\n";
    status = sabpi::cli::exit_failure;
  }
  return status;
}

}  // namespace

SABPI_REGISTER_COMMAND(simulate, [](CLI::App& parent) -> sabpi::cli::Run {
  auto* cmd = parent.add_subcommand(
      "simulate",
      "Execute a saved policy (from `sabpi plan --problem FILE --policy-json POLICY.json`) on "
      "its problem file, from observations only, against hidden states sampled from the "
      "prior; print the success rate with its standard error beside the policy's stored "
      "value.");
  auto opt = std::make_shared<SimulateOptions>();
  cmd->add_option("--problem", opt->problem, "the problem file (docs/problem-files.md)")
      ->required();
  cmd->add_option("--policy", opt->policy, "the policy file (docs/policy-json.md)")->required();
  cmd->add_option("--runs", opt->runs, "number of executions")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000000}))
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "seed of the sampled hidden states and observations")
      ->capture_default_str();
  cmd->add_option("--trajectory", opt->trajectory,
                  "write every run's states, controls, letters and observations, one row per "
                  "integration step, to this CSV file");
  cmd->add_option("--acceptance", opt->acceptance, "override the file's acceptance semantics")
      ->check(CLI::IsMember({"absorbing", "trace"}));
  return [opt] {
    sabpi::cli::ProblemFile file = sabpi::cli::read_problem_file(opt->problem);
    sabpi::cli::override_acceptance(file, opt->acceptance);
    return sabpi::with_problem(file.scenario,
                               [&](auto problem) { return simulate(problem, file, *opt); });
  };
});
