// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Building blocks of the models' metrics: angles on the circle and Euclidean parts, each with
/// the exact lower bound of its distance over an axis-aligned box (the cell of a k-d tree).

#include <Eigen/Core>
#include <sabpi/geometry/angles.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sabpi {

/// 2π in double precision.
inline constexpr double two_pi = 2.0 * std::numbers::pi;

/// \brief Maps an angle to its representative in (-π, π], as OMPL's `SO2StateSpace::enforceBounds`.
///
/// An angle already in (-π, π] is returned unchanged, bit for bit; otherwise the reduction uses
/// `std::remainder`, which is exact, so the result is deterministic on every IEEE platform.
inline double normalize_angle(double a) {
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  double r = std::remainder(a, two_pi);
  if (r <= -std::numbers::pi) r += two_pi;
  return r;
}

/// \brief Lower bound of `angle_distance(q, p)` over all p in the interval [lo, hi].
///
/// The interval is an arc of the circle (it may straddle ±π, or have any winding); an arc of
/// length 2π or more is the whole circle (bound 0). If q lies on the arc the bound is 0, otherwise
/// the nearest point of the arc is one of its endpoints. An empty interval (hi < lo) gives 0, a
/// valid (if useless) bound.
inline double angle_interval_distance(double q, double lo, double hi) {
  const double width = hi - lo;
  if (!(width >= 0.0) || width >= two_pi) return 0.0;
  double t = std::fmod(q - lo, two_pi);  // offset of q from lo along the arc, in [0, 2π)
  if (t < 0.0) t += two_pi;
  if (t <= width) return 0.0;
  return std::min(angle_distance(q, lo), angle_distance(q, hi));
}

namespace detail {

/// Euclidean distance from q to the box [lo, hi]: the distance to q's clamp into the box. The
/// clamp is a point of the box, so the bound is attained and, computed with the same formula as
/// the metric, never exceeds it even after rounding (rounding is monotone).
template <class Q, class L, class H>
double box_euclidean_distance(const Q& q, const L& lo, const H& hi) {
  return (q - q.cwiseMax(lo).cwiseMin(hi)).norm();
}

}  // namespace detail
}  // namespace sabpi
