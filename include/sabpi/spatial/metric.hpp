// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Metrics for nearest-neighbour search: the `SpatialMetric` contract, its refinement
/// `BoxBoundedMetric` (what a k-d tree needs to prune), `EuclideanMetric`, `MetricRef`, and
/// the per-coordinate gap helpers that a model's `box_distance_bound` is built from.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <numbers>
#include "sabpi/geometry/angles.hpp"

namespace sabpi {

/// \brief A point type a spatial index can store: a fixed-size vector of doubles.
///
/// Must provide: `P::SizeAtCompileTime > 0` and `p[i]` (read and write) for `i` in
/// `[0, SizeAtCompileTime)`, as fixed-size Eigen vectors do.
/// Satisfied by: `Eigen::Matrix<double, N, 1>` for every fixed N (states of the library's
/// dynamics models).
template <class P>
concept SpatialPoint = std::copyable<P> &&(P::SizeAtCompileTime > 0) &&
                       requires(P& p, const P& cp, int i) {
  { cp[i] } -> std::convertible_to<double>;
  p[i] = 0.0;
};

/// \brief A distance on points of type `P`, as a nearest-neighbour index consumes it.
///
/// Must provide: `distance(a, b)`, callable on a const object, returning a double.
/// The compiler cannot check: that `distance` is deterministic (the same inputs give the same
/// bits, so that searches are reproducible), non-negative and symmetric. The triangle
/// inequality is not needed.
/// Satisfied by: `EuclideanMetric<P>`, `MetricRef<M>`, every `sabpi::Dynamics` with
/// `P = D::State`.
template <class M, class P>
concept SpatialMetric = requires(const M& m, const P& a, const P& b) {
  { m.distance(a, b) } -> std::convertible_to<double>;
};

/// \brief A `SpatialMetric` with a lower bound over axis-aligned boxes, which lets a k-d tree
/// prune (the same contract as `IndexableDynamics::box_distance_bound`).
///
/// Must provide: `box_distance_bound(q, lo, hi)`, a lower bound on `distance(q, p)` for every
/// `p` with `lo <= p <= hi` coordinate-wise; 0 on the coordinates the metric ignores; aware of
/// wrap-around (angles).
/// The compiler cannot check: that it is a lower bound, also in floating point (compute it with
/// the same formula as `distance`, on per-coordinate gaps that are never larger than the true
/// differences: then rounding is monotone and the bound stays sound). A violated bound makes
/// the index return a point that is not the nearest.
/// Satisfied by: `EuclideanMetric<P>`, `MetricRef<M>` of a bounded M, every
/// `sabpi::IndexableDynamics` with `P = D::State`.
template <class M, class P>
concept BoxBoundedMetric = SpatialMetric<M, P> &&
    requires(const M& m, const P& q, const P& lo, const P& hi) {
  { m.box_distance_bound(q, lo, hi) } -> std::convertible_to<double>;
};

/// The gap between `q` and the interval `[lo, hi]`: 0 inside, else the distance to the nearer
/// end. Never larger than `|q - p|` for `p` in the interval, also in floating point.
[[nodiscard]] inline double interval_gap(double q, double lo, double hi) noexcept {
  return std::max({lo - q, q - hi, 0.0});
}

/// The circular gap between angle `q` and the arc `[lo, hi]` (all three in `[-pi, pi]`,
/// `lo <= hi`): 0 on the arc, else the shorter way round to one of its ends. A lower bound on
/// `angle_distance(q, p)` for every `p` in the arc.
[[nodiscard]] inline double angle_interval_gap(double q, double lo, double hi) noexcept {
  if (q >= lo && q <= hi) return 0.0;
  return std::min(angle_distance(q, lo), angle_distance(q, hi));
}

/// \brief The (optionally weighted) Euclidean distance `sqrt(sum_i w_i (a_i - b_i)^2)`.
///
/// A weight of 0 makes the metric ignore a coordinate (the quadcopter's attitude, say).
/// Weights must be non-negative.
template <SpatialPoint P>
class EuclideanMetric {
 public:
  /// Unit weights: the plain Euclidean distance.
  EuclideanMetric() { weights_.setOnes(); }
  /// Weights `w_i` on the squared differences.
  explicit EuclideanMetric(const P& weights) : weights_(weights) {}

  /// `sqrt(sum_i w_i (a_i - b_i)^2)`.
  [[nodiscard]] double distance(const P& a, const P& b) const {
    double s = 0.0;
    for (int i = 0; i < P::SizeAtCompileTime; ++i) {
      const double d = a[i] - b[i];
      s += weights_[i] * d * d;
    }
    return std::sqrt(s);
  }

  /// The distance from `q` to the box `[lo, hi]` (exact, hence the tightest lower bound).
  [[nodiscard]] double box_distance_bound(const P& q, const P& lo, const P& hi) const {
    double s = 0.0;
    for (int i = 0; i < P::SizeAtCompileTime; ++i) {
      const double d = interval_gap(q[i], lo[i], hi[i]);
      s += weights_[i] * d * d;
    }
    return std::sqrt(s);
  }

  /// The weights, one per coordinate.
  [[nodiscard]] const P& weights() const noexcept { return weights_; }

 private:
  P weights_;
};

/// \brief A non-owning handle on a metric held elsewhere (a dynamics model, say), so that an
/// index does not copy a large object. It offers `box_distance_bound` iff `M` does.
///
/// The referenced metric must outlive the handle.
template <class M>
class MetricRef {
 public:
  /// Refers to `m`.
  explicit MetricRef(const M& m) noexcept : m_(&m) {}

  /// Forwards to `M::distance`.
  template <class P>
  [[nodiscard]] double distance(const P& a, const P& b) const requires SpatialMetric<M, P> {
    return m_->distance(a, b);
  }

  /// Forwards to `M::box_distance_bound`.
  template <class P>
  [[nodiscard]] double box_distance_bound(const P& q, const P& lo,
                                          const P& hi) const requires BoxBoundedMetric<M, P> {
    return m_->box_distance_bound(q, lo, hi);
  }

  /// The referenced metric.
  [[nodiscard]] const M& get() const noexcept { return *m_; }

 private:
  const M* m_;
};

}  // namespace sabpi
