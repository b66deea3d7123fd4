// SPDX-License-Identifier: MIT
// Your robot, your task: a unicycle at constant speed must deliver to the open lab. Lab A is
// open iff the hidden boolean `a_open` holds (prior 0.5), lab B iff it does not; entering a
// closed lab first fails. A beacon reports `a_open` correctly with probability 0.9, so the
// best policy drives through the beacon and then to the lab it names: value 0.9 (0.5 blind).
#include <sabpi/sabpi.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

// xdot = v cos θ, ydot = v sin θ, θdot = ω with v = 1 m/s and |ω| <= 1 rad/s (turn radius 1 m).
struct Unicycle {
  using State = Eigen::Vector3d;  // (x, y, θ)
  using Control = Eigen::Matrix<double, 1, 1>;
  State derivative(const State& x, const Control& u) const {
    return {std::cos(x[2]), std::sin(x[2]), u[0]};
  }
  bool is_valid(const State& x) const { return x[0] >= 0 && x[0] <= 10 && x[1] >= 0 && x[1] <= 10; }
  Control control_lower() const { return Control(-1.0); }
  Control control_upper() const { return Control(1.0); }
  // Nearest neighbours by position only (θ ignored), and its exact lower bound over a box.
  double distance(const State& a, const State& b) const { return (a - b).head<2>().norm(); }
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    return std::hypot(sabpi::interval_gap(q[0], lo[0], hi[0]),
                      sabpi::interval_gap(q[1], lo[1], hi[1]));
  }
};
static_assert(sabpi::ContinuousModel<Unicycle>);

int main() {
  using Robot = sabpi::Integrated<Unicycle>;  // RK4 at the solver's dt
  using Model = sabpi::PoHmm<Unicycle::State, sabpi::ExplicitDfa>;

  auto task = sabpi::ExplicitDfa::from_ltlf("!closed U open");
  auto env = sabpi::Environment::independent_booleans({"a_open"}, {0.5});
  Model model(std::move(task), env, {"open", "closed"});  // the problem's propositions
  const sabpi::Letter open = model.letter_of({"open"}), closed = model.letter_of({"closed"});
  model.add_labeled_region("lab_a", sabpi::box({0, 1}, {0.5, 7.5}, {2.5, 9.5}),
                           [=](std::size_t e) { return e == 1 ? open : closed; });
  model.add_labeled_region("lab_b", sabpi::box({0, 1}, {7.5, 7.5}, {9.5, 9.5}),
                           [=](std::size_t e) { return e == 1 ? closed : open; });
  model.add_observation_region("beacon", sabpi::ball({0, 1}, {5, 4}, 1.0),
                               sabpi::boolean_sensor(env, 0, 0.9));

  sabpi::Problem<Robot, Model> problem{.name = "labs",
                                       .dynamics = Robot{},
                                       .model = std::move(model),
                                       .start = {5, 1, std::numbers::pi / 2},  // facing +y
                                       .sample_lower = {0, 0, -std::numbers::pi},
                                       .sample_upper = {10, 10, std::numbers::pi}};
  auto solver = sabpi::make_sabpi(std::move(problem), {.seed = 7});
  const auto result = solver.solve({.iterations = 30, .target_value = 0.9});
  const auto policy = solver.policy();
  const auto mc = sabpi::evaluate_policy(solver.problem(), policy, 20000, sabpi::Rng(1));
  std::printf("value %.4f after %llu iterations (%s); Monte-Carlo %.4f +- %.4f, %zu mismatches\n",
              result.value, static_cast<unsigned long long>(result.statistics.iterations),
              sabpi::to_string(result.reason), mc.success_rate, mc.standard_error, mc.mismatches);
  const bool sound = mc.mismatches == 0 &&
                     std::abs(result.value - mc.success_rate) <= 4 * mc.standard_error + 1e-12;
  return sound && result.value > 0.5 ? 0 : 1;
}
