// SPDX-License-Identifier: MIT
// Nearest-neighbour indices for the Explore step: SpatialIndex (Bentley-Saxe forest of k-d
// trees) vs BruteForceIndex vs nanoflann's KDTreeSingleIndexDynamicAdaptor (Euclidean only).
//
// Workloads, n = 10^3 .. 10^6 points:
//   BM_Workload_*     rebuild from n points, then 1000 x (query + 2 inserts): one planner
//                     iteration (the rebuild is inside the timed loop: the planner pays it).
//   BM_QueryInsert_*  the same 1000 x (query + 2 inserts) without the rebuild (timer paused).
//   BM_Grow_*         the RRT baseline's pattern: from one point, n x (query + insert).
//   BM_Build_*        the rebuild alone (build(); nanoflann: a new adaptor over the cloud).
//   BM_InsertAll_*    the rebuild by clear() and n single inserts.
//   BM_Query_*        pure queries on a static set.
// Counters: queries/s (rate), points (n). Points uniform in [-1, 1]^4 (Euclidean) or in
// [0, 10]^2 x [-pi, pi] x [-1, 1] (SE(2) x R, OMPL's compound car metric).

#include <benchmark/benchmark.h>
// nanoflann (Debian libnanoflann-dev) is optional: without it only sabpi's indices run.
#if __has_include(<nanoflann.hpp>)
#define SABPI_BENCH_NANOFLANN 1
// nanoflann 1.4.3 copies a tree whose root box is unset: a false -Wmaybe-uninitialized.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#else
#define SABPI_BENCH_NANOFLANN 0
#endif

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "sabpi/spatial/spatial.hpp"

namespace {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Euclid4 = sabpi::EuclideanMetric<Vec4>;

constexpr int kOps = 1000;  // expansions per planner iteration (the paper's k)

/// OMPL's SE(2) x R compound distance: |dxy| + 0.5 angle_distance + 0.25 |dv|.
struct Se2RMetric {
  double distance(const Vec4& a, const Vec4& b) const {
    const double dx = a[0] - b[0];
    const double dy = a[1] - b[1];
    return std::sqrt(dx * dx + dy * dy) + 0.5 * sabpi::angle_distance(a[2], b[2]) +
           0.25 * std::abs(a[3] - b[3]);
  }
  double box_distance_bound(const Vec4& q, const Vec4& lo, const Vec4& hi) const {
    const double dx = sabpi::interval_gap(q[0], lo[0], hi[0]);
    const double dy = sabpi::interval_gap(q[1], lo[1], hi[1]);
    return std::sqrt(dx * dx + dy * dy) + 0.5 * sabpi::angle_interval_gap(q[2], lo[2], hi[2]) +
           0.25 * sabpi::interval_gap(q[3], lo[3], hi[3]);
  }
};

/// The quadcopter: 12 states, the metric sees position and velocity only.
sabpi::EuclideanMetric<Vec12> quad_metric() {
  Vec12 w;
  w << 1, 1, 1, 0, 0, 0, 0.25, 0.25, 0.25, 0, 0, 0;
  return sabpi::EuclideanMetric<Vec12>(w);
}

template <class P>
struct Data {
  std::vector<std::pair<P, std::uint32_t>> initial;
  std::vector<P> queries;
  std::vector<P> inserts;
};

template <class P>
P random_point(std::mt19937_64& rng, bool se2r) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  P p;
  for (int i = 0; i < P::SizeAtCompileTime; ++i) p[i] = u(rng);
  if constexpr (P::SizeAtCompileTime == 4) {
    if (se2r) {
      p[0] = 5.0 * (p[0] + 1.0);
      p[1] = 5.0 * (p[1] + 1.0);
      p[2] *= std::numbers::pi;
    }
  }
  return p;
}

template <class P>
Data<P> make_data(std::size_t n, bool se2r) {
  std::mt19937_64 rng(12345 + n);
  Data<P> d;
  d.initial.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    d.initial.emplace_back(random_point<P>(rng, se2r), static_cast<std::uint32_t>(i));
  }
  for (int i = 0; i < kOps; ++i) d.queries.push_back(random_point<P>(rng, se2r));
  for (int i = 0; i < 2 * kOps; ++i) d.inserts.push_back(random_point<P>(rng, se2r));
  return d;
}

