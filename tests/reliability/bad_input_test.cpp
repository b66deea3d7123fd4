// SPDX-License-Identifier: MIT
// Every bad input of the library that docs/reliability.md lists, with the exception type and
// the exact one-line message it gets: the table's library rows are these checks
// (build/tests/test_reliability -s prints each message).

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include <sabpi/automaton/atom_binding.hpp>
#include <sabpi/belief/environment.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/geometry/region.hpp>
#include <sabpi/ltlf/ltlf.hpp>
#include <sabpi/solver/sabpi.hpp>

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// What `f` throws: "<exception type>: <what()>" (a ParseError's first line), or "nothing".
template <class F>
std::string thrown(F&& f) {
  try {
    f();
  } catch (const sabpi::ValidationError& e) {
    return std::string("ValidationError: ") + e.what();
  } catch (const sabpi::UnknownAtomError& e) {
    return std::string("UnknownAtomError: ") + e.what();
  } catch (const sabpi::ltlf::ParseError& e) {
    const std::string what = e.what();  // then the input and a caret under the column
    return "ParseError: " + what.substr(0, what.find('\n'));
  } catch (const std::length_error& e) {
    return std::string("length_error: ") + e.what();
  } catch (const std::invalid_argument& e) {
    return std::string("invalid_argument: ") + e.what();
  }
  return "nothing";
}

// Checks that the expression after `expected` throws exactly "<type>: <message>".
#define SABPI_CHECK_THROWN(expected, ...)                         \
  do {                                                            \
    const std::string got = thrown([&] { (void)(__VA_ARGS__); }); \
    MESSAGE(#__VA_ARGS__ " -> " << got);                          \
    CHECK(got == (expected));                                     \
  } while (false)

using DoorKeySolver = sabpi::SaBPI<sabpi::DoorKeyDynamics, sabpi::DoorKeyModel<sabpi::ExplicitDfa>>;

}  // namespace

