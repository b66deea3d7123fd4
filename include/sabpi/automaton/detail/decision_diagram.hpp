// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Multi-terminal decision diagrams over the bits of a letter: the symbolic transition function
/// of an `ExplicitDfa`. A node tests one bit; a leaf holds a value (a state). With a fixed
/// variable order (bit 0 first) and the unique table, equal functions get equal references,
/// which is what minimisation compares.

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <sabpi/concepts/concepts.hpp>

namespace sabpi::detail {

/// A reference to a node (high bit clear) or a leaf (high bit set, the value in the low bits).
using DdRef = std::uint32_t;
inline constexpr DdRef dd_leaf_bit = 0x80000000u;

constexpr bool dd_is_leaf(DdRef r) noexcept {
  return (r & dd_leaf_bit) != 0;
}
constexpr DdRef dd_leaf(std::uint32_t value) noexcept {
  return value | dd_leaf_bit;
}
constexpr std::uint32_t dd_value(DdRef r) noexcept {
  return r & ~dd_leaf_bit;
}

struct DdNode {
  std::uint32_t var;  // the letter bit tested
  DdRef lo;           // bit clear
  DdRef hi;           // bit set
};

/// A hash-consed store of decision-diagram nodes. Invariant: every node's children test
/// strictly larger bits (or are leaves), and no node has `lo == hi`.
class DdTable {
 public:
  DdRef make(std::uint32_t var, DdRef lo, DdRef hi) {
    if (lo == hi) return lo;
    const Key key{var, lo, hi};
    auto [it, inserted] = unique_.try_emplace(key, static_cast<DdRef>(nodes_.size()));
    if (inserted) nodes_.push_back(DdNode{var, lo, hi});
    return it->second;
  }

  const DdNode& node(DdRef r) const noexcept { return nodes_[r]; }
  std::size_t size() const noexcept { return nodes_.size(); }
  const std::vector<DdNode>& nodes() const noexcept { return nodes_; }

  /// The leaf value that `letter` reaches from `r`.
  std::uint32_t eval(DdRef r, Letter letter) const noexcept {
    while (!dd_is_leaf(r)) {
      const DdNode& n = nodes_[r];
      r = ((letter >> n.var) & 1u) != 0 ? n.hi : n.lo;
    }
    return dd_value(r);
  }

  void clear() {
    nodes_.clear();
    unique_.clear();
  }

 private:
  struct Key {
    std::uint32_t var;
    DdRef lo;
    DdRef hi;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      std::uint64_t h = (std::uint64_t{k.lo} << 32 | k.hi) * 0x9E3779B97F4A7C15ull;
      h ^= (h >> 29) + k.var * 0xBF58476D1CE4E5B9ull;
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };

  std::vector<DdNode> nodes_;
  std::unordered_map<Key, DdRef, KeyHash> unique_;
};

/// `r` (a diagram of `in`) with every leaf value v replaced by `map[v]`, built in `out`.
/// `memo` has one entry per node of `in`, all `dd_no_ref` at first; it may be shared between
/// calls with the same `in`, `map` and `out`. Recursion depth is the number of letter bits.
inline constexpr DdRef dd_no_ref = 0xFFFFFFFFu;
inline DdRef dd_relabel(const DdTable& in, DdRef r, const std::vector<std::uint32_t>& map,
                        DdTable& out, std::vector<DdRef>& memo) {
  if (dd_is_leaf(r)) return dd_leaf(map[dd_value(r)]);
  if (memo[r] != dd_no_ref) return memo[r];
  const DdNode node = in.node(r);
  const DdRef lo = dd_relabel(in, node.lo, map, out, memo);
  const DdRef hi = dd_relabel(in, node.hi, map, out, memo);
  return memo[r] = out.make(node.var, lo, hi);
}

/// Walks diagrams of one table to their leaves, visiting each inner node at most once per
/// round: a node's leaves are reported the first time the round reaches it. A leaf value may be
/// reported more than once (from different nodes); callers keep their own leaf marks.
class DdLeafWalk {
 public:
  explicit DdLeafWalk(const DdTable& table) : table_(table), visited_(table.size(), 0) {}

  /// Forget the nodes visited so far.
  void next_round() noexcept { ++round_; }

  /// Calls `on_leaf(value)` for the leaves below `root` not reached earlier this round.
  template <class OnLeaf>
  void for_each_leaf(DdRef root, OnLeaf&& on_leaf) {
    stack_.assign(1, root);
    while (!stack_.empty()) {
      const DdRef r = stack_.back();
      stack_.pop_back();
      if (dd_is_leaf(r)) {
        on_leaf(dd_value(r));
        continue;
      }
      if (visited_[r] == round_) continue;
      visited_[r] = round_;
      const DdNode& node = table_.node(r);
      stack_.push_back(node.hi);
      stack_.push_back(node.lo);
    }
  }

 private:
  const DdTable& table_;
  std::vector<std::uint32_t> visited_;
  std::uint32_t round_ = 1;
  std::vector<DdRef> stack_;
};

/// `preds[t]`: the states with a transition to state t (each once, in increasing order), for
/// the transition diagrams `roots` (leaf values are states) of `table`.
inline std::vector<std::vector<std::uint32_t>> dd_predecessors(const DdTable& table,
                                                               const std::vector<DdRef>& roots) {
  const std::size_t n = roots.size();
  std::vector<std::vector<std::uint32_t>> preds(n);
  std::vector<std::uint32_t> last_from(n, 0);  // 1 + the last state found to reach t
  DdLeafWalk walk(table);
  for (std::uint32_t q = 0; q < n; ++q, walk.next_round()) {
    walk.for_each_leaf(roots[q], [&](std::uint32_t t) {
      if (last_from[t] == q + 1) return;
      last_from[t] = q + 1;
      preds[t].push_back(q);
    });
  }
  return preds;
}

}  // namespace sabpi::detail
