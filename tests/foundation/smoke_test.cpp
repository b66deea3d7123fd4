// SPDX-License-Identifier: MIT
// The foundation's own check that a tests/<component>/ folder becomes a doctest executable, and
// that the core vocabulary types and the Automaton concept behave as the design states.
#include <doctest/doctest.h>

#include <array>
#include <climits>
#include <cstddef>
#include <sabpi/sabpi.hpp>
#include <vector>

namespace {

// Hand-written DFA for "a U b" over atoms a (bit 0) and b (bit 1):
//   0 --b--> 1 (accepting sink), 0 --a&!b--> 0, 0 --!a&!b--> 2 (trap sink).
struct AUntilB {
  static constexpr sabpi::Letter a = 1U << 0;
  static constexpr sabpi::Letter b = 1U << 1;
  sabpi::AutomatonState initial() const { return 0; }
  sabpi::AutomatonState next(sabpi::AutomatonState q, sabpi::Letter letter) const {
    if (q != 0) return q;
    if ((letter & b) != 0) return 1;
    return (letter & a) != 0 ? 0 : 2;
  }
  bool is_accepting(sabpi::AutomatonState q) const { return q == 1; }
  bool is_trap(sabpi::AutomatonState q) const { return q == 2; }
  std::size_t num_states() const { return 3; }
};

static_assert(sabpi::Automaton<AUntilB>);

template <sabpi::Automaton A>
sabpi::AutomatonState run(const A& automaton, const std::vector<sabpi::Letter>& trace) {
  sabpi::AutomatonState q = automaton.initial();
  for (const sabpi::Letter letter : trace) q = automaton.next(q, letter);
  return q;
}

}  // namespace

TEST_SUITE("foundation") {
  TEST_CASE("a letter holds 32 atoms and a state indexes any automaton the tests build") {
    CHECK(sizeof(sabpi::Letter) * CHAR_BIT == 32);
    CHECK(sizeof(sabpi::AutomatonState) == 4);
    CHECK(static_cast<sabpi::Letter>(-1) > 0);  // unsigned: a bitmask, shifts well defined
  }

  // The name is the test: brackets, a semicolon and a comma must survive test discovery
  // (cmake/DoctestAddTests.cmake) as one CTest entry that runs exactly this case.
  TEST_CASE(
      "a letter is a bitmask [bit k = atom k]; the union of labels is their or, one bit each") {
    const sabpi::Letter a = 1U << 0;
    const sabpi::Letter b = 1U << 1;
    const sabpi::Letter obs = 1U << 31;
    CHECK((a | b) == 3U);
    CHECK((a | obs) == 0x80000001U);
    CHECK(((a | b | obs) & b) != 0);
  }

  TEST_CASE("a hand-written automaton for a U b accepts, traps and waits as worked out by hand") {
    const AUntilB dfa;
    // a, a, b: two waiting steps, then acceptance; later letters cannot leave the sink.
    CHECK(run(dfa, {AUntilB::a, AUntilB::a, AUntilB::b}) == 1);
    CHECK(dfa.is_accepting(run(dfa, {AUntilB::a, AUntilB::b, 0})));
    // {} before b: a is false while b has not held yet, so no accepting state stays reachable.
    CHECK(dfa.is_trap(run(dfa, {AUntilB::a, 0, AUntilB::b})));
    // a & b at once satisfies "a U b" immediately.
    CHECK(run(dfa, {AUntilB::a | AUntilB::b}) == 1);
    // Only a, forever: neither accepted nor trapped.
    const auto q = run(dfa, {AUntilB::a, AUntilB::a, AUntilB::a});
    CHECK_FALSE(dfa.is_accepting(q));
    CHECK_FALSE(dfa.is_trap(q));

    // Over all 4 letters from the initial state: exactly the two with b accept, one traps.
    std::array<int, 3> reached{};
    for (sabpi::Letter letter = 0; letter < 4; ++letter) ++reached[dfa.next(0, letter)];
    CHECK(reached == std::array<int, 3>{1, 2, 1});
  }
}
