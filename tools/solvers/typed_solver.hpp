// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The typed side of any_solver.hpp: `erase(problem, ...)` wraps a `Problem<D, M>` as an
/// `AnyProblem`, whose solvers and policies are the library's own on that type. Included by
/// the one translation unit per problem type (instance.cpp.in), not by users of the interface.

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <sabpi/evaluation/monte_carlo.hpp>
#include <sabpi/io/policy_json.hpp>
#include <sabpi/oracle/upper_bound.hpp>
#include <sabpi/problem/problem.hpp>
#include <sabpi/random/rng.hpp>
#include <sabpi/viz/policy_svg.hpp>
#include <sabpi/viz/workspace.hpp>

#include "../sabpi/environments.hpp"
#include "../sabpi/policy_file.hpp"
#include "any_solver.hpp"
#include "instances.hpp"

namespace sabpi::solvers {

template <class D, class M>
class TypedProblem;

template <class D, class M>
class TypedPolicy final : public AnyPolicy {
 public:
  using PolicyType = Policy<typename D::State, typename D::Control>;
  TypedPolicy(PolicyType policy, std::shared_ptr<const TypedProblem<D, M>> problem)
      : policy_(std::move(policy)), problem_(std::move(problem)) {}

  double value() const override { return policy_.value(); }
  std::size_t size() const override { return policy_.size(); }
  std::size_t num_branch_points() const override { return policy_.num_branch_points(); }
  std::string to_json(int indent) const override {
    std::ostringstream out;
    write_policy_json(out, policy_, problem_->problem().model, indent,
                      {problem_->source().name, problem_->source().hash});
    return out.str();
  }
  std::vector<BranchPath> branches() const override;
  std::string svg(const viz::PictureInfo& info) const override {
    return viz::policy_svg(problem_->problem(), policy_, info);
  }
  std::string tree_svg(const viz::PictureInfo& info) const override {
    return viz::policy_tree_svg(problem_->problem(), policy_, info);
  }
  double dt() const override { return policy_.dt(); }
  std::shared_ptr<const AnyProblem> problem() const override { return problem_; }
  const PolicyType& policy() const { return policy_; }

 private:
  PolicyType policy_;
  std::shared_ptr<const TypedProblem<D, M>> problem_;
};

template <class Solver, class D, class M>
class TypedSolver final : public AnySolver {
 public:
  TypedSolver(std::shared_ptr<const TypedProblem<D, M>> problem, const SolverParams& params,
              const MctsParams& mcts)
      : solver_(make(problem->problem(), params, mcts)), problem_(std::move(problem)) {}

  SolveResult solve(const Limits& limits,
                    const std::function<void(const Progress&)>& progress) override {
    return solver_.solve(limits, progress);
  }
  double value() const override { return solver_.value(); }
  Statistics statistics() const override { return solver_.statistics(); }
  std::unique_ptr<AnyPolicy> policy() const override {
    return std::make_unique<TypedPolicy<D, M>>(solver_.policy(), problem_);
  }

 private:
  static Solver make(const Problem<D, M>& problem, const SolverParams& params,
                     const MctsParams& mcts) {
    if constexpr (std::is_same_v<Solver, MctsPw<D, M>>)
      return Solver(problem, params, mcts);
    else
      return Solver(problem, params);
  }

