// SPDX-License-Identifier: MIT
// SpatialIndex against BruteForceIndex: same id (smallest id among exact ties) on random sets
// from fixed seeds, with interleaved clear / build / insert / query, for Euclidean 2-D, 4-D,
// 12-D and for an SE(2) x R metric with angle wrap-around.

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <thread>
#include <utility>
#include <vector>

#include "sabpi/spatial/spatial.hpp"
#include "test_metrics.hpp"

namespace {

using sabpi::BruteForceIndex;
using sabpi::EuclideanMetric;
using sabpi::SpatialIndex;
using sabpi::test::PointGen;
using sabpi::test::Se2RMetric;
using sabpi::test::Vec12;
using sabpi::test::Vec2;
using sabpi::test::Vec4;

struct Counts {
  int queries = 0;
  int mismatches = 0;
};

/// Runs one randomized session: for each size, either build() from half the points or insert
/// them one by one, then interleave 0..4 inserts with queries until `size` points are stored;
/// every query is checked against the brute-force answer (id and distance, exactly).
template <class Index, class Brute, class Gen>
Counts run_session(Index& index, Brute& brute, PointGen& rng, Gen gen,
                   const std::vector<std::uint32_t>& sizes) {
  using P = typename Index::Point;
  Counts counts;
  std::uint32_t next_id = 0;
  std::vector<std::pair<P, std::uint32_t>> initial;
  for (const std::uint32_t size : sizes) {
    index.clear();
    brute.clear();
    // Ids are not dense and not in insertion order: smallest-id ties must not depend on order.
    next_id = (next_id * 7919u + 13u) % 100000u;
    const bool bulk = rng.uniform(0.0, 1.0) < 0.5;
    std::uint32_t stored = 0;
    if (bulk) {
      initial.clear();
      for (std::uint32_t i = 0; i < size / 2; ++i) initial.emplace_back(gen(), next_id + 3 * i);
      if (rng.uniform(0.0, 1.0) < 0.5) {
        index.build(initial);
        brute.build(initial);
      } else {
        // Bulk insertion on top of a few single inserts (and of the trees they built).
        for (std::uint32_t i = 0; i < 40; ++i) {
          const P p = gen();
          index.insert(p, 2000000u + i);
          brute.insert(p, 2000000u + i);
        }
        index.insert_bulk(initial);
        brute.insert_bulk(initial);
        stored += 40;
      }
      stored += size / 2;
    }
    std::uint32_t id = next_id + 3 * stored + 1;
    while (stored < size) {
      const std::uint32_t k = std::min(rng.index(5), size - stored);
      for (std::uint32_t j = 0; j < k; ++j) {
        const P p = gen();
        // Some duplicates of earlier points, to exercise exact ties.
        index.insert(p, id);
        brute.insert(p, id);
        if (rng.uniform(0.0, 1.0) < 0.05) {
          index.insert(p, id + 1000003u);
          brute.insert(p, id + 1000003u);
          ++stored;
        }
        id += 2;
        ++stored;
      }
      REQUIRE(index.size() == brute.size());
      if (index.empty()) continue;
      const P q = gen();
      const auto got = index.nearest_neighbor(q);
      const auto want = brute.nearest_neighbor(q);
      ++counts.queries;
      if (got.id != want.id || got.distance != want.distance) ++counts.mismatches;
    }
    // A final burst of queries on the complete set.
    for (int i = 0; i < 50 && !index.empty(); ++i) {
      const P q = gen();
      ++counts.queries;
      if (index.nearest(q) != brute.nearest(q)) ++counts.mismatches;
    }
  }
  return counts;
}

const std::vector<std::uint32_t> sizes = {1, 2, 3, 7, 8, 9, 31, 32, 33, 64, 100, 257, 1000, 5000};

}  // namespace

