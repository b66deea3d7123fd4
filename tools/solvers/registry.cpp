// SPDX-License-Identifier: MIT
// Problems by name (the built-in benchmarks) and by problem file: the dispatch to the one
// factory per problem type of instances.hpp. Compiled as part of the generated unit_b.cpp
// (tools/solvers/CMakeLists.txt), where it shares the parsing of the headers.

#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "../sabpi/environments.hpp"
#include "../sabpi/problem_file.hpp"
#include "any_solver.hpp"
#include "instances.hpp"

namespace sabpi::solvers {

std::vector<std::pair<std::string, std::string>> benchmark_list() {
  std::vector<std::pair<std::string, std::string>> list;
  for (const cli::NamedEntry& e : cli::environments())
    list.emplace_back(std::string(e.name), std::string(e.summary));
  return list;
}

std::shared_ptr<const AnyProblem> make_benchmark(std::string_view name, const std::string& prior,
                                                 std::optional<std::uint64_t> prior_seed,
                                                 Acceptance acceptance) {
  std::string names;
  for (const auto& [n, summary] : benchmark_list()) names += (names.empty() ? "" : ", ") + n;
  if (prior != "" && prior != "paper" && prior != "paper-b")
    throw cli::UsageError("prior: '" + prior +
                          "' is not a prior: give \"paper\", \"paper-b\" or None");
  if (prior_seed && prior == "paper-b")
    throw cli::UsageError("prior: give a fixed prior or a prior_seed, not both");
  if (prior == "paper-b" && name != "rock-sample")
    throw cli::UsageError("prior: 'paper-b' is rock-sample's second prior; " + std::string(name) +
                          " has one");
  const cli::EnvOptions options{prior_seed, prior, acceptance};
  // Under the trace reading the bound's tightness is not known.
  const ProblemSource source{
      std::string(name),
      "",
      acceptance == Acceptance::absorbing && cli::bound_is_tight(name, options),
      {}};
  using Factory = std::shared_ptr<const AnyProblem> (*)(const cli::EnvOptions&, ProblemSource);
  const std::pair<std::string_view, Factory> factories[] = {
      {cli::DoorKeyEnv::name, instances::door_key},
      {cli::ForkEnv::name, instances::fork},
      {cli::RockSampleEnv::name, instances::rock_sample},
      {cli::FireDetectionEnv::name, instances::fire_detection}};
  for (const auto& [n, factory] : factories)
    if (n == name) return factory(options, source);
  throw cli::UsageError("benchmark: unknown name '" + std::string(name) + "'; the benchmarks are " +
                        names);
}

std::shared_ptr<const AnyProblem> load_problem(const std::string& text, const std::string& path) {
  return make_problem(cli::parse_problem(text, path));
}

std::shared_ptr<const AnyProblem> make_problem(const cli::ProblemFile& file) {
  ProblemSource source{file.scenario.name, file.content_hash, false, file.scenario.solver};
  using Factory = std::shared_ptr<const AnyProblem> (*)(const Scenario&, ProblemSource);
  // In the order of RobotParams' alternatives.
  static constexpr Factory factories[] = {
      instances::single_integrator_2, instances::single_integrator_3,
      instances::double_integrator_2, instances::double_integrator_3,
      instances::second_order_car,    instances::fuel_car,
      instances::quadcopter};
  static_assert(std::size(factories) == std::variant_size_v<RobotParams>);
  return factories[file.scenario.robot.index()](file.scenario, std::move(source));
}

}  // namespace sabpi::solvers
