// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The contract of a continuous-time robot model xdot = f(x, u), before discretisation. An
/// integrator policy (`Euler`, `Rk4`) and `Integrated` turn it into a `sabpi::Dynamics`.

#include <Eigen/Core>

#include <concepts>

namespace sabpi {
namespace detail {

/// A fixed-size Eigen column vector of doubles (no heap, size known at compile time).
template <class T>
concept FixedVector = std::derived_from<T, Eigen::MatrixBase<T>> &&
                          std::same_as<typename T::Scalar, double> && T::ColsAtCompileTime == 1 &&
                      T::RowsAtCompileTime != Eigen::Dynamic;

}  // namespace detail

/// \brief A robot's continuous dynamics xdot = f(x, u), with its limits and its metric.
///
/// Must provide: the types `State` and `Control` (fixed-size Eigen column vectors of doubles),
/// `derivative(x, u)` (f, returning a `State`), `is_valid(x)` (the model's own limits: position
/// box, speed bounds, fuel >= 0, attitude limits), `control_lower()` / `control_upper()` (the box
/// U), `distance(a, b)` and `box_distance_bound(q, lo, hi)` (a lower bound of `distance(q, p)` over
/// every p in the box [lo, hi], with wrap-around for angles), all callable on a const object.
/// The compiler cannot check: that `derivative` is a pure, deterministic function (the
/// evaluator re-integrates controls and must reproduce states bit for bit), that `distance` is a
/// (pseudo)metric that treats angles modulo 2π, and that the box bound is a true lower bound.
/// Satisfied by: `SingleIntegrator<N>`, `DoubleIntegrator<N>`, `SecondOrderCar`, `FuelCar`,
/// `Quadcopter`, user models.
template <class M>
concept ContinuousModel = detail::FixedVector<typename M::State> &&
    detail::FixedVector<typename M::Control> &&
    requires(const M& m, const typename M::State& x, const typename M::Control& u) {
  { m.derivative(x, u) } -> std::same_as<typename M::State>;
  { m.is_valid(x) } -> std::convertible_to<bool>;
  { m.control_lower() } -> std::convertible_to<typename M::Control>;
  { m.control_upper() } -> std::convertible_to<typename M::Control>;
  { m.distance(x, x) } -> std::convertible_to<double>;
  { m.box_distance_bound(x, x, x) } -> std::convertible_to<double>;
};

/// \brief A model with a canonical representative for each state (e.g. angles in (-π, π]).
///
/// Must provide: `normalize(x)`, returning the canonical state equivalent to x.
/// The compiler cannot check: that `normalize` leaves a canonical state unchanged bit for bit
/// and that `distance(normalize(x), x) == 0`.
/// Satisfied by: `SecondOrderCar`, `FuelCar`, `Quadcopter` (heading / yaw wrapped); `Integrated`
/// applies it after every step.
template <class M>
concept NormalizingModel = ContinuousModel<M> && requires(const M& m, const typename M::State& x) {
  { m.normalize(x) } -> std::same_as<typename M::State>;
};

/// \brief A model that states the box its states live in (for samplers and spatial indices).
///
/// Must provide: `state_lower()` / `state_upper()`, a box containing every valid normalised state.
/// The compiler cannot check: that `is_valid(x)` implies x is in the box.
/// Satisfied by: every library model.
template <class M>
concept BoundedModel = ContinuousModel<M> && requires(const M& m) {
  { m.state_lower() } -> std::convertible_to<typename M::State>;
  { m.state_upper() } -> std::convertible_to<typename M::State>;
};

/// \brief A model whose state has a position in the workspace (where regions are tested).
///
/// Must provide: `workspace_position(x)`, a fixed-size vector (2-D or 3-D position).
/// The compiler cannot check: that it is the robot's reference point used by the region geometry.
/// Satisfied by: every library model (the first N, 2 or 3 state coordinates).
template <class M>
concept PositionedModel = ContinuousModel<M> && requires(const M& m, const typename M::State& x) {
  {m.workspace_position(x)};
};

}  // namespace sabpi
