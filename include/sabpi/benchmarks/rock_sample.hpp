// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Continuous Rock-Sample (the paper's third benchmark, docs/benchmarks.md): a rover with a fuel
/// tank must sample one rock, and wants it to be a good one; it can judge each rock, imperfectly,
/// from within a radius around it.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/belief/propositions.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/dynamics/fuel_car.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/integrators.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/problem/problem.hpp"

namespace sabpi {

/// The task of Rock-Sample: fuel throughout, and no sample until a good one.
inline constexpr const char* rock_sample_task = "G fuel & (!sample U (sample & good))";

/// The paper's two priors P(rock i good) (its Fig. "C-Rock Sample with two initial beliefs").
inline const std::vector<double> rock_sample_paper_prior_a{0.5, 0.6, 0.7};
inline const std::vector<double> rock_sample_paper_prior_b{0.2, 0.4, 0.9};

/// Rock-Sample's prior, sensor, fuel and car limits.
struct RockSampleParams {
  /// P(rock i good), independent; one entry per rock. The paper's default,
  /// `rock_sample_paper_prior_a`.
  std::vector<double> good_prior = rock_sample_paper_prior_a;
  /// The rock centres (x, y), one per entry of `good_prior`. The defaults are pairwise 5 to
  /// 5.4 apart, so the observation discs (radius 2) are disjoint, and 5.4 to 9.9 from the
  /// start (1, 1).
  std::vector<std::array<double, 2>> rocks{{3.0, 7.0}, {6.0, 3.0}, {8.0, 8.0}};
  /// P(the sensor reports the rock's true quality) in its observation disc.
  double accuracy = 0.8;
  /// Radius of each rock's sample region (labelled `sample`) and observation disc.
  double sample_radius = 0.5;
  double sensor_radius = 2.0;
  /// Fuel at the start, in tanks: half a tank. FuelCar's default burn, 0.01 tank/s +
  /// 0.02 tank/m, is 0.03 tank/m at 1 m/s and 0.034 tank/m at 0.7 m/s, so 0.5 tank drives at
  /// most 16.7 m (14.6 m at 0.7 m/s). Driving to two rocks (start -> rock 1 -> rock 2, centre
  /// to centre) is 10.8 m, to all three (-> rock 0) 15.9 m: about two rocks can be visited
  /// before the tank runs dry. Looking needs less (entering a disc of radius 2), so a good
  /// driver can look at all three and sample one; docs/benchmarks.md has measured values.
  double initial_fuel = 0.5;
  /// Car limits, as in Fork: |a| <= 1 m/s^2, |ω| <= 1 rad/s, |v| <= 1 m/s.
  double max_acceleration = 1.0;
  double max_turn_rate = 1.0;
  double max_speed = 1.0;
  /// How much the Explore step prefers nodes that spent less fuel: the metric's weight of the
  /// fuel difference (`FuelCarParams::fuel_weight`, metres per tank), with every sampled state
  /// at a full `initial_fuel`. The node nearest a sample is then the one that is near it and
  /// got there cheaply: 0.1 tank spent weighs as 1 m of distance at the default 10. The task
  /// needs fuel-efficient paths (the optimal policy's longest branch uses about 0.41 of the
  /// 0.5 tank), and the nearest node alone prefers none (docs/semantics.md, "Resources").
  /// 0 ignores fuel (then sampled over [0, initial_fuel], as it no longer matters).
  double fuel_weight = 10.0;
};

using RockSampleDynamics = Integrated<FuelCar, Rk4>;

template <class A>
using RockSampleModel = PoHmm<FuelCar::State, A>;

/// The fuel region: fuel >= 0 (state coordinate 4), labelled `fuel` wherever it holds.
inline Region rock_sample_fuel_region() {
  return halfspace(4, 0.0);
}

/// \brief Builds Rock-Sample for any automaton of `rock_sample_task` over {fuel, sample, good}.
///
/// A `FuelCar` (x, y, θ, v, fuel), RK4, FuelCar's default burn rates, metric weight
/// `fuel_weight` on fuel (sampled at `initial_fuel` when positive), starts at (1, 1) facing
/// (1, 1) (θ = π/4) at rest with `initial_fuel`, in the obstacle-free workspace [0, 10]^2.
/// Hidden state: one boolean per rock, bit i = rock i good (|E| = 2^n). Rock i's sample
/// region, a disc of `sample_radius` around `params.rocks[i]`, is labelled
/// `sample`, plus `good` iff bit i is set; its observation disc (`sensor_radius`, same centre)
/// reports bit i with P(correct) = `accuracy` on first entry. The sample disc lies inside the
/// observation disc, so the rover always looks before it samples.
///
/// `G fuel` is not a real constraint of the traces the solver produces: the FuelCar is
/// invalid below fuel 0, so propagation stops at the last state with fuel >= 0 and every
/// produced trace holds `fuel` throughout. Running out of fuel simply ends the trajectory;
/// the fuel limit acts through validity, and `fuel` stays in the task as in the paper.
template <Automaton A>
Problem<RockSampleDynamics, RockSampleModel<A>> rock_sample(A automaton,
                                                            const RockSampleParams& params = {}) {
  const std::size_t rocks = params.good_prior.size();
  detail::require(rocks >= 1, "rock_sample.good_prior", rocks, "needs at least one rock");
  detail::require(params.rocks.size() == rocks, "rock_sample.rocks", params.rocks.size(),
                  "needs one centre per entry of good_prior (" + std::to_string(rocks) + ")");
  detail::require(params.sample_radius > 0 && params.sample_radius < params.sensor_radius,
                  "rock_sample.sample_radius", params.sample_radius,
                  "must be > 0 and below sensor_radius");
  detail::require(params.initial_fuel > 0 && params.initial_fuel <= 1, "rock_sample.initial_fuel",
                  params.initial_fuel, "must lie in (0, 1] (the tank holds 1)");
  detail::require(params.max_speed > 0, "rock_sample.max_speed", params.max_speed, "must be > 0");
  detail::require(params.max_acceleration > 0, "rock_sample.max_acceleration",
                  params.max_acceleration, "must be > 0");
  detail::require(params.max_turn_rate > 0, "rock_sample.max_turn_rate", params.max_turn_rate,
                  "must be > 0");
  detail::require(std::isfinite(params.fuel_weight) && params.fuel_weight >= 0,
                  "rock_sample.fuel_weight", params.fuel_weight, "must be finite and >= 0");
  std::vector<std::string> variables;
  for (std::size_t i = 0; i < rocks; ++i) variables.push_back("good" + std::to_string(i));
  Environment env = Environment::independent_booleans(variables, params.good_prior);
  RockSampleModel<A> model(std::move(automaton), env, {"fuel", "sample", "good"});
  model.add_labeled_region("fuel", rock_sample_fuel_region(), {"fuel"});
  const Letter sample = model.letter_of({"sample"});
  const Letter sample_good = model.letter_of({"sample", "good"});
  for (std::size_t i = 0; i < rocks; ++i) {
    const auto& c = params.rocks[i];
    const std::string name = "rock" + std::to_string(i);
    model.add_labeled_region(name, ball({0, 1}, {c[0], c[1]}, params.sample_radius),
                             [=](std::size_t e) { return ((e >> i) & 1U) ? sample_good : sample; });
    model.add_observation_region(name + "_sensor", ball({0, 1}, {c[0], c[1]}, params.sensor_radius),
                                 boolean_sensor(env, i, params.accuracy));
  }

  FuelCarParams robot;
  robot.car.workspace_lower = Eigen::Vector2d(0, 0);
  robot.car.workspace_upper = Eigen::Vector2d(10, 10);
  robot.car.speed_min = -params.max_speed;
  robot.car.speed_max = params.max_speed;
  robot.car.control_lower = Eigen::Vector2d(-params.max_acceleration, -params.max_turn_rate);
  robot.car.control_upper = Eigen::Vector2d(params.max_acceleration, params.max_turn_rate);
  robot.fuel_weight = params.fuel_weight;
  const double pi = std::numbers::pi;
  FuelCar::State start, lower, upper;
  start << 1, 1, pi / 4, 0, params.initial_fuel;
  // Sampled fuel: the full tank, so that a weighted metric prefers the node that spent least.
  lower << 0, 0, -pi, -params.max_speed, params.fuel_weight > 0 ? params.initial_fuel : 0.0;
  upper << 10, 10, pi, params.max_speed, params.initial_fuel;
  return {"rock-sample", RockSampleDynamics(FuelCar(robot)), std::move(model), start, lower, upper};
}

/// Rock-Sample with the minimal DFA of `rock_sample_task`.
inline Problem<RockSampleDynamics, RockSampleModel<ExplicitDfa>> rock_sample(
    const RockSampleParams& params = {}) {
  return rock_sample(ExplicitDfa::from_ltlf(rock_sample_task), params);
}

}  // namespace sabpi
