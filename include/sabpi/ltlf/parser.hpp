// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The LTLf parser (the Spot / LTLf2DFA family of syntaxes).
///
/// Grammar, tightest first: unary `! X WX F G` (Spot: `! X X[!] F G`); `U R W`
/// (right-associative); `&` / `&&`; `|` / `||`; `->` (right-associative); `<->`
/// (right-associative). Atoms are `[a-z_][a-z0-9_]*` (except `true` and `false`); the Spot
/// syntax also reads `1` and `0` as constants. Blanks are space, tab, CR and LF.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sabpi/ltlf/formula.hpp>

namespace sabpi::ltlf {

/// The deepest formula (`Formula::depth`) and the deepest nesting of unary operators and
/// parentheses the parser accepts; deeper input is a `ParseError`, which bounds the recursion
/// of the parser and of the translator.
inline constexpr std::size_t max_formula_depth = 256;

/// \brief A malformed formula: where (1-based byte column) and what was expected there.
///
/// `what()` is a multi-line message: the reason, the input (non-printable bytes shown as `?`)
/// and a caret under the offending column.
class ParseError : public std::invalid_argument {
 public:
  ParseError(std::string_view input, std::size_t column, std::string expected,
             const std::string& reason)
      : std::invalid_argument(render(input, column, reason)),
        column_(column),
        expected_(std::move(expected)) {}

  /// The 1-based byte column of the error (one past the end for an unexpected end of input).
  std::size_t column() const noexcept { return column_; }
  /// What the parser expected at `column()`, e.g. "')'" or "a formula".
  const std::string& expected() const noexcept { return expected_; }

 private:
  static std::string render(std::string_view input, std::size_t column, const std::string& reason) {
    std::string msg =
        "LTLf syntax error at column " + std::to_string(column) + ": " + reason + "\n  ";
    for (char c : input) {
      const auto u = static_cast<unsigned char>(c);
      msg += (u >= 0x20 && u < 0x7f) ? c : '?';
    }
    msg += "\n  ";
    msg.append(column > 0 ? column - 1 : 0, ' ');
    msg += '^';
    return msg;
  }

  std::size_t column_;
  std::string expected_;
};

namespace detail {

enum class Tok {
  end,
  atom,
  kw_true,
  kw_false,
  bang,
  amp,
  bar,
  arrow,
  equivalence_arrow,
  lparen,
  rparen,
  next,         // X
  weak_next,    // WX
  strong_next,  // X[!]
  eventually,
  always,
  until,
  release,
  weak_until,
};

struct Token {
  Tok kind = Tok::end;
  std::size_t pos = 0;  // 0-based byte offset
  std::size_t len = 0;
};

class Parser {
 public:
  Parser(std::string_view text, Syntax syntax) : text_(text), syntax_(syntax) { advance(); }

  Formula parse_all() {
    Formula f = parse_equivalence();
    if (tok_.kind != Tok::end) {
      fail(tok_.pos, "a binary operator or the end of the formula",
           "unexpected " + describe(tok_) + " after a complete formula");
    }
    return f;
  }

 private:
  static constexpr const char* operand_expected =
      "a formula (an atom, true, false, a unary operator or '(')";

  [[noreturn]] void fail(std::size_t pos, std::string expected, const std::string& reason) const {
    throw ParseError(text_, pos + 1, std::move(expected), reason);
  }

  std::string describe(const Token& t) const {
    if (t.kind == Tok::end) return "end of input";
    std::string out(1, '\'');
    out.append(text_.substr(t.pos, t.len));
    out += '\'';
    return out;
  }

  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  static bool is_atom_start(char c) { return (c >= 'a' && c <= 'z') || c == '_'; }
  static bool is_atom_char(char c) { return is_atom_start(c) || (c >= '0' && c <= '9'); }

