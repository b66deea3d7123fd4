// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Binds a problem's proposition names to the bits of its automaton's letters.

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sabpi/automaton/atom_binding.hpp"
#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/validation.hpp"

namespace sabpi {

/// \brief The problem's propositions and the letter bit of each.
///
/// For an automaton with named atoms (`atoms()`, e.g. an `ExplicitDfa` from a formula) the
/// bit of proposition p is the bit of the atom named p, or 0 when the task does not mention
/// p; an atom the problem does not declare throws `UnknownAtomError` naming it. For an automaton
/// without names, proposition i is bit i.
///
/// Usually built by `PoHmm` itself, from the automaton it holds (its constructor that takes the
/// proposition names). Built by hand, it must be built from the very automaton given to the
/// model, before that automaton is moved; `PoHmm` checks that the atoms agree.
class Propositions {
 public:
  Propositions() = default;

  template <Automaton A>
  Propositions(const A& automaton, std::vector<std::string> declared)
      : names_(std::move(declared)) {
    bits_.assign(names_.size(), 0);
    if constexpr (requires { automaton.atoms(); }) {
      atoms_.assign(automaton.atoms().begin(), automaton.atoms().end());
      bits_ = bind_atoms(automaton, names_).bits;  // throws UnknownAtomError naming the atom
    } else {
      detail::require(names_.size() <= 32, "propositions", names_.size(), "at most 32");
      for (std::size_t i = 0; i < names_.size(); ++i) bits_[i] = Letter{1} << i;
    }
  }

  /// The letter in which exactly the named propositions hold.
  Letter letter(const std::vector<std::string>& holding) const {
    Letter out = 0;
    for (const auto& name : holding) {
      const auto it = std::find(names_.begin(), names_.end(), name);
      detail::require(it != names_.end(), "label", name, "is not a declared proposition");
      out |= bits_[static_cast<std::size_t>(it - names_.begin())];
    }
    return out;
  }

  const std::vector<std::string>& names() const { return names_; }
  /// The atoms of the automaton these were bound to (empty for an automaton without names).
  const std::vector<std::string>& atoms() const { return atoms_; }

 private:
  std::vector<std::string> names_;
  std::vector<Letter> bits_;
  std::vector<std::string> atoms_;
};

}  // namespace sabpi
