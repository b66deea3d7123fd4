// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// LTLf formula to minimal `ExplicitDfa` (the algorithm is described in
/// <sabpi/ltlf/detail/translator.hpp>).

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/ltlf/detail/boolean_product.hpp>
#include <sabpi/ltlf/detail/compositional.hpp>
#include <sabpi/ltlf/detail/translator.hpp>
#include <sabpi/ltlf/formula.hpp>
#include <sabpi/ltlf/parser.hpp>

namespace sabpi::ltlf {

/// The most atoms `to_dfa_data` translates (`to_dfa` stops at `sabpi::max_atoms`, 32: the
/// width of a planner's `Letter`).
inline constexpr std::size_t max_translation_atoms = 64;

namespace detail {

inline sabpi::detail::DfaData translate(const Formula& formula,
                                        const std::vector<std::string>& names,
                                        const TranslationParams& params);

/// A connective at the top: `!`, `&`, `|`, `->`, `<->` (what `translate_connective` combines).
inline bool is_connective(const Formula& f) {
  switch (f.op()) {
    case Op::negation:
    case Op::conjunction:
    case Op::disjunction:
    case Op::implication:
    case Op::equivalence:
      return true;
    default:
      return false;
  }
}

/// The connective at the top of `formula` by products of its operands' minimal DFAs
/// (<sabpi/ltlf/detail/boolean_product.hpp>); the operands by `translate`, so nested
/// connectives are products too. Nested `&` (or `|`) are one operand list, combined smallest
/// first.
inline sabpi::detail::DfaData translate_connective(const Formula& formula,
                                                   const std::vector<std::string>& names,
                                                   const TranslationParams& params) {
  WorkCounter work;  // bounded by max_states only, like the last leg of the race
  auto operand = [&](const Formula& g) { return translate(g, names, params); };
  const auto& ops = formula.operands();
  switch (formula.op()) {
    case Op::negation:
      return complement(operand(ops[0]), work);
    case Op::implication:
      return combine(complement(operand(ops[0]), work), operand(ops[1]), Connective::disjunction,
                     params.max_states, work);
    case Op::equivalence:
      return combine(operand(ops[0]), operand(ops[1]), Connective::equivalence, params.max_states,
                     work);
    default:
      break;
  }
  const Op op = formula.op();
  std::vector<Formula> flat;
  std::vector<Formula> todo(ops.rbegin(), ops.rend());
  while (!todo.empty()) {
    Formula g = todo.back();
    todo.pop_back();
    if (g.op() == op) {
      todo.insert(todo.end(), g.operands().rbegin(), g.operands().rend());
    } else {
      flat.push_back(std::move(g));
    }
  }
  std::vector<sabpi::detail::DfaData> parts;
  for (const Formula& g : flat) parts.push_back(operand(g));
  std::stable_sort(parts.begin(), parts.end(),
                   [](const auto& x, const auto& y) { return x.roots.size() < y.roots.size(); });
  const Connective c = op == Op::conjunction ? Connective::conjunction : Connective::disjunction;
  sabpi::detail::DfaData acc = std::move(parts[0]);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    acc = combine(acc, parts[i], c, params.max_states, work);
  }
  return acc;
}

/// `formula` by `params.method`, letter bit k being `names[k]`.
inline sabpi::detail::DfaData translate(const Formula& formula,
                                        const std::vector<std::string>& names,
                                        const TranslationParams& params) {
  switch (params.method) {
    case TranslationMethod::progression:
      return Translator(formula, params, std::numeric_limits<std::size_t>::max(), names).run();
    case TranslationMethod::compositional:
      return CompositionalTranslator(formula, names, params.max_states).run();
    case TranslationMethod::product:
      if (is_connective(formula)) return translate_connective(formula, names, params);
      break;
    case TranslationMethod::automatic:
      break;
  }
  // A race in legs, the bounded ones first: progression is fastest where the obligations stay
  // few (sequences, U chains, the planner's tasks) and on large DFAs whose obligations stay
  // simple; a connective at the top is a product of its operands' DFAs (conjunctions of many
  // clauses, whose product progression would pay for state by state); the compositional
  // translation where progression's obligations or unminimised states explode; progression
  // again, bounded by max_states only, when neither finished within its budget.
  try {
    return Translator(formula, params, params.progression_budget, names).run();
  } catch (const WorkBudgetExceeded&) {
  }
  if (is_connective(formula)) return translate_connective(formula, names, params);
  try {
    return CompositionalTranslator(formula, names, params.max_states, params.compositional_budget)
        .run();
  } catch (const WorkBudgetExceeded&) {
  }
  return Translator(formula, params, std::numeric_limits<std::size_t>::max(), names).run();
}

}  // namespace detail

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
  return detail::translate(formula, names, params);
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
