// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The raw parts an `ExplicitDfa` is built from.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <sabpi/automaton/detail/decision_diagram.hpp>
#include <sabpi/concepts/concepts.hpp>

namespace sabpi {

/// The most atoms a letter (`Letter`, 32 bits) can carry.
inline constexpr std::size_t max_atoms = 32;

namespace detail {

/// Atoms, acceptance and one decision diagram per state whose leaves are states.
struct DfaData {
  std::vector<std::string> atoms;
  AutomatonState initial = 0;
  std::vector<std::uint8_t> accepting;
  std::vector<DdRef> roots;
  DdTable table;
};

}  // namespace detail
}  // namespace sabpi
