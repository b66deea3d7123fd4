// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The default sampler: uniform states in a box, uniform controls, uniform durations.

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/random/rng.hpp"

namespace sabpi {

/// \brief Uniform states in [lo, hi], controls in the dynamics' box, durations in (0, t_max].
template <Dynamics D>
class UniformSampler {
 public:
  using State = typename D::State;
  using Control = typename D::Control;

  UniformSampler(const D& dynamics, State lo, State hi)
      : lo_(lo), hi_(hi), u_lo_(dynamics.control_lower()), u_hi_(dynamics.control_upper()) {
    for (Eigen::Index i = 0; i < lo_.size(); ++i)
      detail::require(lo_[i] <= hi_[i], "sampling_box.hi[" + std::to_string(i) + "]", hi_[i],
                      "is below lo = " + detail::to_text(lo_[i]));
    for (Eigen::Index i = 0; i < u_lo_.size(); ++i)
      detail::require(u_lo_[i] <= u_hi_[i], "control_upper[" + std::to_string(i) + "]", u_hi_[i],
                      "is below control_lower = " + detail::to_text(u_lo_[i]));
  }

  State sample_state(Rng& rng) const {
    State x = lo_;
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = rng.uniform(lo_[i], hi_[i]);
    return x;
  }

  Control sample_control(Rng& rng) const {
    Control u = u_lo_;
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = rng.uniform(u_lo_[i], u_hi_[i]);
    return u;
  }

  /// Uniform in (0, t_max]: 1 - U[0, 1) never returns 0.
  double sample_duration(Rng& rng, double t_max) const { return t_max * (1.0 - rng.uniform01()); }

  const State& lower() const { return lo_; }
  const State& upper() const { return hi_; }

 private:
  State lo_, hi_;
  Control u_lo_, u_hi_;
};

}  // namespace sabpi
