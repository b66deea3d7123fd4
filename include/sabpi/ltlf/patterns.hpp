// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The pattern families of the LTLf benchmarks and tests, as formulas in the standard syntax
/// over atoms p1, p2, ... (and q1, q2, ...).

#include <cstddef>
#include <string>

namespace sabpi::ltlf::patterns {

namespace detail {
inline std::string atom(char prefix, std::size_t i) {
  std::string s(1, prefix);
  s += std::to_string(i);
  return s;
}
}  // namespace detail

/// `F(p1 & F(p2 & ... F pn))`: p1, ..., pn in order; minimal DFA n + 1 states.
inline std::string sequence(std::size_t n) {
  std::string s = "F ";
  s += detail::atom('p', n);
  for (std::size_t i = n - 1; i >= 1; --i) {
    std::string t = "F(";
    t += detail::atom('p', i);
    t += " & ";
    t += s;
    t += ')';
    s = std::move(t);
  }
  return s;
}

/// `F p1 & ... & F pn`: every pi at some time; 2^n states.
inline std::string eventually_conjunction(std::size_t n) {
  std::string s;
  for (std::size_t i = 1; i <= n; ++i) {
    if (i > 1) s += " & ";
    s += "F ";
    s += detail::atom('p', i);
  }
  return s;
}

/// `G(p1 -> F q1) & ... & G(pn -> F qn)`: every request answered; 2^n states.
inline std::string response_conjunction(std::size_t n) {
  std::string s;
  for (std::size_t i = 1; i <= n; ++i) {
    if (i > 1) s += " & ";
    s += "G(";
    s += detail::atom('p', i);
    s += " -> F ";
    s += detail::atom('q', i);
    s += ')';
  }
  return s;
}

/// `p1 OP (p2 OP (... OP pn))` for OP one of "U", "R", "W".
inline std::string binary_chain(std::size_t n, const std::string& op) {
  std::string s = detail::atom('p', n);
  for (std::size_t i = n - 1; i >= 1; --i) {
    std::string t = detail::atom('p', i);
    t += ' ';
    t += op;
    t += i + 1 < n ? " (" : " ";
    t += s;
    if (i + 1 < n) t += ')';
    s = std::move(t);
  }
  return s;
}

/// `X(p1 & WX(p2 & X(p3 & ... pn)))`: strong (odd depth) and weak (even depth) next
/// alternating, n deep.
inline std::string next_chain(std::size_t n) {
  auto op = [](std::size_t i) { return std::string(i % 2 == 1 ? "X" : "WX"); };
  std::string s = op(n);
  s += ' ';
  s += detail::atom('p', n);
  for (std::size_t i = n - 1; i >= 1; --i) {
    std::string t = op(i);
    t += '(';
    t += detail::atom('p', i);
    t += " & ";
    t += s;
    t += ')';
    s = std::move(t);
  }
  return s;
}

}  // namespace sabpi::ltlf::patterns
