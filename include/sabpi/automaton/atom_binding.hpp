// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Binding a problem's propositions to an automaton's atoms, by name.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <sabpi/concepts/concepts.hpp>

namespace sabpi {

/// An atom of the formula that the problem does not declare as a proposition.
class UnknownAtomError : public std::invalid_argument {
 public:
  UnknownAtomError(std::string atom, const std::vector<std::string>& declared)
      : std::invalid_argument(message(atom, declared)), atom_(std::move(atom)) {}

  /// The undeclared atom.
  const std::string& atom() const noexcept { return atom_; }

 private:
  static std::string message(const std::string& atom, const std::vector<std::string>& declared) {
    std::string msg = "the task's atom '" + atom + "' is not a declared proposition (declared:";
    if (declared.empty()) msg += " none";
    for (const std::string& d : declared) msg += " " + d;
    return msg + ")";
  }
  std::string atom_;
};

/// \brief Where each declared proposition sits in the automaton's letters.
///
/// `bits[i]` is the letter bit (a one-bit mask) of declared proposition i, or 0 when the
/// formula does not mention it (the automaton ignores it).
struct AtomBinding {
  std::vector<Letter> bits;

  /// The automaton letter of the set of propositions `propositions` (bit i = proposition i).
  Letter letter(std::uint64_t propositions) const noexcept {
    Letter out = 0;
    for (std::size_t i = 0; i < bits.size() && i < 64; ++i) {
      if ((propositions >> i) & 1u) out |= bits[i];
    }
    return out;
  }
};

/// Binds `declared` (the problem's propositions, in the problem's order) to the atoms of
/// `automaton` (anything with `atoms()`, e.g. `ExplicitDfa`). Throws `UnknownAtomError` for
/// the first atom that is not declared, and std::invalid_argument for a proposition declared
/// twice.
template <class A>
AtomBinding bind_atoms(const A& automaton, const std::vector<std::string>& declared) {
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < declared.size(); ++i) {
    if (!index.emplace(declared[i], i).second) {
      throw std::invalid_argument("proposition '" + declared[i] + "' is declared twice");
    }
  }
  AtomBinding binding;
  binding.bits.assign(declared.size(), 0);
  const std::vector<std::string>& atoms = automaton.atoms();
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    const auto it = index.find(atoms[k]);
    if (it == index.end()) throw UnknownAtomError(atoms[k], declared);
    binding.bits[it->second] = Letter{1} << k;
  }
  return binding;
}

}  // namespace sabpi
