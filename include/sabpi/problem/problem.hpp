// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A planning problem: the robot, the PO-SHS's discrete part, the start and the sampling box.

#include <string>

#include <Eigen/Core>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/validation.hpp"

namespace sabpi {

/// \brief Everything a solver needs to know about one planning instance.
///
/// `model` joins the task automaton with the hidden environment (`PoHmm`); `sample_lower`
/// and `sample_upper` bound the states the RRT bias samples. The model's `State` must be the
/// robot's (`BeliefModelFor`).
template <Dynamics D, BeliefModelFor<D> M>
struct Problem {
  using DynamicsType = D;
  using ModelType = M;
  using State = typename D::State;
  using Control = typename D::Control;

  std::string name;
  D dynamics;
  M model;
  State start;
  State sample_lower;
  State sample_upper;

  /// Throws ValidationError for an invalid start state or an inverted sampling box.
  void validate() const {
    for (Eigen::Index i = 0; i < start.size(); ++i)
      detail::require_finite(start[i], "start[" + std::to_string(i) + "]");
    detail::require(dynamics.is_valid(start), "start", start.transpose(),
                    "is not a valid state (bounds, obstacles or limits)");
    const auto lo = dynamics.control_lower(), hi = dynamics.control_upper();
    for (Eigen::Index i = 0; i < lo.size(); ++i)
      detail::require(lo[i] <= hi[i], "control_upper[" + std::to_string(i) + "]", hi[i],
                      "is below control_lower = " + detail::to_text(lo[i]));
    for (Eigen::Index i = 0; i < sample_lower.size(); ++i)
      detail::require(sample_lower[i] <= sample_upper[i], "sample_upper[" + std::to_string(i) + "]",
                      sample_upper[i],
                      "is below sample_lower = " + detail::to_text(sample_lower[i]));
  }
};

}  // namespace sabpi
