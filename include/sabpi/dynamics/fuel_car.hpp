// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The second-order car with a fuel tank that burns with time and speed (the C-RS rover).

#include <sabpi/dynamics/metric.hpp>
#include <sabpi/dynamics/second_order_car.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sabpi {

/// \brief Parameters of `FuelCar`. Fuel is measured in tanks (1 = full); time in s, speed m/s.
struct FuelCarParams {
  /// The car's own parameters (workspace, speed and control bounds, metric weights).
  SecondOrderCarParams car{};
  /// Burn rate at rest [tank/s]: c0 in fueldot = -(c0 + c1 |v|).
  double idle_burn = 0.01;
  /// Burn per distance driven [tank/m]: c1 in fueldot = -(c0 + c1 |v|).
  double speed_burn = 0.02;
  /// Tank capacity: the upper end of the fuel coordinate's box (valid fuel is in [0, capacity]).
  double fuel_capacity = 1.0;
  /// Weight of |fuel_a - fuel_b| in the metric (0: fuel does not steer nearest neighbours).
  double fuel_weight = 0.0;
};

/// \brief `SecondOrderCar` plus fuel: state (x, y, θ, v, fuel), control (a, ω).
///
/// The first four coordinates follow the car exactly; fueldot = -(c0 + c1 |v|) with
/// c0 = `idle_burn` (0.01 tank/s) and c1 = `speed_burn` (0.02 tank/m): a full tank lasts 100 s
/// at rest and 33.3 s at 1 m/s. Valid iff the car is valid and 0 <= fuel <= capacity.
/// Metric: the car's, plus `fuel_weight` |fuel_a - fuel_b| (0 by default).
class FuelCar {
 public:
  using State = Eigen::Matrix<double, 5, 1>;
  using Control = Eigen::Vector2d;
  using Params = FuelCarParams;
  static constexpr int workspace_dim = 2;

  /// Default parameters (see `FuelCarParams`).
  FuelCar() = default;
  explicit FuelCar(const Params& params) : params_(params), car_(params.car) {}

  /// f = (car's f, -(c0 + c1 |v|)).
  State derivative(const State& x, const Control& u) const {
    State d;
    d.head<4>() = car_.derivative(x.head<4>(), u);
    d[4] = -(params_.idle_burn + params_.speed_burn * std::abs(x[3]));
    return d;
  }

  /// θ into (-π, π]; other coordinates unchanged.
  State normalize(const State& x) const {
    State n = x;
    n[2] = normalize_angle(x[2]);
    return n;
  }

  bool is_valid(const State& x) const {
    return car_.is_valid(x.head<4>()) && x[4] >= 0.0 && x[4] <= params_.fuel_capacity;
  }
  Control control_lower() const { return car_.control_lower(); }
  Control control_upper() const { return car_.control_upper(); }
  State state_lower() const {
    State s;
    s << car_.state_lower(), 0.0;
    return s;
  }
  State state_upper() const {
    State s;
    s << car_.state_upper(), params_.fuel_capacity;
    return s;
  }
  Eigen::Vector2d workspace_position(const State& x) const { return x.head<2>(); }

  /// The car's compound distance plus the weighted fuel difference.
  double distance(const State& a, const State& b) const {
    return car_.distance(a.head<4>(), b.head<4>()) + params_.fuel_weight * std::abs(a[4] - b[4]);
  }
  /// The car's exact box bound plus the fuel interval's.
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    const double df = q[4] < lo[4] ? lo[4] - q[4] : (q[4] > hi[4] ? q[4] - hi[4] : 0.0);
    return car_.box_distance_bound(q.head<4>(), lo.head<4>(), hi.head<4>()) +
           params_.fuel_weight * df;
  }

  /// Whether no control keeps the car valid for one step of length dt, because the tank
  /// cannot pay for it. Within a step the speed changes by at most a_max dt, so every
  /// derivative sample burns at least c0 + c1 (|v| - a_max dt)^+, and an integrator that
  /// averages such samples with non-negative weights (Euler, RK4) burns at least dt times
  /// that. The margin (1e-9, relative) keeps rounding on the safe side: true means stuck.
  bool stuck(const State& x, double dt) const {
    const double a_max =
        std::max(std::abs(car_.control_lower()[0]), std::abs(car_.control_upper()[0]));
    const double v_min = std::max(0.0, std::abs(x[3]) - a_max * dt);
    const double least_burn = dt * (params_.idle_burn + params_.speed_burn * v_min);
    return x[4] < least_burn * (1.0 - 1e-9);
  }

  const Params& params() const { return params_; }
  /// The car without fuel that drives the first four coordinates.
  const SecondOrderCar& car() const { return car_; }

 private:
  Params params_{};
  SecondOrderCar car_{};
};

}  // namespace sabpi
