// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// RRT-style node selection for the Explore step (LaValle and Kuffner, "Randomized
/// kinodynamic planning", 2001): sample a state, expand the nearest node.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/random/rng.hpp"
#include "sabpi/spatial/spatial_index.hpp"
#include "sabpi/tree/chunked_vector.hpp"

namespace sabpi {

/// Adapts a `Dynamics` to the spatial index's metric interface (by reference: no copy).
template <Dynamics D>
struct DynamicsMetric {
  const D* dynamics = nullptr;

  double distance(const typename D::State& a, const typename D::State& b) const {
    return dynamics->distance(a, b);
  }
  double box_distance_bound(const typename D::State& q, const typename D::State& lo,
                            const typename D::State& hi) const requires IndexableDynamics<D> {
    return dynamics->box_distance_bound(q, lo, hi);
  }
};

/// A state rounded to single precision, as the planner's spatial indices store it: half the
/// bytes of the node's own copy, which stays exact. A search then runs on rounded points, so
/// the node it returns is the nearest only to within rounding; which node an Explore step
/// grows never affects the exactness of a value.
template <Dynamics D>
using CompactState = Eigen::Matrix<float, D::State::SizeAtCompileTime, 1>;

/// `DynamicsMetric` on `CompactState`s: both widened to double, then the dynamics' own metric.
template <Dynamics D>
struct CompactDynamicsMetric {
  using Compact = CompactState<D>;
  const D* dynamics = nullptr;

  double distance(const Compact& a, const Compact& b) const {
    return dynamics->distance(a.template cast<double>(), b.template cast<double>());
  }
  double box_distance_bound(const Compact& q, const Compact& lo,
                            const Compact& hi) const requires IndexableDynamics<D> {
    return dynamics->box_distance_bound(q.template cast<double>(), lo.template cast<double>(),
                                        hi.template cast<double>());
  }
};

/// A spatial index of tree nodes under the dynamics' metric, on `CompactState`s.
template <Dynamics D>
using CompactIndex = SpatialIndex<CompactState<D>, CompactDynamicsMetric<D>>;

/// \brief One RRT per discrete mode of the hybrid belief space and one per branch of the
/// policy tree, grown where the selected policy subtree reaches.
///
/// A mode is a discrete state of the hybrid belief space: one belief and one set of occupied
/// regions. A branch is the part of the belief tree below one observation outcome (or below
/// the root) and above the next observations: the nodes whose nearest ancestor, themselves
/// included, that is an outcome of a multi-outcome action (or the root) is the branch's root.
/// Every node joins two persistent spatial indices: its mode's, shared by every path that
/// reaches that discrete state, and its (mode, branch) tree. An iteration activates the modes
/// and the branches that the selected policy subtree reaches (`activate`, `activate_branch`);
/// `select` then takes, with probability 1/2 each,
/// - a *branch* pick: an active branch tree uniformly, then its node nearest to a sampled
///   state (one pick in `uniform_pick_period` takes a uniformly random node of it instead);
/// - a *shared* pick: an active mode uniformly, then its node nearest to a sampled state.
///
/// Why both. A policy needs every branch below an observation solved along its own path, so
/// each branch of the selected subtree must grow as one RRT of its own, from all its nodes,
/// whichever of its actions UCB-ST happens to choose (at a zero-valued node UCB-ST takes the
/// newest arm, so the chain it selects changes every iteration; growing only that chain
/// restarts the branch's tree each time). The shared picks let a discrete state grow from
/// every path that reached it: the Voronoi bias of RRT only means something among nodes that
/// differ in the continuous state alone, and any node of a mode is a valid start for the rest
/// of the task from that discrete state, so its value reaches the root through its own
/// ancestors (docs/semantics.md). Without the shared picks a young branch explores slowly;
/// without the branch picks, two sibling branches are never solved under one observation.
template <Dynamics D>
class RrtExpander {
 public:
  using State = typename D::State;
  using Index = CompactIndex<D>;

  /// One branch pick in this many takes a uniformly random node of the branch tree instead of
  /// the nearest one: every node of an active tree then keeps a positive probability of being
  /// picked, whatever the metric, the sampling box and the approximate search do to its
  /// Voronoi cell (docs/semantics.md, "Why SaBPI converges").
  static constexpr std::uint32_t uniform_pick_period = 16;

  /// Every index gets `index` (`SaBPI` passes `SolverParams::nn_approximation` in it).
  explicit RrtExpander(const D& dynamics, SpatialIndexParams index = {})
      : metric_{&dynamics}, index_params_(index) {}

  /// Forgets every mode and branch (a new solve).
  void reset() {
    modes_.clear();
    slot_of_mode_.clear();
    trees_.clear();
    tree_of_.clear();
    branches_.clear();
    active_modes_.clear();
    active_trees_.clear();
    active_branches_.clear();
    size_ = 0;
    branch_bytes_ = 0;
    filled_.clear();
    merging_.clear();
  }

