// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `SpatialIndex`: exact (or (1 + ε)-approximate) nearest neighbour under a generic metric, with
/// cheap inserts and a cheap rebuild, for the RRT-style Explore step (docs/semantics.md): the index
/// is rebuilt from the selected policy subtree every iteration, then takes k queries interleaved
/// with inserts.
///
/// Structure: the logarithmic method of Bentley and Saxe ("Decomposable searching problems I:
/// Static-to-dynamic transformation", J. Algorithms 1(4), 1980) over static k-d trees
/// (Bentley, "Multidimensional binary search trees used for associative searching", CACM
/// 18(9), 1975) with a tight bounding box per node, searched branch-and-bound with the
/// metric's `box_distance_bound`. See docs/spatial_index.md for the design and the figures.

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "sabpi/spatial/brute_force_index.hpp"
#include "sabpi/spatial/metric.hpp"
#include "sabpi/spatial/neighbor.hpp"

namespace sabpi {

/// A merge an index has prepared (`SpatialIndex::prepare_merge`): `run()` builds it aside, on
/// any thread, while the index answers queries; the index's `commit_merge` then puts it in place.
struct PreparedMerge {
  void* index;
  void (*build)(void*);
  std::size_t points;  ///< the points it rebuilds (to start the largest first)
  void run() const { build(index); }
};

/// Runtime knobs of `SpatialIndex` (designated initialisers: `{.leaf_size = 16}`).
struct SpatialIndexParams {
  /// A k-d node with at most this many points is a leaf, scanned linearly. At least 1.
  std::uint32_t leaf_size = 32;
  /// Inserted points wait in a linear buffer; when it holds this many they are merged into the
  /// forest. At least 1.
  std::uint32_t buffer_size = 32;
  /// ε >= 0: `nearest` may answer any point within (1 + ε) times the exact nearest distance.
  /// The search prunes a box whose bound, times 1 + ε, exceeds the best distance found (Arya
  /// and Mount's approximate search), which visits far fewer leaves for queries away from the
  /// points. 0 (the default) is the exact search, with the smallest-id tie rule.
  double approximation = 0.0;
  /// No merge builds a tree of more than this many points (unless the forest is full): a
  /// merge is one O(n log n) rebuild inside one `insert`, and at 10^6 points it blocked for a
  /// quarter of a second, past any time limit. Trees that reach the cap are left as they
  /// are; the index then holds about n / max_merge of them (a query pays a box bound per
  /// tree). At least `buffer_size`.
  std::size_t max_merge = std::size_t{1} << 17;
};

/// \brief Nearest-neighbour index over points `P` under `Metric`, with inserts: exact, or
/// (1 + ε)-approximate with `SpatialIndexParams::approximation`.
///
/// With a `BoxBoundedMetric` the points live in a forest of static k-d trees of decreasing
/// sizes plus a small buffer of the newest points (the logarithmic method): an insert appends
/// to the buffer; a full buffer is merged with the trailing trees that are not much larger than
/// the points gathered so far and rebuilt as one tree, so that each point is rebuilt O(log n)
/// times; no merge builds more than `max_merge` points, so no insert blocks for long. A tree node
/// splits at about the median of its widest axis, where the width is measured by the metric itself
/// (so ignored coordinates are never split and weights count); every node keeps the tight box of
/// its points, and a query visits the boxes nearest first, pruning a box whose `box_distance_bound`
/// exceeds the best distance found. Without a box bound, `if constexpr` turns the index into a
/// linear scan (every point stays in the buffer), the same as `BruteForceIndex`.
///
/// Complexity (n points, d coordinates): `build` O(n log n); `insert` O(log^2 n) amortised;
/// `nearest` sub-linear for well-spread data (about O(log^2 n) leaf visits in low dimension),
/// O(n) in the worst case (e.g. all points at the same distance). Memory O(n), kept across
/// `clear()` so that the per-iteration rebuild reuses it.
/// Ties: among points at exactly the same distance the smallest id wins, whatever the order
/// of insertion, so answers are reproducible and equal to `BruteForceIndex`'s.
/// Queries allocate nothing and may run concurrently with each other; mutation may not.
template <SpatialPoint P, SpatialMetric<P> Metric>
class SpatialIndex {
 public:
  /// The stored point type.
  using Point = P;
  /// The runtime knobs.
  using Params = SpatialIndexParams;
  /// Whether the k-d forest is used (else a linear scan).
  static constexpr bool uses_tree = BoxBoundedMetric<Metric, P>;

