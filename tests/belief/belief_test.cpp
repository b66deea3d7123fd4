// SPDX-License-Identifier: MIT
// The PO-HMM on the two-rock example, every number worked out by hand below: the Bayes
// update, the DFA jump per environment state, acceptance and trap mass, repeated and joint
// observations with their outcome codes, interning, validation, and sampling frequencies.
#include <sabpi/belief/environment.hpp>
#include <sabpi/belief/po_hmm.hpp>
#include <sabpi/belief/propositions.hpp>
#include <sabpi/geometry/region.hpp>
#include <sabpi/random/rng.hpp>

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

using doctest::Approx;
using sabpi::AutomatonState;
using sabpi::BeliefId;
using sabpi::box;
using sabpi::Environment;
using sabpi::Letter;
using sabpi::ObservationModel;
using sabpi::ObservationOutcome;
using sabpi::RegionMask;
using sabpi::ValidationError;
using V2 = Eigen::Vector2d;

/// `!sample U (sample & good)` over {sample = bit 0, good = bit 1}: 0 waits, 1 accepts
/// (sample with good), 2 is the trap (sample without good).
struct SampleGood {
  AutomatonState initial() const { return 0; }
  AutomatonState next(AutomatonState q, Letter l) const {
    if (q != 0) return q;
    const bool sample = l & 1U, good = l & 2U;
    return sample ? (good ? 1 : 2) : 0;
  }
  bool is_accepting(AutomatonState q) const { return q == 1; }
  bool is_trap(AutomatonState q) const { return q == 2; }
  std::size_t num_states() const { return 3; }
};

/// A DFA whose accepting state is not a sink (next(1, .) = 0): the PO-HMM must still absorb.
struct Blink {
  AutomatonState initial() const { return 0; }
  AutomatonState next(AutomatonState q, Letter l) const { return q == 0 && (l & 1U) ? 1 : 0; }
  bool is_accepting(AutomatonState q) const { return q == 1; }
  bool is_trap(AutomatonState) const { return false; }
  std::size_t num_states() const { return 2; }
};

using Model = sabpi::PoHmm<V2, SampleGood>;

// Geometry (all 1 x 1 boxes at y in [0, 1]): observation of rock0 with accuracy 0.8 at
// x in [0, 1] (region 0), rock0's sample region at [2, 3] (labeled region 0), a second
// observation of rock0, accuracy 0.9, at [4, 5] (region 1).
const V2 outside(-1, -1), at_a(0.5, 0.5), at_sample(2.5, 0.5), at_b(4.5, 0.5);
constexpr RegionMask obs_a = 1, obs_b = 2, sample_region = 1;

/// rock0 good with p = 0.5, rock1 good with p = 0.7; e bit 0 = rock0, bit 1 = rock1, so the
/// prior is b0 = {e0: 0.5*0.3 = 0.15, e1: 0.15, e2: 0.5*0.7 = 0.35, e3: 0.35}.
Environment two_rocks(double p0 = 0.5, double p1 = 0.7) {
  return Environment::independent_booleans({"rock0", "rock1"}, {p0, p1});
}

Model rock_model(const Environment& env) {
  Model m(SampleGood{}, env, sabpi::Propositions(SampleGood{}, {"sample", "good"}));
  const Letter sample = m.letter_of({"sample"}), good = m.letter_of({"good"});
  m.add_labeled_region("sample0", box({0, 1}, {2.0, 0.0}, {3.0, 1.0}),
                       [=](std::size_t e) { return sample | ((e & 1U) ? good : Letter{0}); });
  m.add_observation_region("a", box({0, 1}, {0.0, 0.0}, {1.0, 1.0}),
                           sabpi::boolean_sensor(env, 0, 0.8));
  m.add_observation_region("b", box({0, 1}, {4.0, 0.0}, {5.0, 1.0}),
                           sabpi::boolean_sensor(env, 0, 0.9));
  return m;
}

/// The outcome with this code (fails the test if absent).
const ObservationOutcome& outcome(const std::vector<ObservationOutcome>& out, std::uint32_t code) {
  for (const auto& o : out)
    if (o.code == code) return o;
  FAIL("no outcome with code " << code);
  return out.front();
}

double p_rock(const Model& m, BeliefId b, unsigned bit) {
  double p = 0;
  for (const auto& entry : m.belief(b).entries)
    if ((entry.env >> bit) & 1U) p += entry.p;
  return p;
}

template <class F>
std::string field_of(F make) {
  try {
    make();
  } catch (const ValidationError& e) {
    return e.field();
  }
  return "";
}

/// |frequency - p| <= 4 standard errors of a proportion over n draws.
void check_frequency(std::size_t hits, std::size_t n, double p) {
  const double freq = static_cast<double>(hits) / static_cast<double>(n);
  const double se = std::sqrt(p * (1 - p) / static_cast<double>(n));
  CHECK(std::abs(freq - p) <= 4 * se + 1e-12);
}

}  // namespace

