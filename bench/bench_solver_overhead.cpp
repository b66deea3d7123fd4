// SPDX-License-Identifier: MIT
// sabpi-bench: main
// Overhead against the limit (issue #7, item 2): the share of SaBPI's solve time spent in the
// dynamics' step, on Fire Detection (quadcopter, RK4) and Rock-Sample (fuel car, RK4).
//
// Method. (1) Solve with the problem's own dynamics for a fixed iteration budget and seed;
// T = its CPU time (and wall time), n = Statistics::integration_steps. (2) Solve again, same
// seed, with the dynamics wrapped in `Recorded`, which forwards every call and logs each step's
// (x, u, dt) as chains: a step that continues from the previous step's result under the same
// control extends the current chain, as `propagate` does. The second solve must make the same
// n steps (checked). (3) Replay the chains with the unwrapped dynamics' `step`, exactly the
// same n calls on the same inputs, and time only that loop: T_dyn. Share = T_dyn / T. No timer
// sits inside the step. The replay is repeated and its median taken.
//
// Usage: bench_solver_overhead [--env fire-detection|rock-sample|all] [--iterations N]
//                              [--seed S] [--replays R]
// Prints one JSON object per environment, one per line.

#include <cstdint>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/solver/sabpi.hpp>

#include "solver_bench.hpp"

namespace {

/// The chains of steps one solve made: `count` steps from `x0` under `u`, each from the last.
template <class State, class Control>
struct StepLog {
  struct Chain {
    State x0;
    Control u;
    double dt;
    std::uint32_t count;
  };
  std::vector<Chain> chains;
  State last_out;
  std::uint64_t steps = 0;

  void record(const State& x, const Control& u, double dt, const State& out) {
    ++steps;
    if (!chains.empty()) {
      Chain& c = chains.back();
      if (c.dt == dt && (c.u.array() == u.array()).all() && (last_out.array() == x.array()).all()) {
        ++c.count;
        last_out = out;
        return;
      }
    }
    chains.push_back({x, u, dt, 1});
    last_out = out;
  }
};

/// A `Dynamics` that forwards to `D` and logs every step (for the recording solve only).
template <sabpi::Dynamics D>
class Recorded {
 public:
  using State = typename D::State;
  using Control = typename D::Control;
  using Log = StepLog<State, Control>;

  Recorded(D inner, Log* log) : inner_(std::move(inner)), log_(log) {}

  State step(const State& x, const Control& u, double dt) const {
    const State out = inner_.step(x, u, dt);
    log_->record(x, u, dt, out);
    return out;
  }
  bool is_valid(const State& x) const { return inner_.is_valid(x); }
  double distance(const State& a, const State& b) const { return inner_.distance(a, b); }
  double box_distance_bound(const State& q, const State& lo,
                            const State& hi) const requires sabpi::IndexableDynamics<D> {
    return inner_.box_distance_bound(q, lo, hi);
  }
  bool stuck(const State& x, double dt) const requires sabpi::StuckAwareDynamics<D> {
    return inner_.stuck(x, dt);
  }
  Control control_lower() const { return inner_.control_lower(); }
  Control control_upper() const { return inner_.control_upper(); }