  void advance() {
    std::size_t i = next_;
    while (i < text_.size() && is_blank(text_[i])) ++i;
    tok_ = Token{Tok::end, i, 0};
    if (i >= text_.size()) {
      next_ = i;
      return;
    }
    const char c = text_[i];
    auto at = [&](std::size_t k) { return i + k < text_.size() ? text_[i + k] : '\0'; };
    auto set = [&](Tok kind, std::size_t len) {
      tok_ = Token{kind, i, len};
      next_ = i + len;
    };
    if (is_atom_start(c)) {
      std::size_t j = i;
      while (j < text_.size() && is_atom_char(text_[j])) ++j;
      const std::string_view word = text_.substr(i, j - i);
      set(word == "true" ? Tok::kw_true : word == "false" ? Tok::kw_false : Tok::atom, j - i);
      return;
    }
    switch (c) {
      case '!':
        return set(Tok::bang, 1);
      case '&':
        return set(Tok::amp, at(1) == '&' ? 2 : 1);
      case '|':
        return set(Tok::bar, at(1) == '|' ? 2 : 1);
      case '(':
        return set(Tok::lparen, 1);
      case ')':
        return set(Tok::rparen, 1);
      case '-':
        if (at(1) == '>') return set(Tok::arrow, 2);
        fail(i, "'->'", "'-' must start '->'");
      case '<':
        if (at(1) == '-' && at(2) == '>') return set(Tok::equivalence_arrow, 3);
        fail(i, "'<->'", "'<' must start '<->'");
      case 'F':
        return set(Tok::eventually, 1);
      case 'G':
        return set(Tok::always, 1);
      case 'U':
        return set(Tok::until, 1);
      case 'R':
        return set(Tok::release, 1);
      case 'W':
        if (at(1) == 'X') {
          if (syntax_ == Syntax::spot) {
            fail(i, "a Spot-syntax operator (weak next is a bare 'X' there)",
                 "'WX' is weak next of the standard syntax; in the Spot syntax weak next is "
                 "'X' and strong next 'X[!]' (read the formula with the standard syntax: "
                 "Syntax::standard, --syntax standard)");
          }
          return set(Tok::weak_next, 2);
        }
        return set(Tok::weak_until, 1);
      case 'X':
        if (at(1) == '[') {
          if (at(2) != '!' || at(3) != ']') {
            fail(i + 1, "'[!]' after 'X'", "'X[' must start Spot's strong next 'X[!]'");
          }
          if (syntax_ == Syntax::standard) {
            fail(i, "a standard-syntax operator (strong next is 'X' there)",
                 "'X[!]' is strong next of the Spot syntax; in the standard syntax strong next "
                 "is 'X' and weak next 'WX' (read the formula with the Spot syntax: "
                 "Syntax::spot, --syntax spot)");
          }
          return set(Tok::strong_next, 4);
        }
        return set(Tok::next, 1);
      case '0':
      case '1':
        if (syntax_ == Syntax::spot && !(i + 1 < text_.size() && is_atom_char(text_[i + 1]))) {
          return set(c == '1' ? Tok::kw_true : Tok::kw_false, 1);
        }
        break;
      default:
        break;
    }
    std::string shown;
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      shown = std::string("'") + c + "'";
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      shown = std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
    }
    fail(i, "an atom ([a-z_][a-z0-9_]*), true, false, an operator or a parenthesis",
         "unexpected character " + shown);
  }

  // Guards the recursion of unary operators and parentheses.
  struct DepthGuard {
    explicit DepthGuard(Parser& p) : p_(p) {
      if (++p_.nesting_ > max_formula_depth) {
        p_.fail(p_.tok_.pos, "a shallower formula",
                "formula nested deeper than " + std::to_string(max_formula_depth) + " levels");
      }
    }
    ~DepthGuard() { --p_.nesting_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
    Parser& p_;
  };

  Formula checked(Formula f, std::size_t pos) const {
    if (f.depth() > max_formula_depth) {
      fail(pos, "a shallower formula",
           "formula deeper than " + std::to_string(max_formula_depth) + " levels");
    }
    return f;
  }

