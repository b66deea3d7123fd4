// SPDX-License-Identifier: MIT
#pragma once
// A hand-written minimal DFA of (!door U correctkey) & F door over the propositions
// {door = bit 0, correctkey = bit 1}: 0 needs the key, 1 has it, 2 accepts, 3 is the trap.

#include "sabpi/concepts/concepts.hpp"

namespace sabpi::test {

struct DoorKeyAutomaton {
  AutomatonState initial() const { return 0; }
  AutomatonState next(AutomatonState q, Letter l) const {
    const bool door = l & 1U, key = l & 2U;
    switch (q) {
      case 0:
        return key ? (door ? 2 : 1) : (door ? 3 : 0);
      case 1:
        return door ? 2 : 1;
      default:
        return q;
    }
  }
  bool is_accepting(AutomatonState q) const { return q == 2; }
  bool is_trap(AutomatonState q) const { return q == 3; }
  std::size_t num_states() const { return 4; }
};

}  // namespace sabpi::test
