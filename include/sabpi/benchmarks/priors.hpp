// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Randomised priors for benchmark trials (docs/benchmarks.md): each hidden boolean's prior uniform
/// in [0.05, 0.95], drawn from the trial's prior seed.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sabpi/random/rng.hpp"

namespace sabpi {

/// Bounds of `random_boolean_prior`'s entries: priors stay away from 0 and 1, so that every
/// hidden boolean is genuinely uncertain and observing it can matter.
inline constexpr double random_prior_lower = 0.05;
inline constexpr double random_prior_upper = 0.95;

/// \brief n independent priors P(variable i is true), each uniform in [0.05, 0.95).
///
/// Entry i is the i-th draw of `Rng(prior_seed).uniform(0.05, 0.95)`: the same seed gives the
/// same vector on every platform, and a longer vector extends a shorter one with the same
/// seed (its first entries are equal). Use a seed of its own for the prior, not the solver's,
/// so that algorithms compared on one trial see the same instance.
inline std::vector<double> random_boolean_prior(std::size_t n, std::uint64_t prior_seed) {
  Rng rng(prior_seed);
  std::vector<double> out(n);
  for (auto& p : out) p = rng.uniform(random_prior_lower, random_prior_upper);
  return out;
}

}  // namespace sabpi
