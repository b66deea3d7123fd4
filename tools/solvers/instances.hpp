// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// One factory per problem type, each defined in a translation unit of its own (generated
/// from instance.cpp.in), so that the build compiles the solvers of each type once and in
/// parallel. registry.cpp picks the factory by name or by a problem file's robot model.

#include <memory>
#include <string>

#include <sabpi/scenario/scenario.hpp>

#include "../sabpi/environments.hpp"
#include "any_solver.hpp"

namespace sabpi::solvers {

/// Where a problem came from: what a policy made for it records (docs/policy-json.md).
struct ProblemSource {
  std::string name;
  std::string hash;  ///< a problem file's content hash; empty for a built-in benchmark
  /// The oracle's bound is the optimum: a policy has been shown to reach it
  /// (`cli::bound_is_tight`), so that a solve may stop there.
  bool bound_is_tight = false;
  ScenarioSolver solver;  ///< the parameters a problem file fixes
};

namespace instances {

using Problem = std::shared_ptr<const AnyProblem>;
Problem door_key(const cli::EnvOptions&, ProblemSource);
Problem fork(const cli::EnvOptions&, ProblemSource);
Problem rock_sample(const cli::EnvOptions&, ProblemSource);
Problem fire_detection(const cli::EnvOptions&, ProblemSource);
Problem single_integrator_2(const Scenario&, ProblemSource);
Problem single_integrator_3(const Scenario&, ProblemSource);
Problem double_integrator_2(const Scenario&, ProblemSource);
Problem double_integrator_3(const Scenario&, ProblemSource);
Problem second_order_car(const Scenario&, ProblemSource);
Problem fuel_car(const Scenario&, ProblemSource);
Problem quadcopter(const Scenario&, ProblemSource);

}  // namespace instances
}  // namespace sabpi::solvers
