// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A generic AND/OR tree with exact value backups. It knows nothing of planning: OR nodes
/// choose among actions, an action (AND node) leads to weighted outcome children, and a
/// backup rule folds the children's values into the action's Q-value.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "sabpi/tree/chunked_vector.hpp"

namespace sabpi {

using NodeId = std::uint32_t;
using ActionId = std::uint32_t;
/// "No node" / "no action".
inline constexpr std::uint32_t no_id = std::numeric_limits<std::uint32_t>::max();

/// A node or action value with a tie-breaker: ordered by `value`, then by `tie` (both
/// higher is better). The tie-breaker never changes which value is reported, only which of
/// several equally valued actions counts as best (e.g. the one making more task progress).
struct Score {
  double value = 0;
  double tie = 0;

  friend bool operator==(const Score&, const Score&) = default;
  /// Strictly better in the lexicographic order.
  bool beats(const Score& o) const { return value > o.value || (value == o.value && tie > o.tie); }
};

/// Q(a) = sum_i w_i V(child_i), on both parts: the exact expectation (SaBPI, RRT baseline).
struct ExpectationBackup {
  static constexpr Score start{0.0, 0.0};
  static Score fold(const Score& acc, double weight, const Score& child) {
    return {acc.value + weight * child.value, acc.tie + weight * child.tie};
  }
};

/// Q(a) = min_i V(child_i) in the lexicographic order, weights ignored: the worst case over
/// outcomes (SaBRS).
struct WorstCaseBackup {
  static constexpr Score start{std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::infinity()};
  static Score fold(const Score& acc, double, const Score& child) {
    return acc.beats(child) ? child : acc;
  }
};

/// Whether an `AndOrTree` stores each node's terminal value for later (see `AndOrTree`).
enum class TerminalStorage { keep, drop };

/// \brief An AND/OR tree over node payloads `NodeData` and action payloads `ActionData`.
///
/// V(n) = max(terminal(n), max_a Q(a)) and Q(a) = Backup over a's children, in the order of
/// `Score`. Values are kept exact by `backup` after each action is complete. An action's children
/// are stored contiguously: add them right after `add_action`, before any other node (so the
/// next action's first child ends the range). Visit counts (N(n), N(n, a)) are kept for bandit
/// selection (`UcbSt`).
///
/// Nodes and actions live in chunks (`ChunkedVector`): adding one never copies the others,
/// so no single addition stalls for the size of the tree, and references to nodes stay valid.
///
/// An outcome has a weight (its probability given the action) and a label (which of the
/// action's outcomes it is, for a planner the observation's outcome code; 0 by default).
///
/// Q(a) is not stored: `q(a)` folds a's children when asked, and gives exactly what a stored
/// copy would hold after `backup` (the fold is the same, in the same order). An outcome's
/// weight and label are stored only when they differ from 1 and 0 (most actions of a planner
/// have one outcome, of weight 1, and observe nothing), in a sorted side array flagged by one
/// bit per node: 16 bytes an action and 12 a node less, a fifth of a planner's tree.
///
/// The terminal value is only needed again when the best action of a node gets worse, which
/// never happens when nodes only gain actions and the backup is monotone (expectation, worst
/// case): a planner that never lowers a value may pass `TerminalStorage::drop` and save 16
/// bytes per node. Then `recompute` chooses among the actions alone, and the value stays that
/// of the policy the tree describes (follow `best`), so it is still exact.
template <class NodeData, class ActionData, class Backup = ExpectationBackup,
          TerminalStorage Terminals = TerminalStorage::keep>
class AndOrTree {
  /// The terminal value's storage when dropped: takes a `Score` and keeps nothing.
  struct NoTerminal {
    NoTerminal() = default;
    constexpr NoTerminal(const Score&) {}  // NOLINT: converts, so that nodes initialise alike
  };

 public:
  static constexpr bool keeps_terminals = Terminals == TerminalStorage::keep;

  struct Node {
    NodeData data;
    /// Value if the policy stops here (nothing when terminals are dropped).
    [[no_unique_address]] std::conditional_t<keeps_terminals, Score, NoTerminal> terminal;
    Score value;            ///< V(n)
    ActionId parent;        ///< the action this node is an outcome of (no_id at the root)
    ActionId first_action;  ///< head of this node's action list (newest first)
    ActionId best;          ///< argmax action, or no_id when stopping is best
    std::uint32_t visits;   ///< N(n)
  };

  struct Action {
    ActionData data;
    NodeId parent;
    NodeId first_child;  ///< the children are [first_child, the next action's first_child)
    ActionId next_sibling;
    std::uint32_t visits;  ///< N(n, a)
  };

  void clear() {
    nodes_.clear();
    actions_.clear();
    tagged_.clear();
    outcomes_.clear();
  }
  void reserve(std::size_t nodes, std::size_t actions) {
    nodes_.reserve(nodes);
    actions_.reserve(actions);
  }

