// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// UCB for Strategy (policy-subtree) selection: Ho, Sunberg and Lahijanian, "Sampling-based
/// reactive synthesis for nondeterministic hybrid systems" (SaBRS), Alg. 2 of the SaBPI
/// paper. Each OR node is a multi-armed bandit over its actions; an action's arm value is
/// its exact Q-value (`tree.q(a)`).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "sabpi/tree/and_or_tree.hpp"

namespace sabpi {

/// \brief Selects a policy subtree of an AND/OR tree by UCB1 at every OR node.
///
/// From the root: N(n) += 1; if n has actions, pick argmax Q(n, a) + c sqrt(2 ln N(n) /
/// N(n, a)) (an action never selected goes first, the newest first among those; equal
/// scores go to the better tie-breaker of Q), N(n, a) += 1, and recurse into every outcome
/// of that action. With c = 0 it follows the greedy
/// (current best) policy. Works on any tree with `AndOrTree`'s node and action fields and its
/// `q(a)`.
///
/// `select` keeps, for each node with many actions, the ids of its actions in an array of
/// its own, so that scoring them reads independent addresses instead of following the
/// `next_sibling` chain, one dependent cache miss per action (a node can hold 10^4 actions
/// at 10^6 nodes). It visits the actions in the same order and computes the same scores as
/// `choose`, so it makes the same choices. The array is brought up to date from the head of
/// the node's list, where new actions go; actions are never removed. Call `clear()` when the
/// tree is cleared or replaced (a tree with fewer actions than before clears it by itself).
class UcbSt {
 public:
  /// Appends the nodes of the selected subtree to `out` (root first, depth-first) and
  /// returns their number. Iterative: trees can be far deeper than the call stack.
  template <class Tree>
  std::size_t select(Tree& tree, NodeId root, double c, std::vector<NodeId>& out) {
    if (tree.num_actions() < actions_seen_) clear();  // a new tree
    actions_seen_ = tree.num_actions();
    const std::size_t before = out.size();
    stack_.clear();
    stack_.push_back(root);
    while (!stack_.empty()) {
      const NodeId n = stack_.back();
      stack_.pop_back();
      out.push_back(n);
      auto& node = tree.node(n);
      ++node.visits;
      const ActionId a = choose_cached(tree, n, c);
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
    Chooser<Tree> pick(tree, node, c);
    for (ActionId a = node.first_action; a != no_id; a = tree.action(a).next_sibling)
      if (pick.consider(a)) break;
    return pick.best;
  }

  /// Forgets the cached action arrays.
  void clear() {
    arms_.clear();
    array_bytes_ = 0;
    actions_seen_ = 0;
  }

  /// Bytes held by the cached action arrays (about, for the map's own nodes). O(1): a solver
  /// asks every iteration.
  std::size_t memory_bytes() const {
    constexpr std::size_t per_entry =
        sizeof(NodeId) + sizeof(std::vector<ActionId>) + 2 * sizeof(void*);
    return stack_.capacity() * sizeof(NodeId) + array_bytes_ + arms_.size() * per_entry +
           arms_.bucket_count() * sizeof(void*);
  }

 private:
  /// Nodes with fewer actions are walked along their list: an array would cost more memory
  /// than it saves time.
  static constexpr std::size_t min_cached_arms = 32;

  /// The UCB1 argmax, fed the actions in list order (newest first).
  template <class Tree>
  struct Chooser {
    Chooser(const Tree& t, const typename Tree::Node& node, double c_)
        : tree(t),
          c(c_),
          log_n(std::log(static_cast<double>(node.visits > 0 ? node.visits : 1))),
          bonus_once(c_ > 0 ? c_ * std::sqrt(2.0 * log_n / 1U) : 0.0) {}

    /// Scores action a; true when a decides the choice at once (untried, with c > 0).
    bool consider(ActionId a) {
      const auto& act = tree.action(a);
      if (act.visits == 0 && c > 0) {  // untried arms first
        best = a;
        return true;
      }
      // With c = 0 the choice is purely greedy: untried arms compete by their Q. Most arms
      // were pulled once (their creation): their bonus is computed once, the same value.
      const double bonus =
          (c > 0 && act.visits > 0)
              ? (act.visits == 1 ? bonus_once : c * std::sqrt(2.0 * log_n / act.visits))
              : 0.0;
      const Score q = tree.q(a);
      const Score score{q.value + bonus, q.tie};
      if (best == no_id || score.beats(best_score)) {
        best_score = score;
        best = a;
      }
      return false;
    }

    const Tree& tree;
    double c;
    double log_n;
    double bonus_once;
    ActionId best = no_id;
    Score best_score{-std::numeric_limits<double>::infinity(), 0};
  };

  /// `choose`, reading a busy node's actions from its array.
  template <class Tree>
  ActionId choose_cached(const Tree& tree, NodeId n, double c) {
    const auto& node = tree.node(n);
    if (node.first_action == no_id) return no_id;
    auto it = arms_.find(n);
    if (it == arms_.end()) {
      // Walk the list; a long one gets its array (oldest first, so new ids append).
      Chooser<Tree> pick(tree, node, c);
      std::size_t count = 0;
      ActionId a = node.first_action;
      for (; a != no_id; a = tree.action(a).next_sibling, ++count)
        if (pick.consider(a)) break;
      if (a == no_id && count >= min_cached_arms) {
        std::vector<ActionId>& ids = arms_[n];
        ids.reserve(count);
        for (ActionId b = node.first_action; b != no_id; b = tree.action(b).next_sibling)
          ids.push_back(b);
        std::reverse(ids.begin(), ids.end());
        array_bytes_ += ids.capacity() * sizeof(ActionId);
      }
      return pick.best;
    }
    std::vector<ActionId>& ids = it->second;
    // New actions sit at the head of the list, newer (larger ids) than every cached one.
    const std::size_t old_size = ids.size();
    const std::size_t old_capacity = ids.capacity();
    const ActionId newest_cached = ids.back();
    for (ActionId a = node.first_action; a != no_id && a > newest_cached;
         a = tree.action(a).next_sibling)
      ids.push_back(a);
    std::reverse(ids.begin() + static_cast<std::ptrdiff_t>(old_size), ids.end());
    array_bytes_ += (ids.capacity() - old_capacity) * sizeof(ActionId);
    Chooser<Tree> pick(tree, node, c);
    // Newest first, as the list; the prefetch distance hides the misses behind the scoring:
    // the action `ahead` places on, and the first child (whose value is Q) of the action
    // half as far on, which the first prefetch has brought in by then.
    constexpr std::size_t ahead = 8;
    const std::size_t m = ids.size();
    for (std::size_t i = m; i-- > 0;) {
#if defined(__GNUC__)
      if (i >= ahead) __builtin_prefetch(&tree.action(ids[i - ahead]));
      if (i >= ahead / 2)
        __builtin_prefetch(&tree.node(tree.action(ids[i - ahead / 2]).first_child));
#endif
      if (pick.consider(ids[i])) break;
    }
    return pick.best;
  }

  std::vector<NodeId> stack_;
  std::unordered_map<NodeId, std::vector<ActionId>> arms_;
  std::size_t array_bytes_ = 0;  ///< the arrays' capacities, in bytes
  std::size_t actions_seen_ = 0;
};

}  // namespace sabpi
