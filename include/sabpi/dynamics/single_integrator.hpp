// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The single integrator xdot = u in N dimensions (the Door-Key robot's simplest dynamics).

#include <sabpi/dynamics/metric.hpp>

#include <Eigen/Core>

namespace sabpi {

/// Parameters of `SingleIntegrator<N>`. Units: metres and metres per second.
template <int N>
struct SingleIntegratorParams {
  using Vector = Eigen::Matrix<double, N, 1>;
  /// Position box: valid iff position_lower <= x <= position_upper coordinate-wise.
  Vector position_lower = Vector::Constant(-10.0);
  Vector position_upper = Vector::Constant(10.0);
  /// Velocity (control) box.
  Vector control_lower = Vector::Constant(-1.0);
  Vector control_upper = Vector::Constant(1.0);
};

/// \brief xdot = u, state = position in R^N, control = velocity in R^N.
///
/// Metric: Euclidean, `|a - b|`. Valid iff the position lies in its box. The box bound is exact.
template <int N>
class SingleIntegrator {
  static_assert(N >= 1, "SingleIntegrator needs at least one dimension");

 public:
  using State = Eigen::Matrix<double, N, 1>;
  using Control = Eigen::Matrix<double, N, 1>;
  using Params = SingleIntegratorParams<N>;
  static constexpr int workspace_dim = N;

  /// Default parameters (box [-10, 10]^N m, |u_i| <= 1 m/s).
  SingleIntegrator() = default;
  explicit SingleIntegrator(const Params& params) : params_(params) {}

  /// f(x, u) = u.
  State derivative(const State& /*x*/, const Control& u) const { return u; }

  bool is_valid(const State& x) const {
    return (x.array() >= params_.position_lower.array()).all() &&
           (x.array() <= params_.position_upper.array()).all();
  }
  Control control_lower() const { return params_.control_lower; }
  Control control_upper() const { return params_.control_upper; }
  State state_lower() const { return params_.position_lower; }
  State state_upper() const { return params_.position_upper; }
  Eigen::Matrix<double, N, 1> workspace_position(const State& x) const { return x; }

  /// Euclidean distance.
  double distance(const State& a, const State& b) const { return (a - b).norm(); }
  /// Euclidean distance from q to the box (exact).
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    return detail::box_euclidean_distance(q, lo, hi);
  }

  const Params& params() const { return params_; }

 private:
  Params params_{};
};

}  // namespace sabpi
