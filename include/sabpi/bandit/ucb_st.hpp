#pragma once
/// \file
/// UCB for Strategy (policy-subtree) selection: Ho, Sunberg and Lahijanian, "Sampling-based
/// reactive synthesis for nondeterministic hybrid systems" (SaBRS), Alg. 2 of the SaBPI
/// paper. Each OR node is a multi-armed bandit over its actions; an action's arm value is
/// its exact Q-value.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sabpi/tree/and_or_tree.hpp"

namespace sabpi {

/// \brief Selects a policy subtree of an AND/OR tree by UCB1 at every OR node.
///
/// From the root: N(n) += 1; if n has actions, pick argmax Q(n, a) + c sqrt(2 ln N(n) /
/// N(n, a)) (an action never selected goes first, the newest first among those; equal
/// scores go to the better tie-breaker of Q), N(n, a) += 1, and recurse into every outcome
/// of that action. With c = 0 it follows the greedy
/// (current best) policy. Works on any tree with `AndOrTree`'s node and action fields.
class UcbSt {
 public:
  /// Appends the nodes of the selected subtree to `out` (root first, depth-first) and
  /// returns their number. Iterative: trees can be far deeper than the call stack.
  template <class Tree>
  std::size_t select(Tree& tree, NodeId root, double c, std::vector<NodeId>& out) {
    const std::size_t before = out.size();
    stack_.clear();
    stack_.push_back(root);
    while (!stack_.empty()) {
      const NodeId n = stack_.back();
      stack_.pop_back();
      out.push_back(n);
      auto& node = tree.node(n);
      ++node.visits;
      const ActionId a = choose(tree, n, c);
      if (a == no_id) continue;
      ++tree.action(a).visits;
      const auto [first, last] = tree.children(a);
      for (NodeId child = last; child-- > first;) stack_.push_back(child);
    }
    return out.size() - before;
  }

  /// The action UCB1 picks at node n (no_id for a leaf). Does not change counts.
  template <class Tree>
  static ActionId choose(const Tree& tree, NodeId n, double c) {
    const auto& node = tree.node(n);
    if (node.first_action == no_id) return no_id;
    const double log_n = std::log(static_cast<double>(node.visits > 0 ? node.visits : 1));
    ActionId best = no_id;
    Score best_score{-std::numeric_limits<double>::infinity(), 0};
    for (ActionId a = node.first_action; a != no_id; a = tree.action(a).next_sibling) {
      const auto& act = tree.action(a);
      if (act.visits == 0) {
        if (c > 0) return a;  // untried arms first
        // with c = 0 the choice is purely greedy: untried arms compete by their Q
      }
      const double bonus =
          (c > 0 && act.visits > 0) ? c * std::sqrt(2.0 * log_n / act.visits) : 0.0;
      const Score score{act.q.value + bonus, act.q.tie};
      if (best == no_id || score.beats(best_score)) {
        best_score = score;
        best = a;
      }
    }
    return best;
  }

 private:
  std::vector<NodeId> stack_;
};

}  // namespace sabpi
