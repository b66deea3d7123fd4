// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// A planning problem as plain data (`Scenario`): the robot model and its parameters, the
/// integrator, hard obstacles, labeled and observation regions, the hidden environment, the
/// LTLf task, the start and the sampling box. `with_problem` builds the typed `Problem` from
/// it and hands it to a generic callable, so that a problem read from a file needs no C++.
/// The file format that fills a `Scenario` is described in docs/problem-files.md.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "sabpi/automaton/explicit_dfa.hpp"
#include "sabpi/belief/environment.hpp"
#include "sabpi/belief/po_hmm.hpp"
#include "sabpi/core/validation.hpp"
#include "sabpi/dynamics/continuous_model.hpp"
#include "sabpi/dynamics/double_integrator.hpp"
#include "sabpi/dynamics/fuel_car.hpp"
#include "sabpi/dynamics/integrators.hpp"
#include "sabpi/dynamics/quadcopter.hpp"
#include "sabpi/dynamics/second_order_car.hpp"
#include "sabpi/dynamics/single_integrator.hpp"
#include "sabpi/geometry/region.hpp"
#include "sabpi/problem/problem.hpp"

namespace sabpi {

/// The fixed-step integrators a scenario may choose (`Rk4`, `Euler`).
enum class IntegratorKind { rk4, euler };

/// The parameters of every dynamics model the library ships; the alternative chosen is the
/// model. Their position boxes are overwritten by `Scenario::workspace_lower/upper`.
using RobotParams =
    std::variant<SingleIntegratorParams<2>, SingleIntegratorParams<3>, DoubleIntegratorParams<2>,
                 DoubleIntegratorParams<3>, SecondOrderCarParams, FuelCarParams, QuadcopterParams>;

/// A proposition of a region's label that holds only in some environment states.
struct HiddenProposition {
  std::string proposition;
  std::vector<bool> holds;  ///< holds[e]: the proposition is in the label in state e
};

/// A labeled region: `label` holds in every environment state, each `hidden` entry where it
/// says.
struct ScenarioRegion {
  std::string name;
  Region region;
  std::vector<std::string> label;
  std::vector<HiddenProposition> hidden;
};

/// An observation region and its sensor Z(o | e).
struct ScenarioObservation {
  std::string name;
  Region region;
  ObservationModel model;
};

/// Solver parameters a scenario may fix; unset ones keep the solver's defaults.
struct ScenarioSolver {
  std::optional<std::size_t> k;
  std::optional<double> c, t_prop, dt, nn_approximation;
  std::optional<std::uint64_t> seed;
};

/// \brief A planning problem as data. Vectors of states (`start`, `sample_lower`,
/// `sample_upper`) have the model's state dimension; the workspace box has its position
/// dimension (2 or 3).
struct Scenario {
  std::string name;
  RobotParams robot = SingleIntegratorParams<2>{};
  IntegratorKind integrator = IntegratorKind::rk4;
  std::vector<double> workspace_lower, workspace_upper;
  /// Hard obstacles: a state inside any of them is invalid.
  std::vector<Region> obstacles;
  Environment environment{{1.0}};
  std::vector<ScenarioRegion> regions;
  std::vector<ScenarioObservation> observations;
  /// Propositions no region carries (they hold nowhere), e.g. a task atom kept for its meaning.
  std::vector<std::string> propositions;
  /// The LTLf task (docs/ltlf.md).
  std::string task;
  std::vector<double> start, sample_lower, sample_upper;
  ScenarioSolver solver;
  /// How accepting automaton states are read (`PoHmm::set_acceptance`).
  Acceptance acceptance = Acceptance::absorbing;
};

/// The free space of a scenario: outside every obstacle.
struct ObstacleSet {
  std::vector<Region> obstacles;