  /// An empty index over `metric`.
  explicit SpatialIndex(Metric metric = Metric{}, Params params = {})
      : metric_(std::move(metric)), params_(params), prune_factor_(1.0 + params.approximation) {
    assert(params_.leaf_size >= 1 && params_.buffer_size >= 1 &&
           params_.max_merge >= params_.buffer_size);
    assert(params_.approximation >= 0.0 && prune_factor_ < std::numeric_limits<double>::infinity());
    // Nothing reserved: a planner keeps two indices per discrete mode, most of them small.
  }

  /// Removes every point; keeps the memory of the buffer and of every tree.
  void clear() noexcept {
    buffer_.clear();
    num_trees_ = 0;
    size_ = 0;
    merge_ &= defer_bit;  // no merge prepared
  }

  /// With deferred merges, `insert` and `insert_bulk` only append to the buffer; merges take three
  /// steps: `prepare_merge` (on the owner's thread) fixes the merge a full buffer calls for;
  /// the returned job builds it aside, and may run on any thread while other threads query the
  /// index (they see it as before: the same points); `commit_merge` puts it in place. The
  /// index holds the same points whenever its merges run, so an exact query (approximation 0)
  /// answers the same; an approximate one may depend on the forest's shape, which the order
  /// of prepares and commits fixes. What the parallel Explore steps use to build trees while
  /// the next batch picks and propagates.
  void defer_merges(bool on) noexcept { merge_ = on ? merge_ | defer_bit : merge_ & ~defer_bit; }

  /// Prepares the merge of the buffer (with the trailing trees, as `insert` would) if the
  /// buffer holds `buffer_size` points or more and none is prepared; the job, or nothing.
  std::optional<PreparedMerge> prepare_merge() {
    if constexpr (uses_tree) {
      if (prepared() != 0 || buffer_.size() < params_.buffer_size) return std::nullopt;
      assert(buffer_.size() < defer_bit);
      merge_ |= static_cast<std::uint32_t>(buffer_.size());
      std::size_t points = 0;
      merge_start(buffer_.size(), points);
      slot(num_trees_);  // the spare slot it is built in: queries read only the live ones
      return PreparedMerge{
          this, [](void* index) { static_cast<SpatialIndex*>(index)->build_merge(); }, points};
    } else {
      return std::nullopt;
    }
  }

  /// Puts the prepared merge, built, in place (nothing if none is prepared). The points
  /// inserted since it was prepared stay in the buffer.
  void commit_merge() {
    if constexpr (uses_tree) {
      const std::size_t buffered = prepared();
      if (buffered == 0) return;
      std::size_t points = 0;
      const std::uint32_t first = merge_start(buffered, points);
      const std::uint32_t spare = num_trees_;
      if (first != spare) {
        std::swap(trees_[first], trees_[spare]);
        release_if_large(trees_[spare]);  // what the target held, now merged
        for (std::uint32_t t = first + 1; t < spare; ++t) release_if_large(trees_[t]);
      }
      buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(buffered));
      if (buffer_.empty()) std::vector<Entry>().swap(buffer_);  // as `flush_buffer`
      num_trees_ = first + 1;
      merge_ &= defer_bit;
    }
  }

  /// Makes room for `n` points (in the largest tree, or the scan buffer without a tree).
  void reserve(std::size_t n) {
    if constexpr (uses_tree) {
      slot(0).entries.reserve(n);
    } else {
      buffer_.reserve(n);
    }
  }