// --- sabpi indices -----------------------------------------------------------------------

template <class Index>
void query_insert_loop(Index& index, const Data<typename Index::Point>& d, std::uint32_t n) {
  for (int i = 0; i < kOps; ++i) {
    benchmark::DoNotOptimize(index.nearest(d.queries[i]));
    index.insert(d.inserts[2 * i], n + 2 * i);
    index.insert(d.inserts[2 * i + 1], n + 2 * i + 1);
  }
}

template <class Index, bool Se2r = false>
void BM_Workload(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = make_data<typename Index::Point>(n, Se2r);
  Index index;
  index.reserve(n + 2 * kOps);
  for (auto _ : state) {
    index.build(d.initial);
    query_insert_loop(index, d, static_cast<std::uint32_t>(n));
  }
  state.counters["queries/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kOps,
                                                   benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(n);
}

template <class Index, bool Se2r = false>
void BM_QueryInsert(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = make_data<typename Index::Point>(n, Se2r);
  Index index;
  index.reserve(n + 2 * kOps);
  for (auto _ : state) {
    state.PauseTiming();
    index.build(d.initial);
    state.ResumeTiming();
    query_insert_loop(index, d, static_cast<std::uint32_t>(n));
  }
  state.counters["queries/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * kOps,
                                                   benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(n);
}

template <class Index, bool Se2r = false>
void BM_Build(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = make_data<typename Index::Point>(n, Se2r);
  Index index;
  index.reserve(n);
  for (auto _ : state) {
    index.build(d.initial);
    benchmark::ClobberMemory();
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(n);
}

/// The kinodynamic RRT pattern (OMPL's control::RRT, the baseline grown from the whole tree):
/// from one point, n iterations of one query and one insert. Counter: iterations/s.
template <class Index, bool Se2r = false>
void BM_Grow(benchmark::State& state) {
  using P = typename Index::Point;
  const auto n = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(777);
  std::vector<P> queries(n);
  std::vector<P> points(n);
  for (auto& q : queries) q = random_point<P>(rng, Se2r);
  for (auto& p : points) p = random_point<P>(rng, Se2r);
  Index index;
  index.reserve(n + 1);
  for (auto _ : state) {
    state.PauseTiming();
    index.build(std::vector<std::pair<P, std::uint32_t>>{{points[0], 0}});
    state.ResumeTiming();
    for (std::size_t i = 0; i < n; ++i) {
      benchmark::DoNotOptimize(index.nearest(queries[i]));
      index.insert(points[i], static_cast<std::uint32_t>(i + 1));
    }
  }
  state.counters["iterations/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(n);
}

/// The rebuild by single inserts after clear(), the way to avoid (insert_bulk or build).
template <class Index, bool Se2r = false>
void BM_InsertAll(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = make_data<typename Index::Point>(n, Se2r);
  Index index;
  index.reserve(n);
  for (auto _ : state) {
    index.clear();
    for (const auto& [p, id] : d.initial) index.insert(p, id);
    benchmark::ClobberMemory();
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(n);
}

template <class Index, bool Se2r = false>
void BM_Query(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto d = make_data<typename Index::Point>(n, Se2r);
  Index index;
  index.build(d.initial);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(index.nearest(d.queries[i]));
    i = i + 1 == d.queries.size() ? 0 : i + 1;
  }
  state.counters["queries/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(n);
}

#if SABPI_BENCH_NANOFLANN
// --- nanoflann ----------------------------------------------------------------------------

struct Cloud {
  std::vector<Vec4> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t k) const { return pts[i][k]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const {
    return false;
  }
};
using NanoTree =
    nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud,
                                               4>;

/// nanoflann's dynamic adaptor behind the sabpi interface. It has no clear(): a rebuild
/// constructs a new adaptor over the new cloud.
class NanoIndex {
 public:
  using Point = Vec4;
  void reserve(std::size_t n) { cloud_.pts.reserve(n); }
  void build(const std::vector<std::pair<Vec4, std::uint32_t>>& items) {
    tree_.reset();
    cloud_.pts.clear();
    for (const auto& [p, id] : items) cloud_.pts.push_back(p);
    tree_.emplace(4, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  }
  void insert(const Vec4& p, std::uint32_t) {
    cloud_.pts.push_back(p);
    const std::size_t i = cloud_.pts.size() - 1;
    tree_->addPoints(i, i);
  }
  std::uint32_t nearest(const Vec4& q) const {
    std::size_t idx = 0;
    double d2 = 0;
    nanoflann::KNNResultSet<double> rs(1);
    rs.init(&idx, &d2);
    tree_->findNeighbors(rs, q.data(), nanoflann::SearchParams());
    return static_cast<std::uint32_t>(idx);
  }

 private:
  Cloud cloud_;
  std::optional<NanoTree> tree_;
};

#endif  // SABPI_BENCH_NANOFLANN

using Spatial4 = sabpi::SpatialIndex<Vec4, Euclid4>;
using Brute4 = sabpi::BruteForceIndex<Vec4, Euclid4>;
using SpatialSe2r = sabpi::SpatialIndex<Vec4, Se2RMetric>;
using BruteSe2r = sabpi::BruteForceIndex<Vec4, Se2RMetric>;

struct QuadSpatial : sabpi::SpatialIndex<Vec12, sabpi::EuclideanMetric<Vec12>> {
  QuadSpatial() : SpatialIndex(quad_metric()) {}
};
struct QuadBrute : sabpi::BruteForceIndex<Vec12, sabpi::EuclideanMetric<Vec12>> {
  QuadBrute() : BruteForceIndex(quad_metric()) {}
};

void sizes(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond);
}
/// A fixed iteration count: the paused rebuild would otherwise dominate the wall time.
void sizes_paused(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond)->Iterations(30);
}
/// OMPL's reference points: 10^4 iterations, and a tree of 54k vertices.
void grow_sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10000)->Arg(54000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
}
void sizes_brute(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMicrosecond)->MinTime(0.2);
}

}  // namespace

BENCHMARK(BM_Workload<Spatial4>)->Apply(sizes);
#if SABPI_BENCH_NANOFLANN
BENCHMARK(BM_Workload<NanoIndex>)->Apply(sizes);
#endif
BENCHMARK(BM_Workload<Brute4>)->Apply(sizes_brute);
BENCHMARK(BM_Workload<SpatialSe2r, true>)->Apply(sizes);
BENCHMARK(BM_Workload<BruteSe2r, true>)->Apply(sizes_brute);
BENCHMARK(BM_Workload<QuadSpatial>)->Apply(sizes);

BENCHMARK(BM_QueryInsert<Spatial4>)->Apply(sizes_paused);
#if SABPI_BENCH_NANOFLANN
BENCHMARK(BM_QueryInsert<NanoIndex>)->Apply(sizes_paused);
#endif
BENCHMARK(BM_QueryInsert<SpatialSe2r, true>)->Apply(sizes_paused);

BENCHMARK(BM_Grow<SpatialSe2r, true>)->Apply(grow_sizes);
BENCHMARK(BM_Grow<Spatial4>)->Apply(grow_sizes);
#if SABPI_BENCH_NANOFLANN
BENCHMARK(BM_Grow<NanoIndex>)->Apply(grow_sizes);
#endif

BENCHMARK(BM_Build<Spatial4>)->Apply(sizes);
#if SABPI_BENCH_NANOFLANN
BENCHMARK(BM_Build<NanoIndex>)->Apply(sizes);
#endif
BENCHMARK(BM_Build<SpatialSe2r, true>)->Apply(sizes);
BENCHMARK(BM_InsertAll<Spatial4>)->Apply(sizes);

BENCHMARK(BM_Query<Spatial4>)->Apply(sizes);
#if SABPI_BENCH_NANOFLANN
BENCHMARK(BM_Query<NanoIndex>)->Apply(sizes);
#endif
BENCHMARK(BM_Query<Brute4>)->Apply(sizes_brute);
BENCHMARK(BM_Query<SpatialSe2r, true>)->Apply(sizes);
BENCHMARK(BM_Query<BruteSe2r, true>)->Apply(sizes_brute);
BENCHMARK(BM_Query<QuadSpatial>)->Apply(sizes);
BENCHMARK(BM_Query<QuadBrute>)->Apply(sizes_brute);
