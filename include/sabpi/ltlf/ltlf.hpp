// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The LTLf front end: the formula AST, the parser (standard and Spot syntaxes) and the
/// translation to a minimal `ExplicitDfa`.

#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/ltlf/formula.hpp>
#include <sabpi/ltlf/parser.hpp>
#include <sabpi/ltlf/to_dfa.hpp>
