#pragma once
/// \file
/// RRT-style node selection for the Explore step (LaValle and Kuffner, "Randomized
/// kinodynamic planning", 2001): sample a state, expand the nearest node of the subtree.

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

/// \brief RRT in the hybrid belief space: pick one of the subtree's discrete modes (its
/// distinct beliefs) uniformly, sample a state, expand that mode's node nearest to it under
/// the dynamics' metric.
///
/// Why per mode: the Voronoi bias of RRT only means something among nodes that differ in
/// the continuous state alone. Across beliefs, the nodes of a young branch (say, after the
/// correct key was observed) would lose every nearest-neighbour contest to the older
/// branch's nodes spread over the workspace, and never grow (docs/semantics.md).
/// Outcome siblings can share a state and a belief only if their observations say nothing;
/// ties between equal states go to the first added.
template <Dynamics D>
class RrtExpander {
 public:
  using State = typename D::State;
  using Index = SpatialIndex<State, DynamicsMetric<D>>;

  explicit RrtExpander(const D& dynamics) : metric_{&dynamics} {}

  void clear() {
    for (std::size_t i = 0; i < used_; ++i) modes_[i].index.clear();
    slot_of_mode_.clear();
    used_ = 0;
    size_ = 0;
  }

  void add(std::uint32_t id, const State& x, std::uint32_t mode) {
    auto [it, fresh] = slot_of_mode_.try_emplace(mode, static_cast<std::uint32_t>(used_));
    if (fresh) {
      if (used_ == modes_.size()) modes_.push_back({Index(metric_), {}});
      modes_[used_].ids.clear();
      ++used_;
    }
    Mode& m = modes_[it->second];
    m.index.insert(x, static_cast<std::uint32_t>(m.ids.size()));
    m.ids.push_back(id);
    ++size_;
  }

  std::size_t size() const { return size_; }

  template <class S>
  std::uint32_t select(Rng& rng, S& sampler) {
    const Mode& m = modes_[used_ > 1 ? rng.below(used_) : 0];
    const State target = sampler.sample_state(rng);
    return m.ids[m.index.nearest(target)];
  }

 private:
  struct Mode {
    Index index;
    std::vector<std::uint32_t> ids;  ///< tree node of each point in the index
  };

  DynamicsMetric<D> metric_;
  std::vector<Mode> modes_;  ///< reused across clear(): no allocation once warm
  std::unordered_map<std::uint32_t, std::uint32_t> slot_of_mode_;
  std::size_t used_ = 0;
  std::size_t size_ = 0;
};

}  // namespace sabpi
