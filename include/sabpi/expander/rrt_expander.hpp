// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// RRT-style node selection for the Explore step (LaValle and Kuffner, "Randomized
/// kinodynamic planning", 2001): sample a state, expand the nearest node.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/random/rng.hpp"
#include "sabpi/spatial/spatial_index.hpp"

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

/// \brief One RRT per discrete mode of the hybrid belief space, grown where the selected
/// policy subtree reaches.
///
/// A mode is a discrete state of the hybrid belief space: one belief and one set of
/// occupied regions. Each mode keeps its own spatial index across iterations; an iteration
/// activates the modes its policy subtree reaches, and `select` picks an active mode
/// uniformly, samples a state and returns that mode's node nearest to it.
///
/// Why per mode: the Voronoi bias of RRT only means something among nodes that differ in
/// the continuous state alone. Pooled across beliefs, a young branch (after the correct key
/// was observed, say) would lose every nearest-neighbour contest to the old branch's nodes
/// spread over the workspace and never grow; and grown only from the one chain the subtree
/// selects, a mode would restart its tree every iteration (docs/semantics.md). Any node of
/// a mode is a valid start for the rest of the task from that discrete state, whatever path
/// led to it, so its value reaches the root through its own ancestors. A policy needs
/// every branch solved along one path, though, so a mode also keeps, for the current
/// iteration only, the nodes it has in the selected subtree and their new descendants
/// (`add_local`); half of the selections in a mode search those.
template <Dynamics D>
class RrtExpander {
 public:
  using State = typename D::State;
  using Index = SpatialIndex<State, DynamicsMetric<D>>;

  /// Every mode's index gets `index` (`SaBPI` passes `SolverParams::nn_approximation` in it).
  explicit RrtExpander(const D& dynamics, SpatialIndexParams index = {})
      : metric_{&dynamics}, index_params_(index) {}

  /// Forgets every mode (a new solve).
  void reset() {
    modes_.clear();
    slot_of_mode_.clear();
    active_.clear();
    size_ = 0;
  }

  /// Deactivates every mode and forgets the subtree's nodes (a new subtree is selected).
  void clear() {
    for (std::uint32_t s : active_) {
      modes_[s].active = false;
      modes_[s].local.clear();
    }
    active_.clear();
    size_ = 0;
  }

  /// Makes `mode` one the next selections may grow.
  void activate(std::uint32_t mode) {
    const std::uint32_t s = slot(mode);
    if (modes_[s].active) return;
    modes_[s].active = true;
    active_.push_back(s);
    size_ += modes_[s].index.size();
  }

  /// A node of `mode` at state x joins that mode's tree for good.
  void add(std::uint32_t id, const State& x, std::uint32_t mode) {
    const std::uint32_t s = slot(mode);
    Mode& m = modes_[s];
    m.index.insert(x, id);
    if (m.active) ++size_;
  }

  /// A node of `mode` that is in the selected subtree (or descends from one that is during
  /// this iteration); it should also have been `add`ed.
  void add_local(std::uint32_t id, const State& x, std::uint32_t mode) {
    modes_[slot(mode)].local.insert(x, id);
  }

  /// Whether the last `select` searched the subtree's own nodes.
  bool last_was_local() const { return last_local_; }

  /// Number of nodes in the active modes.
  std::size_t size() const { return size_; }

  /// Bytes held by the modes' indices.
  std::size_t memory_bytes() const {
    std::size_t bytes =
        modes_.capacity() * sizeof(Mode) + active_.capacity() * sizeof(std::uint32_t);
    for (const Mode& m : modes_) bytes += m.index.memory_bytes() + m.local.memory_bytes();
    return bytes + slot_of_mode_.size() * 3 * sizeof(std::uint64_t);  // about, for the map
  }

  template <class S>
  std::uint32_t select(Rng& rng, S& sampler) {
    // Uniform over the active modes that hold a node.
    std::uint32_t s;
    do {
      s = active_[active_.size() > 1 ? rng.below(active_.size()) : 0];
    } while (modes_[s].index.empty());
    const Mode& m = modes_[s];
    const State target = sampler.sample_state(rng);
    last_local_ = !m.local.empty() && (rng() >> 63) != 0;
    return last_local_ ? m.local.nearest(target) : m.index.nearest(target);
  }

 private:
  struct Mode {
    Index index;  ///< every node of the mode, under its tree node id
    Index local;  ///< this iteration's subtree nodes of the mode
    bool active = false;
  };

  std::uint32_t slot(std::uint32_t mode) {
    auto [it, fresh] = slot_of_mode_.try_emplace(mode, static_cast<std::uint32_t>(modes_.size()));
    if (fresh)
      modes_.push_back({Index(metric_, index_params_), Index(metric_, index_params_), false});
    return it->second;
  }

  DynamicsMetric<D> metric_;
  SpatialIndexParams index_params_;
  std::vector<Mode> modes_;
  std::unordered_map<std::uint32_t, std::uint32_t> slot_of_mode_;
  std::vector<std::uint32_t> active_;
  std::size_t size_ = 0;
  bool last_local_ = false;
};

}  // namespace sabpi