  // Right-associative chain: operand (op operand)*, folded from the right.
  template <class Sub, class Match>
  Formula right_chain(Sub sub, Match match) {
    std::vector<Formula> operands{(this->*sub)()};
    std::vector<std::pair<Op, std::size_t>> ops;
    Op op{};
    while (match(tok_.kind, op)) {
      ops.emplace_back(op, tok_.pos);
      advance();
      operands.push_back((this->*sub)());
    }
    Formula acc = std::move(operands.back());
    for (std::size_t k = ops.size(); k-- > 0;) {
      acc = checked(Formula::make(ops[k].first, {std::move(operands[k]), std::move(acc)}),
                    ops[k].second);
    }
    return acc;
  }

  Formula parse_equivalence() {
    return right_chain(&Parser::parse_implication, [](Tok t, Op& op) {
      op = Op::equivalence;
      return t == Tok::equivalence_arrow;
    });
  }

  Formula parse_implication() {
    return right_chain(&Parser::parse_disjunction, [](Tok t, Op& op) {
      op = Op::implication;
      return t == Tok::arrow;
    });
  }

  Formula parse_nary(Formula (Parser::*sub)(), Tok tok, Op op) {
    std::vector<Formula> operands{(this->*sub)()};
    const std::size_t pos = tok_.pos;
    while (tok_.kind == tok) {
      advance();
      operands.push_back((this->*sub)());
    }
    if (operands.size() == 1) return std::move(operands.front());
    return checked(Formula::make(op, std::move(operands)), pos);
  }

  Formula parse_disjunction() {
    return parse_nary(&Parser::parse_conjunction, Tok::bar, Op::disjunction);
  }
  Formula parse_conjunction() {
    return parse_nary(&Parser::parse_binary_temporal, Tok::amp, Op::conjunction);
  }

  Formula parse_binary_temporal() {
    return right_chain(&Parser::parse_unary, [](Tok t, Op& op) {
      switch (t) {
        case Tok::until:
          op = Op::until;
          return true;
        case Tok::release:
          op = Op::release;
          return true;
        case Tok::weak_until:
          op = Op::weak_until;
          return true;
        default:
          return false;
      }
    });
  }

  Formula parse_unary() {
    DepthGuard guard(*this);
    const Token t = tok_;
    Op op{};
    switch (t.kind) {
      case Tok::bang:
        op = Op::negation;
        break;
      case Tok::next:
        op = syntax_ == Syntax::spot ? Op::weak_next : Op::strong_next;
        break;
      case Tok::weak_next:
        op = Op::weak_next;
        break;
      case Tok::strong_next:
        op = Op::strong_next;
        break;
      case Tok::eventually:
        op = Op::eventually;
        break;
      case Tok::always:
        op = Op::always;
        break;
      default:
        return parse_primary();
    }
    advance();
    return checked(Formula::make(op, {parse_unary()}), t.pos);
  }

  Formula parse_primary() {
    const Token t = tok_;
    switch (t.kind) {
      case Tok::atom:
        advance();
        return Formula::atom(std::string(text_.substr(t.pos, t.len)));
      case Tok::kw_true:
        advance();
        return Formula::constant(true);
      case Tok::kw_false:
        advance();
        return Formula::constant(false);
      case Tok::lparen: {
        advance();
        Formula f = parse_equivalence();
        if (tok_.kind != Tok::rparen) {
          fail(tok_.pos, "')'",
               "expected ')' to close the '(' at column " + std::to_string(t.pos + 1) + ", found " +
                   describe(tok_));
        }
        advance();
        return f;
      }
      default:
        fail(t.pos, operand_expected, "expected a formula, found " + describe(t));
    }
  }

  std::string_view text_;
  Syntax syntax_;
  Token tok_;
  std::size_t next_ = 0;
  std::size_t nesting_ = 0;
};

}  // namespace detail

/// Parses `text` in the given syntax. Throws `ParseError` on malformed input; never crashes or
/// hangs, whatever the bytes (time and memory linear in the input).
inline Formula parse(std::string_view text, Syntax syntax = Syntax::standard) {
  return detail::Parser(text, syntax).parse_all();
}

}  // namespace sabpi::ltlf
