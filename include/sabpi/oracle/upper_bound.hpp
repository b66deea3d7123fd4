// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The oracle upper bound (docs/oracle.md): the exact optimal value of a problem relaxed to a point
/// robot that moves freely and instantly through the free workspace. Hard obstacles, region
/// geometry and topology, observations, memory bits, labels and the task automaton are kept;
/// dynamics, speed and fuel are dropped. The relaxation is a finite MDP over (cell of the
/// workspace, belief), solved by value iteration. Written once for every `Problem`; the
/// construction, its guarantee and measured figures are in docs/oracle.md.

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/problem/problem.hpp"

namespace sabpi {

/// Settings of `oracle_upper_bound`.
struct OracleParams {
  /// The workspace coordinates: the first `dims` state coordinates (2 or 3), boxed by the
  /// problem's `sample_lower` / `sample_upper` on them. They must include every coordinate
  /// that obstacles and regions read, except those the embedding holds at a value every valid
  /// state shares (e.g. Rock-Sample's fuel >= 0): a 2-D slice of a 3-D problem (Fire Detection
  /// with dims = 2) is not a bound. 0 (the default) takes the dynamics' `workspace_dim` (the
  /// library's models declare it: 2 for the cars and planar integrators, 3 for the
  /// quadcopter), or 2 for dynamics that declare none.
  int dims = 0;
  /// Voxels per axis of the workspace box (the grid step is (upper - lower) / resolution);
  /// 0 picks 200 in 2-D and 64 in 3-D (grid steps 0.05 m and 0.16 / 0.125 / 0.0625 m on the
  /// benchmarks' workspaces).
  int resolution = 0;

  /// The resolution used for a workspace of `dims` (resolved) dimensions.
  int voxels_per_axis() const { return resolution > 0 ? resolution : dims == 3 ? 64 : 200; }
  /// Value iteration stops when no value changes by more than this in a sweep ...
  double tolerance = 1e-12;
  /// ... or after this many sweeps (then `converged` is false).
  std::size_t max_iterations = 100000;
  /// Treat beliefs equal up to rounding (probabilities rounded to 2^-48) as one MDP state:
  /// the same looks in another order give posteriors that differ in the last bits. Off, every
  /// interned belief is its own state (exact, and many more states on Fire Detection).
  bool merge_rounding = true;
  /// Cap on the (cell, belief) states enumerated; beyond it the function throws.
  std::size_t max_states = 20'000'000;

