// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include <sabpi/ltlf/ltlf.hpp>

#include "reference.hpp"

namespace {

using sabpi::ltlf::Formula;
using sabpi::ltlf::Op;
using sabpi::ltlf::parse;
using sabpi::ltlf::ParseError;
using sabpi::ltlf::Syntax;

Formula atom(const char* name) {
  return Formula::atom(name);
}

// The error a malformed formula raises (fails the test if it parses).
ParseError error_of(const std::string& text, Syntax syntax = Syntax::standard) {
  try {
    parse(text, syntax);
  } catch (const ParseError& e) {
    return e;
  }
  FAIL("parsed without error: ", text);
  return ParseError("", 1, "", "");
}

}  // namespace

TEST_SUITE("ltlf") {
  TEST_CASE("parser: atoms and constants and every operator") {
    CHECK(parse("door_2") == atom("door_2"));
    CHECK(parse("_x") == atom("_x"));
    CHECK(parse("true").op() == Op::constant_true);
    CHECK(parse(" false ").op() == Op::constant_false);
    CHECK(parse("!a") == Formula::make(Op::negation, {atom("a")}));
    CHECK(parse("a && b") == parse("a & b"));
    CHECK(parse("a || b") == parse("a | b"));
    CHECK(parse("X a").op() == Op::strong_next);
    CHECK(parse("WX a").op() == Op::weak_next);
    CHECK(parse("F a").op() == Op::eventually);
    CHECK(parse("G a").op() == Op::always);
    CHECK(parse("a U b").op() == Op::until);
    CHECK(parse("a R b").op() == Op::release);
    CHECK(parse("a W b").op() == Op::weak_until);
    CHECK(parse("a -> b").op() == Op::implication);
    CHECK(parse("a <-> b").op() == Op::equivalence);
    CHECK(parse("GFa") == parse("G (F a)"));
    CHECK(parse("a&b|c->d<->e\n\t") == parse("(((a & b) | c) -> d) <-> e"));
  }

  TEST_CASE("parser: precedence and associativity") {
    // Unary binds tighter than U: (F a) U b.
    CHECK(parse("F a U b") == Formula::make(Op::until, {parse("F a"), atom("b")}));
    CHECK(parse("!a U b") == Formula::make(Op::until, {parse("!a"), atom("b")}));
    // U R W are right-associative and tighter than &.
    CHECK(parse("a U b R c W d") == parse("a U (b R (c W d))"));
    CHECK(parse("a & b U c") == parse("a & (b U c)"));
    CHECK(parse("a | b & c") == parse("a | (b & c)"));
    CHECK(parse("a -> b | c") == parse("a -> (b | c)"));
    CHECK(parse("a <-> b -> c") == parse("a <-> (b -> c)"));
    CHECK(parse("a -> b -> c") == parse("a -> (b -> c)"));
    CHECK(parse("a <-> b <-> c") == parse("a <-> (b <-> c)"));
    // & and | chains are n-ary.
    CHECK(parse("a & b & c").operands().size() == 3);
    CHECK(parse("(a & b) & c").operands().size() == 2);
  }

  TEST_CASE("parser: the Spot syntax reads a bare X as weak next and X-bang as strong next") {
    CHECK(parse("X a", Syntax::spot) == parse("WX a"));
    CHECK(parse("X[!] a", Syntax::spot) == parse("X a"));
    CHECK(parse("X[!]X a", Syntax::spot) == parse("X WX a"));
    CHECK(parse("G(a -> X[!] b) & 1 | 0", Syntax::spot) == parse("G(a -> X b) & true | false"));
    CHECK(parse("a W b", Syntax::spot).op() == Op::weak_until);

    const ParseError strong = error_of("a & X[!] b");
    CHECK(strong.column() == 5);
    CHECK(std::string(strong.what()).find("Spot") != std::string::npos);
    CHECK(std::string(strong.what()).find("--syntax spot") != std::string::npos);

    const ParseError weak = error_of("G(a -> WX b)", Syntax::spot);
    CHECK(weak.column() == 8);
    CHECK(std::string(weak.what()).find("standard syntax") != std::string::npos);
    CHECK(error_of("X[ a", Syntax::spot).column() == 2);
    CHECK(error_of("1", Syntax::standard).column() == 1);
  }

  TEST_CASE("parser: errors name the column and what was expected under a caret") {
    const ParseError e = error_of("a & (b | ");
    CHECK(e.column() == 10);
    CHECK(e.expected().find("formula") != std::string::npos);
    CHECK(std::string(e.what()) ==
          "LTLf syntax error at column 10: expected a formula, found end of input\n"
          "  a & (b | \n"
          "           ^");

    const ParseError close = error_of("(a & b");
    CHECK(close.column() == 7);
    CHECK(close.expected() == "')'");

    const ParseError extra = error_of("a b");
    CHECK(extra.column() == 3);
    CHECK(extra.expected() == "a binary operator or the end of the formula");

    const ParseError bad = error_of("a & Door");
    CHECK(bad.column() == 5);
    CHECK(std::string(bad.what()).find("'D'") != std::string::npos);

    CHECK(error_of("a - b").column() == 3);
    CHECK(error_of("a <- b").column() == 3);
    CHECK(error_of("").column() == 1);
    CHECK(error_of("()").column() == 2);
    CHECK(error_of("a U").column() == 4);
    CHECK(error_of("9a").column() == 1);
    // Non-printable bytes are shown as '?' so that the caret stays aligned.
    const ParseError bin = error_of(std::string("a &\x01 b"));
    CHECK(bin.column() == 4);
    CHECK(std::string(bin.what()).find("a &? b\n     ^") != std::string::npos);
    CHECK(std::string(bin.what()).find("0x01") != std::string::npos);
    // ParseError is an invalid_argument.
    CHECK_THROWS_AS(parse("&"), std::invalid_argument);
  }

  TEST_CASE("parser: nesting is bounded instead of overflowing the stack") {
    const std::size_t deep = sabpi::ltlf::max_formula_depth + 10;
    CHECK_THROWS_AS(parse(std::string(100000, '(')), ParseError);
    CHECK_THROWS_AS(parse(std::string(100000, '!') + "a"), ParseError);
    CHECK_THROWS_AS(parse(std::string(deep, '!') + "a"), ParseError);
    std::string chain = "a";
    for (std::size_t i = 0; i < deep; ++i) chain += " U a";
    CHECK_THROWS_AS(parse(chain), ParseError);
    std::string wide = "a";
    for (int i = 0; i < 20000; ++i) wide += " & a";
    CHECK(parse(wide).operands().size() == 20001);
    CHECK(parse(std::string(100, '!') + "a").depth() == 101);
  }

  TEST_CASE("parser: to_string reads back to the same formula") {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 2000; ++i) {
      const Formula f = sabpi_test::random_formula(rng, 1 + int(rng() % 25), 4);
      INFO(f.to_string());
      CHECK(parse(f.to_string()) == f);
    }
  }

  TEST_CASE("parser: no crash and no hang on random bytes") {
    std::mt19937_64 rng(12345);
    const std::string alphabet = "abcxyz_019 !&|-<>()XWFGURtruefals[]\t\n";
    std::size_t parsed = 0;
    for (int i = 0; i < 30000; ++i) {
      std::string s(rng() % 40, '\0');
      const bool bytes = i % 2 == 0;
      for (char& c : s) {
        c = bytes ? static_cast<char>(rng() & 0xFF) : alphabet[rng() % alphabet.size()];
      }
      for (Syntax syntax : {Syntax::standard, Syntax::spot}) {
        try {
          const Formula f = parse(s, syntax);
          ++parsed;
          CHECK(parse(f.to_string()) == f);
        } catch (const ParseError& e) {
          CHECK(e.column() >= 1);
          CHECK(e.column() <= s.size() + 1);
          CHECK(!e.expected().empty());
        }
      }
    }
    CHECK(parsed > 100);
  }
}
