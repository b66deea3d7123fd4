// SPDX-License-Identifier: MIT
// A hand-written automaton for Door-Key's task `(!door U correctkey) & F door`, used in place
// of the DFA that sabpi compiles from the formula.
//
// An automaton without `atoms()` reads proposition i as letter bit i; `door_key` declares its
// propositions as {door, correctkey}, so door = bit 0 and correctkey = bit 1. The four states:
//
//   0 searching  correctkey & door -> 2, correctkey -> 1, door -> 3, else stay
//   1 has key    door -> 2, else stay
//   2 done       accepting sink
//   3 failed     trap (the door was entered before the correct key)
//
// The example checks three things and exits 1 if any fails: the automaton accepts exactly the
// traces the formula's minimal DFA accepts (a walk of their product over every letter), the
// solve with it gives the same value as the solve with the compiled DFA (same seed, same
// letters: the same tree), and Monte-Carlo execution confirms that value.
#include <sabpi/sabpi.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

struct DoorKeyAutomaton {
  static constexpr sabpi::Letter door = 1U << 0, correctkey = 1U << 1;

  sabpi::AutomatonState initial() const { return 0; }
  sabpi::AutomatonState next(sabpi::AutomatonState q, sabpi::Letter letter) const {
    const bool d = (letter & door) != 0, k = (letter & correctkey) != 0;
    switch (q) {
      case 0:
        return k ? (d ? 2 : 1) : (d ? 3 : 0);
      case 1:
        return d ? 2 : 1;
      default:
        return q;  // 2 and 3 are sinks
    }
  }
  bool is_accepting(sabpi::AutomatonState q) const { return q == 2; }
  bool is_trap(sabpi::AutomatonState q) const { return q == 3; }
  std::size_t num_states() const { return 4; }
};
static_assert(sabpi::Automaton<DoorKeyAutomaton>);
static_assert(!sabpi::Automaton<int>);

// True iff a and b agree on acceptance after every word over the letters {0, .., 3}: a
// breadth-first walk of the reachable pairs of their product.
template <class A, class B>
bool same_language(const A& a, const B& b) {
  std::vector<std::pair<sabpi::AutomatonState, sabpi::AutomatonState>> seen{
      {a.initial(), b.initial()}};
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const auto [p, q] = seen[i];
    if (a.is_accepting(p) != b.is_accepting(q) || a.is_trap(p) != b.is_trap(q)) return false;
    for (sabpi::Letter l = 0; l < 4; ++l) {
      const std::pair next{a.next(p, l), b.next(q, l)};
      if (std::find(seen.begin(), seen.end(), next) == seen.end()) seen.push_back(next);
    }
  }
  return true;
}

int main() {
  const auto compiled = sabpi::ExplicitDfa::from_ltlf(sabpi::door_key_task);
  const bool same = same_language(DoorKeyAutomaton{}, compiled);
  // The compiled DFA names its atoms in order of first appearance: door, then correctkey.
  std::printf("same language as the compiled DFA (%zu states, atoms %s, %s): %s\n",
              compiled.num_states(), compiled.atoms()[0].c_str(), compiled.atoms()[1].c_str(),
              same ? "yes" : "NO");

  const sabpi::Limits limits{.iterations = 60, .target_value = 1.0};
  auto solver = sabpi::make_sabpi(sabpi::door_key(DoorKeyAutomaton{}), {.seed = 3});
  const auto result = solver.solve(limits);
  auto reference = sabpi::make_sabpi(sabpi::door_key(compiled), {.seed = 3});
  const auto expected = reference.solve(limits);
  const auto mc = sabpi::evaluate_policy(solver.problem(), solver.policy(), 20000, sabpi::Rng(1));
  std::printf("value %.4f after %llu iterations (compiled DFA: %.4f after %llu)\n", result.value,
              static_cast<unsigned long long>(result.statistics.iterations), expected.value,
              static_cast<unsigned long long>(expected.statistics.iterations));
  std::printf("Monte-Carlo %.4f +- %.4f, %zu mismatches\n", mc.success_rate, mc.standard_error,
              mc.mismatches);
  const bool sound = mc.mismatches == 0 &&
                     std::abs(result.value - mc.success_rate) <= 4 * mc.standard_error + 1e-12;
  return same && sound && result.value == expected.value ? 0 : 1;
}
