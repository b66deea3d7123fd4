// SPDX-License-Identifier: MIT
// Concept checks and box-bound soundness for the spatial metrics.

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "sabpi/spatial/metric.hpp"
#include "test_metrics.hpp"

namespace {

using sabpi::test::PointGen;
using sabpi::test::Se2RMetric;
using sabpi::test::Vec12;
using sabpi::test::Vec2;
using sabpi::test::Vec4;

struct NoMetric {};
struct WrongReturn {
  void distance(const Vec2&, const Vec2&) const {}
};

static_assert(sabpi::SpatialPoint<Vec2>);
static_assert(sabpi::SpatialPoint<Vec12>);
static_assert(!sabpi::SpatialPoint<Eigen::VectorXd>);
static_assert(!sabpi::SpatialPoint<double>);
static_assert(sabpi::BoxBoundedMetric<sabpi::EuclideanMetric<Vec2>, Vec2>);
static_assert(sabpi::BoxBoundedMetric<Se2RMetric, Vec4>);
static_assert(sabpi::SpatialMetric<sabpi::test::Se2RNoBound, Vec4>);
static_assert(!sabpi::BoxBoundedMetric<sabpi::test::Se2RNoBound, Vec4>);
static_assert(!sabpi::SpatialMetric<NoMetric, Vec2>);
static_assert(!sabpi::SpatialMetric<WrongReturn, Vec2>);

/// A random box and a random point inside it; for the angle coordinate the box lies in
/// [-pi, pi] like the ones a k-d tree builds from points.
template <class P, class Gen>
void random_box(PointGen& rng, Gen gen, P& lo, P& hi, P& inside) {
  const P a = gen();
  const P b = gen();
  lo = a.cwiseMin(b);
  hi = a.cwiseMax(b);
  for (int i = 0; i < P::SizeAtCompileTime; ++i) inside[i] = rng.uniform(lo[i], hi[i]);
}

}  // namespace

TEST_SUITE("spatial") {
  TEST_CASE("angle helpers") {
    using sabpi::angle_distance;
    using sabpi::angle_interval_gap;
    const double pi = std::numbers::pi;
    CHECK(angle_distance(pi - 0.1, -pi + 0.1) == doctest::Approx(0.2));
    CHECK(angle_distance(0.5, -0.5) == doctest::Approx(1.0));
    CHECK(angle_interval_gap(0.0, -1.0, 1.0) == 0.0);
    // From -pi + 0.1 to the arc [2, pi - 0.2]: 0.3 the short way round through pi.
    CHECK(angle_interval_gap(-pi + 0.1, 2.0, pi - 0.2) == doctest::Approx(0.3));
    CHECK(sabpi::interval_gap(5.0, 1.0, 2.0) == 3.0);
    CHECK(sabpi::interval_gap(1.5, 1.0, 2.0) == 0.0);
  }

  TEST_CASE("Euclidean: weighted distance and exact box distance") {
    const sabpi::EuclideanMetric<Vec2> plain;
    CHECK(plain.distance(Vec2(0, 0), Vec2(3, 4)) == doctest::Approx(5.0));
    const sabpi::EuclideanMetric<Vec2> weighted(Vec2(4.0, 0.0));  // 2|dx|, y ignored
    CHECK(weighted.distance(Vec2(0, 0), Vec2(3, 400)) == doctest::Approx(6.0));
    // The box [1,2] x [5,6] seen from (0, 0): gaps (1, 5).
    CHECK(plain.box_distance_bound(Vec2(0, 0), Vec2(1, 5), Vec2(2, 6)) ==
          doctest::Approx(std::sqrt(26.0)));
    CHECK(weighted.box_distance_bound(Vec2(0, 0), Vec2(1, 5), Vec2(2, 6)) == doctest::Approx(2.0));
  }

  TEST_CASE("box bounds are sound: never above the distance to a point of the box") {
    PointGen rng(424242);
    int violations = 0;
    SUBCASE("SE(2) x R with angle wrap") {
      const Se2RMetric m;
      int degenerate_mismatches = 0;
      for (int i = 0; i < 200000; ++i) {
        Vec4 lo, hi, p;
        random_box(
            rng, [&] { return rng.se2r(); }, lo, hi, p);
        const Vec4 q = rng.se2r();
        if (m.box_distance_bound(q, lo, hi) > m.distance(q, p)) ++violations;
        // A degenerate box is the point itself: the bound is the distance, to the bit.
        if (m.box_distance_bound(q, p, p) != m.distance(q, p)) ++degenerate_mismatches;
      }
      CHECK(degenerate_mismatches == 0);
      CHECK(violations == 0);
    }
    SUBCASE("weighted Euclidean 12-D") {
      Vec12 w;
      w << 1, 1, 1, 0, 0, 0, 0.5, 0.5, 0.5, 0, 0, 2;
      const sabpi::EuclideanMetric<Vec12> m(w);
      for (int i = 0; i < 100000; ++i) {
        Vec12 lo, hi, p;
        random_box(
            rng, [&] { return rng.cube<Vec12>(); }, lo, hi, p);
        const Vec12 q = rng.cube<Vec12>();
        if (m.box_distance_bound(q, lo, hi) > m.distance(q, p)) ++violations;
      }
      CHECK(violations == 0);
    }
  }

  TEST_CASE("the SE(2) x R bound is tight across the wrap") {
    const Se2RMetric m{.w_xy = 1.0, .w_theta = 1.0, .w_v = 1.0};
    const double pi = std::numbers::pi;
    // Query at theta = -pi + 0.05; box theta in [pi - 0.3, pi - 0.1]: 0.15 through pi.
    const Vec4 q(0, 0, -pi + 0.05, 0);
    const Vec4 lo(3, 4, pi - 0.3, -1);
    const Vec4 hi(3, 4, pi - 0.1, 1);
    CHECK(m.box_distance_bound(q, lo, hi) == doctest::Approx(5.0 + 0.15));
    CHECK(m.distance(q, Vec4(3, 4, pi - 0.1, 0)) == doctest::Approx(5.0 + 0.15));
  }
}
