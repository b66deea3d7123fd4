// SPDX-License-Identifier: MIT
// Monte-Carlo evaluation of a hand-built policy whose exact value is known: a 1-D robot
// looks at a door (open with prior 0.3, perfect sensor) and goes through only if it is open,
// so it succeeds with probability 0.3 exactly. Broken variants must show up as mismatches.
#include <sabpi/belief/environment.hpp>
#include <sabpi/belief/po_hmm.hpp>
#include <sabpi/belief/propositions.hpp>
#include <sabpi/dynamics/integrated.hpp>
#include <sabpi/dynamics/integrators.hpp>
#include <sabpi/dynamics/single_integrator.hpp>
#include <sabpi/evaluation/monte_carlo.hpp>
#include <sabpi/geometry/region.hpp>
#include <sabpi/policy/policy.hpp>
#include <sabpi/random/rng.hpp>

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stop_token>

namespace {

using doctest::Approx;
using sabpi::AutomatonState;
using sabpi::Letter;

/// F goal over {goal = bit 0}: 0 waits, 1 accepts.
struct EventuallyGoal {
  AutomatonState initial() const { return 0; }
  AutomatonState next(AutomatonState q, Letter l) const { return (q == 1 || (l & 1U)) ? 1 : 0; }
  bool is_accepting(AutomatonState q) const { return q == 1; }
  bool is_trap(AutomatonState) const { return false; }
  std::size_t num_states() const { return 2; }
};

// Euler on xdot = u with u = +-1 and dt = 0.25: every state is a multiple of 0.25, exact in
// binary, so each guard falls on a known step.
using Robot = sabpi::Integrated<sabpi::SingleIntegrator<1>, sabpi::Euler>;
using State = Robot::State;
using Control = Robot::Control;
using Model = sabpi::PoHmm<State, EventuallyGoal>;
using PolicyT = sabpi::Policy<State, Control>;
constexpr double dt = 0.25;
constexpr double p_open = 0.3;

/// The door is e = 1 (open, prior 0.3). Observation region [1, 2] senses it perfectly (outcome
/// 1 = open); the goal region [3, 4] is labelled `goal` only when the door is open.
Model door_model() {
  const auto env = sabpi::Environment::independent_booleans({"open"}, {p_open});
  Model m(EventuallyGoal{}, env, sabpi::Propositions(EventuallyGoal{}, {"goal"}));
  const Letter goal = m.letter_of({"goal"});
  m.add_labeled_region("goal", sabpi::box({0}, {3.0}, {4.0}),
                       [=](std::size_t e) { return e == 1 ? goal : Letter{0}; });
  m.add_observation_region("door", sabpi::box({0}, {1.0}, {2.0}),
                           sabpi::boolean_sensor(env, 0, 1.0));
  return m;
}

State at(double x) {
  return State::Constant(x);
}
Control speed(double u) {
  return Control::Constant(u);
}

PolicyT::Node stop_node(State x, double probability, double accepted, bool observed,
                        std::uint32_t outcome) {
  PolicyT::Node n;
  n.x = x;
  n.probability = probability;
  n.accepted = accepted;
  n.observed = observed;
  n.outcome = outcome;
  n.acts = false;
  n.u = speed(0);
  return n;
}

/// Node 0 at x = 0: u = +1 for 4 steps, to x = 1 where the door is observed.
/// Node 1 (open, P 0.3): u = +1 for 8 steps, to x = 3, the goal's edge (a letter guard).
/// Node 2 (closed, P 0.7): stop, nothing accepted. Node 3 (after node 1): stop, accepted.
/// V = 0.3 * 1 + 0.7 * 0 = 0.3.
PolicyT door_policy(std::uint32_t open_steps = 8) {
  PolicyT p(at(0), dt);
  auto& nodes = p.nodes();
  PolicyT::Node root = stop_node(at(0), 1.0, 0.0, false, 0);
  root.acts = true;
  root.u = speed(1);
  root.steps = 4;
  root.first_child = 1;
  root.num_children = 2;
  PolicyT::Node open = stop_node(at(1), p_open, 0.0, true, 1);
  open.acts = true;
  open.u = speed(1);
  open.steps = open_steps;
  open.first_child = 3;
  open.num_children = 1;
  nodes.push_back(root);
  nodes.push_back(open);
  nodes.push_back(stop_node(at(1), 1 - p_open, 0.0, true, 0));
  nodes.push_back(stop_node(at(3), 1.0, 1.0, false, 0));
  return p;
}

/// |rate - p| within 4 standard errors of a proportion over n runs.
bool within_4_se(double rate, double p, std::size_t n) {
  return std::abs(rate - p) <= 4 * std::sqrt(p * (1 - p) / static_cast<double>(n));
}

}  // namespace

