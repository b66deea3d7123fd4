// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The double integrator pdot = v, vdot = u in N dimensions.

#include <sabpi/dynamics/metric.hpp>

#include <Eigen/Core>

namespace sabpi {

/// Parameters of `DoubleIntegrator<N>`. Units: m, m/s, m/s^2.
template <int N>
struct DoubleIntegratorParams {
  using Vector = Eigen::Matrix<double, N, 1>;
  /// Position box.
  Vector position_lower = Vector::Constant(-10.0);
  Vector position_upper = Vector::Constant(10.0);
  /// Velocity box (a velocity limit: states outside it are invalid).
  Vector velocity_lower = Vector::Constant(-1.0);
  Vector velocity_upper = Vector::Constant(1.0);
  /// Acceleration (control) box.
  Vector control_lower = Vector::Constant(-1.0);
  Vector control_upper = Vector::Constant(1.0);
  /// Weight of the velocity part of the metric (the position part has weight 1).
  double velocity_weight = 0.5;
};

/// \brief pdot = v, vdot = u; state = [p; v] (2N), control = acceleration (N).
///
/// Metric: OMPL-style compound of two Euclidean parts, `|pa - pb| + w_v |va - vb|` with
/// w_v = `velocity_weight` (0.5). Valid iff position and velocity lie in their boxes. The box
/// bound is exact (the two parts are independent).
template <int N>
class DoubleIntegrator {
  static_assert(N >= 1, "DoubleIntegrator needs at least one dimension");

 public:
  using State = Eigen::Matrix<double, 2 * N, 1>;
  using Control = Eigen::Matrix<double, N, 1>;
  using Params = DoubleIntegratorParams<N>;
  static constexpr int workspace_dim = N;

  /// Default parameters (box [-10, 10]^N m, |v_i| <= 1 m/s, |u_i| <= 1 m/s^2).
  DoubleIntegrator() = default;
  explicit DoubleIntegrator(const Params& params) : params_(params) {}

  /// f([p; v], u) = [v; u].
  State derivative(const State& x, const Control& u) const {
    State d;
    d.template head<N>() = x.template tail<N>();
    d.template tail<N>() = u;
    return d;
  }

  bool is_valid(const State& x) const {
    const auto p = x.template head<N>().array();
    const auto v = x.template tail<N>().array();
    return (p >= params_.position_lower.array()).all() &&
           (p <= params_.position_upper.array()).all() &&
           (v >= params_.velocity_lower.array()).all() &&
           (v <= params_.velocity_upper.array()).all();
  }
  Control control_lower() const { return params_.control_lower; }
  Control control_upper() const { return params_.control_upper; }
  State state_lower() const {
    State s;
    s << params_.position_lower, params_.velocity_lower;
    return s;
  }
  State state_upper() const {
    State s;
    s << params_.position_upper, params_.velocity_upper;
    return s;
  }
  Eigen::Matrix<double, N, 1> workspace_position(const State& x) const {
    return x.template head<N>();
  }

  /// |pa - pb| + w_v |va - vb|.
  double distance(const State& a, const State& b) const {
    return (a.template head<N>() - b.template head<N>()).norm() +
           params_.velocity_weight * (a.template tail<N>() - b.template tail<N>()).norm();
  }
  /// Exact lower bound over the box: each part's distance to its sub-box.
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    return detail::box_euclidean_distance(q.template head<N>(), lo.template head<N>(),
                                          hi.template head<N>()) +
           params_.velocity_weight * detail::box_euclidean_distance(q.template tail<N>(),
                                                                    lo.template tail<N>(),
                                                                    hi.template tail<N>());
  }

  const Params& params() const { return params_; }

 private:
  Params params_{};
};

}  // namespace sabpi
