// SPDX-License-Identifier: MIT
// sabpi-bench: main
// RRT growth on the same second-order car: sabpi's own planner (tree, RRT expander, spatial
// index: the code SaBPI runs) with a one-state belief against OMPL's control::RRT.
//
// The shared problem: state (x, y, θ, v), control (a, ω) in [-1, 1]^2, |v| <= 1, workspace
// [0, 10]^2 with three box obstacles, RK4 with dt = 0.05, propagation step 0.1 (two RK4
// steps) and 1..10 steps per control, one control sample per iteration, OMPL's compound
// SE(2) x R distance (R^2 weight 1, SO(2) 0.5, speed 0.3), no goal: the tree grows for the
// whole budget. Both sides call the same step function and the same validity test, so the
// comparison is of everything around the dynamics: sampling, nearest-neighbour search,
// tree bookkeeping.
//
// An iteration is one sample-select-propagate round: OMPL's loop counts it through its
// termination condition; sabpi's is one Explore step (k of them per SaBPI iteration).
//
// Usage: bench_vs_ompl [--iterations N ...] [--seeds S] [--repeat R]
// Prints one JSON object per iteration budget (JSON lines), medians over the seeds x repeats,
// with ours_iterations_per_s, ompl_iterations_per_s, ratio and the tree sizes. "ours" runs the
// default SolverParams, whose nearest neighbour is (1 + 1)-approximate; "ours_exact_nn" and
// "ratio_exact_nn" are the same with the exact search (nn_approximation = 0), as OMPL's GNAT.
// The two build different trees: compare the vertices too.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <sabpi/sabpi.hpp>

#include "solver_bench.hpp"

#if __has_include(<ompl/control/planners/rrt/RRT.h>)
#define SABPI_BENCH_OMPL 1
#include <ompl/base/Goal.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#else
#define SABPI_BENCH_OMPL 0
#endif

namespace {

using Car = sabpi::Integrated<sabpi::SecondOrderCar>;
using State = Car::State;
using Control = Car::Control;

constexpr double kRk4Step = 0.05;
constexpr double kPropagationStep = 0.1;

sabpi::SecondOrderCarParams car_params() {
  sabpi::SecondOrderCarParams p;
  p.workspace_lower = {0.0, 0.0};
  p.workspace_upper = {10.0, 10.0};
  p.control_lower = {-1.0, -1.0};
  p.control_upper = {1.0, 1.0};
  return p;  // speeds [-1, 1], weights 1 / 0.5 / 0.3 (the defaults)
}

/// The three obstacles (x_lo, y_lo, x_hi, y_hi).
constexpr double kObstacles[3][4] = {
    {3.0, 0.0, 4.0, 6.0}, {6.0, 4.0, 7.0, 10.0}, {1.0, 7.5, 4.5, 8.5}};

bool in_free_space(const State& x) {
  for (const auto& o : kObstacles)
    if (x[0] >= o[0] && x[0] <= o[2] && x[1] >= o[1] && x[1] <= o[3]) return false;
  return true;
}

/// The car stepped by one propagation step of 0.1 s: two RK4 steps of 0.05 s (OMPL's
/// propagator below calls exactly this).
struct CarWithObstacles {
  using State = ::State;
  using Control = ::Control;
  Car car{sabpi::SecondOrderCar(car_params())};

  State step(const State& x, const Control& u, double dt) const {
    const int substeps = std::max(1, static_cast<int>(std::lround(dt / kRk4Step)));
    State y = x;
    for (int i = 0; i < substeps; ++i) y = car.step(y, u, dt / substeps);
    return y;
  }
  bool is_valid(const State& x) const { return car.is_valid(x) && in_free_space(x); }
  double distance(const State& a, const State& b) const { return car.distance(a, b); }
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    return car.box_distance_bound(q, lo, hi);
  }
  Control control_lower() const { return car.control_lower(); }
  Control control_upper() const { return car.control_upper(); }
  State state_lower() const { return car.state_lower(); }
  State state_upper() const { return car.state_upper(); }
};

const State kStart{0.5, 0.5, 0.0, 0.0};

struct Run {
  double seconds = 0;
  std::uint64_t iterations = 0;
  std::size_t vertices = 0;
};