  template <class S>
  bool operator()(const S& x) const {
    for (const auto& o : obstacles)
      if (o.contains(x)) return false;
    return true;
  }
};

/// \brief The `Dynamics` of a scenario: model `M` stepped by the chosen integrator, valid iff
/// the model says so and the state is outside every obstacle.
///
/// A step is `Rk4::step` or `Euler::step` followed, for a `NormalizingModel`, by
/// `normalize`, exactly as in `Integrated<M, I>`, so a scenario reproduces the hand-written
/// benchmarks bit for bit. The integrator is a runtime choice (one branch per step) so that
/// each model is one type, not one per integrator.
template <ContinuousModel M>
class ScenarioDynamics {
 public:
  using Model = M;
  using State = typename M::State;
  using Control = typename M::Control;
  static constexpr int state_dim = State::RowsAtCompileTime;
  static constexpr int control_dim = Control::RowsAtCompileTime;

  ScenarioDynamics(M model, IntegratorKind integrator, ObstacleSet free_space)
      : model_(std::move(model)), integrator_(integrator), free_space_(std::move(free_space)) {}

  State step(const State& x, const Control& u, double dt) const {
    const State y = integrator_ == IntegratorKind::rk4 ? Rk4::step(model_, x, u, dt)
                                                       : Euler::step(model_, x, u, dt);
    if constexpr (NormalizingModel<M>) {
      return model_.normalize(y);
    } else {
      return y;
    }
  }
  bool is_valid(const State& x) const { return model_.is_valid(x) && free_space_(x); }
  bool stuck(const State& x, double dt) const requires requires(const M& m) { m.stuck(x, dt); }
  { return model_.stuck(x, dt); }
  double distance(const State& a, const State& b) const { return model_.distance(a, b); }
  double box_distance_bound(const State& q, const State& lo, const State& hi) const {
    return model_.box_distance_bound(q, lo, hi);
  }
  Control control_lower() const { return model_.control_lower(); }
  Control control_upper() const { return model_.control_upper(); }
  State state_lower() const requires BoundedModel<M> { return model_.state_lower(); }
  State state_upper() const requires BoundedModel<M> { return model_.state_upper(); }
  auto workspace_position(const State& x) const requires PositionedModel<M> {
    return model_.workspace_position(x);
  }

  const M& model() const { return model_; }
  IntegratorKind integrator() const { return integrator_; }
  const ObstacleSet& free_space() const { return free_space_; }

