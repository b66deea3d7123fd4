// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Fire Detection (the paper's fourth benchmark, docs/fire_detection.md): a quadcopter checks n
/// fire sites with noisy sensors and reports at exit A (left) if some site burns, else at exit B
/// (right). Geometry, numbers and a top view: docs/fire_detection.md.

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/belief/propositions.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/integrators.hpp"
#include "sabpi/dynamics/quadcopter.hpp"
#include "sabpi/dynamics/with_obstacles.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/problem/problem.hpp"

namespace sabpi {

/// The task of Fire Detection (docs/fire_detection.md): never an obstacle, no exit before the right
/// one, and eventually exit A with fire somewhere or exit B with no fire anywhere.
inline constexpr const char* fire_detection_task =
    "G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))";

/// The paper's initial belief b(fire) at its three sites (Section VI, "Fire Detection").
inline constexpr std::array<double, 3> fire_detection_paper_prior{0.35, 0.84, 0.89};

/// Fire Detection's prior, sensors and obstacle kind. The geometry is fixed by the number of
/// sites (see `fire_detection_sites`, `fire_detection_trees`).
struct FireDetectionParams {
  /// P(fire at site i), independently per site; n = size() sites, 1 <= n <= 8, |E| = 2^n.
  std::vector<double> site_prior{fire_detection_paper_prior.begin(),
                                 fire_detection_paper_prior.end()};
  /// P(the "above" sensor, high over a site, reports the truth).
  double above_accuracy = 0.7;
  /// P(the "close" sensor, low next to a site, reports the truth).
  double close_accuracy = 0.9;
  /// true: trees are hard obstacles (states inside are invalid). false: trees are labelled
  /// `obs` regions instead, so flying into one violates `G !obs` but stays a valid state.
  bool hard_trees = true;
};

/// The workspace box [m] (x to the right, y forward, z up), the quadcopter's position limits.
inline constexpr std::array<double, 3> fire_detection_workspace_lower{0.0, 0.0, 0.0};
inline constexpr std::array<double, 3> fire_detection_workspace_upper{10.0, 8.0, 4.0};
/// The start: hovering at (5, 1, 1.5), level, yaw 0, at rest.
inline constexpr std::array<double, 3> fire_detection_start_position{5.0, 1.0, 1.5};
/// Observation geometry [m]: the "above" dome is centred `above_height` over a site, the
/// "close" dome on the ground at the site; both are upper half-balls (cut at their centre's z).
inline constexpr double fire_detection_above_height = 2.5;
inline constexpr double fire_detection_above_radius = 0.8;
inline constexpr double fire_detection_close_radius = 0.8;
/// Trees: vertical cylinders [m].
inline constexpr double fire_detection_tree_radius = 0.35;
inline constexpr double fire_detection_tree_height = 3.0;

/// A tree: the vertical cylinder |(x, y) - (cx, cy)| <= radius, 0 <= z <= height.
struct FireDetectionTree {
  double cx = 0, cy = 0, radius = fire_detection_tree_radius, height = fire_detection_tree_height;

  template <class S>
  bool contains(const S& s) const {
    const double dx = s[0] - cx, dy = s[1] - cy;
    return dx * dx + dy * dy <= radius * radius && s[2] <= height;
  }
};

/// \brief The (x, y) of n fire sites (on the ground, z = 0).
///
/// n <= 4: one row at y = 5, x evenly from 2.5 to 7.5 (x = 5 for n = 1). 5 <= n <= 8: two
/// rows, ceil(n / 2) sites at y = 4.5 and the rest at y = 6.5, x evenly from 2.5 to 7.5.
inline std::vector<Eigen::Vector2d> fire_detection_sites(std::size_t n) {
  detail::require(n >= 1 && n <= 8, "site_prior", n, "needs 1 to 8 sites");
  const std::size_t rows = n <= 4 ? 1 : 2;
  const std::size_t cols = (n + rows - 1) / rows;
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t row = i / cols, col = i % cols;
    const double x =
        cols == 1 ? 5.0 : 2.5 + 5.0 * static_cast<double>(col) / static_cast<double>(cols - 1);
    const double y = rows == 1 ? 5.0 : 4.5 + 2.0 * static_cast<double>(row);
    out.emplace_back(x, y);
  }
  return out;
}