  /// Adds `point` under `id` (ids need not be unique or dense; `no_neighbor` is reserved).
  /// O(log^2 n) amortised. With deferred merges, returns true when this insert filled the
  /// buffer: the owner's cue to call `prepare_merge` once its appends are done. Once per
  /// filling, since a committed merge empties the buffer (the owner appends nothing between a
  /// prepare and its commit). Otherwise false.
  bool insert(const P& point, std::uint32_t id) {
    assert(id != no_neighbor);
    buffer_.push_back({point, id});
    ++size_;
    if constexpr (uses_tree) {
      if ((merge_ & defer_bit) != 0) return buffer_.size() == params_.buffer_size;
      if (buffer_.size() >= params_.buffer_size) flush_buffer();
    }
    return false;
  }

  /// Replaces the contents by `items`, a range of `(point, id)` pairs (anything that a
  /// structured binding splits in two, e.g. `std::pair<P, std::uint32_t>`), as one k-d tree.
  /// O(n log n).
  template <class Range>
  void build(const Range& items) {
    clear();
    if constexpr (uses_tree) {
      auto& entries = slot(0).entries;
      entries.clear();
      for (const auto& [point, id] : items) {
        assert(id != no_neighbor);
        entries.push_back({point, static_cast<std::uint32_t>(id)});
      }
      size_ = entries.size();
      if (size_ < params_.buffer_size) {
        buffer_.assign(entries.begin(), entries.end());
      } else {
        build_tree(trees_[0]);
        num_trees_ = 1;
      }
    } else {
      for (const auto& [point, id] : items) insert(point, static_cast<std::uint32_t>(id));
    }
  }

  /// Adds every `(point, id)` of `items` (as in `build`) with a single merge: one rebuild of the
  /// merged trees, where as many `insert` calls would rebuild each point about
  /// log2(n / buffer_size) times. Use it (or `build`) to refill the index after `clear()`.
  template <class Range>
  void insert_bulk(const Range& items) {
    for (const auto& [point, id] : items) {
      assert(id != no_neighbor);
      buffer_.push_back({point, static_cast<std::uint32_t>(id)});
      ++size_;
    }
    if constexpr (uses_tree) {
      if ((merge_ & defer_bit) == 0 && buffer_.size() >= params_.buffer_size) flush_buffer();
    }
  }

  /// The id of the point nearest to `q` (smallest id among ties; with `approximation` ε > 0,
  /// of a point within (1 + ε) times the nearest distance). Precondition: `!empty()`.
  [[nodiscard]] std::uint32_t nearest(const P& q) const {
    assert(!empty());
    return nearest_neighbor(q).id;
  }

  /// The nearest point's id and distance; `{no_neighbor, inf}` when empty.
  [[nodiscard]] Neighbor nearest_neighbor(const P& q) const {
    return nearest_neighbor_if(q, detail::AcceptAll{});
  }

  /// The nearest point whose id satisfies `accept(id)` (called only on candidates that would
  /// improve the answer); `{no_neighbor, inf}` if none does. A filter that rejects many points
  /// degrades the search towards a scan. With `approximation` ε > 0: an accepted point within
  /// (1 + ε) times the distance of the nearest accepted one.
  template <class Filter>
  [[nodiscard]] Neighbor nearest_neighbor_if(const P& q, Filter&& accept) const {
    Neighbor best;
    scan(buffer_.data(), buffer_.data() + buffer_.size(), q, best, accept);
    if constexpr (uses_tree) {
      // Visit the trees nearest root box first: a close answer early prunes the others.
      std::pair<double, std::uint32_t> order[max_trees];
      for (std::uint32_t t = 0; t < num_trees_; ++t) {
        order[t] = {bound(q, trees_[t].nodes[0].box), t};
      }
      std::sort(order, order + num_trees_);
      for (std::uint32_t i = 0; i < num_trees_; ++i) {
        if (!(order[i].first * prune_factor_ <= best.distance)) break;
        const Tree& tree = trees_[order[i].second];
        search(tree, 0, q, best, accept);
      }
    }
    return best;
  }

