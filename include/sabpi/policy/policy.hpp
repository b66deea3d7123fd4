// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The result of planning: an observation-feedback motion policy, as a tree of
/// piecewise-constant controls (u, t) with one branch per observation outcome.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/concepts/concepts.hpp"

namespace sabpi {

/// \brief A policy tree, independent of the solver that produced it.
///
/// Node 0 is the start. A node either stops (no control: the task holds there with the
/// belief's accepted mass) or applies control `u` for `steps` integration steps of `dt`,
/// after which the observations taken (if any) pick the child whose `outcome` code they
/// produce; with no observation there is exactly one child. `value()` is recomputed
/// exactly from the leaves, V(n) = accepted(n) at a stop, else sum of P(child) V(child).
template <class State, class Control>
class Policy {
 public:
  struct Node {
    State x;                    ///< planned state on arrival (for drawing; not executed)
    double probability = 1;     ///< P(this outcome | parent's action)
    double accepted = 0;        ///< belief mass on accepting automaton states
    double trapped = 0;         ///< belief mass on trap states
    std::uint64_t memory = 0;   ///< observation regions visited
    bool observed = false;      ///< observations were taken on arrival here ...
    std::uint32_t outcome = 0;  ///< ... with this outcome code
    std::uint32_t belief_offset = 0, belief_count = 0;  ///< into beliefs()
    bool acts = false;                                  ///< false: stop here
    Control u;                                          ///< the control held ...
    std::uint32_t steps = 0;                            ///< ... for steps * dt seconds
    std::uint32_t first_child = 0, num_children = 0;
  };

  Policy() = default;
  Policy(State start, double dt) : start_(start), dt_(dt) {}

  const State& start() const { return start_; }
  double dt() const { return dt_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  std::vector<Node>& nodes() { return nodes_; }
  const Node& node(std::size_t i) const { return nodes_[i]; }
  std::size_t size() const { return nodes_.size(); }
  /// The belief entries of node i: P(e) and q(e) on its support.
  std::span<const BeliefEntry> belief(std::size_t i) const {
    return {beliefs_.data() + nodes_[i].belief_offset, nodes_[i].belief_count};
  }
  std::vector<BeliefEntry>& beliefs() { return beliefs_; }

  /// The exact success probability of executing this policy under the model.
  double value() const { return nodes_.empty() ? 0.0 : value_of(0); }
  double value_of(std::size_t root) const {
    // Children always follow their parent, so one reverse sweep computes every value.
    values_.assign(nodes_.size(), 0.0);
    for (std::size_t i = nodes_.size(); i-- > root;) {
      const Node& n = nodes_[i];
      if (!n.acts) {
        values_[i] = n.accepted;
        continue;
      }
      double v = 0;
      for (std::uint32_t c = n.first_child; c < n.first_child + n.num_children; ++c)
        v += nodes_[c].probability * values_[c];
      values_[i] = v;
    }
    return values_[root];
  }

  /// Number of nodes where the policy branches on an observation.
  std::size_t num_branch_points() const {
    std::size_t k = 0;
    for (const auto& n : nodes_) k += n.num_children > 1;
    return k;
  }

 private:
  State start_;
  double dt_ = 0;
  std::vector<Node> nodes_;
  std::vector<BeliefEntry> beliefs_;
  mutable std::vector<double> values_;
};

/// \brief Runs a policy from observations alone: which control now, which branch next.
template <class State, class Control>
class PolicyExecutor {
 public:
  explicit PolicyExecutor(const Policy<State, Control>& policy) : policy_(&policy) {}

  bool done() const { return !policy_->node(node_).acts; }
  std::size_t node() const { return node_; }
  const Control& control() const { return policy_->node(node_).u; }
  std::uint32_t steps() const { return policy_->node(node_).steps; }
  double duration() const { return steps() * policy_->dt(); }

  using Node = typename Policy<State, Control>::Node;

  /// After the current control: `observed` says whether observations were taken and
  /// `outcome` is their code. False when the policy has no such branch (the model and the
  /// execution disagree), and the executor stays where it is.
  bool advance(bool observed, std::uint32_t outcome) {
    const auto& n = policy_->node(node_);
    for (std::uint32_t c = n.first_child; c < n.first_child + n.num_children; ++c) {
      const Node& child = policy_->node(c);
      const bool match = child.observed == observed && (!observed || child.outcome == outcome);
      if (match) {
        node_ = c;
        return true;
      }
    }
    return false;
  }

 private:
  const Policy<State, Control>* policy_;
  std::size_t node_ = 0;
};

}  // namespace sabpi
