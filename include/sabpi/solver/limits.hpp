// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// When a solve stops (`Limits`, `StopReason`) and what it reports (`Progress`,
/// `SolveResult`): shared by the belief-tree planners, their forests and MCTS-PW.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stop_token>

#include "sabpi/core/validation.hpp"
#include "sabpi/solver/belief_tree.hpp"

namespace sabpi {

/// When to stop. Every limit is optional; the first one reached stops the solve. A solve
/// also stops by itself when the value reaches 1 (`target`: nothing beats a sure success) and
/// when no node can grow any more (`exhausted`).
struct Limits {
  double seconds = std::numeric_limits<double>::infinity();
  /// Iterations that grew the tree: an iteration whose selected subtree had no node to grow
  /// (an empty one) does not count, unless 1000 empty ones come in a row.
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();
  /// Stop once the value reaches this (within 1e-9, so 1.0 is reachable in floating point);
  /// values above 1 act as 1.
  double target_value = std::numeric_limits<double>::infinity();
  /// The problem's optimum, where it is known (for example an upper bound that a policy has
  /// been shown to reach): the solve stops once the value reaches it (within 1e-9), with
  /// `StopReason::optimal`. NaN (the default): not known. Only a value proven reachable
  /// belongs here; a mere upper bound would never be reached, and costs nothing either.
  double optimum = std::numeric_limits<double>::quiet_NaN();
  std::size_t max_nodes = std::numeric_limits<std::size_t>::max();
  std::size_t max_bytes = std::numeric_limits<std::size_t>::max();
  std::stop_token stop = {};  ///< a stop request from another thread

  /// Throws a ValidationError naming the field (`limits.seconds`, ...) if a limit is NaN or
  /// out of range. `solve` calls it.
  void validate() const {
    detail::require(!std::isnan(seconds), "limits.seconds", seconds, "must not be NaN");
    detail::require(!std::isnan(target_value), "limits.target_value", target_value,
                    "must not be NaN");
    detail::require(std::isnan(optimum) || (optimum >= 0 && optimum <= 1), "limits.optimum",
                    optimum, "must be a probability in [0, 1] (or NaN: not known)");
  }
};

enum class StopReason { target, optimal, iterations, time, nodes, memory, stop_request, exhausted };

inline const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::target:
      return "target";
    case StopReason::optimal:
      return "optimal";
    case StopReason::iterations:
      return "iterations";
    case StopReason::time:
      return "time";
    case StopReason::nodes:
      return "nodes";
    case StopReason::memory:
      return "memory";
    case StopReason::stop_request:
      return "stop_request";
    case StopReason::exhausted:
      return "exhausted";
  }
  return "?";
}

/// The clock time at which `limits.seconds` after `start` runs out (never, when infinite).
inline std::chrono::steady_clock::time_point deadline_of(
    const Limits& limits, std::chrono::steady_clock::time_point start) {
  if (!std::isfinite(limits.seconds)) return std::chrono::steady_clock::time_point::max();
  return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(std::max(0.0, limits.seconds)));
}

/// `target` or `optimal` when `value` reaches the limits' target (or 1) or their optimum.
inline std::optional<StopReason> value_reached(const Limits& limits, double value) {
  if (value >= std::min(limits.target_value, 1.0) - 1e-9) return StopReason::target;
  if (value >= limits.optimum - 1e-9) return StopReason::optimal;  // false for NaN
  return std::nullopt;
}

/// The first limit reached before the next iteration of an anytime solve, if any, checked
/// in the order target (the limit's, or 1), optimum, iterations, stop request, time, nodes,
/// memory.
inline std::optional<StopReason> limit_reached(const Limits& limits, std::uint64_t done,
                                               double value, std::size_t nodes, std::size_t bytes,
                                               std::chrono::steady_clock::time_point deadline) {
  if (const auto r = value_reached(limits, value)) return r;
  if (done >= limits.iterations) return StopReason::iterations;
  if (limits.stop.stop_requested()) return StopReason::stop_request;
  if (std::chrono::steady_clock::now() >= deadline) return StopReason::time;
  if (nodes >= limits.max_nodes) return StopReason::nodes;
  if (bytes >= limits.max_bytes) return StopReason::memory;
  return std::nullopt;
}

/// Reported once per iteration to the progress callback.
struct Progress {
  std::uint64_t iteration;
  std::size_t nodes;
  double value;
  double seconds;
};

struct SolveResult {
  double value;
  StopReason reason;
  double seconds;
  Statistics statistics;
};

}  // namespace sabpi