  /// The number of stored points.
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  /// Whether no point is stored.
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  /// The id of the i-th stored point (i < size()), in an order fixed by the sequence of
  /// inserts: a uniform i gives a uniformly random point. O(num_trees()).
  [[nodiscard]] std::uint32_t id_at(std::size_t i) const noexcept {
    assert(i < size_);
    if constexpr (uses_tree) {
      for (std::uint32_t t = 0; t < num_trees_; ++t) {
        const auto& entries = trees_[t].entries;
        if (i < entries.size()) return entries[i].id;
        i -= entries.size();
      }
    }
    return buffer_[i].id;
  }
  /// The metric.
  [[nodiscard]] const Metric& metric() const noexcept { return metric_; }
  /// The runtime knobs.
  [[nodiscard]] const Params& params() const noexcept { return params_; }
  /// The number of k-d trees in the forest (0 without a box bound), O(log n).
  [[nodiscard]] std::size_t num_trees() const noexcept { return num_trees_; }
  /// Bytes held (capacity, not size: what the process pays).
  [[nodiscard]] std::size_t memory_bytes() const noexcept {
    std::size_t bytes = buffer_.capacity() * sizeof(Entry) + trees_.capacity() * sizeof(Tree);
    for (const Tree& t : trees_)
      bytes += t.entries.capacity() * sizeof(Entry) + t.nodes.capacity() * sizeof(Node);
    return bytes;
  }

 private:
  using Entry = detail::SpatialEntry<P>;
  struct Box {
    P lo;
    P hi;
  };
  /// A node of a static k-d tree: it covers `entries[begin, end)`, and `box` is the tight box
  /// of those points. An inner node's left child is the next node (pre-order), its right child
  /// is `right`; a leaf has `right == 0`.
  struct Node {
    Box box;
    std::uint32_t begin;
    std::uint32_t end;
    std::uint32_t right;
  };
  /// A static k-d tree over `entries` (permuted into k-d order); `nodes[0]` is the root.
  struct Tree {
    std::vector<Entry> entries;
    std::vector<Node> nodes;
  };
  /// A new tree holds less than half of the tree before it, so the live trees number about
  /// log2(n / buffer_size) at most; `flush_buffer` enforces the cap regardless.
  static constexpr std::uint32_t max_trees = 96;

  /// The `t`-th tree slot, created on first use; slots keep their memory across `clear()`.
  Tree& slot(std::uint32_t t) {
    while (trees_.size() <= t) trees_.emplace_back();
    return trees_[t];
  }

  /// A trailing tree is merged while it holds at most `merge_ratio` times the points gathered
  /// so far. 1 is the binary counter of Bentley and Saxe; 2 keeps fewer, larger trees (each
  /// more than twice the size of all the trees after it), which measured 15% faster on the RRT
  /// pattern (one query per two inserts), where the per-tree search overhead dominates.
  static constexpr std::size_t merge_ratio = 2;

  /// Merges the buffer with the trailing (smallest) trees while they are not much larger than
  /// the points gathered so far, into the slot of the largest tree merged. A point's tree grows
  /// by a factor of at least 1 + 1/merge_ratio each time the point is rebuilt, so each point is
  /// rebuilt O(log n) times: the O(log^2 n) amortised insert.
  void flush_buffer() {
    std::size_t gathered = 0;
    const std::uint32_t first = merge_start(buffer_.size(), gathered);
    Tree& target = slot(first);
    if (first == num_trees_) target.entries.clear();
    // Exactly the room needed: a doubling would leave up to half of a large tree unused.
    if (target.entries.capacity() < gathered) target.entries.reserve(gathered);
    for (std::uint32_t t = first + 1; t < num_trees_; ++t) {
      target.entries.insert(target.entries.end(), trees_[t].entries.begin(),
                            trees_[t].entries.end());
      release_if_large(trees_[t]);
    }
    target.entries.insert(target.entries.end(), buffer_.begin(), buffer_.end());
    // The buffer gives its room back: a planner holds thousands of small indices (one per
    // branch of its tree), most of which would keep room for `buffer_size` points they do not
    // fill again for a long time (4 B per tree node at 10^6 Rock-Sample nodes).
    std::vector<Entry>().swap(buffer_);
    num_trees_ = first + 1;
    build_tree(target);
  }