  void validate() const {
    detail::require(dims == 0 || dims == 2 || dims == 3, "oracle.dims", dims,
                    "must be 2 or 3 (0: the dynamics' workspace_dim)");
    detail::require(resolution >= 0 && resolution <= 4096, "oracle.resolution", resolution,
                    "must lie in [0, 4096] (0: the default for dims)");
    detail::require(tolerance >= 0, "oracle.tolerance", tolerance, "must be >= 0");
  }
};

/// What `oracle_upper_bound` computed.
struct OracleResult {
  double value = 0;            ///< the optimal value of the relaxed problem (the bound)
  std::size_t cells = 0;       ///< cells of the workspace (nodes of the adjacency graph)
  std::size_t edges = 0;       ///< undirected cell adjacencies
  std::size_t states = 0;      ///< reachable (cell, belief) states of the MDP
  std::size_t beliefs = 0;     ///< distinct beliefs of those states (up to rounding)
  std::size_t iterations = 0;  ///< value-iteration sweeps
  bool converged = false;      ///< the last sweep changed no value by more than the tolerance
  std::size_t free_voxels = 0;
  int dims = 0;        ///< workspace dimension used
  int resolution = 0;  ///< voxels per axis used
  double seconds = 0;  ///< wall time of the whole computation
};

/// One cell: a connected set of free voxels that share one region signature.
struct OracleCell {
  RegionMask occupancy = 0;     ///< the labeled regions containing the cell
  RegionMask observations = 0;  ///< the observation regions containing the cell
  std::size_t voxels = 0;       ///< voxels carrying this cell (a boundary voxel carries several)
  Eigen::VectorXd point;        ///< a sample point of the cell (workspace coordinates)
};

/// The cells of the free workspace and their adjacency (see `oracle_cell_graph`).
struct OracleCellGraph {
  std::vector<OracleCell> cells;
  std::vector<std::vector<std::size_t>> adjacent;  ///< sorted, without the cell itself
  std::size_t start = 0;                           ///< the cell of the start state
  std::size_t free_voxels = 0;
  std::size_t edges() const {
    std::size_t n = 0;
    for (const auto& a : adjacent) n += a.size();
    return n / 2;
  }
};

/// \brief The default embedding of a workspace point into a full state: the start state with
/// its first `position.size()` coordinates replaced.
///
/// The other coordinates (heading, speed, attitude, rates, fuel) keep their start values, so
/// they pass the dynamics' validity checks. For Rock-Sample this keeps the start's fuel (0.5 of
/// a tank, positive): the relaxation drops fuel, and `G fuel` holds everywhere.
template <class State>
struct StartEmbedding {
  State start;
  State operator()(const Eigen::VectorXd& position) const {
    State x = start;
    for (Eigen::Index i = 0; i < position.size(); ++i) x[i] = position[i];
    return x;
  }
};

namespace detail {

/// Union-find with path halving and union by size.
class OracleDisjointSets {
 public:
  explicit OracleDisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::size_t> parent_, size_;
};

struct OracleSignatureHash {
  std::size_t operator()(const std::pair<RegionMask, RegionMask>& s) const {
    return std::hash<std::uint64_t>{}(s.first * 0x9e3779b97f4a7c15ULL ^ s.second);
  }
};

/// The workspace dimension a dynamics type declares: `workspace_dim` of its model (through
/// `model()`, as `Integrated` and `WithObstacles` expose it) or of itself; 2 otherwise.
template <class D>
int oracle_workspace_dim(const D& dynamics) {
  if constexpr (requires { std::remove_cvref_t<decltype(dynamics.model())>::workspace_dim; })
    return std::remove_cvref_t<decltype(dynamics.model())>::workspace_dim;
  else if constexpr (requires { D::workspace_dim; })
    return D::workspace_dim;
  else
    return 2;
}

/// `params` with `dims` = 0 replaced by the problem's workspace dimension.
template <class Problem>
OracleParams oracle_resolve(const Problem& problem, OracleParams params) {
  params.validate();
  if (params.dims == 0) params.dims = oracle_workspace_dim(problem.dynamics);
  params.validate();
  return params;
}

}  // namespace detail

/// \brief The region-cell adjacency graph of the free workspace (docs/oracle.md), the graph that
/// `oracle_upper_bound` walks.
///
/// The workspace box (the problem's sampling box on the first `params.dims` coordinates) is cut
/// into `params.voxels_per_axis()` voxels per axis. Each voxel is sampled at its centre and its
/// corners (and the start voxel also at the start). A sample point is free iff
/// `problem.dynamics.is_valid(embed(point))`; its signature is the pair (labeled regions,
/// observation regions) containing `embed(point)`. A voxel is free iff any of its sample
/// points is, and it carries every signature of its free sample points. A cell is a connected
/// component, under face adjacency, of the free voxels that carry one signature; two cells are
/// adjacent iff one voxel carries both or two face-adjacent free voxels carry them. Every
/// choice errs towards more freedom and more connections, which can only raise the bound; what
/// the sampling can miss (features thinner than the grid step) is stated in docs/oracle.md.
template <class Problem, class Embed>
OracleCellGraph oracle_cell_graph(const Problem& problem, Embed embed,
                                  const OracleParams& requested) {
  const OracleParams params = detail::oracle_resolve(problem, requested);
  const int d = params.dims;
  detail::require(problem.start.size() >= d, "oracle.dims", d,
                  "exceeds the state dimension " + std::to_string(problem.start.size()));
  const auto n = static_cast<std::size_t>(params.voxels_per_axis());
  Eigen::VectorXd lo(d), step(d);
  for (int i = 0; i < d; ++i) {
    lo[i] = problem.sample_lower[i];
    step[i] = (problem.sample_upper[i] - problem.sample_lower[i]) / static_cast<double>(n);
    detail::require(step[i] > 0, "oracle: sample box axis " + std::to_string(i), step[i],
                    "must have a positive width");
  }
  const std::size_t voxels = d == 2 ? n * n : n * n * n;
  const std::size_t corners_per_axis = n + 1;
  const std::size_t corner_count = d == 2 ? corners_per_axis * corners_per_axis
                                          : corners_per_axis * corners_per_axis * corners_per_axis;

  // Signatures are interned; kNotFree marks an invalid sample point.
  constexpr std::uint32_t kNotFree = ~std::uint32_t{0};
  std::unordered_map<std::pair<RegionMask, RegionMask>, std::uint32_t, detail::OracleSignatureHash>
      signature_ids;
  std::vector<std::pair<RegionMask, RegionMask>> signatures;
  Eigen::VectorXd point(d);
  auto sample = [&](const Eigen::VectorXd& p) -> std::uint32_t {
    const auto x = embed(p);
    if (!problem.dynamics.is_valid(x)) return kNotFree;
    const std::pair<RegionMask, RegionMask> sig{problem.model.occupancy(x),
                                                problem.model.unvisited_observations(x, 0)};
    const auto [it, inserted] =
        signature_ids.try_emplace(sig, static_cast<std::uint32_t>(signatures.size()));
    if (inserted) signatures.push_back(sig);
    return it->second;
  };
  auto coords = [&](std::size_t index, std::size_t per_axis, std::size_t out[3]) {
    out[0] = index % per_axis;
    out[1] = (index / per_axis) % per_axis;
    out[2] = index / (per_axis * per_axis);
  };

  std::vector<std::uint32_t> corner_sig(corner_count), centre_sig(voxels);
  std::size_t c[3];
  for (std::size_t i = 0; i < corner_count; ++i) {
    coords(i, corners_per_axis, c);
    for (int a = 0; a < d; ++a) point[a] = lo[a] + static_cast<double>(c[a]) * step[a];
    corner_sig[i] = sample(point);
  }
  for (std::size_t v = 0; v < voxels; ++v) {
    coords(v, n, c);
    for (int a = 0; a < d; ++a) point[a] = lo[a] + (static_cast<double>(c[a]) + 0.5) * step[a];
    centre_sig[v] = sample(point);
  }
  // The start voxel (clamped into the box) also samples the start itself.
  Eigen::VectorXd start_point(d);
  std::size_t start_voxel = 0;
  {
    std::size_t stride = 1;
    for (int a = 0; a < d; ++a) {
      start_point[a] = problem.start[a];
      const double u = std::floor((start_point[a] - lo[a]) / step[a]);
      const auto k = static_cast<std::size_t>(std::clamp(u, 0.0, static_cast<double>(n - 1)));
      start_voxel += k * stride;
      stride *= n;
    }
  }
  const std::uint32_t start_sig = sample(start_point);
  detail::require(start_sig != kNotFree, "oracle: start", problem.start.transpose(),
                  "embeds to an invalid state");

  // Voxel slots: the distinct signatures of each voxel's free sample points (CSR).
  std::vector<std::size_t> slot_begin(voxels + 1, 0);
  std::vector<std::uint32_t> slot_sig;
  slot_sig.reserve(voxels);
  const std::size_t corners_of_voxel = d == 2 ? 4 : 8;
  std::size_t free_voxels = 0;
  for (std::size_t v = 0; v < voxels; ++v) {
    coords(v, n, c);
    slot_begin[v] = slot_sig.size();
    auto add = [&](std::uint32_t s) {
      if (s == kNotFree) return;
      for (std::size_t k = slot_begin[v]; k < slot_sig.size(); ++k)
        if (slot_sig[k] == s) return;
      slot_sig.push_back(s);
    };
    add(centre_sig[v]);
    for (std::size_t k = 0; k < corners_of_voxel; ++k) {
      std::size_t index = 0, stride = 1;
      for (int a = 0; a < d; ++a) {
        index += (c[a] + ((k >> a) & 1U)) * stride;
        stride *= corners_per_axis;
      }
      add(corner_sig[index]);
    }
    if (v == start_voxel) add(start_sig);
    if (slot_sig.size() > slot_begin[v]) ++free_voxels;
  }
  slot_begin[voxels] = slot_sig.size();

  // Cells: union equal signatures across faces.
  detail::OracleDisjointSets sets(slot_sig.size());
  auto for_each_face = [&](auto&& f) {
    std::size_t stride = 1;
    for (int a = 0; a < d; ++a) {
      for (std::size_t v = 0; v < voxels; ++v) {
        coords(v, n, c);
        if (c[a] + 1 < n) f(v, v + stride);
      }
      stride *= n;
    }
  };
  for_each_face([&](std::size_t v, std::size_t w) {
    for (std::size_t i = slot_begin[v]; i < slot_begin[v + 1]; ++i)
      for (std::size_t j = slot_begin[w]; j < slot_begin[w + 1]; ++j)
        if (slot_sig[i] == slot_sig[j]) sets.unite(i, j);
  });
  std::vector<std::size_t> cell_of_root(slot_sig.size(), ~std::size_t{0});
  std::vector<std::size_t> cell_of(slot_sig.size());
  OracleCellGraph graph;
  graph.free_voxels = free_voxels;
  for (std::size_t v = 0; v < voxels; ++v)
    for (std::size_t i = slot_begin[v]; i < slot_begin[v + 1]; ++i) {
      const std::size_t root = sets.find(i);
      if (cell_of_root[root] == ~std::size_t{0}) {
        cell_of_root[root] = graph.cells.size();
        OracleCell cell;
        cell.occupancy = signatures[slot_sig[i]].first;
        cell.observations = signatures[slot_sig[i]].second;
        coords(v, n, c);
        cell.point.resize(d);
        for (int a = 0; a < d; ++a)
          cell.point[a] = lo[a] + (static_cast<double>(c[a]) + 0.5) * step[a];
        graph.cells.push_back(std::move(cell));
      }
      cell_of[i] = cell_of_root[root];
      ++graph.cells[cell_of[i]].voxels;
    }
  for (std::size_t i = slot_begin[start_voxel]; i < slot_begin[start_voxel + 1]; ++i)
    if (slot_sig[i] == start_sig) graph.start = cell_of[i];

  // Adjacency: the cells of one voxel, and the cells of two face-adjacent voxels.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  auto link = [&](std::size_t a, std::size_t b) {
    if (a != b) pairs.emplace_back(std::min(a, b), std::max(a, b));
  };
  for (std::size_t v = 0; v < voxels; ++v)
    for (std::size_t i = slot_begin[v]; i < slot_begin[v + 1]; ++i)
      for (std::size_t j = i + 1; j < slot_begin[v + 1]; ++j) link(cell_of[i], cell_of[j]);
  for_each_face([&](std::size_t v, std::size_t w) {
    for (std::size_t i = slot_begin[v]; i < slot_begin[v + 1]; ++i)
      for (std::size_t j = slot_begin[w]; j < slot_begin[w + 1]; ++j) link(cell_of[i], cell_of[j]);
  });
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  graph.adjacent.assign(graph.cells.size(), {});
  for (const auto& [a, b] : pairs) {
    graph.adjacent[a].push_back(b);
    graph.adjacent[b].push_back(a);
  }
  for (auto& list : graph.adjacent) std::sort(list.begin(), list.end());
  return graph;
}

