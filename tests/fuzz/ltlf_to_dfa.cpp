// SPDX-License-Identifier: MIT
// libFuzzer target: formula -> DFA, checked against LTLf's semantics evaluated directly.
//
// Input: a formula (standard syntax) up to the first newline, then trace bytes. Formulas the
// parser rejects, with more than 24 nodes or 6 atoms, are skipped, and the translation stops
// at 4096 explored states (length_error): 24 nodes can still ask for thousands of states, and
// regressions/ltlf_to_dfa/slow_minimisation_5169_states took 13 s under ASan on a loaded
// machine with a cap of 20000 (0.55 s in a Release build of `sabpi ltlf`). For
// the translated DFA: every successor is a state, and on the trace spelled by the remaining
// bytes (and on each of its prefixes) the DFA accepts iff the formula holds; the product method
// gives a DFA of the same size and the same acceptance there.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <ltlf/reference.hpp>
#include <sabpi/ltlf/ltlf.hpp>

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t newline = std::min(input.find('\n'), input.size());
  sabpi::ltlf::Formula f;
  try {
    f = sabpi::ltlf::parse(input.substr(0, newline));
  } catch (const sabpi::ltlf::ParseError&) {
    return -1;  // not a formula: keep it out of the corpus
  }
  const std::vector<std::string> atoms = sabpi::ltlf::atoms(f);
  if (f.size() > 24 || atoms.size() > 6) return -1;
  std::optional<sabpi::ExplicitDfa> dfa;
  std::optional<sabpi::ExplicitDfa> product;  // the connectives by products: the same DFA
  try {
    dfa.emplace(sabpi::ltlf::to_dfa(f, {.max_states = 4096}));
    product.emplace(sabpi::ltlf::to_dfa(
        f, {.max_states = 4096, .method = sabpi::ltlf::TranslationMethod::product}));
  } catch (const std::length_error&) {
    return 0;
  }
  check(product->num_states() == dfa->num_states());
  check(product->is_accepting(product->initial()) == dfa->is_accepting(dfa->initial()));
  const std::size_t n = dfa->num_states();
  check(n > 0 && dfa->initial() < n);
  const std::uint32_t letters = std::uint32_t{1} << atoms.size();
  for (sabpi::AutomatonState q = 0; q < n; ++q)
    for (std::uint32_t l = 0; l < letters; ++l) check(dfa->next_uncached(q, l) < n);

  std::vector<std::uint32_t> trace;
  sabpi::AutomatonState q = dfa->initial();
  sabpi::AutomatonState p = product->initial();
  for (std::size_t i = newline + 1; i < size && trace.size() < 12; ++i) {
    const std::uint32_t letter = data[i] & (letters - 1);
    trace.push_back(letter);
    q = dfa->next(q, letter);
    p = product->next(p, letter);
    check(dfa->next_uncached(q, letter) == dfa->next(q, letter));
    check(dfa->is_accepting(q) == sabpi_test::holds_everywhere(f, trace, atoms)[0]);
    check(product->is_accepting(p) == dfa->is_accepting(q));
  }
  return 0;
}
