// SPDX-License-Identifier: MIT
#include <sabpi/dynamics/dynamics.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "drive.hpp"

namespace {

using Quad = sabpi::Quadcopter;

using sabpi::test::drive;

Quad::State hover_state(double yaw) {
  Quad::State x = Quad::State::Zero();
  x.head<3>() = Eigen::Vector3d{1.0, -2.0, 2.5};
  x[8] = yaw;
  return x;
}

}  // namespace

TEST_SUITE("dynamics") {
  TEST_CASE("hover thrust m g holds the quadcopter still for 10 s") {
    const Quad quad;
    const double mg = quad.params().mass * quad.params().gravity;
    const Quad::Control u{mg, 0.0, 0.0, 0.0};
    const Quad::State x0 = hover_state(0.7);
    auto check = [&](const Quad::State& x) { CHECK((x - x0).lpNorm<Eigen::Infinity>() < 1e-9); };
    SUBCASE("RK4") {
      check(drive(sabpi::Integrated<Quad, sabpi::Rk4>{}, x0, u, 0.01, 1000));
    }
    SUBCASE("Euler") {
      check(drive(sabpi::Integrated<Quad, sabpi::Euler>{}, x0, u, 0.01, 1000));
    }
    SUBCASE("less thrust falls at (T / m - g)") {
      // No drag, so z = z0 + (T / m - g) t^2 / 2 (RK4 is exact for it).
      const Quad nodrag({.drag = Eigen::Vector3d::Zero()});
      const sabpi::Integrated<Quad> d(nodrag);
      const double thrust = 0.9 * mg;
      const auto x = drive(d, x0, Quad::Control{thrust, 0.0, 0.0, 0.0}, 0.01, 100);
      const double acc = thrust / nodrag.params().mass - nodrag.params().gravity;
      CHECK(x[2] == doctest::Approx(x0[2] + 0.5 * acc).epsilon(1e-12));
      CHECK(x[5] == doctest::Approx(acc).epsilon(1e-12));
      CHECK(x[0] == x0[0]);
      CHECK(x[1] == x0[1]);
    }
  }

  TEST_CASE("a pure yaw torque rotates only yaw") {
    const Quad quad;
    const double mg = quad.params().mass * quad.params().gravity;
    const double tau = 0.004, izz = quad.params().inertia[2];
    const Quad::Control u{mg, 0.0, 0.0, tau};
    const Quad::State x0 = hover_state(2.0);
    const sabpi::Integrated<Quad> d(quad);
    const double dt = 0.01;
    const int n = 300;
    const double t = dt * n;
    const auto x = drive(d, x0, u, dt, n);
    // r = τ t / Izz, ψ = ψ0 + τ t^2 / (2 Izz): 1.36 rad/s and 1.84 rad after 3 s (wraps past π).
    CHECK(x[11] == doctest::Approx(tau * t / izz).epsilon(1e-12));
    CHECK(sabpi::angle_distance(x[8], x0[8] + tau * t * t / (2.0 * izz)) < 1e-10);
    CHECK(x[8] > -std::numbers::pi);
    CHECK(x[8] < 0.0);  // 3.84 rad, normalised to 3.84 - 2π
    CHECK(x[6] == 0.0);
    CHECK(x[7] == 0.0);
    CHECK(x[9] == 0.0);
    CHECK(x[10] == 0.0);
    CHECK((x.head<6>() - x0.head<6>()).lpNorm<Eigen::Infinity>() < 1e-9);
  }

  TEST_CASE("constant pitch: horizontal acceleration g tan(theta) against linear drag") {
    // Hold θ0 (no torque, no rates) with T = m g / cos θ0, so vertical forces balance and
    // vx' = g tan θ0 - k vx, k = A / m: vx = (a / k)(1 - e^{-kt}), x = (a / k) t - (a / k^2)(1 -
    // e^{-kt}).
    const Quad quad;
    const auto& pr = quad.params();
    const double theta0 = 0.2;
    const double thrust = pr.mass * pr.gravity / std::cos(theta0);
    Quad::State x0 = hover_state(0.0);
    x0[7] = theta0;
    const sabpi::Integrated<Quad> d(quad);
    const double dt = 0.01, t = 2.0;
    const auto x = drive(d, x0, Quad::Control{thrust, 0.0, 0.0, 0.0}, dt, 200);
    const double a = pr.gravity * std::tan(theta0), k = pr.drag[0] / pr.mass;
    const double decay = 1.0 - std::exp(-k * t);
    CHECK(x[3] == doctest::Approx(a / k * decay).epsilon(1e-9));
    CHECK(x[0] == doctest::Approx(x0[0] + a / k * t - a / (k * k) * decay).epsilon(1e-9));
    CHECK(std::abs(x[2] - x0[2]) < 1e-9);
    CHECK(std::abs(x[1] - x0[1]) < 1e-12);
    CHECK(x[7] == theta0);
  }

  TEST_CASE("quadcopter Euler-rate and gyroscopic terms by hand") {
    const Quad quad;
    const auto& in = quad.params().inertia;
    Quad::State x = Quad::State::Zero();
    x[6] = 0.3;   // roll
    x[7] = -0.2;  // pitch
    x[9] = 0.1;
    x[10] = -0.4;
    x[11] = 0.25;
    const auto f = quad.derivative(x, Quad::Control{0.0, 0.0, 0.0, 0.0});
    const double sp = std::sin(0.3), cp = std::cos(0.3), tt = std::tan(-0.2), ct = std::cos(-0.2);
    CHECK(f[6] == doctest::Approx(0.1 + (-0.4 * sp + 0.25 * cp) * tt));
    CHECK(f[7] == doctest::Approx(-0.4 * cp - 0.25 * sp));
    CHECK(f[8] == doctest::Approx((-0.4 * sp + 0.25 * cp) / ct));
    CHECK(f[9] == doctest::Approx(-(in[2] - in[1]) * -0.4 * 0.25 / in[0]));
    CHECK(f[10] == doctest::Approx(-(in[0] - in[2]) * 0.1 * 0.25 / in[1]));
    CHECK(f[11] == doctest::Approx(0.0));                    // Ixx == Iyy
    CHECK(f[5] == doctest::Approx(-quad.params().gravity));  // no thrust: free fall
  }

  TEST_CASE("quadcopter validity: box, speed, tilt and rate limits") {
    const Quad quad;
    Quad::State x = hover_state(3.0);
    CHECK(quad.is_valid(x));
    Quad::State y = x;
    y[7] = std::numbers::pi / 4.0 + 0.01;
    CHECK_FALSE(quad.is_valid(y));
    y = x;
    y[6] = -0.8;
    CHECK_FALSE(quad.is_valid(y));
    y = x;
    y[2] = -0.1;
    CHECK_FALSE(quad.is_valid(y));
    y = x;
    y[4] = 2.5;
    CHECK_FALSE(quad.is_valid(y));
    y = x;
    y[11] = -4.0;
    CHECK_FALSE(quad.is_valid(y));
    const Quad::State lo = quad.state_lower(), hi = quad.state_upper();
    CHECK((x.array() >= lo.array()).all());
    CHECK((x.array() <= hi.array()).all());
    CHECK(quad.control_upper() == Quad::Control{2.0 * 0.468 * 9.81, 0.01, 0.01, 0.005});
    CHECK(quad.control_lower() == Quad::Control{0.0, -0.01, -0.01, -0.005});
    const Quad heavy({.mass = 1.0, .max_thrust_to_weight = 3.0});
    CHECK(heavy.control_upper()[0] == doctest::Approx(3.0 * 9.81));
  }

  TEST_CASE("RK4 converges at fourth order on the full nonlinear quadcopter") {
    // No closed form here: the reference is RK4 itself at a 250x finer step.
    const sabpi::Integrated<Quad> d;
    Quad::State x0 = hover_state(0.5);
    x0[3] = 0.4;
    x0[6] = 0.2;
    x0[7] = -0.1;
    x0[9] = 0.3;
    x0[10] = -0.2;
    x0[11] = 0.5;
    const Quad::Control u{5.0, 0.004, -0.006, 0.002};
    auto run = [&](int n) {
      const double dt = 1.0 / n;
      Quad::State x = x0;
      for (int i = 0; i < n; ++i) x = d.step(x, u, dt);
      return x;
    };
    const Quad::State reference = run(2500);
    const double e1 = (run(10) - reference).norm();
    const double e2 = (run(20) - reference).norm();
    const double e3 = (run(40) - reference).norm();
    MESSAGE("quadcopter RK4 errors ", e1, " ", e2, " ", e3, " ratios ", e1 / e2, " ", e2 / e3);
    CHECK(e1 / e2 == doctest::Approx(16.0).epsilon(0.15));
    CHECK(e2 / e3 == doctest::Approx(16.0).epsilon(0.15));
  }
}
