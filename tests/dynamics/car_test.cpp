// SPDX-License-Identifier: MIT
#include <sabpi/dynamics/dynamics.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "drive.hpp"

namespace {

using sabpi::test::drive;

}  // namespace

TEST_SUITE("dynamics") {
  TEST_CASE("car at constant speed with zero steering drives straight") {
    using Car = sabpi::SecondOrderCar;
    const Car::State x0{-3.0, 1.0, 2.2, 0.7};
    const Car::Control u{0.0, 0.0};
    const double dt = 0.05, t = 5.0;
    const int n = 100;
    auto check = [&](const Car::State& x) {
      CHECK(x[0] == doctest::Approx(x0[0] + 0.7 * t * std::cos(2.2)).epsilon(1e-12));
      CHECK(x[1] == doctest::Approx(x0[1] + 0.7 * t * std::sin(2.2)).epsilon(1e-12));
      CHECK(x[2] == x0[2]);
      CHECK(x[3] == x0[3]);
    };
    SUBCASE("RK4") {
      check(drive(sabpi::Integrated<Car, sabpi::Rk4>{}, x0, u, dt, n));
    }
    SUBCASE("Euler") {
      check(drive(sabpi::Integrated<Car, sabpi::Euler>{}, x0, u, dt, n));
    }
  }

  TEST_CASE("car with constant turn rate traces a circle of radius v / omega") {
    using Car = sabpi::SecondOrderCar;
    const double v = 0.8, omega = 0.4;
    const Car::State x0{1.0, 2.0, -0.5, v};
    const Car::Control u{0.0, omega};
    const sabpi::Integrated<Car> car;
    const double dt = 0.01;
    // 20 s is 8 rad: the heading wraps past ±π and keeps being normalised.
    const int n = 2000;
    const auto x = drive(car, x0, u, dt, n);
    const double t = dt * n, radius = v / omega;
    const double theta = x0[2] + omega * t;
    const Eigen::Vector2d centre{x0[0] - radius * std::sin(x0[2]),
                                 x0[1] + radius * std::cos(x0[2])};
    CHECK(x[0] == doctest::Approx(centre[0] + radius * std::sin(theta)).epsilon(1e-9));
    CHECK(x[1] == doctest::Approx(centre[1] - radius * std::cos(theta)).epsilon(1e-9));
    CHECK((x.head<2>() - centre).norm() == doctest::Approx(radius).epsilon(1e-9));
    CHECK(sabpi::angle_distance(x[2], theta) < 1e-9);
    CHECK(x[2] > -std::numbers::pi);
    CHECK(x[2] <= std::numbers::pi);
    CHECK(x[3] == v);
  }

  TEST_CASE("car speed ramps linearly and speed bounds make states invalid") {
    using Car = sabpi::SecondOrderCar;
    const Car car;
    const sabpi::Integrated<Car> d(car);
    const Car::State x0{0.0, 0.0, 0.0, 0.0};
    const auto x = drive(d, x0, Car::Control{0.5, 0.0}, 0.1, 15);
    CHECK(x[3] == doctest::Approx(0.75));
    // x = a t^2 / 2 along the heading.
    CHECK(x[0] == doctest::Approx(0.25 * 1.5 * 1.5).epsilon(1e-12));
    CHECK(d.is_valid(x));
    CHECK_FALSE(d.is_valid(Car::State{0.0, 0.0, 0.0, 1.01}));
    CHECK_FALSE(d.is_valid(Car::State{0.0, 0.0, 0.0, -1.01}));
    CHECK_FALSE(d.is_valid(Car::State{10.5, 0.0, 0.0, 0.0}));
    CHECK_FALSE(d.is_valid(Car::State{0.0, -10.5, 0.0, 0.0}));
    CHECK(d.is_valid(Car::State{10.0, -10.0, 17.0, 1.0}));  // heading is free
    CHECK(d.control_lower() == Car::Control{-0.5, -0.5});
    CHECK(d.control_upper() == Car::Control{0.5, 0.5});
    const Car narrow({.speed_min = 0.0, .speed_max = 2.0});
    CHECK_FALSE(narrow.is_valid(Car::State{0.0, 0.0, 0.0, -0.1}));
    CHECK(narrow.is_valid(Car::State{0.0, 0.0, 0.0, 1.9}));
  }

  TEST_CASE("fuel burns linearly at constant speed") {
    using Model = sabpi::FuelCar;
    const Model model;
    const double c0 = model.params().idle_burn, c1 = model.params().speed_burn;
    const double v = -0.6;  // reversing burns on |v|
    const Model::State x0{0.0, 0.0, 0.4, v, 1.0};
    const double dt = 0.05;
    auto check = [&](const Model::State& x, int n) {
      const double t = dt * n;
      CHECK(x[4] == doctest::Approx(1.0 - (c0 + c1 * std::abs(v)) * t).epsilon(1e-12));
      CHECK(x[0] == doctest::Approx(v * t * std::cos(0.4)).epsilon(1e-12));
    };
    SUBCASE("RK4") {
      check(drive(sabpi::Integrated<Model>{}, x0, {0.0, 0.0}, dt, 100), 100);
    }
    SUBCASE("Euler") {
      check(drive(sabpi::Integrated<Model, sabpi::Euler>{}, x0, {0.0, 0.0}, dt, 100), 100);
    }
    SUBCASE("idle burn at rest, and an empty tank is invalid") {
      const sabpi::Integrated<Model> d;
      const Model::State rest{0.0, 0.0, 0.0, 0.0, 0.05};
      // 0.05 tank at 0.01 tank/s: 5 s to empty.
      const auto x = drive(d, rest, {0.0, 0.0}, 0.1, 40);
      CHECK(x[4] == doctest::Approx(0.01).epsilon(1e-12));
      CHECK(d.is_valid(x));
      const auto y = drive(d, x, {0.0, 0.0}, 0.1, 11);
      CHECK(y[4] < 0.0);
      CHECK_FALSE(d.is_valid(y));
    }
  }

  TEST_CASE("fuel car follows the car on its first four coordinates") {
    const sabpi::Integrated<sabpi::FuelCar> fuel;
    const sabpi::Integrated<sabpi::SecondOrderCar> car;
    sabpi::FuelCar::State xf;
    xf << 1.0, 2.0, 3.0, 0.5, 0.9;
    sabpi::SecondOrderCar::State xc = xf.head<4>();
    const Eigen::Vector2d u{0.3, -0.4};
    for (int i = 0; i < 50; ++i) {
      xf = fuel.step(xf, u, 0.02);
      xc = car.step(xc, u, 0.02);
    }
    CHECK(xf.head<4>() == xc);
  }

  TEST_CASE("fuel car: a state it calls stuck cannot take one valid step, under any control") {
    // Sound means: stuck(x, dt) only where every control ends the first step invalid.
    // Tight enough to matter: just above the bound, braking still gives a valid step.
    const sabpi::Integrated<sabpi::FuelCar> car;
    static_assert(sabpi::StuckAwareDynamics<decltype(car)>);
    const double dt = 0.05;
    std::uint64_t s = 7;
    const auto uniform = [&s](double lo, double hi) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      return lo + (hi - lo) * static_cast<double>(s >> 11) * 0x1.0p-53;
    };
    int stuck = 0;
    int movable_near_bound = 0;
    for (int i = 0; i < 20000; ++i) {
      sabpi::FuelCar::State x;
      x << uniform(1, 9), uniform(1, 9), uniform(-3, 3), uniform(-1, 1), uniform(0, 0.003);
      const bool says_stuck = car.stuck(x, dt);
      bool some_valid = false;
      for (double a = -0.5; a <= 0.5 && !some_valid; a += 0.05)
        for (const double w : {-0.5, 0.0, 0.5})
          if (car.is_valid(car.step(x, sabpi::FuelCar::Control{a, w}, dt))) some_valid = true;
      if (says_stuck) {
        ++stuck;
        CHECK_MESSAGE(!some_valid, "stuck state moved: fuel ", x[4], ", v ", x[3]);
      } else if (some_valid && x[4] < 0.0011) {
        ++movable_near_bound;
      }
    }
    CHECK(stuck > 1000);
    CHECK(movable_near_bound > 100);
    sabpi::FuelCar::State full;
    full << 5, 5, 0, 0.5, 1.0;
    CHECK_FALSE(car.stuck(full, dt));
  }
}
