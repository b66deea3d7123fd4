// SPDX-License-Identifier: MIT
// Problem files (tools/sabpi/problem_file.hpp) and the Scenario builder
// (include/sabpi/scenario/scenario.hpp): the shipped benchmark files reproduce the built-in
// benchmarks exactly, and bad files fail with file, line, column and key path.

#include <doctest/doctest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "problem_file.hpp"
#include "sabpi/benchmarks/door_key.hpp"
#include "sabpi/benchmarks/fire_detection.hpp"
#include "sabpi/benchmarks/fork.hpp"
#include "sabpi/benchmarks/rock_sample.hpp"
#include "sabpi/oracle/upper_bound.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace {

std::string example(const std::string& name) {
  return std::string(SABPI_SOURCE_DIR) + "/examples/problems/" + name + ".yaml";
}

struct Outcome {
  double value = 0;
  std::uint64_t iterations = 0;
  std::size_t nodes = 0;
};

template <class P>
Outcome solve(P problem, std::uint64_t seed, std::uint64_t iterations) {
  sabpi::SolverParams params;
  params.seed = seed;
  sabpi::SaBPI<typename P::DynamicsType, typename P::ModelType> solver(std::move(problem), params);
  sabpi::Limits limits;
  limits.iterations = iterations;
  const auto result = solver.solve(limits);
  return {result.value, result.statistics.iterations, result.statistics.nodes};
}

template <class M, class P>
void same_as_file(P builtin, const std::string& file, std::uint64_t iterations) {
  const auto parsed = sabpi::cli::read_problem_file(example(file));
  for (std::uint64_t seed : {3U, 11U}) {
    CAPTURE(seed);
    const Outcome a = solve(builtin, seed, iterations);
    const Outcome b = solve(sabpi::make_problem<M>(parsed.scenario), seed, iterations);
    CHECK(b.value == a.value);  // bit for bit, not approximately
    CHECK(b.iterations == a.iterations);
    CHECK(b.nodes == a.nodes);
    CHECK(a.iterations == iterations);
  }
}

/// The error message of parsing `text` (named "t.yaml"), or "" if it parses.
std::string error_of(const std::string& text) {
  try {
    sabpi::cli::parse_problem(text, "t.yaml");
  } catch (const sabpi::cli::ProblemFileError& e) {
    return e.what();
  }
  return "";
}

/// The YAML block of docs/problem-files.md's worked example, verbatim.
std::string worked_example() {
  std::ifstream in(std::string(SABPI_SOURCE_DIR) + "/docs/problem-files.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const auto section = doc.find("## A worked example");
  REQUIRE(section != std::string::npos);
  const auto begin = doc.find("```yaml\n", section);
  REQUIRE(begin != std::string::npos);
  const auto end = doc.find("```", begin + 8);
  REQUIRE(end != std::string::npos);
  return doc.substr(begin + 8, end - begin - 8);
}

const char* minimal = R"(name: m
robot: {model: single_integrator, dimension: 2}
workspace: {lower: [0, 0], upper: [10, 10]}
hidden:
  booleans:
    - {name: blocked, prior: 0.25}
regions:
  - name: goal
    shape: {box: {axes: [0, 1], lower: [8, 8], upper: [9, 9]}}
    label: [goal]
  - name: gate
    shape: {ball: {axes: [0, 1], center: [5, 5], radius: 1}}
    label: {obs: blocked}
task: "!obs U goal"
start: [1, 1]
sample: {lower: [0, 0], upper: [10, 10]}
)";

}  // namespace