TEST_SUITE("reliability") {
  TEST_CASE("priors and observation models") {
    SABPI_CHECK_THROWN("ValidationError: prior[1] = -0.5: is negative",
                       sabpi::Environment({0.5, -0.5, 1.0}));
    SABPI_CHECK_THROWN("ValidationError: prior[1] = nan: is NaN",
                       sabpi::Environment({0.5, not_a_number}));
    SABPI_CHECK_THROWN("ValidationError: sum(prior) = 1.1000000000000001: must be 1 within 1e-9",
                       sabpi::Environment({0.5, 0.6}));
    SABPI_CHECK_THROWN("ValidationError: prior = 0: needs at least one state",
                       sabpi::Environment({}));
    SABPI_CHECK_THROWN("ValidationError: p_true = 1: needs one probability per variable (2)",
                       sabpi::Environment::independent_booleans({"a", "b"}, {0.5}));
    SABPI_CHECK_THROWN("ValidationError: p_true[0] = 1.5: must lie in [0, 1]",
                       sabpi::Environment::independent_booleans({"a"}, {1.5}));
    const auto env = sabpi::Environment::independent_booleans({"a"}, {0.5});
    SABPI_CHECK_THROWN(
        "ValidationError: sensor.column[0] = 1.1000000000000001: Z(. | e) must sum to 1 within "
        "1e-9",
        (sabpi::ObservationModel{{"no", "yes"}, {0.5, 0.5, 0.6, 0.5}}.validate(env.size(),
                                                                               "sensor")));
    SABPI_CHECK_THROWN(
        "ValidationError: sensor.z = 3: needs |outcomes| x |E| = 4 entries",
        (sabpi::ObservationModel{{"no", "yes"}, {0.5, 0.5, 0.5}}.validate(env.size(), "sensor")));
    SABPI_CHECK_THROWN("ValidationError: sensor.accuracy = 1.5: must lie in [0, 1]",
                       sabpi::boolean_sensor(env, 0, 1.5));
    SABPI_CHECK_THROWN("ValidationError: sensor.var = 3: names no variable of the environment",
                       sabpi::boolean_sensor(env, 3, 0.9));
    SABPI_CHECK_THROWN(
        "ValidationError: rock_sample.rocks = 3: needs one centre per entry of good_prior (2)",
        sabpi::rock_sample({.good_prior = {0.5, 0.5}}));
    SABPI_CHECK_THROWN("ValidationError: p_true[1] = 1.5: must lie in [0, 1]",
                       sabpi::fire_detection({.site_prior = {0.5, 1.5}}));
  }

  TEST_CASE("regions") {
    SABPI_CHECK_THROWN("ValidationError: box.hi[1] = 0: the box is empty: hi must exceed lo = 0",
                       sabpi::box({0, 1}, {0, 0}, {1, 0}));
    SABPI_CHECK_THROWN("ValidationError: box.lo[1] = nan: must not be NaN",
                       sabpi::box({0, 1}, {0, not_a_number}, {1, 1}));
    SABPI_CHECK_THROWN("ValidationError: box.axes = -1: a state coordinate is >= 0",
                       sabpi::box({0, -1}, {0, 0}, {1, 1}));
    SABPI_CHECK_THROWN("ValidationError: ball.radius = -1: must be finite and >= 0",
                       sabpi::ball({0, 1}, {0, 0}, -1));
    SABPI_CHECK_THROWN("ValidationError: ball.radius = inf: must be finite and >= 0",
                       sabpi::ball({0, 1}, {0, 0}, std::numeric_limits<double>::infinity()));
  }

  TEST_CASE("solver parameters, start state, atoms") {
    SABPI_CHECK_THROWN("ValidationError: params.k = 0: must be at least 1",
                       DoorKeySolver(sabpi::door_key(), {.k = 0}));
    SABPI_CHECK_THROWN("ValidationError: params.c = nan: must be finite and >= 0",
                       DoorKeySolver(sabpi::door_key(), {.c = not_a_number}));
    SABPI_CHECK_THROWN("ValidationError: params.dt = -1: must be > 0",
                       DoorKeySolver(sabpi::door_key(), {.dt = -1}));
    SABPI_CHECK_THROWN(
        "ValidationError: params.t_prop = 0.01: must be >= dt = 0.050000000000000003",
        DoorKeySolver(sabpi::door_key(), {.t_prop = 0.01, .dt = 0.05}));
    SABPI_CHECK_THROWN("ValidationError: params.nn_approximation = -0.5: must be finite and >= 0",
                       DoorKeySolver(sabpi::door_key(), {.nn_approximation = -0.5}));
    auto problem = sabpi::door_key();
    problem.start = {not_a_number, 1};
    SABPI_CHECK_THROWN("ValidationError: start[0] = nan: must be a finite number",
                       DoorKeySolver(problem, {}));
    problem.start = {5, 4};
    SABPI_CHECK_THROWN(
        "ValidationError: start = 5 4: is not a valid state (bounds, obstacles or limits)",
        DoorKeySolver(problem, {}));
    const auto dfa = sabpi::ExplicitDfa::from_ltlf("F (door & lava)");
    SABPI_CHECK_THROWN(
        "UnknownAtomError: the task's atom 'lava' is not a declared proposition (declared: door "
        "key)",
        sabpi::bind_atoms(dfa, {"door", "key"}));
    SABPI_CHECK_THROWN("invalid_argument: proposition 'door' is declared twice",
                       sabpi::bind_atoms(dfa, {"door", "door", "lava"}));
  }

  TEST_CASE("formulas") {
    SABPI_CHECK_THROWN(
        "ParseError: LTLf syntax error at column 5: expected a formula, found end of input",
        sabpi::ltlf::parse("(a U"));
    SABPI_CHECK_THROWN("ParseError: LTLf syntax error at column 5: expected a formula, found '&'",
                       sabpi::ltlf::parse("a & & b"));
    SABPI_CHECK_THROWN("ParseError: LTLf syntax error at column 4: unexpected character '$'",
                       sabpi::ltlf::parse("F a$"));
    SABPI_CHECK_THROWN(
        "ParseError: LTLf syntax error at column 257: formula nested deeper than 256 levels",
        sabpi::ltlf::parse(std::string(300, '(') + "a" + std::string(300, ')')));
    std::string wide = "p0";
    for (int i = 1; i < 33; ++i) wide += " & p" + std::to_string(i);
    SABPI_CHECK_THROWN(
        "invalid_argument: sabpi::ltlf::to_dfa: the formula has 33 atoms, but a letter "
        "(sabpi::Letter, 32 bits) holds at most 32",
        sabpi::ltlf::to_dfa(sabpi::ltlf::parse(wide)));
    SABPI_CHECK_THROWN(
        "length_error: sabpi::ltlf::to_dfa: more than 1000 states explored "
        "(TranslationParams::max_states)",
        sabpi::ltlf::to_dfa(sabpi::ltlf::parse("F (a & X X X X X X X X X X b)"),
                            {.max_states = 1000}));
  }
}
