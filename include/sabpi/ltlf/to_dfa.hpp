// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// LTLf formula to minimal `ExplicitDfa` (the algorithm is described in
/// <sabpi/ltlf/detail/translator.hpp>).

#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/ltlf/detail/compositional.hpp>
#include <sabpi/ltlf/detail/translator.hpp>
#include <sabpi/ltlf/formula.hpp>
#include <sabpi/ltlf/parser.hpp>

namespace sabpi::ltlf {

/// The most atoms `to_dfa_data` translates (`to_dfa` stops at `sabpi::max_atoms`, 32: the
/// width of a planner's `Letter`).
inline constexpr std::size_t max_translation_atoms = 64;

/// \brief The minimal complete DFA of `formula` on non-empty finite traces, as raw parts: up to
/// 64 atoms (bit k of a letter is `atoms(formula)[k]`).
///
/// For tools that print or count automata with more atoms than a planner's letter holds; the
/// planner takes an `ExplicitDfa` from `to_dfa`. Throws std::invalid_argument beyond 64 atoms
/// and std::length_error beyond `params.max_states`.
inline sabpi::detail::DfaData to_dfa_data(const Formula& formula, TranslationParams params = {}) {
  std::vector<std::string> names = atoms(formula);
  if (names.size() > max_translation_atoms) {
    throw std::invalid_argument(
        "sabpi::ltlf::to_dfa_data: the formula has " + std::to_string(names.size()) +
        " atoms, but the translator handles at most " + std::to_string(max_translation_atoms));
  }
  switch (params.method) {
    case TranslationMethod::progression:
      return detail::Translator(formula, params).run();
    case TranslationMethod::compositional:
      return detail::CompositionalTranslator(formula, names, params.max_states).run();
    case TranslationMethod::automatic:
      break;
  }
  // A race in three legs, the first two bounded in work: progression is fastest where the
  // obligations stay few (sequences, U chains, the planner's tasks) and on large DFAs whose
  // obligations stay simple (conjunctions of F); the compositional translation where
  // progression's obligations or unminimised states explode; progression again, bounded by
  // max_states only, when neither finished within its budget.
  try {
    return detail::Translator(formula, params, params.progression_budget).run();
  } catch (const detail::WorkBudgetExceeded&) {
  }
  try {
    return detail::CompositionalTranslator(formula, names, params.max_states,
                                           params.compositional_budget)
        .run();
  } catch (const detail::WorkBudgetExceeded&) {
  }
  return detail::Translator(formula, params).run();
}

/// \brief The minimal complete DFA of `formula` on non-empty finite traces.
///
/// Letters are bitmasks over `atoms(formula)` (order of first appearance). No DFA with fewer
/// states accepts the same non-empty traces; the initial state's acceptance (the empty trace)
/// is whichever choice gives that minimum, rejecting when both do (docs/ltlf.md). Throws
/// std::invalid_argument beyond `sabpi::max_atoms` (32) atoms, the width of a `Letter`, and
/// std::length_error beyond `params.max_states` states.
inline ExplicitDfa to_dfa(const Formula& formula, TranslationParams params = {}) {
  const std::size_t num_atoms = atoms(formula).size();
  if (num_atoms > max_atoms) {
    // The message names the limit and its reason; to_dfa_data goes on to 64 atoms.
    throw std::invalid_argument("sabpi::ltlf::to_dfa: the formula has " +
                                std::to_string(num_atoms) +
                                " atoms, but a letter (sabpi::Letter, 32 bits) holds at most 32");
  }
  return ExplicitDfa(to_dfa_data(formula, params));
}

}  // namespace sabpi::ltlf

namespace sabpi {

inline ExplicitDfa ExplicitDfa::from_ltlf(std::string_view formula, ltlf::Syntax syntax) {
  return ltlf::to_dfa(ltlf::parse(formula, syntax));
}

}  // namespace sabpi
