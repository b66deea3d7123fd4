// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Gaps: the smallest observe-then-choose problem. A wall with n gaps, some of them blocked;
/// a sensor off the route tells, perhaps noisily, which one is open. Its optimum has a closed
/// form (`gaps_optimum`), which makes it the yardstick for whether a solver converges.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/belief/propositions.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/dynamics/integrated.hpp"
#include "sabpi/dynamics/single_integrator.hpp"
#include "sabpi/dynamics/with_obstacles.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/problem/problem.hpp"

namespace sabpi {

/// The task of Gaps: never through a blocked gap, until the goal strip.
inline constexpr const char* gaps_task = "!blocked U goal";

/// How the hidden open gap is sensed.
enum class GapsSensor {
  /// One sensor with one outcome per gap: it names the open gap, correctly with probability
  /// `accuracy`, else one of the others uniformly.
  which_gap,
  /// One boolean sensor per gap ("is gap i open?"), each right with probability `accuracy`,
  /// all in the same disc: the robot enters every one of them on the same step.
  per_gap,
};

/// Gaps' prior and sensor. The geometry is fixed (see `gaps`).
struct GapsParams {
  /// P(gap i is the open one): one entry per gap (2 to 8 gaps), summing to 1.
  std::vector<double> open_prior{0.5, 0.25, 0.25};
  double accuracy = 1.0;
  GapsSensor sensor = GapsSensor::which_gap;
};

/// The wall's band and the gaps: n gaps of width 1.2 centred at x = 10 (i + 0.5) / n.
struct GapsFreeSpace {
  std::size_t gaps = 3;
  template <class S>
  bool operator()(const S& x) const {
    if (x[1] < 4.5 || x[1] > 5.5) return true;
    for (std::size_t i = 0; i < gaps; ++i)
      if (std::abs(x[0] - gap_centre(i)) < 0.6) return true;
    return false;
  }
  double gap_centre(std::size_t i) const {
    return 10.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(gaps);
  }
};

using GapsDynamics = WithObstacles<Integrated<SingleIntegrator<2>>, GapsFreeSpace>;
template <class A>
using GapsModel = PoHmm<Eigen::Vector2d, A>;

namespace detail {
inline void check_gaps_params(const GapsParams& p) {
  require(p.open_prior.size() >= 2 && p.open_prior.size() <= 8, "gaps.open_prior",
          p.open_prior.size(), "needs 2 to 8 entries (one per gap)");
  require(p.accuracy >= 0 && p.accuracy <= 1, "gaps.accuracy", p.accuracy, "must lie in [0, 1]");
}

/// Z(o | e) of the sensor for gap i of `gaps_sensor_models`.
inline std::vector<ObservationModel> gaps_sensor_models(const GapsParams& p) {
  const std::size_t n = p.open_prior.size();
  std::vector<ObservationModel> out;
  if (p.sensor == GapsSensor::which_gap) {
    ObservationModel m;
    for (std::size_t o = 0; o < n; ++o) m.outcome_names.push_back("open" + std::to_string(o));
    m.z.assign(n * n, (1 - p.accuracy) / static_cast<double>(n - 1));
    for (std::size_t e = 0; e < n; ++e) m.z[e * n + e] = p.accuracy;
    out.push_back(std::move(m));
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      ObservationModel m{
          {"gap" + std::to_string(i) + "_blocked", "gap" + std::to_string(i) + "_open"},
          std::vector<double>(2 * n)};
      for (std::size_t e = 0; e < n; ++e) {
        m.z[1 * n + e] = e == i ? p.accuracy : 1 - p.accuracy;
        m.z[0 * n + e] = e == i ? 1 - p.accuracy : p.accuracy;
      }
      out.push_back(std::move(m));
    }
  }
  return out;
}
}  // namespace detail

/// \brief The optimum of `gaps(params)`, in closed form.
///
/// Passing a gap is the only way to the goal, and entering a blocked one fails for good, so a
/// policy observes (the sensor fires once, on entry; observing costs nothing but the detour)
/// and then commits to one gap. The best it can do is sum over joint outcomes o of
/// max_i P(o, gap i open), which is never below the blind max_i P(gap i open).
inline double gaps_optimum(const GapsParams& params) {
  detail::check_gaps_params(params);
  const std::size_t n = params.open_prior.size();
  const auto sensors = detail::gaps_sensor_models(params);
  std::size_t joint = 1;
  for (const auto& s : sensors) joint *= s.num_outcomes();
  double value = 0;
  for (std::size_t code = 0; code < joint; ++code) {
    double best = 0;
    for (std::size_t e = 0; e < n; ++e) {
      double p = params.open_prior[e];
      std::size_t rest = code;
      for (const auto& s : sensors) {
        p *= s(rest % s.num_outcomes(), e, n);
        rest /= s.num_outcomes();
      }
      best = std::max(best, p);
    }
    value += best;
  }
  return value;
}

/// \brief Builds Gaps for any automaton of `gaps_task` over {blocked, goal}.
///
/// A 2-D single integrator (|u_i| <= 1) starts at (5, 1) in [0, 10]^2. A wall fills the band
/// y in [4.5, 5.5] but for n gaps of width 1.2 (`GapsFreeSpace`); the environment state e is
/// the index of the open gap, and every other gap's region (the gap itself) is labelled
/// `blocked`. The goal is the strip y >= 8.5. The sensor disc (radius 0.7, centre (9.2, 1.2))
/// lies off every straight route from the start to a gap.
template <Automaton A>
Problem<GapsDynamics, GapsModel<A>> gaps(A automaton, const GapsParams& params = {}) {
  detail::check_gaps_params(params);
  const std::size_t n = params.open_prior.size();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back("gap" + std::to_string(i) + "_open");
  Environment env(params.open_prior, names);
  GapsModel<A> model(std::move(automaton), env, {"blocked", "goal"});
  const Letter blocked = model.letter_of({"blocked"});
  const GapsFreeSpace free{n};
  for (std::size_t i = 0; i < n; ++i) {
    const double c = free.gap_centre(i);
    model.add_labeled_region("gap" + std::to_string(i), box({0, 1}, {c - 0.6, 4.5}, {c + 0.6, 5.5}),
                             [=](std::size_t e) { return e == i ? Letter{0} : blocked; });
  }
  model.add_labeled_region("goal", box({0, 1}, {0.0, 8.5}, {10.0, 10.0}), {"goal"});
  auto sensors = detail::gaps_sensor_models(params);
  for (std::size_t k = 0; k < sensors.size(); ++k)
    model.add_observation_region("sensor" + std::to_string(k), ball({0, 1}, {9.2, 1.2}, 0.7),
                                 std::move(sensors[k]));
  SingleIntegratorParams<2> robot;
  robot.position_lower = Eigen::Vector2d(0, 0);
  robot.position_upper = Eigen::Vector2d(10, 10);
  GapsDynamics dynamics(Integrated<SingleIntegrator<2>>(SingleIntegrator<2>(robot)), free);
  return {"gaps",
          dynamics,
          std::move(model),
          Eigen::Vector2d(5, 1),
          Eigen::Vector2d(0, 0),
          Eigen::Vector2d(10, 10)};
}

/// Gaps with the minimal DFA of `gaps_task`.
inline Problem<GapsDynamics, GapsModel<ExplicitDfa>> gaps(const GapsParams& params = {}) {
  return gaps(ExplicitDfa::from_ltlf(gaps_task), params);
}

}  // namespace sabpi
