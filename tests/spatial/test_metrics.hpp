// SPDX-License-Identifier: MIT
#pragma once
// Test-local metrics and random point generators for the spatial tests.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "sabpi/spatial/metric.hpp"

namespace sabpi::test {

using Vec2 = Eigen::Matrix<double, 2, 1>;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

/// OMPL's compound SE(2) x R distance on (x, y, theta, v):
/// w_xy sqrt(dx^2 + dy^2) + w_theta angle_distance(theta) + w_v |dv|, theta in [-pi, pi].
struct Se2RMetric {
  double w_xy = 1.0;
  double w_theta = 0.5;
  double w_v = 0.25;

  double distance(const Vec4& a, const Vec4& b) const {
    const double dx = a[0] - b[0];
    const double dy = a[1] - b[1];
    return w_xy * std::sqrt(dx * dx + dy * dy) + w_theta * angle_distance(a[2], b[2]) +
           w_v * std::abs(a[3] - b[3]);
  }
  double box_distance_bound(const Vec4& q, const Vec4& lo, const Vec4& hi) const {
    const double dx = interval_gap(q[0], lo[0], hi[0]);
    const double dy = interval_gap(q[1], lo[1], hi[1]);
    return w_xy * std::sqrt(dx * dx + dy * dy) + w_theta * angle_interval_gap(q[2], lo[2], hi[2]) +
           w_v * interval_gap(q[3], lo[3], hi[3]);
  }
};

/// The same distance without a box bound: SpatialIndex must fall back to a scan.
struct Se2RNoBound {
  Se2RMetric m;
  double distance(const Vec4& a, const Vec4& b) const { return m.distance(a, b); }
};

/// Random points, uniform in [-1, 1]^N, angles (coordinate 2 of Se2R points) near +-pi.
class PointGen {
 public:
  explicit PointGen(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }

  template <class P>
  P cube() {
    P p;
    for (int i = 0; i < P::SizeAtCompileTime; ++i) p[i] = uniform(-1.0, 1.0);
    return p;
  }

  /// (x, y, theta, v) with theta within 0.3 of +-pi half the time, anywhere otherwise.
  Vec4 se2r() {
    Vec4 p = cube<Vec4>();
    const double u = uniform(0.0, 1.0);
    if (u < 0.25) {
      p[2] = std::numbers::pi - uniform(0.0, 0.3);
    } else if (u < 0.5) {
      p[2] = -std::numbers::pi + uniform(0.0, 0.3);
    } else {
      p[2] = uniform(-std::numbers::pi, std::numbers::pi);
    }
    return p;
  }

  std::uint32_t index(std::uint32_t n) {
    return std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng_);
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace sabpi::test
