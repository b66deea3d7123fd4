// SPDX-License-Identifier: MIT
#pragma once
// A problem of a consumer's own, drawn with the library's pictures (<sabpi/viz/policy_svg.hpp>):
// the consumer projects of tests/package build it through the installed headers, and
// tests/render renders it. The robot's state is (battery, x, y, θ): its position is not on the
// leading coordinates, so the problem says where it is with a `sabpi::viz::Workspace`
// specialisation, and the battery is a resource the pictures print.
//
// The story is the labs of examples/your_robot_your_task.cpp: a unicycle must deliver to the
// open lab (lab A open iff the hidden `a_open`, prior 0.5); a beacon reports `a_open` with
// accuracy 0.9; a block (a hard obstacle) stands beside the way.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include <sabpi/sabpi.hpp>

namespace consumer {

// (battery, x, y, θ): xdot = cos θ, ydot = sin θ, θdot = ω, and the battery drains 0.02 per s.
struct Rover {
  using State = Eigen::Vector4d;
  using Control = Eigen::Matrix<double, 1, 1>;
  State derivative(const State& x, const Control& u) const {
    return {-0.02, std::cos(x[3]), std::sin(x[3]), u[0]};
  }
  bool is_valid(const State& x) const {
    return x[0] >= 0 && x[1] >= 0 && x[1] <= 10 && x[2] >= 0 && x[2] <= 10;
  }
  Control control_lower() const { return Control(-1.0); }
  Control control_upper() const { return Control(1.0); }
  double distance(const State& a, const State& b) const { return (a - b).segment<2>(1).norm(); }
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    return std::hypot(sabpi::interval_gap(q[1], lo[1], hi[1]),
                      sabpi::interval_gap(q[2], lo[2], hi[2]));
  }
};

// The block [3.5, 4.5] x [1.5, 2.5]: a hard obstacle.
struct OutsideBlock {
  bool operator()(const Rover::State& x) const {
    return !(x[1] >= 3.5 && x[1] <= 4.5 && x[2] >= 1.5 && x[2] <= 2.5);
  }
};

using Robot = sabpi::WithObstacles<sabpi::Integrated<Rover>, OutsideBlock>;
using Model = sabpi::PoHmm<Rover::State, sabpi::ExplicitDfa>;

}  // namespace consumer

// Where the pictures find the workspace and the battery in a Rover's state.
template <>
struct sabpi::viz::Workspace<consumer::Rover> {
  static constexpr std::array<int, 2> axes = {1, 2};
  static constexpr std::array<std::string_view, 2> names = {"x [m]", "y [m]"};
  static constexpr std::array<sabpi::viz::Resource, 1> resources = {{{0, "battery"}}};
};
static_assert(sabpi::viz::DrawableDynamics<consumer::Robot>);

namespace consumer {

inline sabpi::Problem<Robot, Model> labs() {
  auto env = sabpi::Environment::independent_booleans({"a_open"}, {0.5});
  Model model(sabpi::ExplicitDfa::from_ltlf("!closed U open"), env, {"open", "closed"});
  const sabpi::Letter open = model.letter_of({"open"}), closed = model.letter_of({"closed"});
  model.add_labeled_region("lab_a", sabpi::box({1, 2}, {0.5, 7.5}, {2.5, 9.5}),
                           [=](std::size_t e) { return e == 1 ? open : closed; });
  model.add_labeled_region("lab_b", sabpi::box({1, 2}, {7.5, 7.5}, {9.5, 9.5}),
                           [=](std::size_t e) { return e == 1 ? closed : open; });
  model.add_observation_region("beacon", sabpi::ball({1, 2}, {5, 4}, 1.0),
                               sabpi::boolean_sensor(env, 0, 0.9));
  return {.name = "labs",
          .dynamics = Robot(sabpi::Integrated<Rover>{}, OutsideBlock{}),
          .model = std::move(model),
          .start = {1.0, 5, 1, std::numbers::pi / 2},
          .sample_lower = {0, 0, 0, -std::numbers::pi},
          .sample_upper = {1, 10, 10, std::numbers::pi}};
}

// The solved labs problem (fixed seed and budget) and its two pictures.
struct Drawn {
  double value = 0;
  std::string workspace, tree;
};

inline Drawn draw_labs() {
  auto solver = sabpi::make_sabpi(labs(), {.seed = 7, .threads = 2});  // threads link everywhere
  const auto result = solver.solve({.iterations = 30, .target_value = 0.9});
  const auto policy = solver.policy();
  const sabpi::viz::PictureInfo info{"labs: a problem of the consumer's own",
                                     "value " + std::to_string(result.value)};
  return {result.value, sabpi::viz::policy_svg(solver.problem(), policy, info),
          sabpi::viz::policy_tree_svg(solver.problem(), policy, info)};
}

}  // namespace consumer