  /// Deactivates every mode and branch (a new subtree is selected).
  void clear() {
    for (std::uint32_t s : active_modes_) modes_[s].active = false;
    for (std::uint32_t b : active_branches_) branches_[b].active = false;
    active_modes_.clear();
    active_trees_.clear();
    active_branches_.clear();
    size_ = 0;
  }

  /// Makes `mode` one the next shared picks may grow.
  void activate(std::uint32_t mode) { activate_slot(mode_slot(mode)); }

  /// Makes every tree of `branch` one the next branch picks may grow (and their modes active).
  void activate_branch(std::uint32_t branch) {
    Branch& b = branch_slot(branch);
    if (b.active) return;
    b.active = true;
    active_branches_.push_back(branch);
    for (std::uint32_t t : b.trees) {
      active_trees_.push_back(t);
      activate_slot(trees_[t].mode);
    }
  }

  /// Whether `branch` was activated since the last `clear`.
  bool branch_active(std::uint32_t branch) const {
    const auto it = branches_.find(branch);
    return it != branches_.end() && it->second.active;
  }

  /// A node of `mode` at state x joins that mode's index for good (no branch: for planners
  /// without policy selection, which never activate one).
  void add(std::uint32_t id, const State& x, std::uint32_t mode) {
    const std::uint32_t s = mode_slot(mode);
    insert(mode_target(s), compact(x), id);
    ++modes_[s].count;
    if (modes_[s].active) ++size_;
  }

  /// A node of `mode` and `branch` at state x joins the mode's index and the (mode, branch)
  /// tree for good; the tree is active at once when its branch is.
  void add(std::uint32_t id, const State& x, std::uint32_t mode, std::uint32_t branch) {
    add(id, x, mode);
    const std::uint32_t s = mode_slot(mode);
    const auto [it, fresh] =
        tree_of_.try_emplace(tree_key(s, branch), static_cast<std::uint32_t>(trees_.size()));
    if (fresh) {
      trees_.emplace_back(Tree{new_index(), s});
      Branch& b = branch_slot(branch);
      const std::size_t capacity = b.trees.capacity();
      b.trees.push_back(it->second);
      branch_bytes_ += (b.trees.capacity() - capacity) * sizeof(std::uint32_t);
      if (b.active) {
        active_trees_.push_back(it->second);
        activate_slot(s);
      }
    }
    insert(tree_target(it->second), compact(x), id);
  }

  /// From now on `add` only appends each node to its indices' buffers; the merges that full
  /// buffers call for wait for `prepare_merges`, run through `merge_jobs` (on any thread,
  /// beside `pick`) and are put in place by `commit_merges` (off, as by default: `add` merges at
  /// once). What the parallel Explore steps use: the appends are cheap and stay with the
  /// tree's join, the rebuilds move to the threads. Call before the first `add`.
  void defer_merges(bool on) { defer_ = on; }

  /// Prepares the merges of the buffers that `add` filled since the last call (each index's
  /// merge includes every point appended so far). Every index then answers as inserting one by
  /// one would have made it, once `commit_merges` has run.
  void prepare_merges() {
    for (const std::uint32_t target : filled_)
      if (auto job = index_of(target).prepare_merge()) merging_.push_back({target, *job});
    filled_.clear();
  }

  /// The merges `prepare_merges` prepared: each may be run on any thread, concurrently with
  /// each other and with `pick`, until `commit_merges`.
  void merge_jobs(std::vector<PreparedMerge>& out) const {
    for (const auto& [target, job] : merging_) out.push_back(job);
  }

  /// Puts the prepared merges, all run, in place. Before any other call but `pick`.
  void commit_merges() {
    for (const auto& [target, job] : merging_) {
      Index& index = index_of(target);
      const std::size_t before = index.memory_bytes();
      index.commit_merge();
      if (is_tree(target)) branch_bytes_ += index.memory_bytes() - before;  // modulo 2^64
    }
    merging_.clear();
  }

  /// Part of the `Expander` contract; the branch trees make it unnecessary here.
  void add_local(std::uint32_t, const State&, std::uint32_t) {}

  /// Whether the last `select` was a branch pick.
  bool last_was_local() const { return last_local_; }

  /// Number of nodes in the active modes (every node of an active branch tree is among them).
  std::size_t size() const { return size_; }

  /// Number of (mode, branch) trees.
  std::size_t num_branch_trees() const { return trees_.size(); }

  /// Bytes held by the indices and their maps. O(modes): the branch trees' share (10^5 of
  /// them in a large tree, which a sum would visit at every time-limit check and make the
  /// last iteration of a long solve overrun its deadline) is kept up to date as they grow.
  std::size_t memory_bytes() const {
    std::size_t bytes =
        modes_.capacity() * sizeof(Mode) + trees_.capacity() * sizeof(Tree) +
        (active_modes_.capacity() + active_trees_.capacity() + active_branches_.capacity()) *
            sizeof(std::uint32_t) +
        branch_bytes_;
    for (const Mode& m : modes_) bytes += m.index.memory_bytes();
    constexpr std::size_t map_entry = 4 * sizeof(void*);  // about, for a hash map's node
    return bytes + (slot_of_mode_.size() + tree_of_.size()) * map_entry +
           branches_.size() * (map_entry + sizeof(Branch));
  }