  Solver solver_;
  std::shared_ptr<const TypedProblem<D, M>> problem_;
};

template <class D, class M>
class TypedProblem final : public AnyProblem,
                           public std::enable_shared_from_this<TypedProblem<D, M>> {
 public:
  using State = typename D::State;
  using Control = typename D::Control;
  TypedProblem(Problem<D, M> problem, ProblemSource source)
      : problem_(std::move(problem)),
        source_(std::move(source)),
        optimum_(source_.bound_is_tight ? sabpi::oracle_upper_bound(problem_).value
                                        : std::numeric_limits<double>::quiet_NaN()) {}

  const Problem<D, M>& problem() const { return problem_; }
  const ProblemSource& source() const { return source_; }

  const std::string& name() const override { return source_.name; }
  int state_dim() const override { return static_cast<int>(problem_.start.size()); }
  int control_dim() const override {
    return static_cast<int>(problem_.dynamics.control_lower().size());
  }
  std::vector<double> start() const override {
    return {problem_.start.data(), problem_.start.data() + problem_.start.size()};
  }
  std::vector<int> workspace_axes() const override {
    const auto& axes = viz::Workspace<D>::axes;
    return {axes.begin(), axes.end()};
  }
  std::vector<std::string> workspace_names() const override {
    const auto& names = viz::Workspace<D>::names;
    return {names.begin(), names.end()};
  }
  std::vector<std::string> environment_names() const override {
    std::vector<std::string> names;
    const auto& env = problem_.model.environment();
    for (std::size_t e = 0; e < env.size(); ++e) names.emplace_back(env.name(e));
    return names;
  }
  std::vector<double> environment_prior() const override {
    std::vector<double> prior;
    const auto& env = problem_.model.environment();
    for (std::size_t e = 0; e < env.size(); ++e) prior.push_back(env.prior(e));
    return prior;
  }
  std::vector<std::string> observation_regions() const override {
    std::vector<std::string> names;
    for (const auto& r : problem_.model.observation_regions()) names.push_back(r.name);
    return names;
  }
  double oracle_upper_bound() const override { return sabpi::oracle_upper_bound(problem_).value; }
  double optimum() const override { return optimum_; }
  SolverParams solver_params(SolverParams p) const override {
    const ScenarioSolver& s = source_.solver;
    if (s.k) p.k = *s.k;
    if (s.c) p.c = *s.c;
    if (s.t_prop) p.t_prop = *s.t_prop;
    if (s.dt) p.dt = *s.dt;
    if (s.nn_approximation) p.nn_approximation = *s.nn_approximation;
    if (s.seed) p.seed = *s.seed;
    return p;
  }

  using AnyProblem::make_solver;
  std::unique_ptr<AnySolver> make_solver(std::string_view algorithm, const SolverParams& params,
                                         const MctsParams& mcts) const override {
    params.validate();
    return cli::with_solver_type<D, M>(algorithm, [&](auto type) -> std::unique_ptr<AnySolver> {
      using Solver = typename decltype(type)::type;
      return std::make_unique<TypedSolver<Solver, D, M>>(this->shared_from_this(), params, mcts);
    });
  }

  std::unique_ptr<AnyPolicy> policy_from_json(const std::string& text) const override {
    const auto same_problem = [&](const std::string& name, const std::string& hash) {
      if ((name.empty() || name == source_.name) && hash == source_.hash) return;
      throw cli::PolicyFileError(
          "policy: made for the problem '" + (name.empty() ? std::string("(unnamed)") : name) +
          "' (content hash " + (hash.empty() ? std::string("none: a built-in benchmark") : hash) +
          "), not for '" + source_.name + "' (content hash " +
          (source_.hash.empty() ? std::string("none: a built-in benchmark") : source_.hash) + ")");
    };
    auto file = cli::parse_policy<State, Control>(text, "policy", problem_.model, same_problem);
    if (!problem_.dynamics.is_valid(file.policy.start()))
      throw cli::PolicyFileError("policy: start: not a valid state of the problem");
    return std::make_unique<TypedPolicy<D, M>>(std::move(file.policy), this->shared_from_this());
  }

  MonteCarloResult evaluate(const AnyPolicy& policy, std::size_t runs, std::uint64_t seed,
                            std::stop_token stop) const override {
    return evaluate_policy(problem_, typed(policy).policy(), runs, Rng(seed), std::move(stop));
  }

 private:
  const TypedPolicy<D, M>& typed(const AnyPolicy& policy) const {
    const auto* p = dynamic_cast<const TypedPolicy<D, M>*>(&policy);
    if (p == nullptr || p->problem().get() != this)
      throw cli::UsageError("policy: made for the problem '" + policy.problem()->name() +
                            "', not for this '" + source_.name +
                            "' (another problem object: evaluate it on the policy's own problem)");
    return *p;
  }

  Problem<D, M> problem_;
  ProblemSource source_;
  double optimum_;
};

template <class D, class M>
std::vector<BranchPath> TypedPolicy<D, M>::branches() const {
  const auto& dyn = problem_->problem().dynamics;
  const auto& model = problem_->problem().model;
  const viz::BranchIndex ix = viz::index_branches(policy_, policy_.size());
  std::vector<BranchPath> out;
  out.reserve(ix.branches.size());
  for (const viz::Branch& b : ix.branches) {
    std::vector<std::size_t> path;  // the leaf's ancestors, the start first
    for (std::size_t n = b.leaf;; n = ix.parent[n]) {
      path.push_back(n);
      if (n == 0) break;
    }
    BranchPath p;
    p.probability = b.probability;
    p.success = b.success;
    typename D::State x = policy_.start();
    p.states.assign(x.data(), x.data() + x.size());
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      const auto& node = policy_.node(*it);
      for (std::string& o : viz::observations_at(policy_, model, ix, *it))
        p.observations.push_back(std::move(o));
      if (!node.acts || std::next(it) == path.rend()) continue;
      for (std::uint32_t s = 0; s < node.steps; ++s) {
        x = dyn.step(x, node.u, policy_.dt());
        p.states.insert(p.states.end(), x.data(), x.data() + x.size());
        p.controls.insert(p.controls.end(), node.u.data(), node.u.data() + node.u.size());
      }
      p.steps += node.steps;
    }
    out.push_back(std::move(p));
  }
  return out;
}

/// A problem file's reading of acceptance is part of its scenario (`make_problem` applies it).
template <class P>
void apply_acceptance(P&, const Scenario&) {}
using cli::apply_acceptance;

/// `problem` behind the interface.
template <class D, class M>
std::shared_ptr<const AnyProblem> erase(Problem<D, M> problem, ProblemSource source) {
  problem.validate();
  // Shared: the solvers and policies made for it keep it alive.
  return std::make_shared<const TypedProblem<D, M>>(std::move(problem), std::move(source));
}

}  // namespace sabpi::solvers