  /// The first tree a merge of `buffered` buffer points takes in (`num_trees_` for none), and
  /// in `gathered` the points it rebuilds.
  std::uint32_t merge_start(std::size_t buffered, std::size_t& gathered) const {
    gathered = buffered;
    std::uint32_t first = num_trees_;
    while (first > 0) {
      const std::size_t next = trees_[first - 1].entries.size();
      const bool forced = first >= max_trees;  // no slot left: merge whatever the size
      if (!forced && (next > merge_ratio * gathered || gathered + next > params_.max_merge)) break;
      --first;
      gathered += next;
    }
    return first;
  }

  /// Builds the prepared merge in the spare slot after the live trees: reads the trees and the
  /// buffer (as queries do), writes nothing else.
  void build_merge() {
    const std::size_t buffered = prepared();
    std::size_t points = 0;
    const std::uint32_t first = merge_start(buffered, points);
    Tree& tree = trees_[num_trees_];
    tree.entries.clear();
    if (tree.entries.capacity() < points) tree.entries.reserve(points);
    for (std::uint32_t t = first; t < num_trees_; ++t)
      tree.entries.insert(tree.entries.end(), trees_[t].entries.begin(), trees_[t].entries.end());
    tree.entries.insert(tree.entries.end(), buffer_.begin(),
                        buffer_.begin() + static_cast<std::ptrdiff_t>(buffered));
    build_tree(tree);
  }

  /// The buffer points of the prepared merge (0: none prepared).
  std::size_t prepared() const noexcept { return merge_ & ~defer_bit; }

  /// A merged tree's slot keeps its memory for the next small merges, unless it is large: the
  /// slots beyond the last tree would otherwise hold about as much memory again as the forest.
  /// Freeing a large slot costs one allocation when it is next used, against a rebuild of as
  /// many points.
  static void release_if_large(Tree& tree) {
    constexpr std::size_t keep_up_to = 4096;
    if (tree.entries.capacity() > keep_up_to) {
      std::vector<Entry>().swap(tree.entries);
      std::vector<Node>().swap(tree.nodes);
    }
  }

  void build_tree(Tree& tree) const {
    tree.nodes.clear();
    const auto n = static_cast<std::uint32_t>(tree.entries.size());
    build_node(tree, 0, n, tight_box(tree.entries.data(), tree.entries.data() + n));
    // A tree gives back what the doubling (or a larger tree before it in this slot)
    // over-allocated, up to half its nodes' memory; the copy costs a fraction of the build.
    if (tree.nodes.capacity() > tree.nodes.size() + tree.nodes.size() / 8)
      tree.nodes.shrink_to_fit();
  }

  static Box tight_box(const Entry* first, const Entry* last) {
    Box box{first->point, first->point};
    for (++first; first != last; ++first) {
      for (int k = 0; k < dim; ++k) {
        const double x = first->point[k];
        box.lo[k] = std::min<double>(box.lo[k], x);
        box.hi[k] = std::max<double>(box.hi[k], x);
      }
    }
    return box;
  }