/// \brief The trees for n sites: a screen 1.5 m in front of (lower y than) the first row of
/// sites, one tree midway between each two adjacent columns (none for n = 1).
inline std::vector<FireDetectionTree> fire_detection_trees(std::size_t n) {
  const auto sites = fire_detection_sites(n);
  std::vector<FireDetectionTree> out;
  const double front_y = sites.front().y() - 1.5;
  for (std::size_t i = 0; i + 1 < sites.size() && sites[i + 1].y() == sites.front().y(); ++i)
    out.push_back({0.5 * (sites[i].x() + sites[i + 1].x()), front_y});
  return out;
}

/// The free workspace: outside every hard tree (none when the trees are labels).
struct FireDetectionFreeSpace {
  std::vector<FireDetectionTree> trees;

  template <class S>
  bool operator()(const S& x) const {
    for (const auto& t : trees)
      if (t.contains(x)) return false;
    return true;
  }
};

using FireDetectionRobot = Integrated<Quadcopter, Rk4>;
using FireDetectionDynamics = WithObstacles<FireDetectionRobot, FireDetectionFreeSpace>;

template <class A>
using FireDetectionModel = PoHmm<Quadcopter::State, A>;

/// The quadcopter of Fire Detection: default Luukkonen parameters, position box = workspace.
inline QuadcopterParams fire_detection_quadcopter_params() {
  QuadcopterParams q;
  q.position_lower = Eigen::Vector3d(fire_detection_workspace_lower.data());
  q.position_upper = Eigen::Vector3d(fire_detection_workspace_upper.data());
  return q;
}

/// The control that holds a level quadcopter at rest: thrust m g, no torque.
inline Quadcopter::Control fire_detection_hover_control() {
  const QuadcopterParams q = fire_detection_quadcopter_params();
  return {q.mass * q.gravity, 0.0, 0.0, 0.0};
}

/// A level quadcopter at rest at position p (velocity, attitude and rates 0).
inline Quadcopter::State fire_detection_hover_state(double x, double y, double z) {
  Quadcopter::State s = Quadcopter::State::Zero();
  s.head<3>() << x, y, z;
  return s;
}

/// The exit boxes, strips along the side walls: A = [0, 1] x [0.5, 7.5] x [0, 4] (left),
/// B = [9, 10] x [0.5, 7.5] x [0, 4] (right).
inline Region fire_detection_exit_a() {
  return box({0, 1, 2}, {0.0, 0.5, 0.0}, {1.0, 7.5, 4.0});
}
inline Region fire_detection_exit_b() {
  return box({0, 1, 2}, {9.0, 0.5, 0.0}, {10.0, 7.5, 4.0});
}

/// Site i's "above" region: the upper half of the ball of radius 0.8 centred 2.5 m over it.
inline Region fire_detection_above_region(const Eigen::Vector2d& site) {
  return half_ball({0, 1, 2}, {site.x(), site.y(), fire_detection_above_height},
                   fire_detection_above_radius, 2);
}
/// Site i's "close" region: the dome of radius 0.8 over the site on the ground.
inline Region fire_detection_close_region(const Eigen::Vector2d& site) {
  return half_ball({0, 1, 2}, {site.x(), site.y(), 0.0}, fire_detection_close_radius, 2);
}

