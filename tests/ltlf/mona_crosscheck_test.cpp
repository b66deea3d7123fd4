// SPDX-License-Identifier: MIT
// The LTLf translation against MONA (the minimal-DFA engine behind LTLf2DFA and lydia) and
// against LTLf's semantics evaluated directly: same language on non-empty traces, and the same
// number of states as MONA's DFA once minimised for non-empty traces.

#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <sabpi/ltlf/ltlf.hpp>
#include <sabpi/ltlf/patterns.hpp>

#include "../sanitized.hpp"
#include "mona_oracle.hpp"
#include "reference.hpp"

namespace {

using sabpi::ltlf::Formula;

std::string show(const std::vector<std::uint32_t>& trace) {
  std::string s;
  for (std::uint32_t l : trace) s += std::to_string(l) + " ";
  return s;
}

// Checks each formula's DFA against MONA's; returns the number checked.
std::size_t check_against_mona(const std::vector<Formula>& formulas) {
  const std::vector<sabpi_test::TableDfa> mona = sabpi_test::mona_dfas(formulas);
  REQUIRE(mona.size() == formulas.size());
  for (std::size_t i = 0; i < formulas.size(); ++i) {
    const std::string text = formulas[i].to_string();
    INFO("formula: ", text);
    const sabpi::ExplicitDfa dfa = sabpi::ltlf::to_dfa(formulas[i]);
    const sabpi_test::TableDfa ours = sabpi_test::to_table(dfa);
    const std::vector<std::uint32_t> diff = sabpi_test::distinguishing_trace(ours, mona[i]);
    CHECK_MESSAGE(diff.empty(), "languages differ on the trace (letters) ", show(diff));
    CHECK(dfa.num_states() == sabpi_test::minimal_size_nonempty(mona[i]));
    CHECK(dfa.num_states() == sabpi_test::minimal_size_nonempty(ours));
  }
  return formulas.size();
}

std::vector<Formula> parse_all(const std::vector<std::string>& texts) {
  std::vector<Formula> out;
  for (const std::string& t : texts) out.push_back(sabpi::ltlf::parse(t));
  return out;
}

}  // namespace

TEST_SUITE("ltlf") {
  TEST_CASE("MONA: the benchmark formulas and the paper's originals") {
    const std::vector<std::string> texts = {
        "(!door U correctkey) & F door",
        "!obs U exit",
        "G fuel & (!sample U (sample & good))",
        "G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))",
        "F correctkey & F door & G (door -> correctkey)",
        "G fuel & F (sample -> good)",
        "G (fire -> F a) & G (!fire -> F b) & G !obs",
    };
    CHECK(check_against_mona(parse_all(texts)) == texts.size());
  }

  TEST_CASE("MONA: the pattern families") {
    namespace pat = sabpi::ltlf::patterns;
    std::vector<std::string> texts;
    for (std::size_t n = 1; n <= 7; ++n) texts.push_back(pat::sequence(n));
    for (std::size_t n = 1; n <= 5; ++n) texts.push_back(pat::eventually_conjunction(n));
    for (std::size_t n = 1; n <= 3; ++n) texts.push_back(pat::response_conjunction(n));
    for (const char* op : {"U", "R", "W"}) {
      for (std::size_t n = 2; n <= 5; ++n) texts.push_back(pat::binary_chain(n, op));
    }
    for (std::size_t n = 1; n <= 7; ++n) texts.push_back(pat::next_chain(n));
    texts.push_back("X(a <-> (b <-> (c <-> (d <-> e))))");
    texts.push_back("G(a <-> X(b <-> WX(c <-> d)))");
    for (const char* t :
         {"X X X a", "WX WX WX a", "X WX X false", "WX X WX true", "X true", "WX false", "!X true",
          "G X true", "F WX false", "G(a -> WX b)", "G(a -> X b)", "X[!]", "true", "false", "a"}) {
      if (std::string(t) != "X[!]") texts.push_back(t);
    }
    CHECK(check_against_mona(parse_all(texts)) == texts.size());
    // Hand-counted sizes, independent of MONA.
    for (std::size_t n = 1; n <= 7; ++n) {
      CHECK(sabpi::ExplicitDfa::from_ltlf(pat::sequence(n)).num_states() == n + 1);
      CHECK(sabpi::ExplicitDfa::from_ltlf(pat::eventually_conjunction(n)).num_states() ==
            (std::size_t{1} << n));
    }
  }

  TEST_CASE(
      "MONA and the direct semantics agree on 2000 random formulas up to size 20 over up to 5 "
      "atoms") {
    std::mt19937_64 rng(20260212);
    std::vector<Formula> formulas;
    // the first 300 under the sanitizers: most of the time is MONA's, which they do not check
    const auto count = static_cast<int>(sabpi::test::seeds_to_check(2000, 300));
    for (int i = 0; i < count; ++i) {
      const int size = 1 + static_cast<int>(rng() % 20);
      const int atoms = 1 + static_cast<int>(rng() % 5);
      formulas.push_back(sabpi_test::random_formula(rng, size, atoms));
    }
    // Direct semantics on random traces of length 1..6.
    for (const Formula& f : formulas) {
      INFO("formula: ", f.to_string());
      const sabpi::ExplicitDfa dfa = sabpi::ltlf::to_dfa(f);
      const std::vector<std::string> atoms = sabpi::ltlf::atoms(f);
      for (int t = 0; t < 20; ++t) {
        std::vector<std::uint32_t> trace(1 + rng() % 6);
        for (auto& l : trace) l = static_cast<std::uint32_t>(rng() & 0xFFFFFFFFu);
        sabpi::AutomatonState q = dfa.initial();
        for (std::uint32_t l : trace) q = dfa.next(q, l);
        const bool expected = sabpi_test::holds(f, trace, 0, atoms);
        if (dfa.is_accepting(q) != expected) {
          FAIL_CHECK("direct semantics disagree on trace ", show(trace));
          break;
        }
      }
    }
    for (std::size_t start = 0; start < formulas.size(); start += 500) {
      const std::size_t end = std::min(start + 500, formulas.size());
      const std::vector<Formula> batch(formulas.begin() + std::ptrdiff_t(start),
                                       formulas.begin() + std::ptrdiff_t(end));
      CHECK(check_against_mona(batch) == end - start);
    }
  }
}