  /// Builds the subtree of `entries[b, e)` within `cell` (a box containing those points, used
  /// only to choose the split axis: the parent's cell cut at the split value, which costs
  /// nothing, where a tight box per level would cost a pass over the points). The stored boxes
  /// are tight, computed at the leaves and merged upwards. Returns the node's index.
  std::uint32_t build_node(Tree& tree, std::uint32_t b, std::uint32_t e, const Box& cell) const {
    const auto node = static_cast<std::uint32_t>(tree.nodes.size());
    tree.nodes.push_back({cell, b, e, 0});
    if (e - b <= params_.leaf_size) {
      tree.nodes[node].box = tight_box(tree.entries.data() + b, tree.entries.data() + e);
      return node;
    }
    const int axis = widest_axis(cell);
    double cut = 0.0;
    const std::uint32_t m = split(tree, b, e, axis, cut);
    Box left_cell = cell;
    Box right_cell = cell;
    if (axis >= 0) {
      left_cell.hi[axis] = cut;
      right_cell.lo[axis] = cut;
    }
    const std::uint32_t left = build_node(tree, b, m, left_cell);
    const std::uint32_t right = build_node(tree, m, e, right_cell);
    Node& nd = tree.nodes[node];
    nd.right = right;
    const Box& lb = tree.nodes[left].box;
    const Box& rb = tree.nodes[right].box;
    for (int k = 0; k < dim; ++k) {
      nd.box.lo[k] = std::min<double>(lb.lo[k], rb.lo[k]);
      nd.box.hi[k] = std::max<double>(lb.hi[k], rb.hi[k]);
    }
    return node;
  }

  /// Partitions `entries[b, e)` along `axis` at about the median and returns the split point
  /// `m` (b < m < e); every point left of `m` has `point[axis] <= cut <=` every point right of
  /// it. The pivot is the median of 3 to 31 evenly spaced samples and one partition
  /// pass places it: a third of `nth_element`'s cost. A side shorter than 1/16 of the range
  /// (a bad sample, or heavy ties) falls back to the exact median; points all equal on the
  /// axis, or `axis < 0` (no extent), are split in the middle unchanged.
  std::uint32_t split(Tree& tree, std::uint32_t b, std::uint32_t e, int axis, double& cut) const {
    const std::uint32_t n = e - b;
    const std::uint32_t mid = b + n / 2;
    if (axis < 0) return mid;
    const auto first = tree.entries.begin() + b;
    const auto last = tree.entries.begin() + e;
    constexpr std::uint32_t max_samples = 31;
    double samples[max_samples];
    // Small nodes take fewer samples: there the sampling would cost as much as the partition.
    const std::uint32_t s = std::min(max_samples, std::max<std::uint32_t>(3, n / 16) | 1);
    for (std::uint32_t i = 0; i < s; ++i) {
      const auto at = b + static_cast<std::uint32_t>((std::uint64_t{2} * i + 1) * n / (2 * s));
      samples[i] = tree.entries[at].point[axis];
    }
    std::nth_element(samples, samples + s / 2, samples + s);
    cut = samples[s / 2];
    const double v = cut;
    auto it =
        partition_branchless(first, last, [axis, v](const Entry& x) { return x.point[axis] < v; });
    if (it == first) {
      it = partition_branchless(first, last,
                                [axis, v](const Entry& x) { return x.point[axis] <= v; });
    }
    auto m = static_cast<std::uint32_t>(it - tree.entries.begin());
    const std::uint32_t min_side = n / 16;
    if (m - b <= min_side || e - m <= min_side) {
      std::nth_element(
          first, tree.entries.begin() + mid, last,
          [axis](const Entry& x, const Entry& y) { return x.point[axis] < y.point[axis]; });
      m = mid;
      cut = tree.entries[mid].point[axis];
    }
    return m;
  }

  /// Moves the entries satisfying `pred` to the front and returns the end of that part. Lomuto
  /// without a branch: the comparison of a median split is a coin toss, which a branching
  /// partition pays as a misprediction per entry. Swapping unconditionally keeps
  /// `[first, out)` satisfying and `[out, it)` not, since a swap of two failing entries is
  /// harmless.
  template <class It, class Pred>
  static It partition_branchless(It first, It last, Pred pred) {
    It out = first;
    for (It it = first; it != last; ++it) {
      const bool keep = pred(*it);
      Entry tmp = *it;
      *it = *out;
      *out = tmp;
      out += keep;
    }
    return out;
  }