 private:
  D inner_;
  Log* log_;
};

template <class D, class M>
sabpi::Problem<Recorded<D>, M> recorded(sabpi::Problem<D, M> p, typename Recorded<D>::Log* log) {
  return {p.name,
          Recorded<D>(std::move(p.dynamics), log),
          std::move(p.model),
          p.start,
          p.sample_lower,
          p.sample_upper};
}

template <class Make>
nlohmann::ordered_json measure(const std::string& env, Make make, std::uint64_t iterations,
                               std::uint64_t seed, int replays) {
  using P = decltype(make());
  using D = typename P::DynamicsType;
  using M = typename P::ModelType;
  using sabpi::bench::cpu_seconds;
  using sabpi::bench::wall_seconds;
  const sabpi::SolverParams params{.seed = seed};
  const sabpi::Limits limits{.iterations = iterations};

  // (1) The timed solve, with the problem's own dynamics.
  sabpi::SaBPI<D, M> solver(make(), params);
  const double w0 = wall_seconds(), c0 = cpu_seconds();
  const sabpi::SolveResult r = solver.solve(limits);
  const double t_cpu = cpu_seconds() - c0, t_wall = wall_seconds() - w0;

  // (2) The recording solve: same seed, same steps.
  typename Recorded<D>::Log log;
  {
    sabpi::SaBPI<Recorded<D>, M> rec(recorded(make(), &log), params);
    const auto rr = rec.solve(limits);
    if (rr.statistics.integration_steps != r.statistics.integration_steps ||
        rr.statistics.expansions != r.statistics.expansions)
      throw std::runtime_error(env + ": the recording solve diverged from the timed one");
  }
  if (log.steps != r.statistics.integration_steps)
    throw std::runtime_error(env + ": recorded steps differ from integration_steps");

  // (3) The replay: the same calls of the unwrapped step, timed as a whole.
  const P problem = make();
  const D& dynamics = problem.dynamics;
  std::vector<double> cpu, wall;
  double sink = 0;
  for (int k = 0; k < replays; ++k) {
    const double rw0 = wall_seconds(), rc0 = cpu_seconds();
    for (const auto& c : log.chains) {
      typename D::State x = c.x0;
      for (std::uint32_t i = 0; i < c.count; ++i) x = dynamics.step(x, c.u, c.dt);
      sink += x[0];
    }
    cpu.push_back(cpu_seconds() - rc0);
    wall.push_back(wall_seconds() - rw0);
  }
  const double dyn_cpu = sabpi::bench::median(cpu), dyn_wall = sabpi::bench::median(wall);
  const auto& s = r.statistics;
  return {
      {"bench", "solver_overhead"},
      {"env", env},
      {"seed", seed},
      {"iterations", s.iterations},
      {"expansions", s.expansions},
      {"nodes", s.nodes},
      {"integration_steps", s.integration_steps},
      {"skipped", s.skipped},
      {"zero_length", s.zero_length},
      {"truncated", s.truncated},
      {"non_finite", s.non_finite},
      {"chains", log.chains.size()},
      {"steps_per_expansion", static_cast<double>(s.integration_steps) /
                                  static_cast<double>(std::max<std::uint64_t>(1, s.expansions))},
      {"solve_cpu_s", t_cpu},
      {"solve_wall_s", t_wall},
      {"dynamics_cpu_s", dyn_cpu},
      {"dynamics_wall_s", dyn_wall},
      {"dynamics_cpu_s_min", *std::min_element(cpu.begin(), cpu.end())},
      {"dynamics_cpu_s_max", *std::max_element(cpu.begin(), cpu.end())},
      {"ns_per_step", 1e9 * dyn_cpu / static_cast<double>(s.integration_steps)},
      {"solve_us_per_expansion",
       1e6 * t_cpu / static_cast<double>(std::max<std::uint64_t>(1, s.expansions))},
      {"share_cpu", dyn_cpu / t_cpu},
      {"share_wall", dyn_wall / t_wall},
      {"target_share", env == "fire-detection" ? 0.5 : 0.2},
      {"value", r.value},
      {"sink", sink != sink ? 1 : 0},
  };
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const sabpi::bench::Args args(argc, argv);
    const std::string env = args.str("env", "all");
    const auto iterations = static_cast<std::uint64_t>(args.num("iterations", 150));
    const auto seed = static_cast<std::uint64_t>(args.num("seed", 1));
    const int replays = static_cast<int>(args.num("replays", 5));
    if (env == "all" || env == "fire-detection")
      std::cout << measure(
                       "fire-detection", [] { return sabpi::fire_detection(); }, iterations, seed,
                       replays)
                       .dump()
                << std::endl;
    if (env == "all" || env == "rock-sample")
      std::cout << measure(
                       "rock-sample", [] { return sabpi::rock_sample(); }, iterations, seed,
                       replays)
                       .dump()
                << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_solver_overhead: " << e.what() << '\n';
    return 1;
  }
}
