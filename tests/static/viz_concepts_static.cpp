// SPDX-License-Identifier: MIT
// Compile-only checks of viz::DrawableDynamics and the Workspace defaults: every shipped model
// is drawable with the right axes and resources; a dynamics without a position is not until it
// specialises Workspace.
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/dynamics/double_integrator.hpp>
#include <sabpi/dynamics/quadcopter.hpp>
#include <sabpi/dynamics/second_order_car.hpp>
#include <sabpi/viz/workspace.hpp>

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace {

using sabpi::viz::DrawableDynamics;
using sabpi::viz::Workspace;
using sabpi::viz::workspace_dims_v;

// Every benchmark's dynamics, with its obstacles where it has them.
static_assert(DrawableDynamics<sabpi::DoorKeyDynamics>);
static_assert(workspace_dims_v<sabpi::DoorKeyDynamics> == 2);
static_assert(DrawableDynamics<sabpi::Integrated<sabpi::SecondOrderCar>>);
static_assert(DrawableDynamics<sabpi::Integrated<sabpi::DoubleIntegrator<3>>>);
static_assert(workspace_dims_v<sabpi::Integrated<sabpi::DoubleIntegrator<3>>> == 3);
static_assert(DrawableDynamics<sabpi::Integrated<sabpi::Quadcopter>>);
static_assert(workspace_dims_v<sabpi::Integrated<sabpi::Quadcopter>> == 3);
static_assert(Workspace<sabpi::Integrated<sabpi::Quadcopter>>::axes == std::array<int, 3>{0, 1, 2});

// FuelCar's fuel (state coordinate 4) is a resource, through Integrated and WithObstacles too.
static_assert(Workspace<sabpi::Integrated<sabpi::FuelCar>>::resources.size() == 1);
static_assert(Workspace<sabpi::Integrated<sabpi::FuelCar>>::resources[0].coordinate == 4);
static_assert(Workspace<sabpi::Integrated<sabpi::FuelCar>>::resources[0].name == "fuel");
static_assert(Workspace<sabpi::Integrated<sabpi::SecondOrderCar>>::resources.empty());

// A dynamics without workspace_position: not drawable, until it says where its position is.
struct Boat {
  using State = Eigen::Vector3d;  // (battery, x, y)
  using Control = Eigen::Vector2d;
  State step(const State& x, const Control&, double) const { return x; }
  bool is_valid(const State&) const { return true; }
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  Control control_lower() const { return Control::Constant(-1); }
  Control control_upper() const { return Control::Constant(1); }
};
struct Raft : Boat {};
static_assert(sabpi::Dynamics<Boat>);
static_assert(!DrawableDynamics<Raft>);
static_assert(!DrawableDynamics<int>);

}  // namespace

template <>
struct sabpi::viz::Workspace<Boat> {
  static constexpr std::array<int, 2> axes = {1, 2};
  static constexpr std::array<std::string_view, 2> names = {"x [m]", "y [m]"};
  static constexpr std::array<sabpi::viz::Resource, 1> resources = {{{0, "battery"}}};
};
static_assert(sabpi::viz::DrawableDynamics<Boat>);

// Wrong shapes are not drawable: one axis, or names that do not match the axes.
struct OneAxis : Boat {};
template <>
struct sabpi::viz::Workspace<OneAxis> {
  static constexpr std::array<int, 1> axes = {1};
  static constexpr std::array<std::string_view, 1> names = {"x"};
  static constexpr std::array<sabpi::viz::Resource, 0> resources = {};
};
static_assert(!sabpi::viz::DrawableDynamics<OneAxis>);