TEST_SUITE("belief") {
  TEST_CASE("independent booleans: bitmask environment states and their prior") {
    const Environment env = two_rocks();
    REQUIRE(env.size() == 4);
    CHECK(env.prior(0) == Approx(0.15));
    CHECK(env.prior(1) == Approx(0.15));
    CHECK(env.prior(2) == Approx(0.35));
    CHECK(env.prior(3) == Approx(0.35));
    CHECK(env.name(1) == "rock0,!rock1");
    CHECK(env.name(2) == "!rock0,rock1");
    CHECK(env.variables() == std::vector<std::string>{"rock0", "rock1"});
    // Z of the 0.8 sensor on rock0: Z(1 | e) = 0.8 where bit 0 is set, else 0.2.
    const ObservationModel z = sabpi::boolean_sensor(env, 0, 0.8);
    CHECK(z.outcome_names == std::vector<std::string>{"!rock0", "rock0"});
    CHECK(z(1, 1, 4) == Approx(0.8));
    CHECK(z(1, 2, 4) == Approx(0.2));
    CHECK(z(0, 2, 4) == Approx(0.8));
  }

  TEST_CASE("two rocks: Bayes update of one observation and then the DFA jump") {
    Model m = rock_model(two_rocks());
    const BeliefId b0 = m.initial_belief(outside);
    CHECK(m.belief(b0).memory == 0);
    CHECK(m.belief(b0).entries.size() == 4);
    CHECK(m.probability(b0, 2) == Approx(0.35));
    CHECK(m.accepted_mass(b0) == 0);
    CHECK(m.trapped_mass(b0) == 0);
    CHECK(m.pending_observations(outside, b0) == 0);
    CHECK(m.pending_observations(at_a, b0) == obs_a);
    CHECK(m.occupancy(at_a) == 0);  // observation regions carry no label
    CHECK(m.occupancy(at_sample) == sample_region);

    std::vector<ObservationOutcome> out;
    m.after_observations(b0, obs_a, out);
    REQUIRE(out.size() == 2);
    // P(o = good) = 0.8 * P(rock0) + 0.2 * P(!rock0) = 0.8 * 0.5 + 0.2 * 0.5 = 0.5.
    CHECK(outcome(out, 1).probability == Approx(0.5));
    CHECK(outcome(out, 0).probability == Approx(0.5));
    const BeliefId good = outcome(out, 1).belief, bad = outcome(out, 0).belief;

    SUBCASE("posterior after 'good'") {
      // b(e | good) = b0(e) Z(good | e) / 0.5: e3 = 0.35*0.8/0.5 = 0.56, e1 = 0.15*0.8/0.5 =
      // 0.24, e2 = 0.35*0.2/0.5 = 0.14, e0 = 0.15*0.2/0.5 = 0.06.
      CHECK(m.probability(good, 3) == Approx(0.56));
      CHECK(m.probability(good, 1) == Approx(0.24));
      CHECK(m.probability(good, 2) == Approx(0.14));
      CHECK(m.probability(good, 0) == Approx(0.06));
      CHECK(p_rock(m, good, 0) == Approx(0.8));
      CHECK(p_rock(m, good, 1) == Approx(0.7));  // rock1 is independent: unchanged
      CHECK(m.belief(good).memory == 1);
      CHECK(m.pending_observations(at_a, good) == 0);  // persistent: once only
      CHECK(m.pending_observations(at_b, good) == obs_b);
      // After 'bad' the roles swap: e0 = 0.24, e2 = 0.56, P(rock0) = 0.2.
      CHECK(m.probability(bad, 2) == Approx(0.56));
      CHECK(p_rock(m, bad, 0) == Approx(0.2));
    }

    SUBCASE("entering the sample region: accepted where rock0 is good, trapped elsewhere") {
      const BeliefId s = m.after_letter(good, m.occupancy(at_sample));
      CHECK(m.accepted_mass(s) == Approx(0.8));  // e1 + e3 = 0.24 + 0.56
      CHECK(m.trapped_mass(s) == Approx(0.2));   // e0 + e2
      CHECK(m.belief(s).memory == 1);            // the DFA jump keeps the memory bits
      for (const auto& entry : m.belief(s).entries) CHECK(entry.q == ((entry.env & 1U) ? 1U : 2U));
      // Both states are sinks: leaving the region changes nothing.
      const BeliefId left = m.after_letter(s, m.occupancy(outside));
      CHECK(m.accepted_mass(left) == Approx(0.8));
      CHECK(left == s);
      // The bad outcome: 0.2 accepted. Total 0.5*0.8 + 0.5*0.2 = 0.5, the prior's value.
      const BeliefId s_bad = m.after_letter(bad, sample_region);
      CHECK(m.accepted_mass(s_bad) == Approx(0.2));
      CHECK(m.trapped_mass(s_bad) == Approx(0.8));
    }

    SUBCASE("without observation the prior gives 0.5 / 0.5") {
      const BeliefId s = m.after_letter(b0, sample_region);
      CHECK(m.accepted_mass(s) == Approx(0.5));
      CHECK(m.trapped_mass(s) == Approx(0.5));
      CHECK(m.belief(s).memory == 0);
    }

    SUBCASE("a second observation of rock0, accuracy 0.9, after 'good'") {
      m.after_observations(good, obs_b, out);
      REQUIRE(out.size() == 2);
      // P(good2 | good1) = 0.9 * 0.8 + 0.1 * 0.2 = 0.74; P(bad2 | good1) = 0.26.
      CHECK(outcome(out, 1).probability == Approx(0.74));
      CHECK(outcome(out, 0).probability == Approx(0.26));
      const BeliefId gg = outcome(out, 1).belief, gb = outcome(out, 0).belief;
      // good, good: e3 = 0.56*0.9/0.74 = 0.504/0.74, e1 = 0.216/0.74, e2 = 0.014/0.74,
      // e0 = 0.006/0.74; P(rock0) = 0.72/0.74 = 36/37.
      CHECK(m.probability(gg, 3) == Approx(0.504 / 0.74));
      CHECK(m.probability(gg, 1) == Approx(0.216 / 0.74));
      CHECK(m.probability(gg, 2) == Approx(0.014 / 0.74));
      CHECK(m.probability(gg, 0) == Approx(0.006 / 0.74));
      CHECK(p_rock(m, gg, 0) == Approx(36.0 / 37.0));
      CHECK(p_rock(m, gg, 1) == Approx(0.7));
      CHECK(m.belief(gg).memory == 3);
      // good, bad: P(rock0) = 0.8*0.1 / 0.26 = 4/13; e2 = 0.14*0.9/0.26 = 0.126/0.26.
      CHECK(p_rock(m, gb, 0) == Approx(4.0 / 13.0));
      CHECK(m.probability(gb, 2) == Approx(0.126 / 0.26));
      CHECK(m.pending_observations(at_b, gg) == 0);
      // Sampling afterwards: 36/37 and 4/13 accepted; 0.74*36/37 + 0.26*4/13 = 0.8, as
      // without the second look (the value of information needs a choice to act on).
      const double acc_gg = m.accepted_mass(m.after_letter(gg, sample_region));
      const double acc_gb = m.accepted_mass(m.after_letter(gb, sample_region));
      CHECK(acc_gg == Approx(36.0 / 37.0));
      CHECK(acc_gb == Approx(4.0 / 13.0));
      CHECK(0.74 * acc_gg + 0.26 * acc_gb == Approx(0.8));
    }
  }

  TEST_CASE("a perfect sensor removes environment states from the support") {
    const Environment env = two_rocks();
    Model m = rock_model(env);
    m.add_observation_region("rock1 probe", box({0, 1}, {6.0, 0.0}, {7.0, 1.0}),
                             sabpi::boolean_sensor(env, 1, 1.0));
    m.add_observation_region("both good", box({0, 1}, {8.0, 0.0}, {9.0, 1.0}),
                             sabpi::indicator_sensor(env, {3}, "both"));
    const BeliefId b0 = m.initial_belief(outside);
    std::vector<ObservationOutcome> out;
    SUBCASE("boolean sensor with accuracy 1 on rock1") {
      m.after_observations(b0, RegionMask{1} << 2, out);
      REQUIRE(out.size() == 2);
      // rock1 bad (P 0.3): support {e0, e1}, each 0.15 / 0.3 = 0.5; good (P 0.7): {e2, e3}.
      const auto& no = outcome(out, 0);
      const auto& yes = outcome(out, 1);
      CHECK(no.probability == Approx(0.3));
      CHECK(yes.probability == Approx(0.7));
      CHECK(m.belief(no.belief).entries.size() == 2);
      CHECK(m.probability(no.belief, 0) == Approx(0.5));
      CHECK(m.probability(no.belief, 1) == Approx(0.5));
      CHECK(m.probability(no.belief, 2) == 0);
      CHECK(m.belief(yes.belief).entries.size() == 2);
      for (const auto& entry : m.belief(yes.belief).entries) CHECK((entry.env & 2U) != 0);
      CHECK(m.belief(no.belief).memory == 4);
    }
    SUBCASE("indicator sensor of e = 3") {
      m.after_observations(b0, RegionMask{1} << 3, out);
      REQUIRE(out.size() == 2);
      CHECK(outcome(out, 1).probability == Approx(0.35));
      CHECK(m.belief(outcome(out, 1).belief).entries.size() == 1);
      CHECK(m.probability(outcome(out, 1).belief, 3) == 1.0);
      CHECK(m.belief(outcome(out, 0).belief).entries.size() == 3);
      CHECK(m.probability(outcome(out, 0).belief, 0) == Approx(0.15 / 0.65));
      // Certainty: sampling rock0 from there accepts for sure.
      CHECK(m.accepted_mass(m.after_letter(outcome(out, 1).belief, sample_region)) == 1.0);
    }
    SUBCASE("an outcome of probability 0 is no child") {
      // Once rock1 is known good, the perfect rock1 sensor says "good" with P = 1: one
      // outcome, and its posterior is the same belief (same entries, same memory bits).
      m.after_observations(b0, RegionMask{1} << 2, out);
      const BeliefId yes = outcome(out, 1).belief;
      std::vector<ObservationOutcome> again;
      m.after_observations(yes, RegionMask{1} << 2, again);
      REQUIRE(again.size() == 1);
      CHECK(again[0].code == 1);
      CHECK(again[0].probability == 1.0);
      CHECK(again[0].belief == yes);
      // The indicator of e3 given rock1 good: 0.35 / 0.7 = 0.5 each way.
      m.after_observations(yes, RegionMask{1} << 3, again);
      REQUIRE(again.size() == 2);
      CHECK(outcome(again, 1).probability == Approx(0.5));
    }
    SUBCASE("zero prior states are never in the support") {
      // P(rock1) = 1: e0 and e1 have prior 0.
      Model certain = rock_model(two_rocks(0.5, 1.0));
      const BeliefId c0 = certain.initial_belief(outside);
      CHECK(certain.belief(c0).entries.size() == 2);
      CHECK(certain.probability(c0, 1) == 0);
      CHECK(certain.probability(c0, 3) == Approx(0.5));
    }
  }

  TEST_CASE("a general joint prior: which of three keys is correct") {
    // E = {key0, key1, key2} with prior (0.2, 0.3, 0.5); key region i is labelled {sample,
    // good} iff e = i (a correlated label: exactly one region is good), and a perfect
    // indicator sensor at key region 1 tells whether e = 1.
    const Environment env({0.2, 0.3, 0.5}, {"key0", "key1", "key2"});
    Model m(SampleGood{}, env, sabpi::Propositions(SampleGood{}, {"sample", "good"}));
    const Letter sample = m.letter_of({"sample"}), good = m.letter_of({"good"});
    for (std::size_t i = 0; i < 3; ++i) {
      const double x0 = 2.0 * static_cast<double>(i);
      m.add_labeled_region("key" + std::to_string(i), box({0, 1}, {x0, 5.0}, {x0 + 1, 6.0}),
                           [=](std::size_t e) { return sample | (e == i ? good : Letter{0}); });
    }
    m.add_observation_region("key1", box({0, 1}, {2.0, 5.0}, {3.0, 6.0}),
                             sabpi::indicator_sensor(env, {1}, "key1"));
    CHECK(m.label(1, 1) == (sample | good));
    CHECK(m.label(1, 2) == sample);
    const BeliefId b0 = m.initial_belief(outside);
    // Going straight to key2: accepted iff e = 2, P = 0.5.
    CHECK(m.accepted_mass(m.after_letter(b0, RegionMask{1} << 2)) == Approx(0.5));
    std::vector<ObservationOutcome> out;
    m.after_observations(b0, 1, out);
    REQUIRE(out.size() == 2);
    // Not key1 (P 0.7): posterior (0.2/0.7, 0, 0.5/0.7); key1 (P 0.3): certainty.
    CHECK(outcome(out, 0).probability == Approx(0.7));
    CHECK(m.probability(outcome(out, 0).belief, 0) == Approx(2.0 / 7.0));
    CHECK(m.probability(outcome(out, 0).belief, 2) == Approx(5.0 / 7.0));
    CHECK(m.belief(outcome(out, 0).belief).entries.size() == 2);
    CHECK(m.probability(outcome(out, 1).belief, 1) == 1.0);
    // The observation happens in key region 1: DFA first, then Z (docs/semantics.md). Entering it
    // accepts e = 1 and traps e = 0, 2, whatever is observed afterwards.
    const BeliefId entered = m.after_letter(b0, RegionMask{1} << 1);
    CHECK(m.accepted_mass(entered) == Approx(0.3));
    m.after_observations(entered, 1, out);
    CHECK(m.accepted_mass(outcome(out, 1).belief) == 1.0);
    CHECK(m.trapped_mass(outcome(out, 0).belief) == 1.0);
  }

  TEST_CASE("accepting states absorb even when the automaton leaves them") {
    const Environment env({1.0});
    sabpi::PoHmm<V2, Blink> m(Blink{}, env, sabpi::Propositions(Blink{}, {"a"}));
    m.add_labeled_region("a", box({0, 1}, {0.0, 0.0}, {1.0, 1.0}), {"a"});
    const BeliefId b0 = m.initial_belief(outside);
    CHECK(m.accepted_mass(b0) == 0);
    const BeliefId in = m.after_letter(b0, 1);
    CHECK(m.accepted_mass(in) == 1.0);
    const BeliefId out = m.after_letter(in, 0);  // Blink would go back to 0
    CHECK(m.accepted_mass(out) == 1.0);
    CHECK(m.automaton_step(1, 0, 0) == 1);
    CHECK(m.automaton_step(0, 1, 0) == 1);
    CHECK(m.automaton_step(0, 0, 0) == 0);
    // The start letter counts: starting inside the region is acceptance at time 0.
    CHECK(m.initial_automaton_state(V2(0.5, 0.5), 0) == 1);
    CHECK(m.accepted_mass(m.initial_belief(V2(0.5, 0.5))) == 1.0);
  }

  TEST_CASE("interning: equal beliefs share one id") {
    Model m = rock_model(two_rocks());
    const BeliefId b0 = m.initial_belief(outside);
    const std::size_t n0 = m.num_beliefs();
    CHECK(n0 == 1);
    SUBCASE("a flow step that changes no automaton state adds nothing") {
      CHECK(m.after_letter(b0, 0) == b0);  // next(0, {}) = 0 for every e
      CHECK(m.num_beliefs() == n0);
      CHECK(m.initial_belief(outside) == b0);
      CHECK(m.num_beliefs() == n0);
    }
    SUBCASE("the same jump twice") {
      const BeliefId s1 = m.after_letter(b0, sample_region);
      CHECK(m.num_beliefs() == n0 + 1);
      const BeliefId s2 = m.after_letter(b0, sample_region);
      CHECK(s1 == s2);
      CHECK(m.num_beliefs() == n0 + 1);
      CHECK(s1 != b0);
    }
    SUBCASE("the same observation twice") {
      std::vector<ObservationOutcome> first, second;
      m.after_observations(b0, obs_a, first);
      const std::size_t n1 = m.num_beliefs();
      CHECK(n1 == n0 + 2);
      m.after_observations(b0, obs_a, second);
      CHECK(m.num_beliefs() == n1);
      REQUIRE(second.size() == first.size());
      for (std::size_t i = 0; i < first.size(); ++i) CHECK(second[i].belief == first[i].belief);
    }
    SUBCASE("same support and probabilities but other memory bits: distinct") {
      // A 0.5-accurate sensor is uninformative: both outcomes give the prior back, with
      // memory bit 2 set, so both are one belief, distinct from the prior's.
      const Environment env = two_rocks();
      Model u = rock_model(env);
      u.add_observation_region("coin", box({0, 1}, {6.0, 0.0}, {7.0, 1.0}),
                               sabpi::boolean_sensor(env, 0, 0.5));
      const BeliefId c0 = u.initial_belief(outside);
      std::vector<ObservationOutcome> out;
      u.after_observations(c0, RegionMask{1} << 2, out);
      REQUIRE(out.size() == 2);
      CHECK(out[0].belief == out[1].belief);  // same posterior, same memory: one belief
      CHECK(out[0].belief != c0);             // memory 4 vs 0
      CHECK(u.belief(out[0].belief).memory == 4);
      CHECK(u.probability(out[0].belief, 3) == Approx(0.35));
    }
  }

  TEST_CASE("looking beliefs up stores nothing and finds what the updates stored") {
    static_assert(sabpi::BeliefLookup<Model>);
    Model m = rock_model(two_rocks());
    const BeliefId b0 = m.initial_belief(outside);
    std::vector<sabpi::BeliefEntry> scratch;
    std::vector<ObservationOutcome> found, staged;
    const RegionMask both = obs_a | obs_b;
    // Nothing stored yet: nothing found, and the lookups add nothing.
    CHECK_FALSE(m.find_after_letter(b0, sample_region, scratch).has_value());
    CHECK_FALSE(m.find_after_observations(b0, obs_a, found, staged, scratch));
    CHECK_FALSE(m.find_after_observations(b0, both, found, staged, scratch));
    CHECK(m.num_beliefs() == 1);
    // A flow step that changes no automaton state leads to a stored belief: b0 itself.
    CHECK(m.find_after_letter(b0, 0, scratch) == std::optional<BeliefId>(b0));
    // Once stored, the same ids (and outcomes, in order) as the updates that stored them.
    const BeliefId s = m.after_letter(b0, sample_region);
    CHECK(m.find_after_letter(b0, sample_region, scratch) == std::optional<BeliefId>(s));
    for (const RegionMask regions : {obs_a, both}) {
      std::vector<ObservationOutcome> stored;
      m.after_observations(b0, regions, stored);
      const std::size_t n = m.num_beliefs();
      REQUIRE(m.find_after_observations(b0, regions, found, staged, scratch));
      CHECK(m.num_beliefs() == n);
      REQUIRE(found.size() == stored.size());
      for (std::size_t i = 0; i < stored.size(); ++i) {
        CHECK(found[i].belief == stored[i].belief);
        CHECK(found[i].code == stored[i].code);
        CHECK(found[i].probability == stored[i].probability);
      }
    }
    // Observing a region after the jump: that posterior is not stored.
    CHECK_FALSE(m.find_after_observations(s, obs_a, found, staged, scratch));
  }

  TEST_CASE("two regions observed in one step: product outcomes and their codes") {
    SUBCASE("two boolean looks at rock0 (0.8 then 0.9): code = o_a + 2 o_b") {
      Model m = rock_model(two_rocks());
      const BeliefId b0 = m.initial_belief(outside);
      std::vector<ObservationOutcome> joint;
      m.after_observations(b0, obs_a | obs_b, joint);
      REQUIRE(joint.size() == 4);
      // P(o_a, o_b) = 0.5 Z_a(o_a | good) Z_b(o_b | good) + 0.5 Z_a(o_a | bad) Z_b(o_b | bad):
      // (0,0): 0.5*0.2*0.1 + 0.5*0.8*0.9 = 0.37; (1,0): 0.5*0.8*0.1 + 0.5*0.2*0.9 = 0.13;
      // (0,1): 0.13; (1,1): 0.37.
      CHECK(outcome(joint, 0).probability == Approx(0.37));
      CHECK(outcome(joint, 1).probability == Approx(0.13));
      CHECK(outcome(joint, 2).probability == Approx(0.13));
      CHECK(outcome(joint, 3).probability == Approx(0.37));
      CHECK(m.belief(outcome(joint, 3).belief).memory == 3);
      CHECK(p_rock(m, outcome(joint, 3).belief, 0) == Approx(36.0 / 37.0));
      // Sequentially (a, then b) the same posteriors: and the same interned ids.
      std::vector<ObservationOutcome> first, second;
      m.after_observations(b0, obs_a, first);
      m.after_observations(outcome(first, 1).belief, obs_b, second);
      CHECK(outcome(second, 1).belief == outcome(joint, 3).belief);
      CHECK(outcome(first, 1).probability * outcome(second, 1).probability ==
            Approx(outcome(joint, 3).probability));
      m.after_observations(outcome(first, 0).belief, obs_b, second);
      CHECK(outcome(second, 1).belief == outcome(joint, 2).belief);  // a bad, b good
    }
    SUBCASE("three outcomes then two: code = o1 + 3 o2") {
      const Environment env = two_rocks();
      Model m(SampleGood{}, env, sabpi::Propositions(SampleGood{}, {"sample", "good"}));
      // Z1(. | e) = (0.1, 0.3, 0.6) where rock0 is good, (0.5, 0.3, 0.2) where bad.
      ObservationModel three{{"low", "mid", "high"},
                             {0.5, 0.1, 0.5, 0.1, 0.3, 0.3, 0.3, 0.3, 0.2, 0.6, 0.2, 0.6}};
      m.add_observation_region("three", box({0, 1}, {0.0, 0.0}, {1.0, 1.0}), three);
      m.add_observation_region("rock1", box({0, 1}, {0.0, 0.0}, {1.0, 1.0}),
                               sabpi::boolean_sensor(env, 1, 0.9));
      const BeliefId b0 = m.initial_belief(outside);
      CHECK(m.pending_observations(at_a, b0) == 3);
      std::vector<ObservationOutcome> out;
      m.after_observations(b0, 3, out);
      REQUIRE(out.size() == 6);
      // P(o1, o2) = sum_e b0(e) Z1(o1|e) Z2(o2|e), Z2(1|e) = 0.9 on e2, e3 and 0.1 on e0, e1:
      // (0,0) 0.15*0.5*0.9 + 0.15*0.1*0.9 + 0.35*0.5*0.1 + 0.35*0.1*0.1 = 0.102
      // (1,0) 0.3 * (0.135 + 0.135 + 0.035 + 0.035) = 0.102
      // (2,0) 0.027 + 0.081 + 0.007 + 0.021 = 0.136
      // (0,1) 0.0075 + 0.0015 + 0.1575 + 0.0315 = 0.198
      // (1,1) 0.3 * (0.015 + 0.015 + 0.315 + 0.315) = 0.198
      // (2,1) 0.003 + 0.009 + 0.063 + 0.189 = 0.264
      const double expected[6] = {0.102, 0.102, 0.136, 0.198, 0.198, 0.264};
      double total = 0;
      for (std::uint32_t code = 0; code < 6; ++code) {
        CHECK(outcome(out, code).probability == Approx(expected[code]));
        total += outcome(out, code).probability;
        CHECK(m.belief(outcome(out, code).belief).memory == 3);
      }
      CHECK(total == Approx(1.0));
      // (2, 1): e3 = 0.35*0.6*0.9 / 0.264 = 0.189 / 0.264.
      CHECK(m.probability(outcome(out, 5).belief, 3) == Approx(0.189 / 0.264));

      SUBCASE("sample_observations uses the same codes") {
        // Given e3: P(code) = Z1(o1|3) Z2(o2|3) = (0.01, 0.03, 0.06, 0.09, 0.27, 0.54).
        const double given_e3[6] = {0.01, 0.03, 0.06, 0.09, 0.27, 0.54};
        sabpi::Rng rng(7);
        std::size_t hits[6] = {};
        const std::size_t n = 20000;
        for (std::size_t i = 0; i < n; ++i) {
          const auto code = m.sample_observations(3, 3, rng);
          REQUIRE(code < 6);
          ++hits[code];
        }
        for (int c = 0; c < 6; ++c) check_frequency(hits[c], n, given_e3[c]);
      }
    }
  }

  TEST_CASE("sampling the environment and the observations") {
    Model m = rock_model(two_rocks());
    const std::size_t n = 20000;
    SUBCASE("sample_environment matches the prior within 4 standard errors") {
      sabpi::Rng rng(11);
      std::size_t hits[4] = {};
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t e = m.sample_environment(rng);
        REQUIRE(e < 4);
        ++hits[e];
      }
      const double prior[4] = {0.15, 0.15, 0.35, 0.35};
      for (int e = 0; e < 4; ++e) check_frequency(hits[e], n, prior[e]);
    }
    SUBCASE("states of prior 0 are never drawn") {
      Model certain = rock_model(two_rocks(0.5, 1.0));
      sabpi::Rng rng(3);
      for (std::size_t i = 0; i < 2000; ++i) CHECK(certain.sample_environment(rng) >= 2);
    }
    SUBCASE("sample_observations matches Z") {
      sabpi::Rng rng(5);
      // Region a (0.8) given e = 0 (rock0 bad): P(code 1) = 0.2; given e = 3: 0.8.
      // Both regions given e = 1 (rock0 good): code = o_a + 2 o_b with P(3) = 0.72,
      // P(1) = 0.8*0.1 = 0.08, P(2) = 0.2*0.9 = 0.18, P(0) = 0.02.
      std::size_t ones_e0 = 0, ones_e3 = 0, joint[4] = {};
      for (std::size_t i = 0; i < n; ++i) {
        ones_e0 += m.sample_observations(obs_a, 0, rng);
        ones_e3 += m.sample_observations(obs_a, 3, rng);
        ++joint[m.sample_observations(obs_a | obs_b, 1, rng)];
      }
      check_frequency(ones_e0, n, 0.2);
      check_frequency(ones_e3, n, 0.8);
      const double p_joint[4] = {0.02, 0.08, 0.18, 0.72};
      for (int c = 0; c < 4; ++c) check_frequency(joint[c], n, p_joint[c]);
      CHECK(m.sample_observations(0, 1, rng) == 0);  // no region: the empty code
    }
    SUBCASE("a perfect sensor's sample is the truth") {
      const Environment env = two_rocks();
      Model p = rock_model(env);
      p.add_observation_region("probe", box({0, 1}, {6.0, 0.0}, {7.0, 1.0}),
                               sabpi::boolean_sensor(env, 1, 1.0));
      sabpi::Rng rng(9);
      for (std::size_t e = 0; e < 4; ++e)
        for (int i = 0; i < 200; ++i) CHECK(p.sample_observations(4, e, rng) == (e >> 1));
    }
  }

  TEST_CASE("task progress: breadth-first distance to acceptance") {
    // Prepared on a fresh model before any belief exists (progress is fixed at interning).
    Model m = rock_model(two_rocks());
    CHECK(m.distance_to_acceptance(0) == 0);  // unprepared: all 0
    SUBCASE("letters of the empty and the sample occupancy") {
      // Letters produced: {} and, by e, {sample} or {sample, good}. q0 accepts in one letter
      // (sample & good); the trap never: distance num_states + 1 = 4.
      m.prepare_progress({0, sample_region});
      CHECK(m.distance_to_acceptance(0) == 1);
      CHECK(m.distance_to_acceptance(1) == 0);
      CHECK(m.distance_to_acceptance(2) == 4);
      const BeliefId b0 = m.initial_belief(outside);
      CHECK(m.progress(b0) == Approx(-1.0));
      std::vector<ObservationOutcome> out;
      m.after_observations(b0, obs_a, out);
      // After 'good' and sampling: 0.8 at distance 0, 0.2 in the trap at 4: -0.8.
      CHECK(m.progress(m.after_letter(outcome(out, 1).belief, sample_region)) == Approx(-0.8));
    }
    SUBCASE("only the empty letter: nothing reaches acceptance") {
      m.prepare_progress({0});
      CHECK(m.distance_to_acceptance(0) == 4);
      CHECK(m.distance_to_acceptance(1) == 0);
    }
  }

  TEST_CASE("validation errors name their field") {
    const double not_a_number = std::numeric_limits<double>::quiet_NaN();
    SUBCASE("the joint prior") {
      CHECK(field_of([] { Environment({0.5, -0.1, 0.6}); }) == "prior[1]");
      CHECK(field_of([&] { Environment({0.5, not_a_number, 0.5}); }) == "prior[1]");
      CHECK(field_of([] { Environment({0.5, 0.6}); }) == "sum(prior)");  // sums to 1.1
      CHECK(field_of([] { Environment({0.5, 0.5 + 2e-9}); }) == "sum(prior)");
      CHECK_NOTHROW(Environment({0.5, 0.5 + 5e-10}));  // within 1e-9
      CHECK(field_of([] { Environment(std::vector<double>{}); }) == "prior");
      CHECK(field_of([] { Environment({0.5, 0.5}, {"only one"}); }) == "names");
      try {
        Environment({0.5, -0.25, 0.75});
        FAIL("no throw");
      } catch (const ValidationError& e) {
        CHECK(e.value() == "-0.25");
        CHECK(std::string(e.what()) == "prior[1] = -0.25: is negative");
      }
      try {
        Environment({0.5, not_a_number, 0.5});
        FAIL("no throw");
      } catch (const ValidationError& e) {
        CHECK(std::string(e.what()).find("is NaN") != std::string::npos);
      }
    }
    SUBCASE("independent booleans") {
      CHECK(field_of([] { Environment::independent_booleans({"a", "b"}, {0.5}); }) == "p_true");
      CHECK(field_of([] {
              Environment::independent_booleans({"a", "b"}, {0.5, 1.5});
            }) == "p_true[1]");
      CHECK(field_of([&] { Environment::independent_booleans({"a"}, {not_a_number}); }) ==
            "p_true[0]");
    }
    SUBCASE("observation models") {
      const Environment env = two_rocks();
      Model m = rock_model(env);
      const auto region = box({0, 1}, {0.0, 0.0}, {1.0, 1.0});
      const std::string where = "observation region 'bad'";
      CHECK(field_of([&] {
              m.add_observation_region("bad", region, ObservationModel{{"x", "y"}, {0.5, 0.5}});
            }) == where + ".z");
      // Column e = 2 sums to 0.5 + 0.4 = 0.9.
      CHECK(field_of([&] {
              m.add_observation_region(
                  "bad", region,
                  ObservationModel{{"x", "y"}, {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.4, 0.5}});
            }) == where + ".column[2]");
      CHECK(field_of([&] {
              m.add_observation_region(
                  "bad", region,
                  ObservationModel{{"x", "y"}, {0.5, 1.5, 0.5, 0.5, 0.5, -0.5, 0.5, 0.5}});
            }) == where + ".Z(0|1)");
      CHECK(field_of([&] {
              m.add_observation_region("bad", region, ObservationModel{{}, {}});
            }) == where + ".outcomes");
      CHECK(m.observation_regions().size() == 2);  // none of the bad ones was added
      CHECK(field_of([&] { sabpi::boolean_sensor(env, 2, 0.8); }) == "sensor.var");
      CHECK(field_of([&] { sabpi::boolean_sensor(env, 0, 1.5); }) == "sensor.accuracy");
      CHECK(field_of([&] { sabpi::indicator_sensor(env, {7}, "x"); }) == "sensor.hits");
      ObservationModel direct{{"x", "y"}, {1, 1, 1, 0.5, 0, 0, 0, 0.5 + 1e-6}};
      CHECK(field_of([&] { direct.validate(4, "Z"); }) == "Z.column[3]");
    }
    SUBCASE("labels and regions") {
      Model m = rock_model(two_rocks());
      CHECK(field_of([&] {
              m.add_labeled_region("x", box({0, 1}, {0.0, 0.0}, {1.0, 1.0}), {"nope"});
            }) == "label");
      // Axis 2 of a 2-D state.
      CHECK(field_of([&] { m.add_labeled_region("far", box({2}, {0.0}, {1.0}), {"sample"}); }) ==
            "labeled region 'far'.axes");
      CHECK(field_of([&] {
              m.add_observation_region("far", box({0, 2}, {0.0, 0.0}, {1.0, 1.0}),
                                       sabpi::boolean_sensor(m.environment(), 0, 0.8));
            }) == "observation region 'far'.axes");
    }
  }

  TEST_CASE("outcome codes: at most 2^31 joint outcomes, else a validation error") {
    // Codes are 31 bits (the tree keeps bit 31 as a flag) and any set of observation regions
    // may be entered on one step: the product of the outcome counts must be <= 2^31. The
    // model has two two-outcome regions (product 4); 29 more make 2^31, the 32nd overflows.
    const Environment env = two_rocks();
    Model m = rock_model(env);
    REQUIRE(m.observation_regions().size() == 2);
    const auto region = box({0, 1}, {5.0, 5.0}, {6.0, 6.0});
    for (int i = 0; i < 29; ++i) {
      std::string name = "s";  // appended: GCC 12 -O3 warns falsely (-Wrestrict) on "s" + string
      name += std::to_string(i);
      CHECK_NOTHROW(m.add_observation_region(name, region, sabpi::boolean_sensor(env, 0, 0.8)));
    }
    CHECK(m.observation_regions().size() == 31);
    CHECK(field_of([&] {
            m.add_observation_region("one too many", region, sabpi::boolean_sensor(env, 0, 0.8));
          }) == "observation regions");
    CHECK(m.observation_regions().size() == 31);
    static_assert(sabpi::max_outcome_codes == std::uint64_t{1} << 31);
  }
}
