// SPDX-License-Identifier: MIT
#include <doctest/doctest.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

#include <sabpi/automaton/atom_binding.hpp>
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/ltlf/ltlf.hpp>
#include <sabpi/ltlf/patterns.hpp>

#include "mona_oracle.hpp"
#include "reference.hpp"

namespace {

using sabpi::AutomatonState;
using sabpi::ExplicitDfa;
using sabpi::Letter;

static_assert(sabpi::Automaton<ExplicitDfa>);

bool accepts(const ExplicitDfa& dfa, const std::vector<Letter>& trace) {
  AutomatonState q = dfa.initial();
  for (Letter l : trace) q = dfa.next(q, l);
  return dfa.is_accepting(q);
}

}  // namespace

TEST_SUITE("ltlf") {
  TEST_CASE("dfa: the Door-Key task worked out by hand") {
    const ExplicitDfa dfa = ExplicitDfa::from_ltlf("(!door U correctkey) & F door");
    REQUIRE(dfa.atoms() == std::vector<std::string>{"door", "correctkey"});
    // States: waiting for the key (0), key held, door pending (1), door first (trap), done.
    REQUIRE(dfa.num_states() == 4);
    const Letter door = 1, key = 2;
    const AutomatonState q0 = dfa.initial();
    CHECK(dfa.next(q0, 0) == q0);
    const AutomatonState held = dfa.next(q0, key);
    const AutomatonState trap = dfa.next(q0, door);
    const AutomatonState done = dfa.next(q0, door | key);
    CHECK(!dfa.is_accepting(held));
    CHECK(!dfa.is_trap(held));
    CHECK(dfa.is_trap(trap));
    CHECK(!dfa.is_accepting(trap));
    CHECK(dfa.is_accepting(done));
    CHECK(!dfa.is_trap(done));
    CHECK(dfa.next(held, 0) == held);
    CHECK(dfa.next(held, door) == done);
    // The DFA is not made absorbing at acceptance (here acceptance happens to be final).
    CHECK(dfa.next(done, 0) == done);
    // Bits beyond the atoms are ignored.
    CHECK(dfa.next(q0, key | 0xFFFFFFF0u) == held);
    CHECK(dfa.next_uncached(q0, door) == trap);
    CHECK(dfa.has_dense_table());
  }

  TEST_CASE("dfa: strong and weak next at the last position") {
    const ExplicitDfa x = ExplicitDfa::from_ltlf("X a");
    CHECK(!accepts(x, {1}));
    CHECK(accepts(x, {0, 1}));
    CHECK(!accepts(x, {0, 0}));
    const ExplicitDfa wx = ExplicitDfa::from_ltlf("WX a");
    CHECK(accepts(wx, {0}));
    CHECK(accepts(wx, {0, 1}));
    CHECK(!accepts(wx, {0, 0}));
    // G(a -> X b): an `a` at the last position fails; with WX it is fine.
    CHECK(!accepts(ExplicitDfa::from_ltlf("G(a -> X b)"), {0, 1}));
    CHECK(accepts(ExplicitDfa::from_ltlf("G(a -> WX b)"), {0, 1}));
    // Spot syntax: a bare X is weak.
    CHECK(accepts(ExplicitDfa::from_ltlf("G(a -> X b)", sabpi::ltlf::Syntax::spot), {0, 1}));
    // "last" as WX false: exactly the traces of length 1.
    const ExplicitDfa last = ExplicitDfa::from_ltlf("WX false");
    CHECK(accepts(last, {0}));
    CHECK(!accepts(last, {0, 0}));
  }

  TEST_CASE("dfa: the empty trace (the initial state's flag) follows the documented rule") {
    // G a: accepting the empty trace saves a state, so the initial state accepts.
    const ExplicitDfa g = ExplicitDfa::from_ltlf("G a");
    CHECK(g.num_states() == 2);
    CHECK(g.is_accepting(g.initial()));
    // F a: both choices give 2 states; the empty trace is rejected.
    const ExplicitDfa f = ExplicitDfa::from_ltlf("F a");
    CHECK(f.num_states() == 2);
    CHECK(!f.is_accepting(f.initial()));
    const ExplicitDfa t = ExplicitDfa::from_ltlf("true");
    CHECK(t.num_states() == 1);
    CHECK(t.is_accepting(0));
    const ExplicitDfa n = ExplicitDfa::from_ltlf("false");
    CHECK(n.num_states() == 1);
    CHECK(n.is_trap(0));
  }

  TEST_CASE("dfa: the sequence family up to 20 atoms without enumerating letters") {
    const auto start = std::chrono::steady_clock::now();
    const ExplicitDfa dfa = ExplicitDfa::from_ltlf(sabpi::ltlf::patterns::sequence(20));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(dfa.num_states() == 21);
    CHECK(dfa.atoms().size() == 20);
    CHECK(seconds < 1.0);
    CHECK(!dfa.has_dense_table());
    // p1 ... p20 one after another reaches acceptance; all at once too; p2 first does nothing.
    AutomatonState q = dfa.initial();
    for (Letter k = 0; k < 20; ++k) {
      CHECK(!dfa.is_accepting(q));
      q = dfa.next(q, Letter{1} << k);
    }
    CHECK(dfa.is_accepting(q));
    CHECK(dfa.is_accepting(dfa.next(dfa.initial(), 0xFFFFFu)));
    CHECK(dfa.next(dfa.initial(), 2) == dfa.initial());
    // The lazy cache agrees with the diagrams on random letters.
    std::mt19937_64 rng(3);
    for (int i = 0; i < 20000; ++i) {
      const AutomatonState s = static_cast<AutomatonState>(rng() % dfa.num_states());
      const Letter l = static_cast<Letter>(rng());
      REQUIRE(dfa.next(s, l) == dfa.next_uncached(s, l));
      REQUIRE(dfa.next(s, l) == dfa.next(s, l));
    }
    CHECK(dfa.relevant_atoms(dfa.initial()) == 0xFFFFFu);
  }

  TEST_CASE("dfa: guards partition the letters and agree with next") {
    const ExplicitDfa dfa =
        ExplicitDfa::from_ltlf("G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))");
    const std::size_t k = dfa.atoms().size();
    for (AutomatonState q = 0; q < dfa.num_states(); ++q) {
      for (Letter l = 0; l < (Letter{1} << k); ++l) {
        int hits = 0;
        for (const sabpi::Guard& g : dfa.guards(q)) {
          for (const sabpi::LetterCube& c : g.cubes) {
            if ((l & c.care) == c.value) {
              ++hits;
              CHECK(g.target == dfa.next(q, l));
            }
          }
        }
        CHECK(hits == 1);
      }
    }
  }

  TEST_CASE("dfa: every translation method gives progression's minimal DFA") {
    // The same language on non-empty traces, the same size and the same empty-trace choice:
    // random formulas (connectives nest often, which the product method combines), and
    // conjunctions whose product is not minimal before minimisation.
    using sabpi::ltlf::TranslationMethod;
    std::mt19937_64 rng(20261218);
    std::vector<sabpi::ltlf::Formula> formulas;
    for (int i = 0; i < 600; ++i) {
      formulas.push_back(sabpi_test::random_formula(rng, 1 + int(rng() % 20), 1 + int(rng() % 5)));
    }
    for (const char* t : {"F a & G !a", "(F a & F b) | (F b & F a)", "G a & F b & G(a -> X a)",
                          "!(F a & F b) <-> (G !a | G !b)", "(a U b) & !(a U b)",
                          "G p1 & F p2 & F p3 & F p4 & F p5", "(X[!] a | X b) -> (a & b)"}) {
      formulas.push_back(sabpi::ltlf::parse(t, sabpi::ltlf::Syntax::spot));
    }
    for (const auto& f : formulas) {
      INFO("formula: ", f.to_string());
      const ExplicitDfa reference =
          sabpi::ltlf::to_dfa(f, {.method = TranslationMethod::progression});
      const sabpi_test::TableDfa expected = sabpi_test::to_table(reference);
      for (const auto method : {TranslationMethod::compositional, TranslationMethod::product,
                                TranslationMethod::automatic}) {
        INFO("method: ", static_cast<int>(method));
        const ExplicitDfa dfa = sabpi::ltlf::to_dfa(f, {.method = method});
        CHECK(dfa.num_states() == reference.num_states());
        CHECK(dfa.is_accepting(dfa.initial()) == reference.is_accepting(reference.initial()));
        CHECK(sabpi_test::distinguishing_trace(sabpi_test::to_table(dfa), expected).empty());
      }
    }
  }

  TEST_CASE("dfa: traps are exactly the states that cannot reach acceptance") {
    std::mt19937_64 rng(99);
    for (int i = 0; i < 300; ++i) {
      const ExplicitDfa dfa =
          sabpi::ltlf::to_dfa(sabpi_test::random_formula(rng, 1 + int(rng() % 15), 3));
      const std::size_t letters = std::size_t{1} << dfa.atoms().size();
      for (AutomatonState q = 0; q < dfa.num_states(); ++q) {
        std::vector<char> seen(dfa.num_states(), 0);
        std::vector<AutomatonState> stack{q};
        seen[q] = 1;
        bool reach = false;
        while (!stack.empty()) {
          const AutomatonState s = stack.back();
          stack.pop_back();
          reach = reach || dfa.is_accepting(s);
          for (std::size_t l = 0; l < letters; ++l) {
            const AutomatonState r = dfa.next(s, Letter(l));
            if (!seen[r]) {
              seen[r] = 1;
              stack.push_back(r);
            }
          }
        }
        CHECK(dfa.is_trap(q) == !reach);
      }
    }
  }

  TEST_CASE("dfa: at most 32 atoms and max_states are enforced") {
    std::string wide = "p0";
    for (int i = 1; i < 32; ++i) wide += " & p" + std::to_string(i);
    wide = "F(" + wide + ")";
    const ExplicitDfa dfa32 = ExplicitDfa::from_ltlf(wide);
    CHECK(dfa32.atoms().size() == 32);
    CHECK(dfa32.num_states() == 2);
    CHECK(dfa32.is_accepting(dfa32.next(dfa32.initial(), 0xFFFFFFFFu)));
    CHECK(!dfa32.is_accepting(dfa32.next(dfa32.initial(), 0x7FFFFFFFu)));
    CHECK_THROWS_AS(ExplicitDfa::from_ltlf("F(" + wide + " & p32)"), std::invalid_argument);
    CHECK_THROWS_AS(
        sabpi::ltlf::to_dfa(sabpi::ltlf::parse(sabpi::ltlf::patterns::eventually_conjunction(8)),
                            {.max_states = 100}),
        std::length_error);
  }

  TEST_CASE("dfa: a chain of 20 equivalences stays polynomial") {
    std::string parity = "a20";
    for (int i = 19; i >= 1; --i) {
      std::string next = "a";
      next += std::to_string(i);
      next += " <-> (";
      next += parity;
      next += ')';
      parity = std::move(next);
    }
    const auto start = std::chrono::steady_clock::now();
    // Parity of the first letter: accept, reject, and the initial state (3 states); under X,
    // one more state to skip the first letter.
    CHECK(ExplicitDfa::from_ltlf(parity).num_states() == 3);
    CHECK(ExplicitDfa::from_ltlf("X(" + parity + ")").num_states() == 4);
    CHECK(ExplicitDfa::from_ltlf("F(" + parity + ")").num_states() == 2);
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5.0);
  }

  TEST_CASE("binding: propositions to letter bits by name") {
    const ExplicitDfa dfa = ExplicitDfa::from_ltlf("(!door U correctkey) & F door");
    const sabpi::AtomBinding b = sabpi::bind_atoms(dfa, {"wrongkey", "correctkey", "door"});
    CHECK(b.bits == std::vector<Letter>{0, 2, 1});
    CHECK(b.letter(0b110) == 3);
    CHECK(b.letter(0b001) == 0);
    try {
      sabpi::bind_atoms(dfa, {"door", "key"});
      FAIL("no error");
    } catch (const sabpi::UnknownAtomError& e) {
      CHECK(e.atom() == "correctkey");
      const std::string what = e.what();
      CHECK(what.find("'correctkey'") != std::string::npos);
      CHECK(what.find("door key") != std::string::npos);
    }
    CHECK_THROWS_AS(sabpi::bind_atoms(dfa, {"door"}), std::invalid_argument);
    CHECK_THROWS_AS(sabpi::bind_atoms(dfa, {"door", "door", "correctkey"}), std::invalid_argument);
  }
}
