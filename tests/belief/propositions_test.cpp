// SPDX-License-Identifier: MIT
// Declaring the problem's propositions to a PoHmm: by name through its constructor (bound to
// the automaton the model holds), or as a `Propositions` bound beforehand, which the model
// checks against its automaton's atoms.
#include <sabpi/automaton/atom_binding.hpp>
#include <sabpi/belief/environment.hpp>
#include <sabpi/belief/po_hmm.hpp>
#include <sabpi/belief/propositions.hpp>
#include <sabpi/ltlf/ltlf.hpp>

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace {

using sabpi::AutomatonState;
using sabpi::Environment;
using sabpi::ExplicitDfa;
using sabpi::Letter;
using DfaModel = sabpi::PoHmm<Eigen::Vector2d, ExplicitDfa>;

/// Two states, no atom names: proposition i is letter bit i.
struct Unnamed {
  AutomatonState initial() const { return 0; }
  AutomatonState next(AutomatonState q, Letter l) const { return q == 0 && (l & 2U) ? 1 : q; }
  bool is_accepting(AutomatonState q) const { return q == 1; }
  bool is_trap(AutomatonState) const { return false; }
  std::size_t num_states() const { return 2; }
};

Environment coin() {
  return Environment::independent_booleans({"a_open"}, {0.5});
}

}  // namespace

TEST_SUITE("belief") {
  TEST_CASE("propositions by name: bound to the automaton the model holds") {
    // The atoms of `!closed U open` in order of first appearance: closed = bit 0, open = bit 1.
    auto task = ExplicitDfa::from_ltlf("!closed U open");
    REQUIRE(task.atoms() == std::vector<std::string>{"closed", "open"});
    SUBCASE("the names constructor") {
      DfaModel model(std::move(task), coin(), {"open", "closed"});
      CHECK(model.letter_of({"open"}) == 2U);
      CHECK(model.letter_of({"closed"}) == 1U);
      CHECK(model.letter_of({"open", "closed"}) == 3U);
      CHECK(model.propositions().names() == std::vector<std::string>{"open", "closed"});
    }
    SUBCASE("a proposition the formula does not mention changes no letter") {
      DfaModel model(std::move(task), coin(), {"open", "closed", "beacon"});
      CHECK(model.letter_of({"beacon"}) == 0U);
      CHECK(model.letter_of({"open", "beacon"}) == 2U);
    }
    SUBCASE("an atom the problem does not declare") {
      try {
        DfaModel model(std::move(task), coin(), {"open"});
        FAIL("no throw");
      } catch (const sabpi::UnknownAtomError& e) {
        CHECK(e.atom() == "closed");
      }
    }
    SUBCASE("Propositions bound before the move, the old way") {
      const sabpi::Propositions props(task, {"open", "closed"});
      DfaModel model(std::move(task), coin(), props);
      CHECK(model.letter_of({"open"}) == 2U);
      CHECK(model.letter_of({"closed"}) == 1U);
    }
    SUBCASE("Propositions bound after the move: an error, not labels without letters") {
      DfaModel first(std::move(task), coin(), {"open", "closed"});
      const sabpi::Propositions late(task, {"open", "closed"});  // NOLINT: task moved from
      CHECK(late.atoms().empty());
      try {
        DfaModel second(first.automaton(), coin(), late);
        FAIL("no throw");
      } catch (const sabpi::ValidationError& e) {
        CHECK(e.field() == "propositions.atoms");
        CHECK(e.value() == "{}");
        CHECK(std::string(e.what()).find("{closed, open}") != std::string::npos);
      }
    }
    SUBCASE("Propositions of another automaton") {
      const auto other = ExplicitDfa::from_ltlf("F open");
      const sabpi::Propositions props(other, {"open", "closed"});
      CHECK_THROWS_AS(DfaModel(std::move(task), coin(), props), sabpi::ValidationError);
    }
  }

  TEST_CASE("propositions by name for an automaton without atom names: bit i") {
    sabpi::PoHmm<Eigen::Vector2d, Unnamed> model(Unnamed{}, coin(), {"closed", "open"});
    CHECK(model.letter_of({"closed"}) == 1U);
    CHECK(model.letter_of({"open"}) == 2U);
  }
}