  /// The axis along which the metric sees the box widest: the bound from the low corner to
  /// the corner moved half-way along the axis (half-way, so that a full turn of an angle does
  /// not measure 0). Ignored coordinates measure 0 and are never chosen; -1 if all are 0.
  int widest_axis(const Box& box) const {
    int axis = -1;
    double widest = -1.0;
    for (int k = 0; k < dim; ++k) {
      if (!(box.hi[k] > box.lo[k])) continue;
      P mid = box.lo;
      mid[k] = 0.5 * (box.lo[k] + box.hi[k]);
      const double w = metric_.box_distance_bound(box.lo, mid, mid);
      if (w > 0.0 && w > widest) {
        widest = w;
        axis = k;
      }
    }
    return axis;
  }

  double bound(const P& q, const Box& box) const {
    return metric_.box_distance_bound(q, box.lo, box.hi);
  }

  template <class Filter>
  void scan(const Entry* first, const Entry* last, const P& q, Neighbor& best,
            Filter& accept) const {
    for (; first != last; ++first) {
      const double d = metric_.distance(q, first->point);
      if (detail::better(d, first->id, best) && accept(first->id)) best = {first->id, d};
    }
  }

  /// Branch and bound: visit the nearer child box first; visit a box only if its bound (times
  /// 1 + ε) does not exceed the best distance (equal bounds are visited, for the smallest-id
  /// tie rule). Sound for the approximation: a pruned box holds no point nearer than
  /// best / (1 + ε), and best only falls.
  /// `flatten` inlines the metric's calls, which compilers otherwise leave out of line for a
  /// compound metric (10% of the query time measured on SE(2) x R).
  template <class Filter>
  [[gnu::flatten]] void search(const Tree& tree, std::uint32_t node, const P& q, Neighbor& best,
                               Filter& accept) const {
    const Node& nd = tree.nodes[node];
    if (nd.right == 0) {
      scan(tree.entries.data() + nd.begin, tree.entries.data() + nd.end, q, best, accept);
      return;
    }
    const std::uint32_t left = node + 1;
    const std::uint32_t right = nd.right;
    const double bl = bound(q, tree.nodes[left].box);
    const double br = bound(q, tree.nodes[right].box);
    // Exact search: prune_factor_ = 1, and the products are the bounds themselves.
    const double fl = bl * prune_factor_;
    const double fr = br * prune_factor_;
    if (bl <= br) {
      if (fl <= best.distance) search(tree, left, q, best, accept);
      if (fr <= best.distance) search(tree, right, q, best, accept);
    } else {
      if (fr <= best.distance) search(tree, right, q, best, accept);
      if (fl <= best.distance) search(tree, left, q, best, accept);
    }
  }

  static constexpr int dim = P::SizeAtCompileTime;

  Metric metric_;
  Params params_;
  double prune_factor_;  ///< 1 + approximation
  /// The newest points (fewer than `buffer_size` with a tree; all of them without).
  std::vector<Entry> buffer_;
  /// Tree slots; the first `num_trees_` are live, in decreasing size (strictly, below the
  /// trees that reached `max_merge`).
  std::vector<Tree> trees_;
  std::uint32_t num_trees_ = 0;
  /// Deferred merges: `defer_bit` set when on, the low bits the buffer points of the prepared
  /// merge (its trees follow from them: `merge_start`). One word, in the padding after
  /// `num_trees_`: a planner holds thousands of indices.
  static constexpr std::uint32_t defer_bit = 0x80000000u;
  std::uint32_t merge_ = 0;
  std::size_t size_ = 0;
};

}  // namespace sabpi
