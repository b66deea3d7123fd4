// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Fork (the paper's second benchmark, docs/benchmarks.md): a second-order car must reach the exit
/// through one of two passages, each of which may be blocked; it can look at each passage,
/// imperfectly, from an observation region in front of it.

#include <cmath>
#include <numbers>
#include <vector>

#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/belief/propositions.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/integrators.hpp"
#include "sabpi/dynamics/second_order_car.hpp"
#include "sabpi/dynamics/with_obstacles.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/problem/problem.hpp"

namespace sabpi {

/// The task of Fork: no blocked passage before the exit.
inline constexpr const char* fork_task = "!obs U exit";

/// Fork's prior, sensor and car limits. The geometry is fixed (see `fork`).
struct ForkParams {
  /// P(left passage blocked), P(right passage blocked); independent.
  double left_blocked = 0.5;
  double right_blocked = 0.5;
  /// P(the sensor reports the passage's true state), for both observation regions.
  double accuracy = 0.8;
  /// Control box of the car, u = (a, ω): |a| <= 1 m/s^2, |ω| <= 1 rad/s, so that it can turn
  /// with a radius of 0.5 m at 0.5 m/s (the OMPL.app default |ω| <= 0.5 doubles the radius).
  double max_acceleration = 1.0;
  double max_turn_rate = 1.0;
  /// Speed bounds: valid iff -max_speed <= v <= max_speed.
  double max_speed = 1.0;
};

/// Fork's walls, all on y in [3, 7]: x in [0, 2] (left), [3.5, 6.5] (the central block),
/// [8, 10] (right). The passages are the gaps x in [2, 3.5] and [6.5, 8], 1.5 wide.
struct ForkFreeSpace {
  template <class S>
  bool operator()(const S& x) const {
    if (x[1] < 3 || x[1] > 7) return true;
    return (x[0] > 2 && x[0] < 3.5) || (x[0] > 6.5 && x[0] < 8);
  }
};

using ForkCar = Integrated<SecondOrderCar, Rk4>;
using ForkDynamics = WithObstacles<ForkCar, ForkFreeSpace>;

template <class A>
using ForkModel = PoHmm<Eigen::Vector4d, A>;

/// The passage regions (labelled `obs` when blocked): the full length of each gap between the
/// walls, so that every path from below y = 3 to above y = 7 crosses one of them.
inline Region fork_left_passage() {
  return box({0, 1}, {2.0, 3.0}, {3.5, 7.0});
}
inline Region fork_right_passage() {
  return box({0, 1}, {6.5, 3.0}, {8.0, 7.0});
}
/// The exit, behind both passages: the strip y >= 8.5.
inline Region fork_exit() {
  return box({0, 1}, {0.0, 8.5}, {10.0, 10.0});
}
/// The observation regions: discs of radius 1 centred 1.25 below each passage's mouth.
inline Region fork_left_sensor() {
  return ball({0, 1}, {2.75, 1.75}, 1.0);
}
inline Region fork_right_sensor() {
  return ball({0, 1}, {7.25, 1.75}, 1.0);
}

/// \brief Builds Fork for any automaton of `fork_task` over {obs, exit}.
///
/// A second-order car (x, y, θ, v), RK4, starts at (5, 1) facing up (θ = π/2) at rest, in the
/// workspace [0, 10]^2 with the walls of `ForkFreeSpace` as hard obstacles. Hidden state: two
/// independent booleans, bit 0 = left passage blocked, bit 1 = right passage blocked. A
/// passage region is labelled `obs` iff its boolean is true; the exit strip y >= 8.5 is
/// labelled `exit`; the exit is reachable only through a passage. Each observation disc
/// (`fork_left_sensor`, `fork_right_sensor`) reports its passage's boolean with
/// P(correct) = `accuracy`. With the defaults (0.5, 0.5, 0.8) the optimum is 0.65: observe
/// one passage, take it if reported open (0.8), else take the other (0.5); observing both
/// gives the same 0.75 * 0.8 + 0.25 * 0.2 = 0.65; not observing gives 0.5.
template <Automaton A>
Problem<ForkDynamics, ForkModel<A>> fork(A automaton, const ForkParams& params = {}) {
  detail::require(params.max_speed > 0, "fork.max_speed", params.max_speed, "must be > 0");
  detail::require(params.max_acceleration > 0, "fork.max_acceleration", params.max_acceleration,
                  "must be > 0");
  detail::require(params.max_turn_rate > 0, "fork.max_turn_rate", params.max_turn_rate,
                  "must be > 0");
  Environment env = Environment::independent_booleans({"left_blocked", "right_blocked"},
                                                      {params.left_blocked, params.right_blocked});
  ForkModel<A> model(std::move(automaton), env, {"obs", "exit"});
  const Letter obs = model.letter_of({"obs"});
  model.add_labeled_region("left_passage", fork_left_passage(),
                           [=](std::size_t e) { return (e & 1U) ? obs : Letter{0}; });
  model.add_labeled_region("right_passage", fork_right_passage(),
                           [=](std::size_t e) { return (e & 2U) ? obs : Letter{0}; });
  model.add_labeled_region("exit", fork_exit(), {"exit"});
  model.add_observation_region("left_sensor", fork_left_sensor(),
                               boolean_sensor(env, 0, params.accuracy));
  model.add_observation_region("right_sensor", fork_right_sensor(),
                               boolean_sensor(env, 1, params.accuracy));

  SecondOrderCarParams car;
  car.workspace_lower = Eigen::Vector2d(0, 0);
  car.workspace_upper = Eigen::Vector2d(10, 10);
  car.speed_min = -params.max_speed;
  car.speed_max = params.max_speed;
  car.control_lower = Eigen::Vector2d(-params.max_acceleration, -params.max_turn_rate);
  car.control_upper = Eigen::Vector2d(params.max_acceleration, params.max_turn_rate);
  ForkDynamics dynamics(ForkCar(SecondOrderCar(car)), ForkFreeSpace{});
  const double pi = std::numbers::pi;
  return {"fork",
          dynamics,
          std::move(model),
          Eigen::Vector4d(5, 1, pi / 2, 0),
          Eigen::Vector4d(0, 0, -pi, -params.max_speed),
          Eigen::Vector4d(10, 10, pi, params.max_speed)};
}

/// Fork with the minimal DFA of `fork_task`.
inline Problem<ForkDynamics, ForkModel<ExplicitDfa>> fork(const ForkParams& params = {}) {
  return fork(ExplicitDfa::from_ltlf(fork_task), params);
}

}  // namespace sabpi
