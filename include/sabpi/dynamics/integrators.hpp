// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Fixed-step integrator policies for xdot = f(x, u) with u held constant over the step.

#include <sabpi/dynamics/continuous_model.hpp>

#include <concepts>

namespace sabpi {

/// \brief An integrator policy: one fixed step of a `ContinuousModel`.
///
/// Must provide: `I::step(model, x, u, dt)` (static), returning the state after dt, and
/// `I::order` (the global order of accuracy).
/// The compiler cannot check: that the step is deterministic (no state, no randomness).
/// Satisfied by: `Euler`, `Rk4`.
template <class I, class M>
concept IntegratorPolicy = ContinuousModel<M> &&
    requires(const M& m, const typename M::State& x, const typename M::Control& u, double dt) {
  { I::step(m, x, u, dt) } -> std::same_as<typename M::State>;
  { I::order } -> std::convertible_to<int>;
};

/// \brief Explicit (forward) Euler: x + dt f(x, u). First order; one evaluation of f per step.
struct Euler {
  static constexpr int order = 1;

  /// One step of length dt from x under the constant control u.
  template <ContinuousModel M>
  static typename M::State step(const M& m, const typename M::State& x,
                                const typename M::Control& u, double dt) {
    const typename M::State k1 = m.derivative(x, u);
    return x + dt * k1;
  }
};

/// \brief The classical fourth-order Runge-Kutta method. Four evaluations of f per step.
///
/// x' = x + dt (k1 + 2 k2 + 2 k3 + k4) / 6, with k1 = f(x), k2 = f(x + dt k1 / 2),
/// k3 = f(x + dt k2 / 2), k4 = f(x + dt k3). The weighted sum is divided by 6 before the
/// multiplication by dt, so a constant derivative with dyadic values integrates exactly.
struct Rk4 {
  static constexpr int order = 4;

  /// One step of length dt from x under the constant control u.
  template <ContinuousModel M>
  static typename M::State step(const M& m, const typename M::State& x,
                                const typename M::Control& u, double dt) {
    using State = typename M::State;
    const double half = 0.5 * dt;
    const State k1 = m.derivative(x, u);
    const State x2 = x + half * k1;
    const State k2 = m.derivative(x2, u);
    const State x3 = x + half * k2;
    const State k3 = m.derivative(x3, u);
    const State x4 = x + dt * k3;
    const State k4 = m.derivative(x4, u);
    const State slope = (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
    return x + dt * slope;
  }
};

}  // namespace sabpi
