// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Whether this test build runs under AddressSanitizer (the nested build of quality.sanitizers),
/// where solves are about ten times slower. A test that repeats a statistical check over many
/// seeds checks the first few there: the repetitions are for the statistics, which the Release
/// build checks, while every code path still runs under the sanitizers.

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

}  // namespace sabpi::test
