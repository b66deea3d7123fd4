// SPDX-License-Identifier: MIT
// `sabpi plan --problem` and `sabpi simulate` on the real binary: the file route reports what
// the built-in route does, bad files give status 2 with file:line:column, saved policies run
// on their problem and are refused on another.

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/sabpi_process.hpp"

namespace {

std::string quoted_example(const std::string& name) {
  return sabpi::test::shell_quote(std::string(SABPI_SOURCE_DIR) + "/examples/problems/" + name +
                                  ".yaml");
}

nlohmann::json plan_json(const std::string& args) {
  const auto r = sabpi::test::run("plan " + args + " --report json -q");
  REQUIRE(r.status == 0);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_SUITE("scenario") {
  TEST_CASE("cli_plan_problem_equals_env") {
    if (!sabpi::test::have_cli()) return;
    for (const char* env : {"door-key", "fork", "rock-sample", "fire-detection"}) {
      CAPTURE(env);
      const std::string budget = " --seed 5 --iterations 8";
      const auto a = plan_json(std::string("--env ") + env + budget);
      const auto b = plan_json("--problem " + quoted_example(env) + budget);
      CHECK(b["env"] == env);
      CHECK(b["value"].get<double>() == a["value"].get<double>());
      CHECK(b["iterations"] == a["iterations"]);
      CHECK(b["nodes"] == a["nodes"]);
      CHECK(b["upper_bound"].get<double>() == a["upper_bound"].get<double>());
    }
  }

  TEST_CASE("cli_bad_problem_file") {
    if (!sabpi::test::have_cli()) return;
    const auto path = sabpi::test::scratch("bad.yaml");
    std::ofstream(path) << "name: bad\nrobot: {model: single_integrator, dimension: 2}\n"
                           "workspace: {lower: [0, 0], upper: [1, 1]}\n"
                           "hidden: {booleans: [{name: a, prior: 1.3}]}\n"
                           "task: F a\nstart: [0.5, 0.5]\nsample: {lower: [0, 0], upper: [1, 1]}\n";
    const auto r = sabpi::test::run("plan --problem " + sabpi::test::shell_quote(path.string()) +
                                    " --iterations 1 2>&1");
    CHECK(r.status == 2);
    CHECK(r.out.find("bad.yaml:4:38: hidden.booleans[0].prior: must be in [0, 1], got 1.3") !=
          std::string::npos);
    const auto missing = sabpi::test::run("plan --problem /nonexistent.yaml 2>&1");
    CHECK(missing.status == 2);
    CHECK(missing.out.find("cannot read the problem file '/nonexistent.yaml'") !=
          std::string::npos);
    const auto neither = sabpi::test::run("plan --iterations 1 2>&1");
    CHECK(neither.status == 2);
    const auto both =
        sabpi::test::run("plan --env fork --problem " + quoted_example("fork") + " 2>&1");
    CHECK(both.status == 2);
    const auto acceptance = sabpi::test::run("plan --problem " + quoted_example("fork") +
                                             " --acceptance sometimes 2>&1");
    CHECK(acceptance.status == 2);
  }

  TEST_CASE("cli_simulate_saved_policy") {
    if (!sabpi::test::have_cli()) return;
    // Door-Key with perfect sensors: seed 3 reaches value 1 within 400 iterations (the solve
    // stops there), so every execution succeeds (success rate 1, standard error 0).
    const auto policy = sabpi::test::scratch("door-key.json");
    const auto csv = sabpi::test::scratch("door-key.csv");
    const auto planned = plan_json("--problem " + quoted_example("door-key") +
                                   " --seed 3 --iterations 400 --policy-json " +
                                   sabpi::test::shell_quote(policy.string()));
    REQUIRE(planned["value"].get<double>() == 1.0);
    const auto r = sabpi::test::run("simulate --problem " + quoted_example("door-key") +
                                    " --policy " + sabpi::test::shell_quote(policy.string()) +
                                    " --runs 300 --seed 2 --trajectory " +
                                    sabpi::test::shell_quote(csv.string()));
    REQUIRE(r.status == 0);
    CHECK(r.out.find("stored value 1 ") != std::string::npos);
    CHECK(r.out.find("simulated    1 +- 0 (300 runs, seed 2, 0 mismatches)") != std::string::npos);
    std::ifstream in(csv);
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    CHECK(header == "run,env,time,x0,x1,u0,u1,letter,observations,accepting");
    CHECK(first.rfind("0,key", 0) == 0);
    CHECK(first.find(",0,1,1,0,0,\"\",\"\",0") != std::string::npos);

    // Under another acceptance reading it is another problem: refused too.
    const auto trace = sabpi::test::run("simulate --problem " + quoted_example("door-key") +
                                        " --acceptance trace --policy " +
                                        sabpi::test::shell_quote(policy.string()) + " 2>&1");
    CHECK(trace.status == 2);
    CHECK(trace.out.find("+trace") != std::string::npos);

    // The same policy on another problem is refused.
    const auto other =
        sabpi::test::run("simulate --problem " + quoted_example("fork") + " --policy " +
                         sabpi::test::shell_quote(policy.string()) + " 2>&1");
    CHECK(other.status == 2);
    CHECK(other.out.find("made for the problem 'door-key'") != std::string::npos);
  }

  TEST_CASE("cli_bench_problems") {
    if (!sabpi::test::have_cli()) return;
    // Every row of `bench --problems` is the run `plan --problem` makes with that row's seed.
    const auto csv = sabpi::test::scratch("bench.csv");
    const auto r = sabpi::test::run("bench --problems " + quoted_example("fork") + " " +
                                    quoted_example("door-key") +
                                    " --algorithms sabpi --trials 2 --iterations 6 --no-bound -q "
                                    "--csv " +
                                    sabpi::test::shell_quote(csv.string()) + " 2>&1");
    REQUIRE_MESSAGE(r.status == 0, r.out);
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    int rows = 0;
    while (std::getline(in, line)) {
      CAPTURE(line);
      std::vector<std::string> f;
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
      // env,algorithm,trial,seed,prior_seed,time_limit,value,upper_bound,iterations,nodes,
      // seconds,iteration_limit,base_seed,version
      REQUIRE(f.size() == 14);
      const auto plan =
          plan_json("--problem " + quoted_example(f[0]) + " --seed " + f[3] + " --iterations 6");
      CHECK(plan["value"].get<double>() == std::stod(f[6]));
      CHECK(plan["iterations"].get<std::uint64_t>() == std::stoull(f[8]));
      CHECK(plan["nodes"].get<std::uint64_t>() == std::stoull(f[9]));
      ++rows;
    }
    CHECK(rows == 4);
  }
}
