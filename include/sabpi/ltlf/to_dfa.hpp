// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// LTLf formula to minimal `ExplicitDfa` (the algorithm is described in
/// <sabpi/ltlf/detail/translator.hpp>).

#include <string_view>

#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/ltlf/detail/translator.hpp>
#include <sabpi/ltlf/formula.hpp>
#include <sabpi/ltlf/parser.hpp>

namespace sabpi::ltlf {

/// \brief The minimal complete DFA of `formula` on non-empty finite traces.
///
/// Letters are bitmasks over `atoms(formula)` (order of first appearance). No DFA with fewer
/// states accepts the same non-empty traces; the initial state's acceptance (the empty trace)
/// is whichever choice gives that minimum, rejecting when both do (docs/ltlf.md). Throws
/// std::invalid_argument beyond 32 atoms and std::length_error beyond `params.max_states`
/// explored states.
inline ExplicitDfa to_dfa(const Formula& formula, TranslationParams params = {}) {
  return ExplicitDfa(detail::Translator(formula, params).run());
}

}  // namespace sabpi::ltlf

namespace sabpi {

inline ExplicitDfa ExplicitDfa::from_ltlf(std::string_view formula, ltlf::Syntax syntax) {
  return ltlf::to_dfa(ltlf::parse(formula, syntax));
}

}  // namespace sabpi
