// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// MCTS with progressive widening (Couëtoux et al., "Continuous upper confidence trees",
/// LION 2011; the double progressive widening of Sunberg and Kochenderfer's POMCPOW without
/// the observation widening, since observations here are finite) on the same belief tree:
/// the baseline of docs/baselines.md.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/problem/problem.hpp"
#include "sabpi/random/rng.hpp"
#include "sabpi/sampler/uniform_sampler.hpp"
#include "sabpi/solver/belief_tree.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace sabpi {

/// How a rollout picks its controls.
enum class MctsRollout {
  uniform,  ///< a fresh uniform (u, t) every step: a random walk
  sticky,   ///< keeps its previous u with probability 3/4 (a fresh t each step): a control
            ///< lasts 4 steps on average, so a rollout turns less than a random walk
};

/// Which action the returned policy takes at a node.
enum class MctsFinal {
  mean,    ///< the highest mean reward
  visits,  ///< the most visited (ties: the higher mean), robust against lucky single visits
};

/// MCTS-PW's knobs; the defaults are those of the sweep in docs/baselines.md.
struct MctsParams {
  /// Progressive widening: a node visited N times may hold k_a (N + 1)^alpha_a actions. With
  /// (1, 0.1) that is 2 once N >= 1, 3 once N >= 1024, 4 once N >= 59049: the tree grows
  /// deep, which tasks of tens of seconds of motion need.
  double k_a = 1;
  double alpha_a = 0.1;
  double c = 1.0;  ///< UCT exploration constant, in units of the observed reward range
  /// Scale c by the range of the rewards seen so far (1 until two differ).
  bool normalise_c = true;
  /// Controls of a rollout after a new action, each of a random duration up to t_prop
  /// (50: about 25 s of motion with the default t_prop of 1 s).
  std::uint32_t rollout_depth = 50;
  MctsRollout rollout = MctsRollout::uniform;
  MctsFinal final_action = MctsFinal::mean;
  std::size_t simulations = 1000;  ///< simulations per iteration (SolverParams::k is unused)

  void validate() const {
    detail::require(std::isfinite(k_a) && k_a > 0, "mcts.k_a", k_a, "must be > 0");
    detail::require(std::isfinite(alpha_a) && alpha_a >= 0 && alpha_a <= 1, "mcts.alpha_a", alpha_a,
                    "must lie in [0, 1]");
    detail::require(std::isfinite(c) && c >= 0, "mcts.c", c, "must be finite and >= 0");
    detail::require(simulations > 0, "mcts.simulations", simulations, "must be at least 1");
  }
};

/// \brief UCT over sampled (u, t) actions with progressive widening and random rollouts;
/// reward = accepted mass at the end of a simulation. Its value estimates are not sound,
/// so `value()` is the exact success probability of its greedy policy (highest mean reward
/// at every node, every outcome; an outcome never expanded stops there), as docs/baselines.md
/// prescribes for every algorithm.
template <Dynamics D, BeliefModel M, class S = UniformSampler<D>>
requires Sampler<S, D>
class MctsPw {
 public:
  using State = typename D::State;
  using Control = typename D::Control;
  using Tree = AndOrTree<BeliefNode<State>, ControlAction<Control>, ExpectationBackup>;
  using PolicyType = Policy<State, Control>;
  using ProgressCallback = std::function<void(const Progress&)>;

  MctsPw(Problem<D, M> problem, SolverParams params = {}, MctsParams mcts = {})
      : problem_(std::move(problem)),
        params_((params.validate(), params)),
        mcts_((mcts.validate(), mcts)),
        sampler_(problem_.dynamics, problem_.sample_lower, problem_.sample_upper),
        rng_(params.seed) {
    problem_.validate();
    // One tree on one thread: a thread or tree count it would ignore is an error, not a default.
    if (params_.resolved_threads() != 1)
      throw ValidationError("params.threads", detail::to_text(params_.threads),
                            "MCTS-PW runs on one thread; use 1");
    if (params_.trees > 1)
      throw ValidationError("params.trees", detail::to_text(params_.trees),
                            "MCTS-PW grows one tree; use 1 (or 0)");
    reset();
  }

