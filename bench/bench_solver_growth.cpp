// SPDX-License-Identifier: MIT
// sabpi-bench: main
// Growth (issue #7, item 4): SaBPI's expansions per second as the hidden state grows and as
// the tree grows, and nearest-neighbour cost against the number of indexed states.
//
//   --part fire   Fire Detection with n = 1..8 sites (|E| = 2^n), each solved for --seconds
//                 of CPU time. --prior half (default): every site burns with 1 - 0.5^(1/n),
//                 so P(no fire) = 1/2 for every n and sensing matters as in the balanced
//                 instance; --prior paper: the paper's 0.35, 0.84, 0.89, cycled
//                 (stop requested from the progress callback, checked once per iteration):
//                 expansions per CPU second and per wall second, nodes, beliefs. For n = 3
//                 (the paper's instance) also the nearest-neighbour sweep over its tree.
//   --part rock   Rock-Sample grown by iterate() to --max-nodes: the rate in a window at each
//                 of 1e3, 1e4, 1e5, 1e6 nodes (from the first iteration at >= N nodes, for at
//                 least 3 iterations and until 1.1 N nodes), then the nearest-neighbour sweep
//                 over the tree's states (SpatialIndex vs linear scan, 1e3 .. 1e6 points).
//                 At the end of each window, the cost of one UCB-ST selection on the tree
//                 (subtree nodes, actions walked by UcbSt::choose, CPU time of the walk, and
//                 of UcbSt::select with its cached action arrays).
//   --part all    both (default).
//
// The nearest-neighbour sweep pools every node of the tree (all beliefs) into one index; the
// solver keeps one index per mode, which is smaller, so the sweep is the index's worst case
// for a given tree size. Prints one JSON object per line.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/sampler/uniform_sampler.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "solver_bench.hpp"