TEST_SUITE("evaluation") {
  TEST_CASE("the door policy: exact value 0.3 and Monte-Carlo agrees") {
    const Robot robot;
    const Model model = door_model();
    const PolicyT policy = door_policy();
    REQUIRE(policy.size() == 4);
    CHECK(policy.value() == Approx(0.3));
    CHECK(policy.value_of(1) == Approx(1.0));
    CHECK(policy.value_of(2) == 0.0);
    CHECK(policy.num_branch_points() == 1);

    // The model agrees with the hand-made policy's branch probabilities and accepted mass.
    Model planning = door_model();
    const auto b0 = planning.initial_belief(at(0));
    CHECK(planning.pending_observations(at(1), b0) == 1);
    std::vector<sabpi::ObservationOutcome> out;
    planning.after_observations(b0, 1, out);
    REQUIRE(out.size() == 2);
    CHECK(out[1].code == 1);
    CHECK(out[1].probability == Approx(p_open));
    const auto in_goal = planning.after_letter(out[1].belief, planning.occupancy(at(3)));
    CHECK(planning.accepted_mass(in_goal) == 1.0);
    CHECK(planning.accepted_mass(planning.after_letter(out[0].belief, 1)) == 0.0);

    const std::size_t runs = 20000;
    const auto result = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(42));
    CHECK(result.runs == runs);
    CHECK(result.mismatches == 0);
    CHECK(within_4_se(result.success_rate, 0.3, runs));
    CHECK(result.success_rate ==
          Approx(static_cast<double>(result.successes) / static_cast<double>(runs)));
    CHECK(result.standard_error ==
          Approx(std::sqrt(result.success_rate * (1 - result.success_rate) / runs)));
    SUBCASE("the same seed gives the same result, another seed another sample") {
      const auto again = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(42));
      CHECK(again.successes == result.successes);
      const auto other = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(43));
      CHECK(within_4_se(other.success_rate, 0.3, runs));
      CHECK(other.mismatches == 0);
    }
    SUBCASE("a stop request ends the evaluation before its next run") {
      std::stop_source stop;
      stop.request_stop();
      const auto none =
          sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(42), stop.get_token());
      CHECK(none.runs == 0);
      CHECK(none.successes == 0);
      CHECK(none.success_rate == 0.0);
      // Not requested: the same runs as without a token.
      const std::stop_source idle;
      const auto all =
          sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(42), idle.get_token());
      CHECK(all.runs == runs);
      CHECK(all.successes == result.successes);
    }
    SUBCASE("no runs") {
      const auto none = sabpi::evaluate_policy(robot, model, policy, 0, sabpi::Rng(1));
      CHECK(none.successes == 0);
      CHECK(none.success_rate == 0.0);
    }
  }

  TEST_CASE("broken policies are caught as mismatches") {
    const Robot robot;
    const Model model = door_model();
    const std::size_t runs = 20000;
    SUBCASE("the open branch drives on past the goal guard") {
      // 12 steps: the goal is entered at step 8 (x = 3), which must end the control, yet it
      // goes on to x = 4. Every open run (P 0.3) is a mismatch; closed runs fail honestly.
      const PolicyT policy = door_policy(12);
      CHECK(policy.value() == Approx(0.3));  // the tree itself does not know
      const auto r = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(7));
      CHECK(r.mismatches > 0);
      CHECK(within_4_se(static_cast<double>(r.mismatches) / runs, 0.3, runs));
      CHECK(r.successes == 0);
    }
    SUBCASE("the first control drives through the observation region") {
      PolicyT policy = door_policy();
      policy.nodes()[0].steps = 6;  // observed at step 4 (x = 1), still moving at step 5
      const auto r = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(7));
      CHECK(r.mismatches == runs);
      CHECK(r.successes == 0);
    }
    SUBCASE("the open branch stops short: a control that ends before its guard") {
      // 7 steps end at x = 2.75, no guard, but the only child expects nothing observed and
      // is reached; the robot then stops outside the goal: a failure, not a mismatch.
      const PolicyT policy = door_policy(7);
      const auto r = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(7));
      CHECK(r.mismatches == 0);
      CHECK(r.successes == 0);
    }
    SUBCASE("a missing branch") {
      PolicyT policy = door_policy();
      policy.nodes()[0].num_children = 1;  // only the 'open' child: 'closed' has no branch
      const auto r = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(7));
      CHECK(within_4_se(static_cast<double>(r.mismatches) / runs, 0.7, runs));
      CHECK(within_4_se(r.success_rate, 0.3, runs));
    }
    SUBCASE("a control that leaves the valid box") {
      // The closed branch backs off at u = -1 for 50 steps: x = 1 - 0.25 k is valid down to
      // -10 (k = 44) and invalid at k = 45.
      PolicyT policy = door_policy();
      auto& closed = policy.nodes()[2];
      closed.acts = true;
      closed.u = speed(-1);
      closed.steps = 50;
      closed.first_child = 4;
      closed.num_children = 1;
      policy.nodes().push_back(stop_node(at(-11.5), 1.0, 0.0, false, 0));
      const auto r = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(7));
      CHECK(within_4_se(static_cast<double>(r.mismatches) / runs, 0.7, runs));
      CHECK(r.mismatches + r.successes == runs);
      SUBCASE("44 steps stay valid") {
        policy.nodes()[2].steps = 44;
        const auto ok = sabpi::evaluate_policy(robot, model, policy, runs, sabpi::Rng(7));
        CHECK(ok.mismatches == 0);
        CHECK(within_4_se(ok.success_rate, 0.3, runs));
      }
    }
  }
}
