// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `WithObstacles<D, FreeSpace>`: a `Dynamics` whose valid states must also lie in free space.

#include <sabpi/concepts/concepts.hpp>

#include <concepts>
#include <utility>

namespace sabpi {

/// \brief Adds hard obstacles to a `Dynamics`: `is_valid(x)` = `inner.is_valid(x) && free(x)`.
///
/// `FreeSpace` is any callable `bool(const State&)` that says whether x is in the free
/// workspace (the region geometry lives elsewhere; this wrapper takes any predicate). Inner
/// validity is tested first, so the predicate only sees states within the model's own limits.
/// Everything else (step, metric, box bound, control box) is the inner dynamics'.
/// Labeled "obstacles" that appear in the task are labels, not invalid states (docs/semantics.md).
template <Dynamics D, class FreeSpace>
requires std::predicate<const FreeSpace&, const typename D::State&>
class WithObstacles {
 public:
  using Inner = D;
  using State = typename D::State;
  using Control = typename D::Control;

  /// Wraps `dynamics` with the free-space predicate `free_space`.
  WithObstacles(D dynamics, FreeSpace free_space)
      : dynamics_(std::move(dynamics)), free_space_(std::move(free_space)) {}

  /// The inner step (obstacles do not change the motion, only its validity).
  State step(const State& x, const Control& u, double dt) const { return dynamics_.step(x, u, dt); }
  /// Inner validity and free space.
  bool is_valid(const State& x) const {
    return dynamics_.is_valid(x) && static_cast<bool>(free_space_(x));
  }
  /// Stuck if the inner dynamics is (obstacles only remove valid states), where it says.
  bool stuck(const State& x, double dt) const requires requires(const D& d) { d.stuck(x, dt); }
  { return dynamics_.stuck(x, dt); }
  /// The inner metric.
  double distance(const State& a, const State& b) const { return dynamics_.distance(a, b); }
  /// The inner box bound, when the inner dynamics is indexable.
  double box_distance_bound(const State& q, const State& lo,
                            const State& hi) const requires IndexableDynamics<D> {
    return dynamics_.box_distance_bound(q, lo, hi);
  }
  /// The control box U.
  Control control_lower() const { return dynamics_.control_lower(); }
  Control control_upper() const { return dynamics_.control_upper(); }

  /// The inner state box, when it has one.
  State state_lower() const requires requires(const D& d) { d.state_lower(); }
  { return dynamics_.state_lower(); }
  State state_upper() const requires requires(const D& d) { d.state_upper(); }
  { return dynamics_.state_upper(); }
  /// The inner workspace position, when it has one.
  auto workspace_position(const State& x) const requires requires(const D& d, const State& s) {
    d.workspace_position(s);
  }
  { return dynamics_.workspace_position(x); }
  /// The inner continuous model, when the inner dynamics is `Integrated`.
  const auto& model() const requires requires(const D& d) { d.model(); }
  { return dynamics_.model(); }

  /// The wrapped dynamics and the predicate.
  const D& dynamics() const { return dynamics_; }
  const FreeSpace& free_space() const { return free_space_; }

 private:
  D dynamics_;
  FreeSpace free_space_;
};

}  // namespace sabpi