namespace {

using sabpi::bench::cpu_seconds;
using sabpi::bench::wall_seconds;

/// Actions at the root and the most actions at any node: UcbSt::choose walks a node's whole
/// action list (a linked list through the action array) every time the node is selected.
template <class Solver>
nlohmann::ordered_json action_fan_out(const Solver& solver) {
  const auto& tree = solver.tree();
  std::vector<std::uint32_t> count(tree.num_nodes(), 0);
  for (sabpi::ActionId a = 0; a < tree.num_actions(); ++a) ++count[tree.action(a).parent];
  return {{"root_actions", count[0]},
          {"max_actions_per_node", *std::max_element(count.begin(), count.end())}};
}

/// The work of one UCB-ST selection on the current tree, without changing its counts: the
/// subtree `UcbSt::select` would pick now (same `choose`, visits not incremented), the number
/// of nodes in it, the actions `choose` walks over, and the CPU time of the list walk (median
/// of 5; warm caches, so a lower bound of the in-solver cost, where expansions evict the
/// tree); then `select_cached_us`, the same selection as the solver makes it (cached arrays).
template <class Solver>
nlohmann::ordered_json selection_cost(const Solver& solver) {
  const auto& tree = solver.tree();
  const double c = solver.params().c;
  std::vector<sabpi::NodeId> stack;
  std::size_t nodes = 0, walked = 0;
  const auto walk = [&](bool count) {
    stack.assign(1, 0);
    while (!stack.empty()) {
      const sabpi::NodeId n = stack.back();
      stack.pop_back();
      if (count) {
        ++nodes;
        for (auto a = tree.node(n).first_action; a != sabpi::no_id; a = tree.action(a).next_sibling)
          ++walked;
      }
      const sabpi::ActionId a = sabpi::UcbSt::choose(tree, n, c);
      if (a == sabpi::no_id) continue;
      const auto [first, last] = tree.children(a);
      for (sabpi::NodeId child = last; child-- > first;) stack.push_back(child);
    }
  };
  walk(true);
  std::vector<double> times;
  for (int rep = 0; rep < 5; ++rep) {
    const double t0 = cpu_seconds();
    walk(false);
    times.push_back(cpu_seconds() - t0);
  }
  // What the solver runs: UcbSt::select with its per-node action arrays, on a copy of the
  // tree (select counts visits). The first call builds the arrays, as the solver's own
  // instance has already done; the next five are timed.
  auto copy = tree;
  sabpi::UcbSt ucb;
  std::vector<sabpi::NodeId> out;
  ucb.select(copy, 0, c, out);
  std::vector<double> cached;
  for (int rep = 0; rep < 5; ++rep) {
    out.clear();
    const double t0 = cpu_seconds();
    ucb.select(copy, 0, c, out);
    cached.push_back(cpu_seconds() - t0);
  }
  return {{"subtree_nodes", nodes},
          {"actions_walked", walked},
          {"selection_us", 1e6 * sabpi::bench::median(times)},
          {"select_cached_us", 1e6 * sabpi::bench::median(cached)}};
}

template <class Solver>
auto tree_states(const Solver& solver) {
  std::vector<typename Solver::State> out;
  out.reserve(solver.tree().num_nodes());
  for (sabpi::NodeId n = 0; n < solver.tree().num_nodes(); ++n)
    out.push_back(solver.tree().node(n).data.x);
  return out;
}

void fire_part(double seconds, std::uint64_t seed, std::size_t queries, bool paper_prior) {
  for (std::size_t n = 1; n <= 8; ++n) {
    sabpi::FireDetectionParams params;
    params.site_prior.clear();
    for (std::size_t i = 0; i < n; ++i)
      params.site_prior.push_back(paper_prior ? sabpi::fire_detection_paper_prior[i % 3]
                                              : 1.0 - std::pow(0.5, 1.0 / static_cast<double>(n)));
    auto problem = sabpi::fire_detection(params);
    using P = decltype(problem);
    sabpi::SaBPI<P::DynamicsType, P::ModelType> solver(std::move(problem), {.seed = seed});
    std::stop_source stop;
    sabpi::Limits limits;
    limits.stop = stop.get_token();
    const double w0 = wall_seconds(), c0 = cpu_seconds();
    const auto r = solver.solve(limits, [&](const sabpi::Progress&) {
      if (cpu_seconds() - c0 >= seconds) stop.request_stop();
    });
    const double cpu = cpu_seconds() - c0, wall = wall_seconds() - w0;
    const auto& s = r.statistics;
    nlohmann::ordered_json j{{"bench", "solver_growth"},
                             {"part", "fire"},
                             {"sites", n},
                             {"environments", std::size_t{1} << n},
                             {"site_prior", params.site_prior[0]},
                             {"seed", seed},
                             {"cpu_s", cpu},
                             {"wall_s", wall},
                             {"iterations", s.iterations},
                             {"expansions", s.expansions},
                             {"nodes", s.nodes},
                             {"beliefs", s.beliefs},
                             {"integration_steps", s.integration_steps},
                             {"expansions_per_cpu_s", static_cast<double>(s.expansions) / cpu},
                             {"expansions_per_wall_s", static_cast<double>(s.expansions) / wall},
                             {"stop_reason", sabpi::to_string(r.reason)},
                             {"value", r.value},
                             {"fan_out", action_fan_out(solver)}};
    if (n == 3) {
      const auto& pr = solver.problem();
      const sabpi::UniformSampler<P::DynamicsType> sampler(pr.dynamics, pr.sample_lower,
                                                           pr.sample_upper);
      j["nearest_neighbour"] =
          sabpi::bench::nearest_neighbour_sweep(pr.dynamics, sampler, tree_states(solver),
                                                {1000, 10000, 100000, 1000000}, queries, 100000);
    }
    std::cout << j.dump() << std::endl;
  }
}

void rock_part(std::size_t max_nodes, std::uint64_t seed, std::size_t queries) {
  auto problem = sabpi::rock_sample();
  using P = decltype(problem);
  sabpi::SaBPI<P::DynamicsType, P::ModelType> solver(std::move(problem), {.seed = seed});
  struct Window {
    std::size_t at;
    bool open = false, done = false;
    std::size_t start_nodes = 0, iterations = 0;
    std::uint64_t start_expansions = 0;
    double start_cpu = 0, start_wall = 0;
  };
  std::vector<Window> windows;
  for (std::size_t at : {1000, 10000, 100000, 1000000})
    if (at <= max_nodes) windows.push_back({at});
  const double c_begin = cpu_seconds(), w_begin = wall_seconds();
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  bool more = true;
  while (more) {
    const std::size_t nodes = solver.tree().num_nodes();
    const auto s = solver.statistics();
    const double c = cpu_seconds(), w = wall_seconds();
    bool pending = false;
    for (Window& win : windows) {
      if (!win.open && !win.done && nodes >= win.at) {
        win.open = true;
        win.start_nodes = nodes;
        win.start_expansions = s.expansions;
        win.start_cpu = c;
        win.start_wall = w;
      } else if (win.open && win.iterations >= 3 && nodes * 10 >= win.at * 11) {
        win.open = false;
        win.done = true;
        const double de = static_cast<double>(s.expansions - win.start_expansions);
        rows.push_back({{"at_nodes", win.at},
                        {"from_nodes", win.start_nodes},
                        {"to_nodes", nodes},
                        {"iterations", win.iterations},
                        {"expansions", s.expansions - win.start_expansions},
                        {"expansions_per_cpu_s", de / (c - win.start_cpu)},
                        {"expansions_per_wall_s", de / (w - win.start_wall)},
                        {"cpu_s_to_reach", win.start_cpu - c_begin},
                        {"selection", selection_cost(solver)}});
      }
      pending = pending || !win.done;
    }
    if (!pending) break;
    more = solver.iterate();
    for (Window& win : windows)
      if (win.open) ++win.iterations;
  }
  const auto s = solver.statistics();
  nlohmann::ordered_json j{{"bench", "solver_growth"},
                           {"part", "rock"},
                           {"seed", seed},
                           {"nodes", s.nodes},
                           {"expansions", s.expansions},
                           {"iterations", s.iterations},
                           {"cpu_s", cpu_seconds() - c_begin},
                           {"wall_s", wall_seconds() - w_begin},
                           {"value", solver.value()},
                           {"fan_out", action_fan_out(solver)},
                           {"windows", rows}};
  const auto& pr = solver.problem();
  const sabpi::UniformSampler<P::DynamicsType> sampler(pr.dynamics, pr.sample_lower,
                                                       pr.sample_upper);
  j["nearest_neighbour"] = sabpi::bench::nearest_neighbour_sweep(
      pr.dynamics, sampler, tree_states(solver), {1000, 10000, 100000, 1000000}, queries, 100000);
  std::cout << j.dump() << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const sabpi::bench::Args args(argc, argv);
    const std::string part = args.str("part", "all");
    const auto seed = static_cast<std::uint64_t>(args.num("seed", 1));
    const auto queries = static_cast<std::size_t>(args.num("queries", 20000));
    if (part == "all" || part == "fire")
      fire_part(args.num("seconds", 3.0), seed, queries, args.str("prior", "half") == "paper");
    if (part == "all" || part == "rock")
      rock_part(static_cast<std::size_t>(args.num("max-nodes", 1e6)), seed, queries);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_solver_growth: " << e.what() << '\n';
    return 1;
  }
}