/// sabpi: a PoHmm with one environment and no regions (one belief, never accepting), so the
/// planner runs its whole code path and the tree only grows.
template <template <class...> class Planner>
Run run_ours(std::uint64_t iterations, std::uint64_t seed,
             double nn_approximation = sabpi::SolverParams{}.nn_approximation) {
  using Model = sabpi::PoHmm<State, sabpi::ExplicitDfa>;
  auto task = sabpi::ExplicitDfa::from_ltlf("F goal");
  sabpi::Environment env({1.0});
  sabpi::Propositions props(task, {"goal"});
  Model model(std::move(task), env, props);
  CarWithObstacles dynamics;
  sabpi::Problem<CarWithObstacles, Model> problem{.name = "car",
                                                  .dynamics = dynamics,
                                                  .model = std::move(model),
                                                  .start = kStart,
                                                  .sample_lower = dynamics.state_lower(),
                                                  .sample_upper = dynamics.state_upper()};
  constexpr std::size_t k = 1000;
  Planner<CarWithObstacles, Model> solver(std::move(problem),
                                          {.k = k,
                                           .t_prop = 10 * kPropagationStep,
                                           .dt = kPropagationStep,
                                           .seed = seed,
                                           .nn_approximation = nn_approximation});
  const auto t0 = std::chrono::steady_clock::now();
  const auto result = solver.solve({.iterations = (iterations + k - 1) / k});
  const auto t1 = std::chrono::steady_clock::now();
  const auto& s = result.statistics;
  return {std::chrono::duration<double>(t1 - t0).count(),
          s.expansions + s.zero_length + s.non_finite + s.skipped, s.nodes};
}

template <class D, class M>
using SaBPIPlanner = sabpi::SaBPI<D, M>;
template <class D, class M>
using RrtPlanner = sabpi::KinodynamicRrt<D, M>;

#if SABPI_BENCH_OMPL
namespace ob = ompl::base;
namespace oc = ompl::control;

/// A goal no state satisfies: the planner grows until its termination condition.
class NoGoal : public ob::Goal {
 public:
  using ob::Goal::Goal;
  bool isSatisfied(const ob::State*) const override { return false; }
};

State to_eigen(const ob::State* s) {
  const auto* c = s->as<ob::CompoundState>();
  const auto* se2 = c->as<ob::SE2StateSpace::StateType>(0);
  return {se2->getX(), se2->getY(), se2->getYaw(),
          c->as<ob::RealVectorStateSpace::StateType>(1)->values[0]};
}
void from_eigen(const State& x, ob::State* s) {
  auto* c = s->as<ob::CompoundState>();
  auto* se2 = c->as<ob::SE2StateSpace::StateType>(0);
  se2->setXY(x[0], x[1]);
  se2->setYaw(x[2]);
  c->as<ob::RealVectorStateSpace::StateType>(1)->values[0] = x[3];
}

Run run_ompl(std::uint64_t iterations) {
  const CarWithObstacles dynamics;
  auto se2 = std::make_shared<ob::SE2StateSpace>();  // R^2 weight 1, SO(2) weight 0.5
  ob::RealVectorBounds xy(2);
  xy.setLow(0.0);
  xy.setHigh(10.0);
  se2->setBounds(xy);
  auto speed = std::make_shared<ob::RealVectorStateSpace>(1);
  speed->setBounds(-1.0, 1.0);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(se2, 1.0);
  space->addSubspace(speed, 0.3);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  controls->setBounds(ob::RealVectorBounds(2));
  ob::RealVectorBounds ub(2);
  ub.setLow(-1.0);
  ub.setHigh(1.0);
  controls->setBounds(ub);

  oc::SimpleSetup setup(controls);
  auto si = setup.getSpaceInformation();
  setup.setStateValidityChecker(
      [&dynamics](const ob::State* s) { return dynamics.is_valid(to_eigen(s)); });
  setup.setStatePropagator(
      [&dynamics](const ob::State* from, const oc::Control* u, double duration, ob::State* to) {
        const double* v = u->as<oc::RealVectorControlSpace::ControlType>()->values;
        from_eigen(dynamics.step(to_eigen(from), Control{v[0], v[1]}, duration), to);
      });
  si->setPropagationStepSize(kPropagationStep);
  si->setMinMaxControlDuration(1, 10);
  ob::ScopedState<> start(space);
  from_eigen(kStart, start.get());
  setup.setStartState(start);
  setup.setGoal(std::make_shared<NoGoal>(si));
  auto planner = std::make_shared<oc::RRT>(si);
  planner->setGoalBias(0.0);
  setup.setPlanner(planner);
  setup.setup();

  std::uint64_t rounds = 0;
  const ob::PlannerTerminationCondition ptc([&] { return rounds++ >= iterations; });
  const auto t0 = std::chrono::steady_clock::now();
  planner->solve(ptc);
  const auto t1 = std::chrono::steady_clock::now();
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  return {std::chrono::duration<double>(t1 - t0).count(), std::min(rounds - 1, iterations),
          data.numVertices()};
}
#endif