 private:
  M model_;
  IntegratorKind integrator_;
  ObstacleSet free_space_;
};

/// The belief model of a scenario over model `M`'s states.
template <ContinuousModel M>
using ScenarioModel = PoHmm<typename M::State, ExplicitDfa>;

/// The problem type a scenario with model `M` builds.
template <ContinuousModel M>
using ScenarioProblem = Problem<ScenarioDynamics<M>, ScenarioModel<M>>;

namespace detail {

template <class T>
struct scenario_model_of;
template <int N>
struct scenario_model_of<SingleIntegratorParams<N>> {
  using type = SingleIntegrator<N>;
};
template <int N>
struct scenario_model_of<DoubleIntegratorParams<N>> {
  using type = DoubleIntegrator<N>;
};
template <>
struct scenario_model_of<SecondOrderCarParams> {
  using type = SecondOrderCar;
};
template <>
struct scenario_model_of<FuelCarParams> {
  using type = FuelCar;
};
template <>
struct scenario_model_of<QuadcopterParams> {
  using type = Quadcopter;
};

template <int N>
Eigen::Matrix<double, N, 1> scenario_vector(const std::vector<double>& v,
                                            const std::string& field) {
  require(v.size() == static_cast<std::size_t>(N), field, v.size(),
          "needs " + std::to_string(N) + " entries");
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

/// The model's parameters with the scenario's workspace as its position box.
template <class P>
P scenario_with_workspace(P p, const Scenario& s) {
  if constexpr (requires { p.car; }) {
    p.car = scenario_with_workspace(p.car, s);
  } else if constexpr (requires { p.workspace_lower; }) {
    p.workspace_lower = scenario_vector<2>(s.workspace_lower, "workspace.lower");
    p.workspace_upper = scenario_vector<2>(s.workspace_upper, "workspace.upper");
  } else {
    constexpr int n = decltype(p.position_lower)::RowsAtCompileTime;
    p.position_lower = scenario_vector<n>(s.workspace_lower, "workspace.lower");
    p.position_upper = scenario_vector<n>(s.workspace_upper, "workspace.upper");
  }
  return p;
}

template <ContinuousModel M>
ScenarioProblem<M> build_scenario_problem(const Scenario& s, const M& robot) {
  using State = typename M::State;
  constexpr int n = State::RowsAtCompileTime;
  std::vector<std::string> propositions;
  const auto declare = [&](const std::string& p) {
    if (std::find(propositions.begin(), propositions.end(), p) == propositions.end())
      propositions.push_back(p);
  };
  for (const auto& r : s.regions) {
    for (const auto& p : r.label) declare(p);
    for (const auto& h : r.hidden) declare(h.proposition);
  }
  for (const auto& p : s.propositions) declare(p);
  ScenarioModel<M> model(ExplicitDfa::from_ltlf(s.task), s.environment, propositions);
  model.set_acceptance(s.acceptance);
  const std::size_t num_env = s.environment.size();
  for (std::size_t i = 0; i < s.regions.size(); ++i) {
    const auto& r = s.regions[i];
    std::vector<Letter> table(num_env, model.letter_of(r.label));
    for (const auto& h : r.hidden) {
      require(h.holds.size() == num_env, "regions[" + std::to_string(i) + "].hidden",
              h.holds.size(),
              "needs one entry per environment state (" + std::to_string(num_env) + ")");
      const Letter bit = model.letter_of({h.proposition});
      for (std::size_t e = 0; e < num_env; ++e)
        if (h.holds[e]) table[e] |= bit;
    }
    model.add_labeled_region(r.name, r.region, [table](std::size_t e) { return table[e]; });
  }
  for (const auto& o : s.observations) model.add_observation_region(o.name, o.region, o.model);
  return {s.name,
          ScenarioDynamics<M>(robot, s.integrator, ObstacleSet{s.obstacles}),
          std::move(model),
          scenario_vector<n>(s.start, "start"),
          scenario_vector<n>(s.sample_lower, "sample.lower"),
          scenario_vector<n>(s.sample_upper, "sample.upper")};
}

}  // namespace detail

/// \brief Builds the problem `s` describes when its robot is the model `M` (known to the
/// caller); throws ValidationError (`robot.model`) otherwise. Instantiates one problem type,
/// where `with_problem` instantiates `f` for every shipped model.
template <ContinuousModel M>
ScenarioProblem<M> make_problem(const Scenario& s) {
  const auto* params = std::get_if<typename M::Params>(&s.robot);
  detail::require(params != nullptr, "robot.model", s.robot.index(),
                  "is not the model the caller asked for");
  auto problem = detail::build_scenario_problem(s, M(detail::scenario_with_workspace(*params, s)));
  problem.validate();
  return problem;
}

/// \brief Builds the problem `s` describes and returns `f(problem)`; `f` is called with a
/// `ScenarioProblem<M>` for the scenario's model M and must return one type for all of them.
///
/// Throws ValidationError (field named as in the file format) for vectors of the wrong size,
/// `UnknownAtomError` for a task atom that no region's label mentions, and whatever
/// `Problem::validate` throws for an invalid start or sampling box.
template <class F>
decltype(auto) with_problem(const Scenario& s, F&& f) {
  return std::visit(
      [&](const auto& params) -> decltype(auto) {
        using P = std::decay_t<decltype(params)>;
        using M = typename detail::scenario_model_of<P>::type;
        auto problem =
            detail::build_scenario_problem(s, M(detail::scenario_with_workspace(params, s)));
        problem.validate();
        return f(std::move(problem));
      },
      s.robot);
}

}  // namespace sabpi
