// SPDX-License-Identifier: MIT
#include <sabpi/dynamics/dynamics.hpp>

#include <doctest/doctest.h>

#include <cmath>

#include "drive.hpp"

namespace {

using sabpi::test::drive;

/// Position error of the car after t_end on the closed-form circle of radius v / ω.
template <class I>
double circle_error(double dt, double t_end) {
  const sabpi::Integrated<sabpi::SecondOrderCar, I> car;
  const double v = 1.0, omega = 1.0, theta0 = 0.3;
  const sabpi::SecondOrderCar::State x0{0.5, -0.25, theta0, v};
  const sabpi::SecondOrderCar::Control u{0.0, omega};
  const int n = static_cast<int>(std::lround(t_end / dt));
  const auto x = drive(car, x0, u, dt, n);
  const double radius = v / omega, theta = theta0 + omega * t_end;
  const double ex = x0[0] + radius * (std::sin(theta) - std::sin(theta0));
  const double ey = x0[1] - radius * (std::cos(theta) - std::cos(theta0));
  return std::hypot(x[0] - ex, x[1] - ey);
}

}  // namespace

TEST_SUITE("dynamics") {
  TEST_CASE("single integrator is x0 + u t exactly") {
    // Dyadic values: every intermediate is exact, so both integrators must land exactly.
    const Eigen::Vector3d x0{1.0, -2.5, 0.125};
    const Eigen::Vector3d u{0.5, -0.25, 0.75};
    const double dt = 0.0625;
    const int n = 64;
    const Eigen::Vector3d expected = x0 + u * (dt * n);
    SUBCASE("Euler") {
      const sabpi::Integrated<sabpi::SingleIntegrator<3>, sabpi::Euler> d;
      CHECK(drive(d, x0, u, dt, n) == expected);
    }
    SUBCASE("RK4") {
      const sabpi::Integrated<sabpi::SingleIntegrator<3>, sabpi::Rk4> d;
      CHECK(drive(d, x0, u, dt, n) == expected);
    }
  }

  TEST_CASE("double integrator against p0 + v0 t + a t^2 / 2") {
    using Model = sabpi::DoubleIntegrator<2>;
    const Model model({.velocity_lower = Eigen::Vector2d::Constant(-100.0),
                       .velocity_upper = Eigen::Vector2d::Constant(100.0)});
    const Eigen::Vector2d p0{1.0, -3.0}, v0{0.5, 2.0}, a{-0.75, 0.25};
    Model::State x0;
    x0 << p0, v0;
    const double dt = 0.01;
    const int n = 250;
    const double t = dt * n;
    SUBCASE("RK4 is exact for quadratics (up to rounding)") {
      const sabpi::Integrated<Model, sabpi::Rk4> d(model);
      const auto x = drive(d, x0, a, dt, n);
      const Eigen::Vector2d p = p0 + v0 * t + 0.5 * a * t * t;
      const Eigen::Vector2d v = v0 + a * t;
      for (int i = 0; i < 2; ++i) {
        CHECK(x[i] == doctest::Approx(p[i]).epsilon(1e-12));
        CHECK(x[2 + i] == doctest::Approx(v[i]).epsilon(1e-12));
      }
    }
    SUBCASE("Euler matches its hand-integrated sum") {
      // v_k = v0 + k dt a, p_n = p0 + n dt v0 + dt^2 a n (n - 1) / 2.
      const sabpi::Integrated<Model, sabpi::Euler> d(model);
      const auto x = drive(d, x0, a, dt, n);
      const Eigen::Vector2d p = p0 + v0 * (n * dt) + a * (dt * dt * n * (n - 1) / 2.0);
      const Eigen::Vector2d v = v0 + a * t;
      for (int i = 0; i < 2; ++i) {
        CHECK(x[i] == doctest::Approx(p[i]).epsilon(1e-12));
        CHECK(x[2 + i] == doctest::Approx(v[i]).epsilon(1e-12));
      }
      // and it differs from the exact parabola by a t dt / 2.
      const Eigen::Vector2d exact = p0 + v0 * t + 0.5 * a * t * t;
      CHECK((exact - x.head<2>()).norm() ==
            doctest::Approx((0.5 * a * t * dt).norm()).epsilon(1e-9));
    }
  }

  TEST_CASE("RK4 error shrinks at fourth order, Euler at first") {
    const double t_end = 2.0;
    SUBCASE("RK4") {
      const double e1 = circle_error<sabpi::Rk4>(0.2, t_end);
      const double e2 = circle_error<sabpi::Rk4>(0.1, t_end);
      const double e3 = circle_error<sabpi::Rk4>(0.05, t_end);
      MESSAGE("RK4 errors ", e1, " ", e2, " ", e3, " ratios ", e1 / e2, " ", e2 / e3);
      CHECK(e3 > 1e-12);  // still far above rounding, so the ratio measures truncation
      CHECK(e1 / e2 == doctest::Approx(16.0).epsilon(0.1));
      CHECK(e2 / e3 == doctest::Approx(16.0).epsilon(0.05));
    }
    SUBCASE("Euler") {
      const double e1 = circle_error<sabpi::Euler>(0.02, t_end);
      const double e2 = circle_error<sabpi::Euler>(0.01, t_end);
      const double e3 = circle_error<sabpi::Euler>(0.005, t_end);
      MESSAGE("Euler errors ", e1, " ", e2, " ", e3, " ratios ", e1 / e2, " ", e2 / e3);
      CHECK(e1 / e2 == doctest::Approx(2.0).epsilon(0.05));
      CHECK(e2 / e3 == doctest::Approx(2.0).epsilon(0.05));
    }
  }

  TEST_CASE("re-integration reproduces states bit for bit") {
    const sabpi::Integrated<sabpi::Quadcopter> a;
    const sabpi::Integrated<sabpi::Quadcopter> b(a.model());
    sabpi::Quadcopter::State x = sabpi::Quadcopter::State::Zero();
    x[2] = 2.0;
    x[8] = 3.1;
    const sabpi::Quadcopter::Control u{4.7, 0.003, -0.002, 0.004};
    const auto xa = drive(a, x, u, 0.01, 300);
    const auto xb = drive(b, x, u, 0.01, 300);
    CHECK(xa == xb);
  }

  TEST_CASE("integrator policies") {
    static_assert(sabpi::IntegratorPolicy<sabpi::Euler, sabpi::SecondOrderCar>);
    static_assert(sabpi::IntegratorPolicy<sabpi::Rk4, sabpi::Quadcopter>);
    static_assert(sabpi::Euler::order == 1 && sabpi::Rk4::order == 4);
    // One Euler step is x + dt f(x, u), by hand.
    const sabpi::SecondOrderCar car;
    const sabpi::SecondOrderCar::State x{1.0, 2.0, 0.5, 0.8};
    const sabpi::SecondOrderCar::Control u{0.25, -0.5};
    const auto y = sabpi::Euler::step(car, x, u, 0.1);
    CHECK(y[0] == doctest::Approx(1.0 + 0.1 * 0.8 * std::cos(0.5)));
    CHECK(y[1] == doctest::Approx(2.0 + 0.1 * 0.8 * std::sin(0.5)));
    CHECK(y[2] == doctest::Approx(0.5 - 0.05));
    CHECK(y[3] == doctest::Approx(0.8 + 0.025));
  }
}