nlohmann::json summary(const std::vector<Run>& runs) {
  std::vector<double> rate, vertices;
  for (const Run& r : runs) {
    rate.push_back(static_cast<double>(r.iterations) / r.seconds);
    vertices.push_back(static_cast<double>(r.vertices));
  }
  return {{"iterations_per_s", sabpi::bench::median(rate)},
          {"iterations_per_s_min", *std::min_element(rate.begin(), rate.end())},
          {"iterations_per_s_max", *std::max_element(rate.begin(), rate.end())},
          {"vertices", sabpi::bench::median(vertices)}};
}

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: bench_vs_ompl [--iterations N]... [--seeds S] [--repeat R]\n"
               "  defaults: --iterations 10000 --iterations 50000 --seeds 5 --repeat 1\n");
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::uint64_t> budgets;
  std::uint64_t seeds = 5, repeat = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) usage();
    const auto value = std::strtoull(argv[++i], nullptr, 10);
    if (value == 0) usage();
    if (arg == "--iterations")
      budgets.push_back(value);
    else if (arg == "--seeds")
      seeds = value;
    else if (arg == "--repeat")
      repeat = value;
    else
      usage();
  }
  if (budgets.empty()) budgets = {10000, 50000};
#if SABPI_BENCH_OMPL
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // OMPL seeds once per process, before its first random number: the runs are reproducible
  // as a sequence, not one by one.
  ompl::RNG::setSeed(1);
#endif
  for (const std::uint64_t n : budgets) {
    std::vector<Run> sabpi_runs, exact_runs, rrt_runs, ompl_runs;
    for (std::uint64_t r = 0; r < repeat; ++r)
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        sabpi_runs.push_back(run_ours<SaBPIPlanner>(n, seed));
        exact_runs.push_back(run_ours<SaBPIPlanner>(n, seed, 0.0));
        rrt_runs.push_back(run_ours<RrtPlanner>(n, seed));
#if SABPI_BENCH_OMPL
        ompl_runs.push_back(run_ompl(n));
#endif
      }
    nlohmann::json out{{"iterations", n}, {"runs", seeds * repeat}};
    const auto ours = summary(sabpi_runs);
    out["ours_iterations_per_s"] = ours["iterations_per_s"];
    out["ours"] = ours;
    out["ours_exact_nn"] = summary(exact_runs);
    out["ours_whole_tree_rrt"] = summary(rrt_runs);
    if (!ompl_runs.empty()) {
      const auto theirs = summary(ompl_runs);
      out["ompl_iterations_per_s"] = theirs["iterations_per_s"];
      out["ompl"] = theirs;
      out["ratio"] =
          ours["iterations_per_s"].get<double>() / theirs["iterations_per_s"].get<double>();
      out["ratio_exact_nn"] = out["ours_exact_nn"]["iterations_per_s"].get<double>() /
                              theirs["iterations_per_s"].get<double>();
      out["ratio_whole_tree_rrt"] = out["ours_whole_tree_rrt"]["iterations_per_s"].get<double>() /
                                    theirs["iterations_per_s"].get<double>();
    } else {
      out["ompl"] = "not built: install libompl-dev (scripts/install-deps.sh --bench)";
    }
    std::printf("%s\n", out.dump().c_str());
    std::fflush(stdout);
  }
  return 0;
}