  /// Adds the root (the tree must be empty); its value starts at `terminal`.
  NodeId add_root(NodeData data, Score terminal) {
    nodes_.push_back({std::move(data), terminal, terminal, no_id, no_id, no_id, 0});
    tagged_.push_back(false);
    return 0;
  }

  /// Adds an action at node `n` with no outcomes yet.
  ActionId add_action(NodeId n, ActionData data) {
    const auto a = static_cast<ActionId>(actions_.size());
    actions_.push_back(
        {std::move(data), n, static_cast<NodeId>(nodes_.size()), nodes_[n].first_action, 0});
    nodes_[n].first_action = a;
    return a;
  }

  /// Adds an outcome of the newest action `a` reached with probability `weight`, labelled
  /// `label`.
  NodeId add_outcome(ActionId a, NodeData data, double weight, Score terminal,
                     std::uint32_t label = 0) {
    const auto id = static_cast<NodeId>(nodes_.size());
    if (a + 1 != actions_.size())
      throw std::logic_error("AndOrTree::add_outcome: outcomes must follow their action");
    nodes_.push_back({std::move(data), terminal, terminal, a, no_id, no_id, 0});
    const bool stored = weight != 1.0 || label != 0;
    tagged_.push_back(stored);
    if (stored) outcomes_.push_back({id, label, weight});  // ids only grow: stays sorted
    return id;
  }

  /// The probability of reaching node n from its action (1 at the root).
  double weight(NodeId n) const { return tagged_[n] ? stored(n).weight : 1.0; }

  /// The label node n was added with (0 at the root).
  std::uint32_t label(NodeId n) const { return tagged_[n] ? stored(n).label : 0; }

  /// Q(a): a's children folded by the backup rule (`Backup::start` before its outcomes).
  Score q(ActionId a) const {
    Score q = Backup::start;
    for (auto [c, end] = children(a); c < end; ++c) q = Backup::fold(q, weight(c), nodes_[c].value);
    return q;
  }

  /// Recomputes Q(a) and the values on the path to the root. Values only change where they
  /// must: the walk stops at the first node whose value and best action are unchanged.
  void backup(ActionId a) {
    while (a != no_id) {
      const Action& act = actions_[a];
      const Score q = this->q(a);
      Node& n = nodes_[act.parent];
      const Score old_value = n.value;
      const ActionId old_best = n.best;
      if (q.beats(n.value)) {
        n.value = q;
        n.best = a;
      } else if (n.best == a && n.value.beats(q)) {
        recompute(act.parent);  // the best action got worse: only possible for user trees
      }
      if (n.value == old_value && n.best == old_best) return;
      a = n.parent;
    }
  }

  std::size_t num_nodes() const { return nodes_.size(); }
  std::size_t num_actions() const { return actions_.size(); }
  const Node& node(NodeId n) const { return nodes_[n]; }
  Node& node(NodeId n) { return nodes_[n]; }
  const Action& action(ActionId a) const { return actions_[a]; }
  Action& action(ActionId a) { return actions_[a]; }
  /// V(n) without its tie-breaker.
  double value(NodeId n) const { return nodes_[n].value.value; }

  /// The children of action a, as a contiguous id range [first, first + count).
  std::pair<NodeId, NodeId> children(ActionId a) const {
    const NodeId end =
        a + 1 < actions_.size() ? actions_[a + 1].first_child : static_cast<NodeId>(nodes_.size());
    return {actions_[a].first_child, end};
  }

  std::size_t memory_bytes() const {
    return nodes_.memory_bytes() + actions_.memory_bytes() + tagged_.capacity() / 8 +
           outcomes_.capacity() * sizeof(StoredOutcome);
  }

 private:
  /// An outcome's weight and label, where either is not the default.
  struct StoredOutcome {
    NodeId node;
    std::uint32_t label;
    double weight;
  };

  const StoredOutcome& stored(NodeId n) const {
    return *std::lower_bound(outcomes_.begin(), outcomes_.end(), n,
                             [](const StoredOutcome& o, NodeId id) { return o.node < id; });
  }

  void recompute(NodeId id) {
    Node& n = nodes_[id];
    if constexpr (keeps_terminals) {
      n.value = n.terminal;
      n.best = no_id;
    } else {
      n.value =
          Score{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    }
    for (ActionId a = n.first_action; a != no_id; a = actions_[a].next_sibling)
      if (const Score q = this->q(a); q.beats(n.value)) {
        n.value = q;
        n.best = a;
      }
  }

  ChunkedVector<Node> nodes_;
  ChunkedVector<Action> actions_;
  std::vector<bool> tagged_;             ///< per node: in `outcomes_` (weight or label set)
  std::vector<StoredOutcome> outcomes_;  ///< by node id
};

}  // namespace sabpi