TEST_SUITE("spatial") {
  TEST_CASE("SpatialIndex equals brute force: Euclidean") {
    PointGen rng(20261212);
    SUBCASE("2-D") {
      SpatialIndex<Vec2, EuclideanMetric<Vec2>> index;
      BruteForceIndex<Vec2, EuclideanMetric<Vec2>> brute;
      const auto c = run_session(
          index, brute, rng, [&] { return rng.cube<Vec2>(); }, sizes);
      CHECK(c.queries > 2000);
      CHECK(c.mismatches == 0);
    }
    SUBCASE("4-D, small leaves and buffer") {
      SpatialIndex<Vec4, EuclideanMetric<Vec4>> index({}, {.leaf_size = 1, .buffer_size = 1});
      BruteForceIndex<Vec4, EuclideanMetric<Vec4>> brute;
      const auto c = run_session(
          index, brute, rng, [&] { return rng.cube<Vec4>(); }, sizes);
      CHECK(c.queries > 2000);
      CHECK(c.mismatches == 0);
    }
    SUBCASE("4-D, merges capped at 64 points: many trees, the same answers") {
      SpatialIndex<Vec4, EuclideanMetric<Vec4>> index({}, {.buffer_size = 8, .max_merge = 64});
      BruteForceIndex<Vec4, EuclideanMetric<Vec4>> brute;
      const auto c = run_session(
          index, brute, rng, [&] { return rng.cube<Vec4>(); }, sizes);
      CHECK(c.queries > 2000);
      CHECK(c.mismatches == 0);
      // 5000 points inserted one by one, in trees of at most 64 (uncapped: about 8 trees).
      index.clear();
      for (std::uint32_t i = 0; i < 5000; ++i) index.insert(rng.cube<Vec4>(), i);
      CHECK(index.size() == 5000);
      CHECK(index.num_trees() >= 5000 / 64);
    }
    SUBCASE("12-D weighted, half the coordinates ignored") {
      Vec12 w;
      w << 1, 1, 1, 0, 0, 0, 0.5, 0.5, 0.5, 0, 0, 0;
      SpatialIndex<Vec12, EuclideanMetric<Vec12>> index{EuclideanMetric<Vec12>(w)};
      BruteForceIndex<Vec12, EuclideanMetric<Vec12>> brute{EuclideanMetric<Vec12>(w)};
      const auto c = run_session(
          index, brute, rng, [&] { return rng.cube<Vec12>(); }, sizes);
      CHECK(c.queries > 2000);
      CHECK(c.mismatches == 0);
    }
  }

  TEST_CASE("SpatialIndex equals brute force: SE(2) x R with angle wrap") {
    PointGen rng(7);
    SpatialIndex<Vec4, Se2RMetric> index;
    BruteForceIndex<Vec4, Se2RMetric> brute;
    static_assert(decltype(index)::uses_tree);
    const auto c = run_session(
        index, brute, rng, [&] { return rng.se2r(); }, sizes);
    CHECK(c.queries > 2000);
    CHECK(c.mismatches == 0);
    // The index survives reuse: a second session on the same objects.
    const auto c2 = run_session(index, brute, rng, [&] { return rng.se2r(); }, {5000, 10, 1000});
    CHECK(c2.mismatches == 0);
  }

  TEST_CASE("wrap-around: the nearest point across theta = pi is found") {
    SpatialIndex<Vec4, Se2RMetric> index({}, {.leaf_size = 2, .buffer_size = 4});
    std::vector<std::pair<Vec4, std::uint32_t>> pts;
    // Points at theta = pi - 0.1 (id 0) and a spread of others at theta near 0.
    pts.emplace_back(Vec4(0, 0, std::numbers::pi - 0.1, 0), 0);
    for (std::uint32_t i = 1; i < 100; ++i) pts.emplace_back(Vec4(0, 0, 0.01 * i - 0.5, 0), i);
    index.build(pts);
    // Query at theta = -pi + 0.1: 0.2 from id 0 the short way round; others >= pi - 0.6 away.
    const auto nn = index.nearest_neighbor(Vec4(0, 0, -std::numbers::pi + 0.1, 0));
    CHECK(nn.id == 0);
    CHECK(nn.distance == doctest::Approx(0.5 * 0.2));
  }

  TEST_CASE("metric without a box bound: SpatialIndex falls back to a scan") {
    using sabpi::test::Se2RNoBound;
    static_assert(!SpatialIndex<Vec4, Se2RNoBound>::uses_tree);
    PointGen rng(99);
    SpatialIndex<Vec4, Se2RNoBound> index;
    BruteForceIndex<Vec4, Se2RMetric> brute;
    const auto c = run_session(index, brute, rng, [&] { return rng.se2r(); }, {1, 50, 1000});
    CHECK(c.mismatches == 0);
    CHECK(index.num_trees() == 0);
  }

  TEST_CASE("MetricRef forwards with or without the bound") {
    const Se2RMetric m{.w_xy = 2.0, .w_theta = 1.0, .w_v = 0.0};
    using Ref = sabpi::MetricRef<Se2RMetric>;
    static_assert(sabpi::BoxBoundedMetric<Ref, Vec4>);
    static_assert(!sabpi::BoxBoundedMetric<sabpi::MetricRef<sabpi::test::Se2RNoBound>, Vec4>);
    static_assert(sabpi::SpatialMetric<sabpi::MetricRef<sabpi::test::Se2RNoBound>, Vec4>);
    PointGen rng(5);
    SpatialIndex<Vec4, Ref> index{Ref(m)};
    BruteForceIndex<Vec4, Se2RMetric> brute{m};
    const auto c = run_session(index, brute, rng, [&] { return rng.se2r(); }, {200, 2000});
    CHECK(c.mismatches == 0);
  }

  TEST_CASE("filtered queries equal filtered brute force") {
    PointGen rng(3);
    SpatialIndex<Vec4, Se2RMetric> index;
    BruteForceIndex<Vec4, Se2RMetric> brute;
    for (std::uint32_t i = 0; i < 3000; ++i) {
      const Vec4 p = rng.se2r();
      index.insert(p, i);
      brute.insert(p, i);
    }
    const auto every_third = [](std::uint32_t id) { return id % 3 == 0; };
    for (int i = 0; i < 300; ++i) {
      const Vec4 q = rng.se2r();
      const auto got = index.nearest_neighbor_if(q, every_third);
      const auto want = brute.nearest_neighbor_if(q, every_third);
      REQUIRE(got.id == want.id);
      CHECK(got.id % 3 == 0);
    }
    const auto none = index.nearest_neighbor_if(Vec4::Zero(), [](std::uint32_t) { return false; });
    CHECK(!none);
    CHECK(none.id == sabpi::no_neighbor);
  }

  TEST_CASE("approximate search: within (1 + eps) of the exact distance, and fewer distances") {
    // A metric that counts its distance calls, to see that the approximation prunes more.
    struct CountingMetric {
      Se2RMetric inner;
      std::uint64_t* calls;
      double distance(const Vec4& a, const Vec4& b) const {
        ++*calls;
        return inner.distance(a, b);
      }
      double box_distance_bound(const Vec4& q, const Vec4& lo, const Vec4& hi) const {
        return inner.box_distance_bound(q, lo, hi);
      }
    };
    for (const double eps : {0.25, 1.0, 3.0}) {
      CAPTURE(eps);
      PointGen rng(11);
      std::uint64_t exact_calls = 0;
      std::uint64_t approx_calls = 0;
      SpatialIndex<Vec4, CountingMetric> exact(CountingMetric{{}, &exact_calls});
      SpatialIndex<Vec4, CountingMetric> approx(CountingMetric{{}, &approx_calls},
                                                {.approximation = eps});
      BruteForceIndex<Vec4, Se2RMetric> brute;
      std::vector<Vec4> points;
      int strictly_farther = 0;
      for (std::uint32_t i = 0; i < 20000; ++i) {
        const Vec4 p = rng.se2r();
        points.push_back(p);
        exact.insert(p, i);
        approx.insert(p, i);
        brute.insert(p, i);
        if (i % 10 != 0) continue;
        // Queries drawn from a wider box than the points, as an RRT's samples are.
        Vec4 q = rng.se2r();
        q.head<2>() *= 1.5;
        const auto want = brute.nearest_neighbor(q);
        const auto got = approx.nearest_neighbor(q);
        REQUIRE(got.id != sabpi::no_neighbor);
        CHECK(got.distance == Se2RMetric{}.distance(q, points[got.id]));
        CHECK(got.distance >= want.distance);
        CHECK(got.distance <= (1.0 + eps) * want.distance);
        strictly_farther += got.distance > want.distance;
        CHECK(exact.nearest_neighbor(q).id == want.id);
      }
      // It really approximates (some answers are not the nearest) and saves work.
      CHECK(strictly_farther > 0);
      CHECK(approx_calls < exact_calls);
      MESSAGE("eps ", eps, ": distance calls ", approx_calls, " against ", exact_calls);
    }
  }

  TEST_CASE("degenerate inputs") {
    SUBCASE("empty index answers no_neighbor") {
      SpatialIndex<Vec2, EuclideanMetric<Vec2>> index;
      CHECK(index.empty());
      CHECK(!index.nearest_neighbor(Vec2::Zero()));
    }
    SUBCASE("one point") {
      SpatialIndex<Vec2, EuclideanMetric<Vec2>> index;
      index.insert(Vec2(3, 4), 42);
      CHECK(index.size() == 1);
      const auto nn = index.nearest_neighbor(Vec2::Zero());
      CHECK(nn.id == 42);
      CHECK(nn.distance == doctest::Approx(5.0));
    }
    SUBCASE("all points equal: the smallest id wins, whatever the insertion order") {
      SpatialIndex<Vec4, Se2RMetric> index({}, {.leaf_size = 4, .buffer_size = 8});
      std::vector<std::pair<Vec4, std::uint32_t>> pts;
      for (std::uint32_t i = 0; i < 1000; ++i) pts.emplace_back(Vec4(1, 1, 3, 0), 5000 - 3 * i);
      index.build(pts);
      for (std::uint32_t i = 0; i < 500; ++i) index.insert(Vec4(1, 1, 3, 0), 9000 - i);
      CHECK(index.size() == 1500);
      CHECK(index.num_trees() >= 2);
      CHECK(index.nearest(Vec4(0, 0, 0, 0)) == 5000 - 3 * 999);
      CHECK(index.nearest(Vec4(1, 1, 3, 0)) == 5000 - 3 * 999);
    }
    SUBCASE("collinear points with duplicates") {
      SpatialIndex<Vec2, EuclideanMetric<Vec2>> index({}, {.leaf_size = 3, .buffer_size = 5});
      BruteForceIndex<Vec2, EuclideanMetric<Vec2>> brute;
      for (std::uint32_t i = 0; i < 2000; ++i) {
        const double t = static_cast<double>(i % 700);  // each t occurs two or three times
        index.insert(Vec2(t, 2 * t), i);
        brute.insert(Vec2(t, 2 * t), i);
      }
      PointGen rng(11);
      for (int i = 0; i < 500; ++i) {
        const Vec2 q(rng.uniform(-10, 710), rng.uniform(-10, 1410));
        REQUIRE(index.nearest(q) == brute.nearest(q));
      }
      // Exactly on a point with three copies (ids 100, 800, 1500): the smallest id.
      CHECK(index.nearest(Vec2(100, 200)) == 100);
    }
  }

  TEST_CASE("the forest stays logarithmic and memory is reused across clear()") {
    SpatialIndex<Vec2, EuclideanMetric<Vec2>> index({}, {.leaf_size = 8, .buffer_size = 16});
    PointGen rng(1);
    for (std::uint32_t i = 0; i < 100000; ++i) index.insert(rng.cube<Vec2>(), i);
    CHECK(index.size() == 100000);
    // 100000 / 16 = 6250 < 2^13: a binary counter has at most 13 trees.
    CHECK(index.num_trees() <= 13);
    index.clear();
    CHECK(index.empty());
    CHECK(index.num_trees() == 0);
    index.insert(Vec2(0, 0), 1);
    CHECK(index.nearest(Vec2(1, 1)) == 1);
  }

  TEST_CASE("deferred merges: the same answers before, during and after, built on another thread") {
    // The parallel planner's cycle: a batch of inserts, the merges it calls for prepared, built
    // on another thread while this one queries, committed; queries always equal brute force.
    SpatialIndex<Vec4, EuclideanMetric<Vec4>> index({}, {.leaf_size = 4, .buffer_size = 8});
    index.defer_merges(true);
    BruteForceIndex<Vec4, EuclideanMetric<Vec4>> brute;
    PointGen rng(20261218);
    int queries = 0;
    int mismatches = 0;
    int merged = 0;
    auto query = [&] {
      const Vec4 q = rng.cube<Vec4>();
      ++queries;
      const auto got = index.nearest_neighbor(q);
      const auto want = brute.nearest_neighbor(q);
      if (got.id != want.id || got.distance != want.distance) ++mismatches;
    };
    std::uint32_t id = 0;
    for (int batch = 0; batch < 400; ++batch) {
      const std::uint32_t n = rng.index(40);
      int fills = 0;  // inserts that reported a full buffer: once per filling
      for (std::uint32_t i = 0; i < n; ++i) {
        const Vec4 p = rng.cube<Vec4>();
        fills += index.insert(p, id) ? 1 : 0;
        brute.insert(p, id);
        ++id;
      }
      const auto job = index.prepare_merge();
      CHECK(!index.prepare_merge());  // one at a time
      REQUIRE(fills == (job ? 1 : 0));
      if (job) {
        ++merged;
        std::thread builder([&] { job->run(); });
        for (int i = 0; i < 5; ++i) query();
        builder.join();
        query();  // built, not yet committed: still the old forest
        index.commit_merge();
      }
      if (index.size() > 0) query();
      REQUIRE(index.size() == brute.size());
    }
    CHECK(merged > 100);
    CHECK(queries > 1000);
    CHECK(mismatches == 0);
    // Every point is still there once: id_at enumerates the ids inserted.
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < index.size(); ++i) ids.push_back(index.id_at(i));
    std::sort(ids.begin(), ids.end());
    CHECK(ids.size() == id);
    CHECK(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
    CHECK(ids.back() == id - 1);
    // The forest stays logarithmic (the merges are the same rule as one insert's).
    CHECK(index.num_trees() <= 14);
    // Without a merge, a deferring index keeps everything in its buffer and still answers.
    index.clear();
    brute.clear();
    CHECK(!index.prepare_merge());
    for (std::uint32_t i = 0; i < 100; ++i) {
      const Vec4 p = rng.cube<Vec4>();
      index.insert(p, i);
      brute.insert(p, i);
    }
    CHECK(index.num_trees() == 0);
    query();
    CHECK(mismatches == 0);
  }
}
