// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// What a nearest-neighbour query returns, and the stored (point, id) record.

#include <cstdint>
#include <limits>

namespace sabpi {

/// The id a query returns when no point qualifies (empty index, or a filter rejecting all).
inline constexpr std::uint32_t no_neighbor = std::numeric_limits<std::uint32_t>::max();

/// The answer of a nearest-neighbour query. Among points at exactly the same distance the
/// smallest id wins, so the answer depends only on the stored set, not on the insertion order
/// or the index's internal layout.
struct Neighbor {
  /// The id given at insertion, or `no_neighbor`.
  std::uint32_t id = no_neighbor;
  /// `distance(q, point)`, or +infinity when `id == no_neighbor`.
  double distance = std::numeric_limits<double>::infinity();

  /// Whether some point qualified.
  [[nodiscard]] explicit operator bool() const noexcept { return id != no_neighbor; }
};

namespace detail {

/// A stored point with its id, kept contiguously so that a leaf scan streams through memory.
/// The point keeps its own type (aligned, for Eigen's vectorisable sizes): the metric takes a
/// `const P&`, and a packed copy would be converted on every distance, which measured 2x
/// slower on Fire Detection's 12-D states (docs/performance.md).
template <class P>
struct SpatialEntry {
  P point;
  std::uint32_t id;
};

/// Whether candidate (d, id) beats the current best: strictly closer, or as close with a
/// smaller id (the deterministic tie rule).
[[nodiscard]] inline bool better(double d, std::uint32_t id, const Neighbor& best) noexcept {
  return d < best.distance || (d == best.distance && id < best.id);
}

/// The filter that accepts every id.
struct AcceptAll {
  constexpr bool operator()(std::uint32_t) const noexcept { return true; }
};

}  // namespace detail
}  // namespace sabpi
