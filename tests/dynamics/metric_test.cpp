// SPDX-License-Identifier: MIT
#include <sabpi/dynamics/dynamics.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace {

constexpr double pi = std::numbers::pi;

/// Uniform state in the box [lo, hi].
template <class State>
State uniform_in(std::mt19937_64& rng, const State& lo, const State& hi) {
  State s;
  for (int i = 0; i < s.size(); ++i) {
    s[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
  }
  return s;
}

/// A random box around the model's state box, with angle coordinates (those listed) given
/// arbitrary windings: boxes straddling ±π, boxes beyond π, tiny and near-full-circle arcs.
template <class M, std::size_t K>
void check_box_bound(const M& model, const std::array<int, K>& angles, std::uint64_t seed) {
  using State = typename M::State;
  std::mt19937_64 rng(seed);
  const State slo = model.state_lower(), shi = model.state_upper();
  const State span = shi - slo;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int positive = 0;
  for (int trial = 0; trial < 400; ++trial) {
    State a = uniform_in(rng, State(slo - 0.2 * span), State(shi + 0.2 * span));
    State b = uniform_in(rng, State(slo - 0.2 * span), State(shi + 0.2 * span));
    State lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    for (int idx : angles) {
      const double centre = std::uniform_real_distribution<double>(-2.0 * pi, 2.0 * pi)(rng);
      const double kind = unit(rng);
      const double width = kind < 0.2 ? 1e-3 : (kind < 0.4 ? 6.2 : 3.0 * unit(rng));
      lo[idx] = centre - 0.5 * width;
      hi[idx] = centre + 0.5 * width;
    }
    for (int qi = 0; qi < 20; ++qi) {
      State q = uniform_in(rng, State(slo - 0.3 * span), State(shi + 0.3 * span));
      for (int idx : angles) q[idx] = sabpi::normalize_angle(q[idx]);
      const double bound = model.box_distance_bound(q, lo, hi);
      REQUIRE(bound >= 0.0);
      if (bound > 0.0) ++positive;
      for (int pi_ = 0; pi_ < 60; ++pi_) {
        State p = uniform_in(rng, lo, hi);
        // Corners and faces too, where the bound is attained.
        for (int i = 0; i < p.size(); ++i) {
          const double c = unit(rng);
          if (c < 0.15) p[i] = lo[i];
          if (c > 0.85) p[i] = hi[i];
        }
        const double d = model.distance(q, p);
        if (!(bound <= d)) {
          FAIL("bound ", bound, " exceeds distance ", d);
        }
      }
    }
  }
  // Most queries fall outside their box, so the check is not vacuous.
  CHECK(positive > 4000);
}

}  // namespace