  void reset() {
    tree_.clear();
    reward_sum_.clear();
    reward_low_ = std::numeric_limits<double>::infinity();
    reward_high_ = -std::numeric_limits<double>::infinity();
    depth_ = 0;
    problem_.model.clear_beliefs();
    rng_.reseed(params_.seed);
    stats_ = {};
    const State& x0 = problem_.start;
    const BeliefId b0 = problem_.model.initial_belief(x0);
    tree_.add_root({x0, b0}, {problem_.model.accepted_mass(b0), 0.0});
    value_ = problem_.model.accepted_mass(b0);
  }

  SolveResult solve(const Limits& limits = {}, const ProgressCallback& progress = {}) {
    limits.validate();
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const auto deadline = deadline_of(limits, start);
    StopReason reason = StopReason::iterations;
    for (std::uint64_t done = 0;; ++done) {
      if (const auto r =
              limit_reached(limits, done, value_, tree_.num_nodes(), memory_bytes(), deadline)) {
        reason = *r;
        break;
      }
      for (std::size_t j = 0; j < mcts_.simulations; ++j) {
        simulate();
        if ((j & 31U) == 31U && std::chrono::steady_clock::now() >= deadline) break;
        if (tree_.num_nodes() >= limits.max_nodes) break;
      }
      ++stats_.iterations;
      value_ = policy().value();
      if (progress) progress({stats_.iterations, tree_.num_nodes(), value_, elapsed()});
    }
    return {value_, reason, elapsed(), statistics()};
  }

  double value() const { return value_; }

  PolicyType policy() const {
    return extract_policy(tree_, problem_.model, problem_.start, params_.dt,
                          [this](NodeId n) { return greedy(n); });
  }

  Statistics statistics() const {
    Statistics s = stats_;
    s.nodes = tree_.num_nodes();
    s.actions = tree_.num_actions();
    s.beliefs = problem_.model.num_beliefs();
    s.bytes = memory_bytes();
    return s;
  }
  std::size_t memory_bytes() const {
    return tree_.memory_bytes() + problem_.model.memory_bytes() +
           reward_sum_.capacity() * sizeof(double);
  }
  const Tree& tree() const { return tree_; }
  const Problem<D, M>& problem() const { return problem_; }
  const MctsParams& mcts_params() const { return mcts_; }
  /// The most actions on one path from the root so far.
  std::uint32_t max_depth() const { return depth_; }

 private:
  bool resolved(BeliefId b) const {
    return problem_.model.accepted_mass(b) + problem_.model.trapped_mass(b) >= 1.0 - 1e-12;
  }

  double mean(ActionId a) const {
    const auto n = tree_.action(a).visits;
    return n > 0 ? reward_sum_[a] / n : 0.0;
  }

  ActionId greedy(NodeId n) const {
    if (resolved(tree_.node(n).data.belief)) return no_id;
    ActionId best = no_id;
    const auto better = [&](ActionId a, ActionId b) {
      if (mcts_.final_action == MctsFinal::visits &&
          tree_.action(a).visits != tree_.action(b).visits)
        return tree_.action(a).visits > tree_.action(b).visits;
      return mean(a) > mean(b);
    };
    for (ActionId a = tree_.node(n).first_action; a != no_id; a = tree_.action(a).next_sibling)
      if (tree_.action(a).visits > 0 && (best == no_id || better(a, best))) best = a;
    return best;
  }

  NodeId sample_child(ActionId a) {
    const auto [first, last] = tree_.children(a);
    double u = rng_.uniform01();
    for (NodeId c = first; c + 1 < last; ++c) {
      u -= tree_.weight(c);
      if (u < 0) return c;
    }
    return last - 1;
  }

  /// A new action at n from a sampled (u, t); no_id if the propagation was discarded.
  ActionId widen(NodeId n) {
    const Control u = sampler_.sample_control(rng_);
    const std::uint32_t max_steps =
        steps_for(sampler_.sample_duration(rng_, params_.t_prop), params_.dt);
    const BeliefNode<State> from = tree_.node(n).data;
    auto& model = problem_.model;
    const auto [x, occupancy, observations, steps, from_occupancy] =
        propagate(problem_.dynamics, model, from, u, max_steps, params_.dt, stats_);
    if (steps == 0) return no_id;
    ++stats_.expansions;
    BeliefId b = from.belief;
    if (occupancy != from_occupancy) b = model.after_letter(b, occupancy);
    const ActionId a = tree_.add_action(n, {u, steps});
    reward_sum_.push_back(0.0);
    if (observations != 0) {
      model.after_observations(b, observations, outcomes_);
      for (const auto& o : outcomes_)
        tree_.add_outcome(a, {x, o.belief}, o.probability, {model.accepted_mass(o.belief), 0.0},
                          o.code | observed_bit);
    } else {
      tree_.add_outcome(a, {x, b}, 1.0, {model.accepted_mass(b), 0.0});
    }
    return a;
  }

