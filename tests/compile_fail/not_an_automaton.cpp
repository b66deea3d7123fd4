// SPDX-License-Identifier: MIT
// expect-error: satisf[a-z]* .*Automaton
// A type without `next(q, letter)` is not an Automaton: a function constrained on the concept
// rejects it, and both g++ and clang++ name the unsatisfied concept in the diagnostic.
#include <cstddef>
#include <sabpi/concepts/concepts.hpp>

struct MissingNext {
  sabpi::AutomatonState initial() const { return 0; }
  bool is_accepting(sabpi::AutomatonState) const { return false; }
  bool is_trap(sabpi::AutomatonState) const { return false; }
  std::size_t num_states() const { return 1; }
};

template <sabpi::Automaton A>
std::size_t count_states(const A& automaton) {
  return automaton.num_states();
}

int main() {
  return static_cast<int>(count_states(MissingNext{}));
}
