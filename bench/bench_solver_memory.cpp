// SPDX-License-Identifier: MIT
// sabpi-bench: main
// Memory per tree node (issue #7, item 3) on Rock-Sample: SaBPI grown to N nodes
// (Limits::max_nodes), each N in a child process of its own (fork), so that its peak RSS is
// not the previous point's. Per point: growth of the peak RSS (VmHWM after the solve minus
// VmRSS before the problem is built) per node, the solver's own memory_bytes() per node
// (tree + beliefs: vector capacities, so up to 2x the live size after a doubling), the tree's
// exact live bytes per node (sizeof(Node) + actions/nodes * sizeof(Action)), and the time.
// The spatial indices of the RRT expander are not in memory_bytes(); RSS sees them.
//
// Usage: bench_solver_memory [--nodes 1e5,3e5,1e6] [--seed S]
// Prints one JSON object per point, one per line. Target: <= 200 bytes/node.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "solver_bench.hpp"

namespace {

using Problem = decltype(sabpi::rock_sample());
using Solver = sabpi::SaBPI<Problem::DynamicsType, Problem::ModelType>;

nlohmann::ordered_json measure(std::size_t max_nodes, std::uint64_t seed) {
  using sabpi::bench::proc_status_bytes;
  const std::size_t rss0 = proc_status_bytes("VmRSS"), hwm0 = proc_status_bytes("VmHWM");
  const double w0 = sabpi::bench::wall_seconds(), c0 = sabpi::bench::cpu_seconds();
  Solver solver(sabpi::rock_sample(), {.seed = seed});
  const auto r = solver.solve({.max_nodes = max_nodes});
  const double wall = sabpi::bench::wall_seconds() - w0, cpu = sabpi::bench::cpu_seconds() - c0;
  const std::size_t rss1 = proc_status_bytes("VmRSS"), hwm1 = proc_status_bytes("VmHWM");
  const auto& s = r.statistics;
  const double nodes = static_cast<double>(s.nodes);
  using Node = Solver::Tree::Node;
  using Action = Solver::Tree::Action;
  const double live_tree =
      static_cast<double>(sizeof(Node)) +
      static_cast<double>(s.actions) / nodes * static_cast<double>(sizeof(Action));
  return {{"bench", "solver_memory"},
          {"env", "rock-sample"},
          {"seed", seed},
          {"max_nodes", max_nodes},
          {"nodes", s.nodes},
          {"actions", s.actions},
          {"beliefs", s.beliefs},
          {"iterations", s.iterations},
          {"stop_reason", sabpi::to_string(r.reason)},
          {"wall_s", wall},
          {"cpu_s", cpu},
          {"rss_before", rss0},
          {"hwm_before", hwm0},
          {"rss_after", rss1},
          {"hwm_after", hwm1},
          {"peak_rss_bytes_per_node", static_cast<double>(hwm1 - rss0) / nodes},
          {"rss_bytes_per_node", static_cast<double>(rss1 - rss0) / nodes},
          {"memory_bytes", solver.memory_bytes()},
          {"memory_bytes_per_node", static_cast<double>(solver.memory_bytes()) / nodes},
          {"live_tree_bytes_per_node", live_tree},
          {"sizeof_node", sizeof(Node)},
          {"sizeof_action", sizeof(Action)},
          {"sizeof_belief_node", sizeof(sabpi::BeliefNode<Problem::State>)},
          {"sizeof_state", sizeof(Problem::State)},
          {"target_bytes_per_node", 200}};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const sabpi::bench::Args args(argc, argv);
    const auto seed = static_cast<std::uint64_t>(args.num("seed", 1));
    int status = 0;
    for (double n : args.list("nodes", {1e5, 3e5, 1e6})) {
      std::cout.flush();
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("fork failed");
      if (pid == 0) {
        std::cout << measure(static_cast<std::size_t>(n), seed).dump() << std::endl;
        std::_Exit(0);
      }
      int child = 0;
      waitpid(pid, &child, 0);
      if (!WIFEXITED(child) || WEXITSTATUS(child) != 0) status = 1;
    }
    return status;
  } catch (const std::exception& e) {
    std::cerr << "bench_solver_memory: " << e.what() << '\n';
    return 1;
  }
}