  /// Random controls from a node's discrete state, outcomes sampled by probability.
  double rollout(BeliefNode<State> at) {
    auto& model = problem_.model;
    Control u{};
    for (std::uint32_t d = 0; d < mcts_.rollout_depth && !resolved(at.belief); ++d) {
      if (d == 0 || mcts_.rollout == MctsRollout::uniform || rng_.uniform01() >= 0.75)
        u = sampler_.sample_control(rng_);
      const std::uint32_t max_steps =
          steps_for(sampler_.sample_duration(rng_, params_.t_prop), params_.dt);
      const auto [x, occupancy, observations, steps, from_occupancy] =
          propagate(problem_.dynamics, model, at, u, max_steps, params_.dt, stats_);
      if (steps == 0) continue;
      BeliefId b = at.belief;
      if (occupancy != from_occupancy) b = model.after_letter(b, occupancy);
      if (observations != 0) {
        model.after_observations(b, observations, outcomes_);
        double r = rng_.uniform01();
        b = outcomes_.back().belief;
        for (const auto& o : outcomes_) {
          r -= o.probability;
          if (r < 0) {
            b = o.belief;
            break;
          }
        }
      }
      at = {x, b};
    }
    return model.accepted_mass(at.belief);
  }

  /// One simulation: UCT descent with progressive widening, one new action, a rollout,
  /// and the reward backed up along the path.
  void simulate() {
    path_.clear();
    NodeId n = 0;
    double reward = 0;
    for (;;) {
      const auto& node = tree_.node(n);
      if (resolved(node.data.belief)) {
        reward = problem_.model.accepted_mass(node.data.belief);
        break;
      }
      std::uint32_t actions = 0;
      for (ActionId a = node.first_action; a != no_id; a = tree_.action(a).next_sibling) ++actions;
      const double allowed = mcts_.k_a * std::pow(node.visits + 1.0, mcts_.alpha_a);
      if (actions < allowed || actions == 0) {
        const ActionId a = widen(n);
        if (a == no_id) {
          reward = rollout(tree_.node(n).data);
          break;
        }
        path_.push_back({n, a});
        reward = rollout(tree_.node(sample_child(a)).data);
        break;
      }
      const double log_n = std::log(node.visits + 1.0);
      // Rewards are accepted masses; where all seen so far lie in a narrow band, an unscaled c
      // would drown the differences between the means.
      const double c =
          mcts_.c *
          (mcts_.normalise_c && reward_high_ > reward_low_ ? reward_high_ - reward_low_ : 1.0);
      ActionId best = no_id;
      double best_score = -std::numeric_limits<double>::infinity();
      for (ActionId a = node.first_action; a != no_id; a = tree_.action(a).next_sibling) {
        const auto visits = tree_.action(a).visits;
        const double score = visits == 0 ? std::numeric_limits<double>::infinity()
                                         : mean(a) + c * std::sqrt(log_n / visits);
        if (score > best_score) {
          best_score = score;
          best = a;
        }
      }
      path_.push_back({n, best});
      n = sample_child(best);
    }
    reward_low_ = std::min(reward_low_, reward);
    reward_high_ = std::max(reward_high_, reward);
    depth_ = std::max(depth_, static_cast<std::uint32_t>(path_.size()));
    ++tree_.node(0).visits;
    for (const auto& [node, action] : path_) {
      if (node != 0) ++tree_.node(node).visits;
      ++tree_.action(action).visits;
      reward_sum_[action] += reward;
    }
  }

  struct Step {
    NodeId node;
    ActionId action;
  };

  Problem<D, M> problem_;
  SolverParams params_;
  MctsParams mcts_;
  S sampler_;
  Rng rng_;
  Tree tree_;
  std::vector<double> reward_sum_;  ///< per action: sum of the rewards backed up through it
  double reward_low_ = 0, reward_high_ = 0;  ///< the range of the rewards seen so far
  std::uint32_t depth_ = 0;
  Statistics stats_;
  std::vector<Step> path_;
  std::vector<ObservationOutcome> outcomes_;
  double value_ = 0;
};

}  // namespace sabpi