/// \brief Builds Fire Detection for any automaton of `fire_detection_task` over
/// {obs, a, b, fire}.
///
/// The 12-state `Quadcopter` (RK4) flies in [0, 10] x [0, 8] x [0, 4] m from a hover at
/// (5, 1, 1.5). Hidden state e: bit i set iff site i burns (`independent_booleans`, variable
/// `"fire<i>"`). Labeled regions, in this order: exit A (`a`, plus `fire` iff e != 0), exit B
/// (`b`, plus `fire` iff e != 0), then, only when `hard_trees` is false, one `obs` cylinder
/// per tree. Observation regions, in this order per site i: `"above<i>"` (`boolean_sensor`
/// of `fire<i>`, `above_accuracy`), then `"close<i>"` (`close_accuracy`). Hard trees make their
/// states invalid.
template <Automaton A>
Problem<FireDetectionDynamics, FireDetectionModel<A>> fire_detection(
    A automaton, const FireDetectionParams& params = {}) {
  const std::size_t n = params.site_prior.size();
  const auto sites = fire_detection_sites(n);  // throws unless 1 <= n <= 8
  const auto trees = fire_detection_trees(n);
  std::vector<std::string> vars;
  for (std::size_t i = 0; i < n; ++i) vars.push_back("fire" + std::to_string(i));
  Environment env = Environment::independent_booleans(vars, params.site_prior);
  FireDetectionModel<A> model(std::move(automaton), env, {"obs", "a", "b", "fire"});

  const Letter a = model.letter_of({"a"}), b = model.letter_of({"b"});
  const Letter fire = model.letter_of({"fire"});
  model.add_labeled_region("exit_a", fire_detection_exit_a(),
                           [=](std::size_t e) { return e != 0 ? a | fire : a; });
  model.add_labeled_region("exit_b", fire_detection_exit_b(),
                           [=](std::size_t e) { return e != 0 ? b | fire : b; });
  if (!params.hard_trees) {
    for (std::size_t t = 0; t < trees.size(); ++t)
      model.add_labeled_region(
          "tree" + std::to_string(t),
          Region(ball({0, 1}, {trees[t].cx, trees[t].cy}, trees[t].radius)) &
              Region(box({2}, {fire_detection_workspace_lower[2]}, {trees[t].height})),
          {"obs"});
  }
  for (std::size_t i = 0; i < n; ++i) {
    model.add_observation_region("above" + std::to_string(i), fire_detection_above_region(sites[i]),
                                 boolean_sensor(env, i, params.above_accuracy));
    model.add_observation_region("close" + std::to_string(i), fire_detection_close_region(sites[i]),
                                 boolean_sensor(env, i, params.close_accuracy));
  }

  FireDetectionDynamics dynamics(
      FireDetectionRobot(Quadcopter(fire_detection_quadcopter_params())),
      FireDetectionFreeSpace{params.hard_trees ? trees : std::vector<FireDetectionTree>{}});

  // The RRT's random targets: the whole workspace, moderate velocities; attitude and rates
  // do not enter the default metric but are kept near level for any metric that weighs them.
  Quadcopter::State lo, hi;
  lo << Eigen::Vector3d(fire_detection_workspace_lower.data()), Eigen::Vector3d::Constant(-1.0),
      -0.2, -0.2, -std::numbers::pi, Eigen::Vector3d::Constant(-0.5);
  hi << Eigen::Vector3d(fire_detection_workspace_upper.data()), Eigen::Vector3d::Constant(1.0), 0.2,
      0.2, std::numbers::pi, Eigen::Vector3d::Constant(0.5);
  const auto& p0 = fire_detection_start_position;
  return {"fire-detection",
          std::move(dynamics),
          std::move(model),
          fire_detection_hover_state(p0[0], p0[1], p0[2]),
          lo,
          hi};
}

/// Fire Detection with the minimal DFA of `fire_detection_task`.
inline Problem<FireDetectionDynamics, FireDetectionModel<ExplicitDfa>> fire_detection(
    const FireDetectionParams& params = {}) {
  return fire_detection(ExplicitDfa::from_ltlf(fire_detection_task), params);
}

}  // namespace sabpi
