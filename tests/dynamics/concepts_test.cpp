// SPDX-License-Identifier: MIT
#include <sabpi/concepts/concepts.hpp>
#include <sabpi/dynamics/dynamics.hpp>

#include <doctest/doctest.h>

#include <Eigen/Core>

namespace {

/// Everything a ContinuousModel needs except `derivative`.
struct NoDerivative {
  using State = Eigen::Vector2d;
  using Control = Eigen::Vector2d;
  bool is_valid(const State&) const { return true; }
  Control control_lower() const { return Control::Constant(-1.0); }
  Control control_upper() const { return Control::Constant(1.0); }
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  double box_distance_bound(const State&, const State&, const State&) const { return 0.0; }
};

/// A complete model.
struct Complete : NoDerivative {
  State derivative(const State&, const Control& u) const { return u; }
};

/// Heap-allocated state: not a fixed-size Eigen vector.
struct DynamicState : Complete {
  using State = Eigen::VectorXd;
  State derivative(const State&, const Control&) const { return State(); }
  bool is_valid(const State&) const { return true; }
  double distance(const State&, const State&) const { return 0.0; }
  double box_distance_bound(const State&, const State&, const State&) const { return 0.0; }
};

/// A Dynamics without a box bound, to wrap.
struct PlainDynamics {
  using State = Eigen::Vector2d;
  using Control = Eigen::Vector2d;
  State step(const State& x, const Control& u, double dt) const { return x + dt * u; }
  bool is_valid(const State&) const { return true; }
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  Control control_lower() const { return Control::Constant(-1.0); }
  Control control_upper() const { return Control::Constant(1.0); }
};

struct NotAnIntegrator {};

template <class M, class I>
concept CanIntegrate = requires {
  typename sabpi::Integrated<M, I>;
};

using FreeSpace = bool (*)(const Eigen::Vector4d&);

}  // namespace

static_assert(sabpi::ContinuousModel<Complete>);
static_assert(!sabpi::ContinuousModel<NoDerivative>);
static_assert(!sabpi::ContinuousModel<DynamicState>);
static_assert(!sabpi::ContinuousModel<PlainDynamics>);

static_assert(sabpi::ContinuousModel<sabpi::SingleIntegrator<1>>);
static_assert(sabpi::ContinuousModel<sabpi::SingleIntegrator<2>>);
static_assert(sabpi::ContinuousModel<sabpi::DoubleIntegrator<3>>);
static_assert(sabpi::NormalizingModel<sabpi::SecondOrderCar>);
static_assert(sabpi::NormalizingModel<sabpi::FuelCar>);
static_assert(sabpi::NormalizingModel<sabpi::Quadcopter>);
static_assert(!sabpi::NormalizingModel<sabpi::DoubleIntegrator<2>>);
static_assert(sabpi::BoundedModel<sabpi::Quadcopter> && sabpi::PositionedModel<sabpi::FuelCar>);

static_assert(sabpi::Dynamics<sabpi::Integrated<sabpi::SingleIntegrator<2>>>);
static_assert(
    sabpi::IndexableDynamics<sabpi::Integrated<sabpi::SingleIntegrator<2>, sabpi::Euler>>);
static_assert(sabpi::IndexableDynamics<sabpi::Integrated<sabpi::DoubleIntegrator<2>>>);
static_assert(sabpi::IndexableDynamics<sabpi::Integrated<sabpi::SecondOrderCar>>);
static_assert(sabpi::IndexableDynamics<sabpi::Integrated<sabpi::SecondOrderCar, sabpi::Euler>>);
static_assert(sabpi::IndexableDynamics<sabpi::Integrated<sabpi::FuelCar>>);
static_assert(sabpi::IndexableDynamics<sabpi::Integrated<sabpi::Quadcopter>>);
static_assert(sabpi::IndexableDynamics<sabpi::Integrated<Complete>>);

static_assert(CanIntegrate<sabpi::SecondOrderCar, sabpi::Rk4>);
static_assert(!CanIntegrate<sabpi::SecondOrderCar, NotAnIntegrator>);
static_assert(!CanIntegrate<NoDerivative, sabpi::Rk4>);

static_assert(sabpi::IndexableDynamics<
              sabpi::WithObstacles<sabpi::Integrated<sabpi::SecondOrderCar>, FreeSpace>>);
static_assert(
    sabpi::Dynamics<sabpi::WithObstacles<PlainDynamics, bool (*)(const Eigen::Vector2d&)>>);
static_assert(!sabpi::IndexableDynamics<
              sabpi::WithObstacles<PlainDynamics, bool (*)(const Eigen::Vector2d&)>>);

TEST_SUITE("dynamics") {
  TEST_CASE("WithObstacles: valid iff inner valid and free; motion unchanged") {
    using Car = sabpi::Integrated<sabpi::SecondOrderCar>;
    const Car car;
    // A disc obstacle of radius 1 at the origin.
    const auto free = [](const Car::State& x) { return x.head<2>().norm() > 1.0; };
    const sabpi::WithObstacles world(car, free);
    static_assert(sabpi::IndexableDynamics<decltype(world)>);
    const Car::State outside{2.0, 0.0, 0.0, 0.5}, inside{0.5, 0.0, 0.0, 0.5};
    const Car::State too_fast{2.0, 0.0, 0.0, 3.0};
    CHECK(world.is_valid(outside));
    CHECK_FALSE(world.is_valid(inside));
    CHECK(car.is_valid(inside));
    CHECK_FALSE(world.is_valid(too_fast));
    const Car::Control u{0.1, 0.2};
    CHECK(world.step(outside, u, 0.1) == car.step(outside, u, 0.1));
    CHECK(world.distance(outside, inside) == car.distance(outside, inside));
    CHECK(world.box_distance_bound(outside, inside, inside) ==
          car.box_distance_bound(outside, inside, inside));
    CHECK(world.control_upper() == car.control_upper());
    CHECK(world.state_lower() == car.state_lower());
    CHECK(world.workspace_position(outside) == Eigen::Vector2d{2.0, 0.0});
    CHECK(world.model().params().speed_max == 1.0);
  }
}
