// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `Integrated<Model, Integrator>`: a continuous model discretised by an integrator policy, the
/// library's model of `sabpi::Dynamics` and `sabpi::IndexableDynamics`.

#include <sabpi/concepts/concepts.hpp>
#include <sabpi/dynamics/continuous_model.hpp>
#include <sabpi/dynamics/integrators.hpp>

#include <concepts>
#include <utility>

namespace sabpi {

/// \brief A `ContinuousModel` stepped by the integrator policy `I` (default `Rk4`).
///
/// `step(x, u, dt)` is one integrator step followed, for a `NormalizingModel`, by
/// `model().normalize(...)` (angles back into (-π, π]): states stay canonical, so samplers and
/// k-d trees see bounded angles and distances agree with OMPL's. Both operations are pure and
/// deterministic, so re-integrating the same controls from the same state reproduces every
/// state bit for bit (within one build; see docs/dynamics.md on floating-point contraction).
/// Validity, metric, box bound and control box are the model's.
template <ContinuousModel M, class I = Rk4>
requires IntegratorPolicy<I, M>
class Integrated {
 public:
  using Model = M;
  using Integrator = I;
  using State = typename M::State;
  using Control = typename M::Control;

  /// Number of state and control coordinates.
  static constexpr int state_dim = State::RowsAtCompileTime;
  static constexpr int control_dim = Control::RowsAtCompileTime;

  /// The model with its default parameters.
  Integrated() requires std::default_initializable<M>
  = default;
  /// Wraps the given model.
  explicit Integrated(M model) : model_(std::move(model)) {}

  /// One integration step of length dt under the constant control u, then normalisation.
  State step(const State& x, const Control& u, double dt) const {
    if constexpr (NormalizingModel<M>) {
      return model_.normalize(I::step(model_, x, u, dt));
    } else {
      return I::step(model_, x, u, dt);
    }
  }

  /// The model's own limits (bounds, speed, fuel, attitude).
  bool is_valid(const State& x) const { return model_.is_valid(x); }
  /// The model's `stuck(x, dt)`, where it has one: no control keeps x valid for a step of dt.
  bool stuck(const State& x, double dt) const requires requires(const M& m) { m.stuck(x, dt); }
  { return model_.stuck(x, dt); }
  /// The model's metric.
  double distance(const State& a, const State& b) const { return model_.distance(a, b); }
  /// Lower bound of `distance(q, p)` over p in the box [lo, hi].
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    return model_.box_distance_bound(q, lo, hi);
  }
  /// The control box U.
  Control control_lower() const { return model_.control_lower(); }
  Control control_upper() const { return model_.control_upper(); }

  /// The box of valid normalised states, if the model states one.
  State state_lower() const requires BoundedModel<M> { return model_.state_lower(); }
  State state_upper() const requires BoundedModel<M> { return model_.state_upper(); }
  /// The workspace position of x, if the model has one.
  auto workspace_position(const State& x) const requires PositionedModel<M> {
    return model_.workspace_position(x);
  }

  /// The continuous model (its parameters, its derivative).
  const M& model() const { return model_; }

 private:
  M model_{};
};

}  // namespace sabpi
