// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A 12-state quadcopter: rigid body with ZYX Euler angles, driven by collective thrust and three
/// body torques (the Fire Detection robot).
///
/// Equations and default parameters follow T. Luukkonen, "Modelling and control of
/// quadcopter", Aalto University, 2011 (m = 0.468 kg, I = diag(4.856, 4.856, 8.801) 1e-3 kg m^2,
/// linear drag 0.25 kg/s), with the rotor model replaced by direct thrust and torque inputs.

#include <sabpi/dynamics/metric.hpp>

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace sabpi {

/// \brief Parameters of `Quadcopter`. SI units: kg, m/s^2, kg m^2, kg/s, N, N m, rad, rad/s.
struct QuadcopterParams {
  /// Mass [kg].
  double mass = 0.468;
  /// Gravitational acceleration [m/s^2], along -z (z points up).
  double gravity = 9.81;
  /// Principal moments of inertia (Ixx, Iyy, Izz) [kg m^2]; the body axes are principal.
  Eigen::Vector3d inertia{4.856e-3, 4.856e-3, 8.801e-3};
  /// Linear translational drag coefficients (Ax, Ay, Az) [kg/s]: force -A v in the world frame.
  Eigen::Vector3d drag{0.25, 0.25, 0.25};
  /// Position box [m].
  Eigen::Vector3d position_lower{-10.0, -10.0, 0.0};
  Eigen::Vector3d position_upper{10.0, 10.0, 5.0};
  /// Velocity limit: valid iff |v_i| <= speed_max for each world axis [m/s].
  double speed_max = 2.0;
  /// Attitude limit: valid iff |roll| <= tilt_max and |pitch| <= tilt_max [rad] (yaw is free).
  double tilt_max = std::numbers::pi / 4.0;
  /// Body-rate limit: valid iff |p|, |q|, |r| <= rate_max [rad/s].
  double rate_max = std::numbers::pi;
  /// Control box (T, τx, τy, τz) = [0, max_thrust_to_weight m g] x [-torque_max, torque_max]:
  /// thrust up to twice the weight (m g = 4.591 N hovers); torques small enough (0.01 N m roll
  /// and pitch, 0.005 N m yaw: about 2 rad/s^2 and 0.6 rad/s^2) that randomly sampled controls
  /// do not flip the vehicle within a propagation.
  double max_thrust_to_weight = 2.0;
  Eigen::Vector3d torque_max{0.01, 0.01, 0.005};
  /// Metric weights: w_p |p_a - p_b| + w_v |v_a - v_b| + w_η |η_a ⊖ η_b| + w_ω |ω_a - ω_b|,
  /// where η ⊖ is the per-angle circular difference. Attitude and rates are ignored by default.
  double position_weight = 1.0;
  double velocity_weight = 0.5;
  double attitude_weight = 0.0;
  double rate_weight = 0.0;
};

/// \brief Rigid-body quadcopter, state (p, v, η, ω) in R^12, control (T, τx, τy, τz).
///
/// p = world position (z up), v = world velocity, η = (φ, θ, ψ) roll, pitch, yaw (ZYX: the body
/// frame is R = Rz(ψ) Ry(θ) Rx(φ)), ω = (p, q, r) body angular rates. With
/// s = sin, c = cos, t = tan:
///
///     pdot = v
///     vdot = (T / m) R e3 - g e3 - (A / m) v,
///            R e3 = (cφ sθ cψ + sφ sψ, cφ sθ sψ - sφ cψ, cφ cθ)
///     φdot = p + (q sφ + r cφ) tθ
///     θdot = q cφ - r sφ
///     ψdot = (q sφ + r cφ) / cθ
///     ωdot = I^-1 (τ - ω x I ω)
///
/// The Euler-rate map is singular at θ = ±π/2, which `tilt_max` (< π/2) keeps invalid.
/// `normalize` wraps yaw into (-π, π]. Valid iff p is in its box, |v_i| <= speed_max,
/// |φ|, |θ| <= tilt_max and |ω_i| <= rate_max. Hover: T = m g, η = (0, 0, ψ), v = ω = 0.
class Quadcopter {
 public:
  using State = Eigen::Matrix<double, 12, 1>;
  using Control = Eigen::Vector4d;
  using Params = QuadcopterParams;
  static constexpr int workspace_dim = 3;

  /// Default parameters (see `QuadcopterParams`).
  Quadcopter() = default;
  explicit Quadcopter(const Params& params) : params_(params) {}

  /// The rigid-body equations of the class comment.
  State derivative(const State& x, const Control& u) const {
    const double sphi = std::sin(x[6]), cphi = std::cos(x[6]);
    const double sth = std::sin(x[7]), cth = std::cos(x[7]);
    const double spsi = std::sin(x[8]), cpsi = std::cos(x[8]);
    const double p = x[9], q = x[10], r = x[11];
    const double thrust_per_mass = u[0] / params_.mass;
    const double inv_mass = 1.0 / params_.mass;
    const Eigen::Vector3d& in = params_.inertia;

    State d;
    d.segment<3>(0) = x.segment<3>(3);
    d[3] = thrust_per_mass * (cphi * sth * cpsi + sphi * spsi) - params_.drag[0] * inv_mass * x[3];
    d[4] = thrust_per_mass * (cphi * sth * spsi - sphi * cpsi) - params_.drag[1] * inv_mass * x[4];
    d[5] = thrust_per_mass * (cphi * cth) - params_.gravity - params_.drag[2] * inv_mass * x[5];
    const double q_s_r_c = q * sphi + r * cphi;
    d[6] = p + q_s_r_c * (sth / cth);
    d[7] = q * cphi - r * sphi;
    d[8] = q_s_r_c / cth;
    // ω x I ω for diagonal I: ((Izz - Iyy) q r, (Ixx - Izz) p r, (Iyy - Ixx) p q).
    d[9] = (u[1] - (in[2] - in[1]) * q * r) / in[0];
    d[10] = (u[2] - (in[0] - in[2]) * p * r) / in[1];
    d[11] = (u[3] - (in[1] - in[0]) * p * q) / in[2];
    return d;
  }

  /// Yaw into (-π, π]; other coordinates unchanged.
  State normalize(const State& x) const {
    State n = x;
    n[8] = normalize_angle(x[8]);
    return n;
  }

  bool is_valid(const State& x) const {
    return (x.segment<3>(0).array() >= params_.position_lower.array()).all() &&
           (x.segment<3>(0).array() <= params_.position_upper.array()).all() &&
           (x.segment<3>(3).array().abs() <= params_.speed_max).all() &&
           std::abs(x[6]) <= params_.tilt_max && std::abs(x[7]) <= params_.tilt_max &&
           (x.segment<3>(9).array().abs() <= params_.rate_max).all();
  }
  Control control_lower() const {
    return Control{0.0, -params_.torque_max[0], -params_.torque_max[1], -params_.torque_max[2]};
  }
  Control control_upper() const {
    return Control{params_.max_thrust_to_weight * params_.mass * params_.gravity,
                   params_.torque_max[0], params_.torque_max[1], params_.torque_max[2]};
  }
  State state_lower() const {
    State s;
    s << params_.position_lower, Eigen::Vector3d::Constant(-params_.speed_max), -params_.tilt_max,
        -params_.tilt_max, -std::numbers::pi, Eigen::Vector3d::Constant(-params_.rate_max);
    return s;
  }
  State state_upper() const {
    State s;
    s << params_.position_upper, Eigen::Vector3d::Constant(params_.speed_max), params_.tilt_max,
        params_.tilt_max, std::numbers::pi, Eigen::Vector3d::Constant(params_.rate_max);
    return s;
  }
  Eigen::Vector3d workspace_position(const State& x) const { return x.head<3>(); }

  /// Weighted sum of the position, velocity, attitude and rate distances (see `Params`).
  double distance(const State& a, const State& b) const {
    double d = params_.position_weight * (a.segment<3>(0) - b.segment<3>(0)).norm() +
               params_.velocity_weight * (a.segment<3>(3) - b.segment<3>(3)).norm();
    if (params_.attitude_weight != 0.0) {
      const Eigen::Vector3d da{angle_distance(a[6], b[6]), angle_distance(a[7], b[7]),
                               angle_distance(a[8], b[8])};
      d += params_.attitude_weight * da.norm();
    }
    if (params_.rate_weight != 0.0) {
      d += params_.rate_weight * (a.segment<3>(9) - b.segment<3>(9)).norm();
    }
    return d;
  }
  /// Exact lower bound over the box, part by part (per-angle arcs for the attitude).
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    double d = params_.position_weight * detail::box_euclidean_distance(
                                             q.segment<3>(0), lo.segment<3>(0), hi.segment<3>(0)) +
               params_.velocity_weight * detail::box_euclidean_distance(
                                             q.segment<3>(3), lo.segment<3>(3), hi.segment<3>(3));
    if (params_.attitude_weight != 0.0) {
      const Eigen::Vector3d da{angle_interval_distance(q[6], lo[6], hi[6]),
                               angle_interval_distance(q[7], lo[7], hi[7]),
                               angle_interval_distance(q[8], lo[8], hi[8])};
      d += params_.attitude_weight * da.norm();
    }
    if (params_.rate_weight != 0.0) {
      d += params_.rate_weight *
           detail::box_euclidean_distance(q.segment<3>(9), lo.segment<3>(9), hi.segment<3>(9));
    }
    return d;
  }

  const Params& params() const { return params_; }

 private:
  Params params_{};
};

}  // namespace sabpi
