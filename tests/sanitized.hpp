// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Whether this test build runs under AddressSanitizer (the nested build of quality.sanitizers),
/// where solves are about ten times slower. A test that repeats a statistical check over many
/// seeds checks the first few there: the repetitions are for the statistics, which the Release
/// build checks, while every code path still runs under the sanitizers.

#include <cstddef>
#include <cstdint>

namespace sabpi::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool sanitized = true;
#else
inline constexpr bool sanitized = false;
#endif

/// `all` seeds in the Release build, `few` under the sanitizers.
constexpr std::uint64_t seeds_to_check(std::uint64_t all, std::uint64_t few) {
  return sanitized ? few : all;
}

/// Monte-Carlo executions per soundness check: 20000 in the Release build, 2000 under the
/// sanitizers (where each runs about ten times slower; the 4-standard-error check holds at
/// either count, only less tightly).
inline constexpr std::size_t monte_carlo_runs = sanitized ? 2000 : 20000;

}  // namespace sabpi::test
