// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Door-Key (the paper's first benchmark, docs/benchmarks.md): find the correct key among several
/// key regions, then go through the door. Observations are perfect, so the optimum is 1.

#include <cstddef>
#include <string>
#include <vector>

#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/belief/propositions.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/single_integrator.hpp"
#include "sabpi/dynamics/with_obstacles.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/problem/problem.hpp"

namespace sabpi {

/// The task of Door-Key: no door before the correct key, and eventually the door.
inline constexpr const char* door_key_task = "(!door U correctkey) & F door";

/// Door-Key's geometry and prior (workspace [0, 10]^2, units of length).
struct DoorKeyParams {
  /// P(key i is the correct one); one entry per key region, summing to 1.
  std::vector<double> key_prior{1.0 / 3, 1.0 / 3, 1.0 / 3};
};

/// The free workspace: inside [0, 10]^2 and outside the central wall [3, 7] x [3, 5].
struct DoorKeyFreeSpace {
  template <class S>
  bool operator()(const S& x) const {
    return !(x[0] >= 3 && x[0] <= 7 && x[1] >= 3 && x[1] <= 5);
  }
};

using DoorKeyDynamics = WithObstacles<Integrated<SingleIntegrator<2>>, DoorKeyFreeSpace>;

template <class A>
using DoorKeyModel = PoHmm<Eigen::Vector2d, A>;

/// The key regions: 1 x 1 boxes along the top edge, spread evenly.
inline std::vector<Region> door_key_key_regions(std::size_t keys) {
  std::vector<Region> out;
  for (std::size_t i = 0; i < keys; ++i) {
    const double x0 = keys == 1 ? 4.5 : 1.0 + 7.0 * static_cast<double>(i) / (keys - 1);
    out.emplace_back(box({0, 1}, {x0, 8.0}, {x0 + 1.0, 9.0}));
  }
  return out;
}

/// \brief Builds Door-Key for any automaton of `door_key_task` over {door, correctkey}.
///
/// A 2-D single integrator (|u_i| <= 1) starts at (1, 1); key regions are 1 x 1 boxes at
/// y in [8, 9]; the door is [8, 9] x [1, 2]; a wall [3, 7] x [3, 5] is a hard obstacle.
/// Environment state e = index of the correct key; key region i is labelled `correctkey`
/// iff e = i, and observing it (on first entry) tells perfectly whether it is.
template <Automaton A>
Problem<DoorKeyDynamics, DoorKeyModel<A>> door_key(A automaton, const DoorKeyParams& params = {}) {
  const std::size_t keys = params.key_prior.size();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < keys; ++i) names.push_back("key" + std::to_string(i));
  Environment env(params.key_prior, names);
  DoorKeyModel<A> model(std::move(automaton), env, {"door", "correctkey"});
  const auto key_regions = door_key_key_regions(keys);
  const Letter correct = model.letter_of({"correctkey"});
  for (std::size_t i = 0; i < keys; ++i) {
    model.add_labeled_region("key" + std::to_string(i), key_regions[i],
                             [=](std::size_t e) { return e == i ? correct : Letter{0}; });
    model.add_observation_region("key" + std::to_string(i), key_regions[i],
                                 indicator_sensor(env, {i}, "correctkey"));
  }
  model.add_labeled_region("door", box({0, 1}, {8.0, 1.0}, {9.0, 2.0}), {"door"});

  SingleIntegratorParams<2> robot;
  robot.position_lower = Eigen::Vector2d(0, 0);
  robot.position_upper = Eigen::Vector2d(10, 10);
  DoorKeyDynamics dynamics(Integrated<SingleIntegrator<2>>(SingleIntegrator<2>(robot)),
                           DoorKeyFreeSpace{});
  return {"door-key",
          dynamics,
          std::move(model),
          Eigen::Vector2d(1, 1),
          Eigen::Vector2d(0, 0),
          Eigen::Vector2d(10, 10)};
}

/// Door-Key with the minimal DFA of `door_key_task`.
inline Problem<DoorKeyDynamics, DoorKeyModel<ExplicitDfa>> door_key(
    const DoorKeyParams& params = {}) {
  return door_key(ExplicitDfa::from_ltlf(door_key_task), params);
}

}  // namespace sabpi