TEST_SUITE("dynamics") {
  TEST_CASE("angles: normalisation and circular distance") {
    CHECK(sabpi::normalize_angle(0.5) == 0.5);
    CHECK(sabpi::normalize_angle(pi) == pi);
    CHECK(sabpi::normalize_angle(-pi) == pi);
    CHECK(sabpi::normalize_angle(3.0 * pi / 2.0) == doctest::Approx(-pi / 2.0));
    CHECK(sabpi::normalize_angle(-7.0) == doctest::Approx(-7.0 + 2.0 * pi));
    CHECK(sabpi::normalize_angle(100.0) == doctest::Approx(100.0 - 32.0 * pi));
    const double eps = 1e-3;
    CHECK(sabpi::angle_distance(pi - eps, -pi + eps) == doctest::Approx(2.0 * eps));
    CHECK(sabpi::angle_distance(0.25, 0.25 + 6.0 * pi) == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(sabpi::angle_distance(0.0, pi) == doctest::Approx(pi));
    // OMPL's SO2StateSpace::distance on in-range angles, bit for bit.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-pi, pi);
    for (int i = 0; i < 1000; ++i) {
      const double a = angle(rng), b = angle(rng);
      const double d = std::fabs(a - b);
      CHECK(sabpi::angle_distance(a, b) == (d > pi ? 2.0 * pi - d : d));
    }
  }

  TEST_CASE("angle interval bound") {
    // Arc [2.5, 4.0] straddles π: 3.5 ≡ -2.78 is on it; from 0 the near end is 4.0, 2π - 4 away.
    CHECK(sabpi::angle_interval_distance(-2.78, 2.5, 4.0) == 0.0);
    CHECK(sabpi::angle_interval_distance(0.0, 2.5, 4.0) == doctest::Approx(2.0 * pi - 4.0));
    CHECK(sabpi::angle_interval_distance(1.0, 2.5, 4.0) == doctest::Approx(1.5));
    CHECK(sabpi::angle_interval_distance(-1.0, 2.5, 4.0) == doctest::Approx(2.0 * pi - 4.0 - 1.0));
    CHECK(sabpi::angle_interval_distance(1.0, -7.0, -0.5) == 0.0);  // 6.5 > 2π: the whole circle
    CHECK(sabpi::angle_interval_distance(1.0, -0.5, 0.5) == doctest::Approx(0.5));
    CHECK(sabpi::angle_interval_distance(1.0, 0.5, -0.5) == 0.0);  // empty box
  }

  TEST_CASE("car metric is OMPL's compound SE(2) x R distance") {
    const sabpi::SecondOrderCar car;
    const sabpi::SecondOrderCar::State a{1.0, 2.0, pi - 0.1, 0.5};
    const sabpi::SecondOrderCar::State b{4.0, -2.0, -pi + 0.2, -0.5};
    // SE2 (weight 1): 1.0 * |(3, -4)| + 0.5 * 0.3; R^1 (weight 0.3): 0.3 * 1.0.
    CHECK(car.distance(a, b) == doctest::Approx(5.0 + 0.15 + 0.3));
    CHECK(car.distance(a, b) == car.distance(b, a));
    CHECK(car.distance(a, a) == 0.0);
    const double eps = 1e-6;
    const sabpi::SecondOrderCar::State c{1.0, 2.0, pi - eps, 0.5};
    const sabpi::SecondOrderCar::State e{1.0, 2.0, -pi + eps, 0.5};
    CHECK(car.distance(c, e) == doctest::Approx(0.5 * 2.0 * eps));
    // Unwrapped angles are treated modulo 2π.
    const sabpi::SecondOrderCar::State f{1.0, 2.0, pi - eps + 4.0 * pi, 0.5};
    CHECK(car.distance(c, f) == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(car.distance(car.normalize(f), c) < 1e-12);
  }

  TEST_CASE("metrics are symmetric and zero on equal states") {
    std::mt19937_64 rng(11);
    auto check = [&](const auto& m) {
      using State = typename std::decay_t<decltype(m)>::State;
      for (int i = 0; i < 200; ++i) {
        const State a = uniform_in(rng, m.state_lower(), m.state_upper());
        const State b = uniform_in(rng, m.state_lower(), m.state_upper());
        CHECK(m.distance(a, b) == m.distance(b, a));
        CHECK(m.distance(a, a) == 0.0);
        CHECK(m.distance(a, b) >= 0.0);
      }
    };
    check(sabpi::SingleIntegrator<2>{});
    check(sabpi::DoubleIntegrator<3>{});
    check(sabpi::SecondOrderCar{});
    check(sabpi::FuelCar({.fuel_weight = 0.7}));
    check(sabpi::Quadcopter({.attitude_weight = 0.3, .rate_weight = 0.1}));
  }

  TEST_CASE("quadcopter and double integrator metrics by hand") {
    sabpi::Quadcopter::State a = sabpi::Quadcopter::State::Zero();
    sabpi::Quadcopter::State b = a;
    b.head<3>() = Eigen::Vector3d{1.0, 2.0, 2.0};      // |dp| = 3
    b.segment<3>(3) = Eigen::Vector3d{0.0, 0.6, 0.8};  // |dv| = 1
    b[8] = 1.0;                                        // yaw, ignored by default
    CHECK(sabpi::Quadcopter{}.distance(a, b) == doctest::Approx(3.0 + 0.5));
    const sabpi::Quadcopter weighted({.attitude_weight = 2.0});
    a[8] = pi - 0.1;
    b[8] = -pi + 0.1;
    CHECK(weighted.distance(a, b) == doctest::Approx(3.5 + 2.0 * 0.2));
    sabpi::DoubleIntegrator<2>::State c{0.0, 0.0, 0.0, 0.0}, d{3.0, 4.0, 0.0, 2.0};
    CHECK(sabpi::DoubleIntegrator<2>{}.distance(c, d) == doctest::Approx(5.0 + 0.5 * 2.0));
    CHECK(sabpi::SingleIntegrator<2>{}.distance(Eigen::Vector2d{0, 0}, Eigen::Vector2d{3, 4}) ==
          5.0);
  }

  TEST_CASE("box_distance_bound never exceeds the true distance") {
    SUBCASE("single integrator") {
      check_box_bound(sabpi::SingleIntegrator<3>{}, std::array<int, 0>{}, 1);
    }
    SUBCASE("double integrator") {
      check_box_bound(sabpi::DoubleIntegrator<2>{}, std::array<int, 0>{}, 2);
    }
    SUBCASE("car (heading wraps)") {
      check_box_bound(sabpi::SecondOrderCar{}, std::array<int, 1>{2}, 3);
    }
    SUBCASE("fuel car") {
      check_box_bound(sabpi::FuelCar({.fuel_weight = 0.5}), std::array<int, 1>{2}, 4);
    }
    SUBCASE("quadcopter (all parts weighted)") {
      check_box_bound(sabpi::Quadcopter({.attitude_weight = 0.4, .rate_weight = 0.2}),
                      std::array<int, 3>{6, 7, 8}, 5);
    }
    SUBCASE("bound is zero inside the box and exact at a clamp") {
      const sabpi::SecondOrderCar car;
      const sabpi::SecondOrderCar::State lo{0.0, 0.0, 3.0, -0.5}, hi{1.0, 1.0, 3.5, 0.5};
      CHECK(car.box_distance_bound(sabpi::SecondOrderCar::State{0.5, 0.5, -3.0, 0.0}, lo, hi) ==
            0.0);  // -3.0 ≡ 3.28 is on the arc [3.0, 3.5]
      const sabpi::SecondOrderCar::State q{4.0, 5.0, 0.0, 1.0};
      // From heading 0 the arc's near end is 3.5 (2π - 3.5 = 2.78 < 3.0).
      const sabpi::SecondOrderCar::State nearest{1.0, 1.0, 3.5, 0.5};
      CHECK(car.box_distance_bound(q, lo, hi) == car.distance(q, nearest));
      CHECK(car.box_distance_bound(q, lo, hi) ==
            doctest::Approx(5.0 + 0.5 * (2.0 * pi - 3.5) + 0.3 * 0.5));
    }
  }
}
