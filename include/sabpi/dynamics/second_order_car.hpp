// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The second-order car (x, y, θ, v) driven by acceleration and turn rate (the Fork robot).

#include <sabpi/dynamics/metric.hpp>

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace sabpi {

/// \brief Parameters of `SecondOrderCar`. Units: m, rad, m/s, m/s^2, rad/s.
///
/// The speed and acceleration defaults are OMPL.app's `DynamicCarPlanning` (|v| <= 1,
/// |a| <= 0.5); the metric weights reproduce the compound space
/// `CompoundStateSpace{SE2StateSpace (weight 1), RealVectorStateSpace(1) (weight 0.3)}`.
struct SecondOrderCarParams {
  /// Workspace box of the reference point (x, y).
  Eigen::Vector2d workspace_lower{-10.0, -10.0};
  Eigen::Vector2d workspace_upper{10.0, 10.0};
  /// Speed bounds: valid iff speed_min <= v <= speed_max.
  double speed_min = -1.0;
  double speed_max = 1.0;
  /// Control box: u = (a, ω), acceleration [m/s^2] and turn rate [rad/s].
  Eigen::Vector2d control_lower{-0.5, -0.5};
  Eigen::Vector2d control_upper{0.5, 0.5};
  /// Metric weights. OMPL's SE2StateSpace weighs its R^2 part 1.0 and its SO(2) part 0.5; the
  /// speed is an R^1 subspace of weight 0.3 (OMPL.app's dynamic car weighs its (v, φ) part 0.3).
  double position_weight = 1.0;
  double heading_weight = 0.5;
  double speed_weight = 0.3;
};

/// \brief Second-order unicycle: xdot = v cos θ, ydot = v sin θ, θdot = ω, vdot = a.
///
/// State (x, y, θ, v), control (a, ω): the "steering rate" input acts on the heading directly,
/// as in OMPL's control demos (no steering-angle state). θ is kept in (-π, π] by `normalize`
/// (applied by `Integrated` after each step). Valid iff (x, y) is in the workspace box and
/// speed_min <= v <= speed_max; θ is unconstrained.
/// Metric (OMPL 1.5's compound distance, a sum of weighted component distances):
/// `w_p |(x, y)_a - (x, y)_b| + w_θ angle_distance(θa, θb) + w_v |va - vb|`.
class SecondOrderCar {
 public:
  using State = Eigen::Vector4d;
  using Control = Eigen::Vector2d;
  using Params = SecondOrderCarParams;
  static constexpr int workspace_dim = 2;

  /// Default parameters (see `SecondOrderCarParams`).
  SecondOrderCar() = default;
  explicit SecondOrderCar(const Params& params) : params_(params) {}

  /// f((x, y, θ, v), (a, ω)) = (v cos θ, v sin θ, ω, a).
  State derivative(const State& x, const Control& u) const {
    const double v = x[3];
    return State{v * std::cos(x[2]), v * std::sin(x[2]), u[1], u[0]};
  }

  /// θ into (-π, π]; other coordinates unchanged.
  State normalize(const State& x) const {
    State n = x;
    n[2] = normalize_angle(x[2]);
    return n;
  }

  bool is_valid(const State& x) const {
    return x[0] >= params_.workspace_lower[0] && x[0] <= params_.workspace_upper[0] &&
           x[1] >= params_.workspace_lower[1] && x[1] <= params_.workspace_upper[1] &&
           x[3] >= params_.speed_min && x[3] <= params_.speed_max;
  }
  Control control_lower() const { return params_.control_lower; }
  Control control_upper() const { return params_.control_upper; }
  State state_lower() const {
    return State{params_.workspace_lower[0], params_.workspace_lower[1], -std::numbers::pi,
                 params_.speed_min};
  }
  State state_upper() const {
    return State{params_.workspace_upper[0], params_.workspace_upper[1], std::numbers::pi,
                 params_.speed_max};
  }
  Eigen::Vector2d workspace_position(const State& x) const { return x.head<2>(); }

  /// The weighted compound SE(2) x R distance (see the class comment).
  double distance(const State& a, const State& b) const {
    return params_.position_weight * (a.head<2>() - b.head<2>()).norm() +
           params_.heading_weight * angle_distance(a[2], b[2]) +
           params_.speed_weight * std::abs(a[3] - b[3]);
  }
  /// Exact lower bound over the box: planar distance to the rectangle, angular distance to the
  /// arc [lo_θ, hi_θ] (wrap-aware), speed distance to the interval.
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    const double dv = q[3] < lo[3] ? lo[3] - q[3] : (q[3] > hi[3] ? q[3] - hi[3] : 0.0);
    return params_.position_weight *
               detail::box_euclidean_distance(q.head<2>(), lo.head<2>(), hi.head<2>()) +
           params_.heading_weight * angle_interval_distance(q[2], lo[2], hi[2]) +
           params_.speed_weight * dv;
  }

  const Params& params() const { return params_; }

 private:
  Params params_{};
};

}  // namespace sabpi