TEST_SUITE("scenario") {
  TEST_CASE("door_key_file_equals_builtin") {
    same_as_file<sabpi::SingleIntegrator<2>>(sabpi::door_key(), "door-key", 40);
  }
  TEST_CASE("fork_file_equals_builtin") {
    same_as_file<sabpi::SecondOrderCar>(sabpi::fork(), "fork", 20);
  }
  TEST_CASE("rock_sample_file_equals_builtin") {
    same_as_file<sabpi::FuelCar>(sabpi::rock_sample(), "rock-sample", 20);
  }
  TEST_CASE("fire_detection_file_equals_builtin") {
    same_as_file<sabpi::Quadcopter>(sabpi::fire_detection(), "fire-detection", 15);
  }

  TEST_CASE("worked_example") {
    // Two doors, blocked with 0.3 and 0.4, perfect sensors: the best policy succeeds iff some
    // door is open, 1 - 0.3 * 0.4 = 0.88, and so does the oracle's point robot.
    const auto f = sabpi::cli::parse_problem(worked_example(), "two-doors.yaml");
    CHECK(f.scenario.name == "two-doors");
    REQUIRE(f.scenario.solver.seed);
    CHECK(*f.scenario.solver.seed == 1);
    auto problem = sabpi::make_problem<sabpi::SingleIntegrator<2>>(f.scenario);
    CHECK(sabpi::oracle_upper_bound(problem).value == doctest::Approx(0.88));
    const Outcome o = solve(std::move(problem), *f.scenario.solver.seed, 200);
    CHECK(o.value == doctest::Approx(0.88));
  }

  TEST_CASE("labels_priors_and_sensors_as_written") {
    const auto f = sabpi::cli::parse_problem(minimal, "m.yaml");
    const auto& s = f.scenario;
    REQUIRE(s.environment.size() == 2);
    CHECK(s.environment.prior(0) == doctest::Approx(0.75));
    CHECK(s.environment.prior(1) == doctest::Approx(0.25));
    REQUIRE(s.regions.size() == 2);
    CHECK(s.regions[0].label == std::vector<std::string>{"goal"});
    REQUIRE(s.regions[1].hidden.size() == 1);
    CHECK(s.regions[1].hidden[0].holds == std::vector<bool>{false, true});
    const auto p = sabpi::make_problem<sabpi::SingleIntegrator<2>>(s);
    // The gate (region 1) is labelled obs only where blocked (e = 1).
    CHECK(p.model.occupancy(Eigen::Vector2d(5, 5)) == 2U);
    CHECK(p.model.label(1, 0) == 0U);
    CHECK(p.model.label(1, 1) == p.model.letter_of({"obs"}));
    CHECK(p.model.label(0, 0) == p.model.letter_of({"goal"}));
  }

  TEST_CASE("errors_name_file_line_column_and_key_path") {
    std::string text = minimal;
    const auto with = [&](const std::string& from, const std::string& to) {
      std::string t = text;
      const auto at = t.find(from);
      REQUIRE(at != std::string::npos);
      return t.replace(at, from.size(), to);
    };
    CHECK(error_of(minimal).empty());
    CHECK(error_of(with("prior: 0.25", "prior: 1.3")) ==
          "t.yaml:6:30: hidden.booleans[0].prior: must be in [0, 1], got 1.3");
    CHECK(error_of(with("label: [goal]", "label: [goal]\n    colour: red")) ==
          "t.yaml:11:5: regions[0].colour: unknown key (expected one of: name, shape, label)");
    CHECK(error_of(with("radius: 1", "radius: -1")) ==
          "t.yaml:12:58: regions[1].shape.ball.radius: must be >= 0, got -1");
    CHECK(error_of(with("upper: [9, 9]", "upper: [9, 7]")) ==
          "t.yaml:9:59: regions[0].shape.box.upper[1]: must exceed lower (8), got 7");
    CHECK(error_of(with("{obs: blocked}", "{obs: open}")) ==
          "t.yaml:13:18: regions[1].label.obs: 'open' is not a hidden variable (declared under "
          "hidden.booleans)");
    CHECK(error_of(with("dimension: 2", "dimension: 4")) ==
          "t.yaml:2:46: robot.dimension: must be in [2, 3], got 4");
    CHECK(error_of(with("start: [1, 1]", "start: [1]")) ==
          "t.yaml:15:8: start: needs 2 numbers, got 1");
    CHECK(error_of(with("start: [1, 1]", "start: [1, x]")) ==
          "t.yaml:15:12: start[1]: must be a number, got 'x'");
    CHECK(error_of(with("sample: {lower: [0, 0], upper: [10, 10]}\n", "")) ==
          "t.yaml:1:1: sample: missing (required)");
    CHECK(error_of(with("\"!obs U goal\"", "\"!obs U (goal\""))
              .rfind("t.yaml:14:7: task: not an LTLf formula", 0) == 0);
    CHECK(error_of(with("\"!obs U goal\"", "\"!obs U goal & F key\""))
              .rfind("t.yaml:14:7: task: the task's atom 'key'", 0) == 0);
    CHECK(error_of(with("start: [1, 1]", "start: [1, 11]")) ==
          "t.yaml:15:8: start: is not a valid state of the robot (outside its limits or inside an "
          "obstacle)");
    CHECK(error_of("name: [a\n") == "t.yaml:2:1: not valid YAML: end of sequence flow not found");
    CHECK(error_of("") == "t.yaml: the file is empty");
  }
}
