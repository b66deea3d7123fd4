// SPDX-License-Identifier: MIT
// The program every consumer project of tests/package builds: it needs sabpi's headers, C++20
// concepts and Eigen (sabpi's one usage requirement), and prints "sabpi consumer: ok".
#include <Eigen/Core>
#include <cstdio>
#include <sabpi/sabpi.hpp>

namespace {

// Accepts once it has read a letter with atom 0: a two-state DFA for "F a".
struct EventuallyA {
  sabpi::AutomatonState initial() const { return 0; }
  sabpi::AutomatonState next(sabpi::AutomatonState q, sabpi::Letter letter) const {
    return (q == 1 || (letter & 1U) != 0) ? 1 : 0;
  }
  bool is_accepting(sabpi::AutomatonState q) const { return q == 1; }
  bool is_trap(sabpi::AutomatonState) const { return false; }
  std::size_t num_states() const { return 2; }
};

static_assert(sabpi::Automaton<EventuallyA>);
static_assert(!sabpi::Automaton<int>);

}  // namespace

int main() {
  const EventuallyA dfa;
  const auto q = dfa.next(dfa.next(dfa.initial(), 0b10U), 0b01U);
  const Eigen::Vector2d x(3.0, 4.0);
  if (!dfa.is_accepting(q) || x.norm() != 5.0) {
    std::puts("sabpi consumer: wrong result");
    return 1;
  }
  std::puts("sabpi consumer: ok");
  return 0;
}
