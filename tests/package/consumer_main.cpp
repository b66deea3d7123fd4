// SPDX-License-Identifier: MIT
// The program every consumer project of tests/package builds: it needs sabpi's headers, C++20
// concepts, Eigen and the platform's threads (sabpi's usage requirements), and prints "sabpi
// consumer: ok". It also solves a problem of its own on two threads (drawn_problem.hpp) and
// draws it with the library's pictures.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <sabpi/sabpi.hpp>
#include <string>

#include "drawn_problem.hpp"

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
  // The beacon is right with probability 0.9, so the best policy's value is 0.9; the pictures
  // show the consumer's regions, its obstacle and its battery (1 at the start).
  const consumer::Drawn drawn = consumer::draw_labs();
  const auto has = [](const std::string& svg, const char* what) {
    return svg.find(what) != std::string::npos;
  };
  if (std::abs(drawn.value - 0.9) > 1e-9 || !has(drawn.workspace, "id=\"workspace-top\"") ||
      !has(drawn.workspace, "id=\"obstacles-top\"") || !has(drawn.workspace, ">lab_a<") ||
      !has(drawn.workspace, ">beacon<") || !has(drawn.workspace, "battery 1 at the start") ||
      !has(drawn.tree, ">battery 1<")) {
    std::puts("sabpi consumer: wrong picture");
    return 1;
  }
  std::puts("sabpi consumer: ok");
  return 0;
}
