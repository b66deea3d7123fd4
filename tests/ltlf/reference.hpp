// SPDX-License-Identifier: MIT
#pragma once
// Test support: random LTLf formulas from a seed, and LTLf's semantics evaluated directly on a
// finite trace (De Giacomo and Vardi 2013, Sec. 2), a second oracle independent of both the
// translator and MONA.

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <sabpi/ltlf/ltlf.hpp>

namespace sabpi_test {

/// A random formula with exactly `size` nodes (n-ary operators drawn binary) over the first
/// `num_atoms` of a, b, c, d, e.
inline sabpi::ltlf::Formula random_formula(std::mt19937_64& rng, int size, int num_atoms) {
  using sabpi::ltlf::Formula;
  using sabpi::ltlf::Op;
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
  if (size <= 1) {
    const int r = pick(12);
    if (r == 0) return Formula::constant(true);
    if (r == 1) return Formula::constant(false);
    return Formula::atom(std::string(1, static_cast<char>('a' + pick(num_atoms))));
  }
  static constexpr Op unary[] = {Op::negation, Op::strong_next, Op::weak_next, Op::eventually,
                                 Op::always};
  static constexpr Op binary[] = {Op::conjunction, Op::disjunction, Op::implication,
                                  Op::equivalence, Op::until,       Op::release,
                                  Op::weak_until};
  if (size == 2 || pick(5) < 2) {
    return Formula::make(unary[pick(5)], {random_formula(rng, size - 1, num_atoms)});
  }
  const int left = 1 + pick(size - 2);
  Formula a = random_formula(rng, left, num_atoms);
  Formula b = random_formula(rng, size - 1 - left, num_atoms);
  return Formula::make(binary[pick(7)], {a, b});
}

/// Whether trace[i..] satisfies f (0 <= i < trace.size()); bit k of a letter is atoms[k].
inline bool holds(const sabpi::ltlf::Formula& f, const std::vector<std::uint32_t>& trace,
                  std::size_t i, const std::vector<std::string>& atoms) {
  using sabpi::ltlf::Op;
  const auto& o = f.operands();
  const std::size_t last = trace.size() - 1;
  switch (f.op()) {
    case Op::constant_true:
      return true;
    case Op::constant_false:
      return false;
    case Op::atom:
      for (std::size_t k = 0; k < atoms.size(); ++k) {
        if (atoms[k] == f.name()) return ((trace[i] >> k) & 1u) != 0;
      }
      return false;
    case Op::negation:
      return !holds(o[0], trace, i, atoms);
    case Op::conjunction:
      for (const auto& g : o) {
        if (!holds(g, trace, i, atoms)) return false;
      }
      return true;
    case Op::disjunction:
      for (const auto& g : o) {
        if (holds(g, trace, i, atoms)) return true;
      }
      return false;
    case Op::implication:
      return !holds(o[0], trace, i, atoms) || holds(o[1], trace, i, atoms);
    case Op::equivalence:
      return holds(o[0], trace, i, atoms) == holds(o[1], trace, i, atoms);
    case Op::strong_next:
      return i < last && holds(o[0], trace, i + 1, atoms);
    case Op::weak_next:
      return i == last || holds(o[0], trace, i + 1, atoms);
    case Op::eventually:
      for (std::size_t j = i; j <= last; ++j) {
        if (holds(o[0], trace, j, atoms)) return true;
      }
      return false;
    case Op::always:
      for (std::size_t j = i; j <= last; ++j) {
        if (!holds(o[0], trace, j, atoms)) return false;
      }
      return true;
    case Op::until:
    case Op::weak_until:
      for (std::size_t j = i; j <= last; ++j) {
        if (holds(o[1], trace, j, atoms)) return true;
        if (!holds(o[0], trace, j, atoms)) return false;
      }
      return f.op() == Op::weak_until;
    case Op::release:
      for (std::size_t j = i; j <= last; ++j) {
        if (!holds(o[1], trace, j, atoms)) return false;
        if (holds(o[0], trace, j, atoms)) return true;
      }
      return true;
  }
  return false;
}

/// `holds(f, trace, i, atoms)` for every i at once, by one pass per subformula from the last
/// position back: O(|f| |trace|) instead of the recursion's exponential cost in the nesting
/// depth (what a fuzzer needs for its deeply nested inputs). Entry i is trace[i..] |= f.
inline std::vector<bool> holds_everywhere(const sabpi::ltlf::Formula& f,
                                          const std::vector<std::uint32_t>& trace,
                                          const std::vector<std::string>& atoms) {
  using sabpi::ltlf::Op;
  const std::size_t n = trace.size();
  std::vector<bool> out(n, false);
  if (n == 0) return out;
  const auto& o = f.operands();
  std::vector<std::vector<bool>> sub;
  for (const auto& g : o) sub.push_back(holds_everywhere(g, trace, atoms));
  const std::size_t last = n - 1;
  for (std::size_t k = n; k-- > 0;) {
    bool v = false;
    switch (f.op()) {
      case Op::constant_true:
        v = true;
        break;
      case Op::constant_false:
        v = false;
        break;
      case Op::atom:
        for (std::size_t a = 0; a < atoms.size(); ++a)
          if (atoms[a] == f.name()) v = ((trace[k] >> a) & 1u) != 0;
        break;
      case Op::negation:
        v = !sub[0][k];
        break;
      case Op::conjunction:
        v = std::all_of(sub.begin(), sub.end(), [k](const auto& s) { return bool(s[k]); });
        break;
      case Op::disjunction:
        v = std::any_of(sub.begin(), sub.end(), [k](const auto& s) { return bool(s[k]); });
        break;
      case Op::implication:
        v = !sub[0][k] || sub[1][k];
        break;
      case Op::equivalence:
        v = sub[0][k] == sub[1][k];
        break;
      case Op::strong_next:
        v = k < last && sub[0][k + 1];
        break;
      case Op::weak_next:
        v = k == last || sub[0][k + 1];
        break;
      case Op::eventually:
        v = sub[0][k] || (k < last && out[k + 1]);
        break;
      case Op::always:
        v = sub[0][k] && (k == last || out[k + 1]);
        break;
      case Op::until:
        v = sub[1][k] || (sub[0][k] && k < last && out[k + 1]);
        break;
      case Op::weak_until:
        v = sub[1][k] || (sub[0][k] && (k == last || out[k + 1]));
        break;
      case Op::release:
        v = sub[1][k] && (sub[0][k] || k == last || out[k + 1]);
        break;
    }
    out[k] = v;
  }
  return out;
}

}  // namespace sabpi_test