  template <class S>
  std::uint32_t select(Rng& rng, S& sampler) {
    const ExpanderPick p = pick(rng, sampler);
    last_local_ = p.local;
    return p.id;
  }

  /// What `select` does, recording nothing: safe on several threads at once (with a sampler
  /// whose draws are), while no node is added or activated.
  template <class S>
  ExpanderPick pick(Rng& rng, S& sampler) const {
    if (!active_trees_.empty() && (rng() >> 63) != 0) {
      const Tree& t = trees_[active_trees_[uniform(rng, active_trees_.size())]];
      if (rng.below(uniform_pick_period) == 0)
        return {t.index.id_at(rng.below(t.index.size())), true};
      return {t.index.nearest(compact(sampler.sample_state(rng))), true};
    }
    // Uniform over the active modes that hold a node.
    std::uint32_t s;
    do {
      s = active_modes_[uniform(rng, active_modes_.size())];
    } while (modes_[s].index.empty());
    return {modes_[s].index.nearest(compact(sampler.sample_state(rng))), false};
  }

 private:
  struct Mode {
    Index index;  ///< every node of the mode, under its tree node id
    bool active = false;
    std::size_t count = 0;  ///< nodes of the mode
  };

  /// An index by number: 2 s is mode slot s's index, 2 t + 1 tree t's.
  static std::uint32_t mode_target(std::uint32_t slot) { return 2 * slot; }
  static std::uint32_t tree_target(std::uint32_t tree) { return 2 * tree + 1; }
  static bool is_tree(std::uint32_t target) { return (target & 1U) != 0; }
  Index& index_of(std::uint32_t target) {
    return is_tree(target) ? trees_[target / 2].index : modes_[target / 2].index;
  }

  void insert(std::uint32_t target, const CompactState<D>& point, std::uint32_t id) {
    Index& index = index_of(target);
    const std::size_t before = index.memory_bytes();
    const bool filled = index.insert(point, id);                          // deferred merges only
    if (is_tree(target)) branch_bytes_ += index.memory_bytes() - before;  // modulo 2^64
    if (filled) filled_.push_back(target);
  }
  struct Tree {
    Index index;         ///< the nodes of one branch in one mode
    std::uint32_t mode;  ///< the mode's slot
  };
  struct Branch {
    std::vector<std::uint32_t> trees;  ///< its (mode, branch) trees, in creation order
    bool active = false;
  };

  static CompactState<D> compact(const State& x) { return x.template cast<float>(); }
  static std::size_t uniform(Rng& rng, std::size_t n) { return n > 1 ? rng.below(n) : 0; }
  static std::uint64_t tree_key(std::uint32_t mode_slot, std::uint32_t branch) {
    return (std::uint64_t{mode_slot} << 32) | branch;
  }

  Index new_index() const {
    Index index(metric_, index_params_);
    index.defer_merges(defer_);
    return index;
  }

  std::uint32_t mode_slot(std::uint32_t mode) {
    auto [it, fresh] = slot_of_mode_.try_emplace(mode, static_cast<std::uint32_t>(modes_.size()));
    if (fresh) modes_.push_back({new_index(), false, 0});
    return it->second;
  }

  Branch& branch_slot(std::uint32_t branch) { return branches_[branch]; }

  void activate_slot(std::uint32_t s) {
    if (modes_[s].active) return;
    modes_[s].active = true;
    active_modes_.push_back(s);
    size_ += modes_[s].count;
  }

  CompactDynamicsMetric<D> metric_;
  SpatialIndexParams index_params_;
  std::vector<Mode> modes_;
  std::unordered_map<std::uint32_t, std::uint32_t> slot_of_mode_;
  ChunkedVector<Tree, 8> trees_;  ///< never reallocated: no doubling slack over 10^4 trees
  std::unordered_map<std::uint64_t, std::uint32_t> tree_of_;
  std::unordered_map<std::uint32_t, Branch> branches_;
  std::vector<std::uint32_t> active_modes_;
  std::vector<std::uint32_t> active_trees_;
  std::vector<std::uint32_t> active_branches_;
  std::size_t size_ = 0;
  std::size_t branch_bytes_ = 0;  ///< the branch trees' indices and the branches' tree lists
  bool last_local_ = false;
  bool defer_ = false;
  std::vector<std::uint32_t> filled_;  ///< indices whose buffer filled since `prepare_merges`
  std::vector<std::pair<std::uint32_t, PreparedMerge>> merging_;  ///< (target, job), prepared
};

}  // namespace sabpi
