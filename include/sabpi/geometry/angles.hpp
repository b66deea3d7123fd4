// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Angles on the circle, shared by the models' metrics and the spatial index.

#include <cmath>
#include <numbers>

namespace sabpi {

/// \brief Geodesic distance of two angles on the circle, in [0, π].
///
/// For angles in (-π, π] this is bit for bit OMPL 1.5's `SO2StateSpace::distance`
/// (`d = |a - b|; d > π ? 2π - d : d`); other angles are first reduced modulo 2π (exact `fmod`).
[[nodiscard]] inline double angle_distance(double a, double b) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double d = std::abs(a - b);
  if (d > two_pi) d = std::fmod(d, two_pi);
  return d > std::numbers::pi ? two_pi - d : d;
}

}  // namespace sabpi
