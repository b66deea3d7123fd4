// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `BruteForceIndex`: the linear scan, the reference the k-d forest is tested against and the
/// index for metrics without a box bound.

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "sabpi/spatial/metric.hpp"
#include "sabpi/spatial/neighbor.hpp"

namespace sabpi {

/// \brief Nearest neighbour by scanning every stored point: O(1) insert, O(n) query.
///
/// The same interface as `SpatialIndex`; needs only `distance`. Memory is kept across
/// `clear()`. Queries allocate nothing and may run concurrently; mutation may not.
template <SpatialPoint P, SpatialMetric<P> Metric>
class BruteForceIndex {
 public:
  /// The stored point type.
  using Point = P;

  /// An empty index over `metric`.
  explicit BruteForceIndex(Metric metric = Metric{}) : metric_(std::move(metric)) {}

  /// Bytes held (capacity).
  [[nodiscard]] std::size_t memory_bytes() const noexcept {
    return entries_.capacity() * sizeof(detail::SpatialEntry<P>);
  }
  /// Removes every point; keeps the memory.
  void clear() noexcept { entries_.clear(); }
  /// Makes room for `n` points.
  void reserve(std::size_t n) { entries_.reserve(n); }

  /// Adds `point` under `id` (ids need not be unique or dense; `no_neighbor` is reserved).
  void insert(const P& point, std::uint32_t id) {
    assert(id != no_neighbor);
    entries_.push_back({point, id});
  }

  /// Replaces the contents by `items`, a range of `(point, id)` pairs (anything with
  /// `.first`/`.second`, or `std::get<0>/<1>`).
  template <class Range>
  void build(const Range& items) {
    clear();
    for (const auto& [point, id] : items) insert(point, id);
  }

  /// Adds every `(point, id)` of `items`.
  template <class Range>
  void insert_bulk(const Range& items) {
    for (const auto& [point, id] : items) insert(point, id);
  }

  /// The id of the point nearest to `q`. Precondition: `!empty()`.
  [[nodiscard]] std::uint32_t nearest(const P& q) const {
    assert(!empty());
    return nearest_neighbor(q).id;
  }

  /// The nearest point's id and distance; `{no_neighbor, inf}` when empty.
  [[nodiscard]] Neighbor nearest_neighbor(const P& q) const {
    return nearest_neighbor_if(q, detail::AcceptAll{});
  }

  /// The nearest point whose id satisfies `accept(id)`; `{no_neighbor, inf}` if none does.
  template <class Filter>
  [[nodiscard]] Neighbor nearest_neighbor_if(const P& q, Filter&& accept) const {
    Neighbor best;
    for (const auto& e : entries_) {
      const double d = metric_.distance(q, e.point);
      if (detail::better(d, e.id, best) && accept(e.id)) best = {e.id, d};
    }
    return best;
  }

  /// The number of stored points.
  [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }
  /// Whether no point is stored.
  [[nodiscard]] bool empty() const noexcept { return entries_.empty(); }
  /// The metric.
  [[nodiscard]] const Metric& metric() const noexcept { return metric_; }

 private:
  Metric metric_;
  std::vector<detail::SpatialEntry<P>> entries_;
};

}  // namespace sabpi