/// `oracle_cell_graph` with the default `StartEmbedding`.
template <class Problem>
OracleCellGraph oracle_cell_graph(const Problem& problem, const OracleParams& params = {}) {
  return oracle_cell_graph(problem, StartEmbedding<typename Problem::State>{problem.start}, params);
}

/// \brief The optimal value of `problem` relaxed to a point robot moving freely and instantly
/// through the free workspace (docs/oracle.md): an upper bound on the value any algorithm can reach
/// (under the sampling assumption of docs/oracle.md).
///
/// `embed(position)` maps a workspace point (an `Eigen::VectorXd` of `params.dims`
/// coordinates) to a full state, used to test validity and region membership. The MDP's
/// states are (cell, belief), beliefs interned in a copy of `problem.model`. It starts in the
/// start cell with `initial_belief(start)`. An action moves to an adjacent cell c' (or stays,
/// which matters only while the start cell's observations are pending): the automaton steps on
/// c''s occupancy if it differs from the current one, then every observation region of c'
/// whose memory bit is 0 fires, with one successor per outcome. V(c, b) = max(accepted(b),
/// max over c' of E[V(c', b')]), from V = accepted by Gauss-Seidel value iteration to a fixed
/// point; the reachable states are enumerated first, breadth first.
template <class Problem, class Embed>
OracleResult oracle_upper_bound(const Problem& problem, Embed embed,
                                const OracleParams& requested) {
  const auto t0 = std::chrono::steady_clock::now();
  const OracleParams params = detail::oracle_resolve(problem, requested);
  const OracleCellGraph graph = oracle_cell_graph(problem, embed, params);
  auto model = problem.model;  // PoHmm interns beliefs: plan on a copy
  model.clear_beliefs();

  // Signature ids of the cells (transitions depend on the cell only through its signature).
  std::unordered_map<std::pair<RegionMask, RegionMask>, std::uint32_t, detail::OracleSignatureHash>
      sig_ids;
  std::vector<std::uint32_t> cell_sig(graph.cells.size());
  for (std::size_t i = 0; i < graph.cells.size(); ++i)
    cell_sig[i] = sig_ids
                      .try_emplace({graph.cells[i].occupancy, graph.cells[i].observations},
                                   static_cast<std::uint32_t>(sig_ids.size()))
                      .first->second;
  const std::uint64_t nsig = sig_ids.size();

  // Memoised belief transitions: (belief, letter step?, signature) -> outcomes.
  struct Outcome {
    double p;
    BeliefId b;
  };
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> memo;
  std::vector<Outcome> pool;
  std::vector<ObservationOutcome> observed;
  auto transition = [&](BeliefId b, bool step, std::size_t target) {
    const std::uint64_t key = (std::uint64_t{b} * nsig + cell_sig[target]) * 2 + (step ? 1 : 0);
    const auto found = memo.find(key);
    if (found != memo.end()) return found->second;
    const OracleCell& cell = graph.cells[target];
    const BeliefId b1 = step ? model.after_letter(b, cell.occupancy) : b;
    const RegionMask pending = cell.observations & ~model.belief(b1).memory;
    const std::size_t begin = pool.size();
    if (pending == 0) {
      pool.push_back({1.0, b1});
    } else {
      model.after_observations(b1, pending, observed);
      for (const auto& o : observed) pool.push_back({o.probability, o.belief});
    }
    const std::pair<std::size_t, std::size_t> range{begin, pool.size()};
    memo.emplace(key, range);
    return range;
  };

  // Beliefs that differ only by rounding (the same looks in another order give posteriors
  // that differ in the last bits) are one MDP state: each belief is mapped to the first one
  // with the same memory, automaton states and probabilities rounded to 2^-48. This merges
  // beliefs at most |E| 2^-48 apart (L1), which moves a value by at most that per merge.
  std::map<std::vector<std::uint64_t>, BeliefId> canonical_of_key;
  std::vector<BeliefId> canonical_of;
  std::vector<std::uint64_t> rounded;
  auto canonical = [&](BeliefId b) {
    if (!params.merge_rounding) return b;
    while (canonical_of.size() <= b) {
      const auto id = static_cast<BeliefId>(canonical_of.size());
      const auto view = model.belief(id);
      rounded.assign(1, view.memory);
      for (const auto& entry : view.entries) {
        rounded.push_back(std::uint64_t{entry.env} << 32 | entry.q);
        rounded.push_back(static_cast<std::uint64_t>(std::llround(std::ldexp(entry.p, 48))));
      }
      canonical_of.push_back(canonical_of_key.try_emplace(rounded, id).first->second);
    }
    return canonical_of[b];
  };

  // Breadth-first enumeration of the reachable (cell, belief) states and their actions (CSR).
  std::vector<std::pair<std::size_t, BeliefId>> states;
  std::unordered_map<std::uint64_t, std::size_t> index;
  auto state_of = [&](std::size_t cell, BeliefId b) {
    const std::uint64_t key = std::uint64_t{b} * graph.cells.size() + cell;
    const auto [it, inserted] = index.try_emplace(key, states.size());
    if (inserted) {
      detail::require(states.size() < params.max_states, "oracle.max_states", params.max_states,
                      "is too small for the reachable (cell, belief) states");
      states.emplace_back(cell, b);
    }
    return it->second;
  };
  std::vector<std::size_t> action_begin{0}, outcome_begin{0};
  std::vector<std::pair<double, std::size_t>> outcomes;
  state_of(graph.start, canonical(model.initial_belief(problem.start)));
  for (std::size_t s = 0; s < states.size(); ++s) {
    const std::size_t cell = states[s].first;
    const BeliefId b = states[s].second;
    const double accepted = model.accepted_mass(b), trapped = model.trapped_mass(b);
    if (accepted + trapped < 1.0 - 1e-15) {  // else nothing can change the value
      auto act = [&](std::size_t target) {
        const bool step = graph.cells[target].occupancy != graph.cells[cell].occupancy;
        const auto [begin, end] = transition(b, step, target);
        if (target == cell && end - begin == 1 && canonical(pool[begin].b) == b) return;  // no-op
        for (std::size_t i = begin; i < end; ++i) {
          const Outcome o = pool[i];
          outcomes.emplace_back(o.p, state_of(target, canonical(o.b)));
        }
        outcome_begin.push_back(outcomes.size());
      };
      act(cell);
      for (std::size_t target : graph.adjacent[cell]) act(target);
    }
    action_begin.push_back(outcome_begin.size() - 1);
  }

  // Gauss-Seidel value iteration from V = accepted, in reverse discovery order.
  std::vector<double> value(states.size());
  for (std::size_t s = 0; s < states.size(); ++s) value[s] = model.accepted_mass(states[s].second);
  OracleResult result;
  for (result.iterations = 0; result.iterations < params.max_iterations;) {
    ++result.iterations;
    double change = 0;
    for (std::size_t s = states.size(); s-- > 0;) {
      double best = value[s];
      for (std::size_t a = action_begin[s]; a < action_begin[s + 1]; ++a) {
        double q = 0;
        for (std::size_t i = outcome_begin[a]; i < outcome_begin[a + 1]; ++i)
          q += outcomes[i].first * value[outcomes[i].second];
        best = std::max(best, q);
      }
      change = std::max(change, best - value[s]);
      value[s] = best;
    }
    if (change <= params.tolerance) {
      result.converged = true;
      break;
    }
  }
  result.value = value.empty() ? 0.0 : value[0];
  result.cells = graph.cells.size();
  result.edges = graph.edges();
  result.states = states.size();
  result.beliefs = params.merge_rounding ? canonical_of_key.size() : model.num_beliefs();
  result.free_voxels = graph.free_voxels;
  result.dims = params.dims;
  result.resolution = params.voxels_per_axis();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

/// `oracle_upper_bound` with the default `StartEmbedding` (the start state with its first
/// `params.dims` coordinates replaced).
template <class Problem>
OracleResult oracle_upper_bound(const Problem& problem, const OracleParams& params = {}) {
  return oracle_upper_bound(problem, StartEmbedding<typename Problem::State>{problem.start},
                            params);
}

}  // namespace sabpi
