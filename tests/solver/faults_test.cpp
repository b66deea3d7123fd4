// SPDX-License-Identifier: MIT
// Faults at run time: dynamics that return NaN are discarded and counted, the solve goes on.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "door_key_automaton.hpp"
#include "sabpi/benchmarks/door_key.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

// Door-Key's robot, but every step that would end left of x = 0.5 returns NaN.
struct FaultyRobot : sabpi::DoorKeyDynamics {
  explicit FaultyRobot(const sabpi::DoorKeyDynamics& d) : sabpi::DoorKeyDynamics(d) {}
  State step(const State& x, const Control& u, double dt) const {
    State next = sabpi::DoorKeyDynamics::step(x, u, dt);
    if (next[0] < 0.5) next[0] = std::numeric_limits<double>::quiet_NaN();
    return next;
  }
};

}  // namespace

TEST_SUITE("solver") {
  TEST_CASE("non-finite dynamics are discarded and counted; planning goes on") {
    auto base = sabpi::door_key(sabpi::test::DoorKeyAutomaton{});
    sabpi::Problem<FaultyRobot, decltype(base.model)> problem{
        "faulty",   FaultyRobot(base.dynamics), base.model,
        base.start, base.sample_lower,          base.sample_upper};
    sabpi::SaBPI<FaultyRobot, decltype(base.model)> solver(problem, {.seed = 1});
    const auto r = solver.solve({.iterations = 100});
    CHECK(r.statistics.non_finite > 0);
    CHECK(r.statistics.expansions > 0);
    for (sabpi::NodeId n = 0; n < solver.tree().num_nodes(); ++n)
      CHECK_MESSAGE(solver.tree().node(n).data.x.allFinite(), "node ", n);
  }
}
