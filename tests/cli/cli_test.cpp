// SPDX-License-Identifier: MIT
// The `sabpi plan` and `sabpi ltlf` commands on the real binary: its JSON report, the Monte-Carlo
// check of the reported value, usage errors (status 2), the policy file and --help.
//
// Where the binary is: tests/CMakeLists.txt puts test_<component> in <build>/tests/ and the tool
// goes to <build>/bin/sabpi (cmake/SabpiTargets.cmake, SABPI_BIN_DIR), so the binary is
// found from this executable's own path (/proc/self/exe): <dirname>/../bin/sabpi. The
// environment variable SABPI_EXECUTABLE overrides that (e.g. for an installed tool). The test
// executable does not depend on the `sabpi` target: build both (a full build does). A tree
// configured without the tool (SABPI_BUILD_TOOLS=OFF in its CMakeCache.txt, as in the nested
// sanitizer tree of tests/quality) has no binary to drive: the binary's tests then pass with a
// message saying so, and a missing binary in any other tree fails them.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>
#include "cli/sabpi_process.hpp"

namespace {

namespace fs = std::filesystem;

// The entries of a --help text's "Options:" and "Positionals:" sections (an entry: its first
// line, starting with two blanks, and its continuation lines) that neither state a default
// (CLI11's "TYPE=value", or "default" in the description) nor say REQUIRED or "required".
std::vector<std::string> entries_without_default(const std::string& help) {
  std::vector<std::string> entries;
  bool in_section = false;
  std::size_t at = 0;
  while (at < help.size()) {
    std::size_t end = help.find('\n', at);
    if (end == std::string::npos) end = help.size();
    const std::string line = help.substr(at, end - at);
    at = end + 1;
    if (line == "Options:" || line == "Positionals:") {
      in_section = true;
    } else if (line.empty()) {
      in_section = false;
    } else if (in_section && line.size() > 2 && line[0] == ' ' && line[1] == ' ' &&
               line[2] != ' ') {
      entries.push_back(line);
    } else if (in_section && !entries.empty()) {
      entries.back() += "\n" + line;
    }
  }
  std::vector<std::string> bad;
  for (const std::string& e : entries) {
    // The option's names and type come first, then two or more blanks and the description.
    std::string head = e.substr(0, std::min(e.find('\n'), e.find("   ")));
    for (std::size_t p; (p = head.find(">=")) != std::string::npos;) head.replace(p, 2, "GE");
    const bool fine =
        head.find('=') != std::string::npos || e.find("REQUIRED") != std::string::npos ||
        e.find("required") != std::string::npos || e.find("default") != std::string::npos ||
        e.find("--help") != std::string::npos || e.find("--version") != std::string::npos;
    if (!fine) bad.push_back(e);
  }
  return bad;
}
using namespace sabpi::test;  // NOLINT: a test file

nlohmann::json parse_report(const Run& r) {
  INFO("stdout: ", r.out);
  REQUIRE(r.status == 0);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));  // exactly one JSON value, nothing else
  REQUIRE(j.is_object());
  return j;
}

}  // namespace

TEST_SUITE("cli") {
  TEST_CASE("plan door-key: the JSON report and its Monte-Carlo check agree") {
    if (!have_cli()) return;
    const Run r =
        run("plan --env door-key --seed 1 --iterations 300 --report json --evaluate 2000 --quiet");
    const nlohmann::json j = parse_report(r);
    for (const char* key : {"env", "algorithm", "seed", "value", "iterations", "nodes", "seconds",
                            "stop_reason", "k", "c", "t_prop", "dt", "nn_approximation", "mc_runs",
                            "mc_success", "mc_stderr", "mc_mismatches"})
      CHECK_MESSAGE(j.contains(key), "missing ", key);
    CHECK(j["env"] == "door-key");
    CHECK(j["algorithm"] == "sabpi");
    CHECK(j["seed"] == 1);
    CHECK(j["k"] == 1000);  // the SolverParams defaults
    CHECK(j["c"].get<double>() == doctest::Approx(0.05));
    CHECK(j["t_prop"].get<double>() == doctest::Approx(1.0));
    CHECK(j["dt"].get<double>() == doctest::Approx(0.05));

    const double value = j["value"].get<double>();
    CHECK(value >= 0.0);
    CHECK(value <= 1.0);
    CHECK(j["iterations"].get<std::uint64_t>() <= 300);
    CHECK(j["nodes"].get<std::uint64_t>() >= 1);
    const std::string reason = j["stop_reason"];
    CHECK((reason == "iterations" || reason == "target" || reason == "exhausted"));
    if (reason == "target") CHECK(value >= 1.0 - 1e-9);

    // The value is exact under the model, so 2000 independent executions estimate it with a
    // binomial standard error; 4 standard errors (at least 4 / 2000, for a value of 0 or 1
    // where the estimated error vanishes) fail a correct solver with probability < 1e-4.
    CHECK(j["mc_runs"] == 2000);
    CHECK(j["mc_mismatches"] == 0);
    const double mc = j["mc_success"].get<double>(), se = j["mc_stderr"].get<double>();
    CHECK(se == doctest::Approx(std::sqrt(mc * (1 - mc) / 2000)));
    CHECK(std::abs(value - mc) <= 4 * std::max(se, 1.0 / 2000) + 1e-9);
    // Door-Key's dynamics are deterministic and its observations perfect: a policy succeeds
    // in a subset of the three equally likely correct keys, so its value is a multiple of 1/3.
    CHECK(std::abs(3 * value - std::round(3 * value)) <= 1e-9);
  }

  TEST_CASE("plan: a benchmark whose bound is known to be reached stops there, as optimal") {
    if (!have_cli()) return;
    // Fork with the paper's prior: the oracle's 0.65 is reached (docs/benchmarks.md).
    const nlohmann::json j =
        parse_report(run("plan --env fork --seed 1 --iterations 2000 --report json -q"));
    CHECK(j["stop_reason"] == "optimal");
    CHECK(j["optimum"].get<double>() == j["upper_bound"].get<double>());
    CHECK(j["value"].get<double>() >= j["upper_bound"].get<double>() - 1e-9);
    CHECK(j["iterations"].get<std::uint64_t>() < 2000);
    // A randomised prior: the bound's tightness is not known, so no optimum.
    const nlohmann::json r =
        parse_report(run("plan --env fork --prior-seed 3 --iterations 3 --report json -q"));
    CHECK(r["optimum"].is_null());
    CHECK(r["stop_reason"] == "iterations");
  }

  TEST_CASE("plan door-key: a value strictly between 0 and 1 survives Monte-Carlo too") {
    if (!have_cli()) return;
    // Seed 2 stops at 60 iterations short of the optimum (2/3 on the build this was written
    // on), so the check below runs with a non-zero standard error.
    const nlohmann::json j = parse_report(
        run("plan --env door-key --seed 2 --iterations 60 --report json --evaluate 4000 -q"));
    const double value = j["value"].get<double>();
    const double mc = j["mc_success"].get<double>(), se = j["mc_stderr"].get<double>();
    CHECK(j["stop_reason"] == (value >= 1.0 - 1e-9 ? "target" : "iterations"));
    CHECK(j["mc_mismatches"] == 0);
    CHECK(std::abs(3 * value - std::round(3 * value)) <= 1e-9);
    CHECK(std::abs(value - mc) <= 4 * std::max(se, 1.0 / 4000) + 1e-9);
  }

  TEST_CASE("plan: the same seed gives the same solve") {
    if (!have_cli()) return;
    const std::string args =
        "plan --env door-key --seed 7 --iterations 20 --k 200 --report json -q";
    const nlohmann::json a = parse_report(run(args)), b = parse_report(run(args));
    CHECK(a["value"] == b["value"]);
    CHECK(a["nodes"] == b["nodes"]);
    CHECK(a["iterations"] == b["iterations"]);
  }

  TEST_CASE("plan: the text report and the progress lines") {
    if (!have_cli()) return;
    const fs::path err = scratch("plan_progress.txt");
    const Run r = run("plan --env door-key --iterations 5 --k 100 2>" + shell_quote(err.string()));
    INFO("stdout: ", r.out);
    CHECK(r.status == 0);
    CHECK(r.out.find("env          door-key\n") != std::string::npos);
    CHECK(r.out.find("\nvalue        ") != std::string::npos);
    CHECK(r.out.find("\niterations   5\n") != std::string::npos);
    CHECK(r.out.find("\nstop reason  iterations\n") != std::string::npos);
    // stderr is a file here, not a terminal: plain lines, no carriage returns, and the final
    // state last.
    std::ifstream in(err);
    const std::string progress((std::istreambuf_iterator<char>(in)), {});
    INFO("stderr: ", progress);
    CHECK(progress.find('\r') == std::string::npos);
    CHECK(progress.rfind("iteration 5  nodes ") != std::string::npos);
    CHECK(progress.size() > 0);
    CHECK(progress.back() == '\n');

    const Run quiet = run("plan --env door-key --iterations 2 --k 10 --quiet 2>&1 >/dev/null");
    CHECK(quiet.status == 0);
    CHECK(quiet.out.empty());
  }

  TEST_CASE("plan: bad values are usage errors, status 2, naming the option") {
    if (!have_cli()) return;
    struct Case {
      const char* args;
      const char* names;
    };
    for (const Case& c :
         {Case{"--k 0", "k"}, Case{"--c -1", "--c"}, Case{"--dt 0", "--dt"},
          Case{"--dt -0.5", "--dt"}, Case{"--t-prop 0.01", "--t-prop"}, Case{"--time -1", "--time"},
          Case{"--nn-approximation -1", "--nn-approximation"}, Case{"--env nope", "--env"},
          Case{"--seed -1", "--seed"}, Case{"--iterations -3", "--iterations"},
          Case{"--evaluate 0", "--evaluate"}, Case{"--report xml", "--report"},
          Case{"--target 2", "--target"}, Case{"--threads 5000", "--threads"},
          Case{"--threads -1", "--threads"}, Case{"--trees 5000", "--trees"},
          Case{"--trees -1", "--trees"}, Case{"--share-every -1", "--share-every"},
          Case{"--share-every x", "--share-every"}}) {
      std::string args = c.args;
      if (args.find("--env") == std::string::npos) args = "--env door-key " + args;
      if (args.find("--iterations") == std::string::npos) args += " --iterations 1";
      const Run r = run("plan " + args + " -q 2>&1 >/dev/null");
      CAPTURE(c.args);
      INFO("stderr: ", r.out);
      CHECK(r.status == 2);
      CHECK(r.out.find(c.names) != std::string::npos);
      CHECK(r.out.find("run 'sabpi plan --help'") != std::string::npos);
    }
    // --k 0 fails where the help says it would (INT>=1): one line, then the hint.
    const Run k0 = run("plan --env door-key --k 0 2>&1 >/dev/null");
    CHECK(k0.status == 2);
    CHECK(k0.out.rfind("--k: must be an integer >= 1, got 0", 0) == 0);
    CHECK(std::count(k0.out.begin(), k0.out.end(), '\n') == 2);
  }

  TEST_CASE("plan: --policy-json writes the policy with the report's value") {
    if (!have_cli()) return;
    const fs::path file = scratch("plan_policy.json");
    fs::remove(file);
    const nlohmann::json report =
        parse_report(run("plan --env door-key --seed 1 --iterations 50 --report json -q "
                         "--policy-json " +
                         shell_quote(file.string())));
    REQUIRE(fs::exists(file));
    std::ifstream in(file);
    nlohmann::json policy;
    REQUIRE_NOTHROW(policy = nlohmann::json::parse(in));
    CHECK(policy["format"] == "sabpi-policy");
    CHECK(policy["version"] == 1);
    // The solver's backed-up value and the policy's recomputation from its leaves sum the
    // same terms; allow for a different rounding order.
    const double value = report["value"].get<double>();
    CHECK(policy["value"].get<double>() == doctest::Approx(value).epsilon(1e-12));
    const auto& nodes = policy["nodes"];
    REQUIRE(nodes.is_array());
    REQUIRE(!nodes.empty());
    CHECK(nodes[0]["value"].get<double>() == policy["value"].get<double>());
    CHECK(report["policy_nodes"] == nodes.size());
    CHECK(policy["environment"]["states"] == nlohmann::json({"key0", "key1", "key2"}));

    // Every node's value, recomputed here from the file alone: accepted mass at a stop, else
    // the probability-weighted sum over the children; each belief a distribution.
    const double dt = policy["dt"].get<double>();
    for (std::size_t i = nodes.size(); i-- > 0;) {
      const auto& n = nodes[i];
      CAPTURE(i);
      CHECK(n["id"] == i);
      double mass = 0;
      for (const auto& b : n["belief"]) mass += b["p"].get<double>();
      CHECK(mass == doctest::Approx(1.0));
      if (n["action"].is_null()) {
        CHECK(n["children"].empty());
        CHECK(n["value"].get<double>() == doctest::Approx(n["accepted"].get<double>()));
        continue;
      }
      CHECK(n["action"]["duration"].get<double>() ==
            doctest::Approx(n["action"]["steps"].get<double>() * dt));
      double v = 0, p = 0;
      for (const auto& c : n["children"]) {
        const std::size_t id = c.get<std::size_t>();
        REQUIRE(id > i);
        REQUIRE(id < nodes.size());
        v += nodes[id]["probability"].get<double>() * nodes[id]["value"].get<double>();
        p += nodes[id]["probability"].get<double>();
      }
      CHECK(p == doctest::Approx(1.0));
      CHECK(n["value"].get<double>() == doctest::Approx(v));
    }
  }

  TEST_CASE("plan: an unwritable policy file is status 1") {
    if (!have_cli()) return;
    const Run r =
        run("plan --env door-key --iterations 1 -q --policy-json /nonexistent-dir/p.json 2>&1");
    INFO("output: ", r.out);
    CHECK(r.status == 1);
    CHECK(r.out.find("/nonexistent-dir/p.json") != std::string::npos);
  }

  TEST_CASE("ltlf: the table, a caret error (status 2), and the state cap (status 1)") {
    if (!have_cli()) return;
    const Run table = run("ltlf '(!door U correctkey) & F door'");
    CHECK(table.status == 0);
    CHECK(table.out.find("states: 4") != std::string::npos);
    const Run bad = run("ltlf 'a U' 2>&1");
    CHECK(bad.status == 2);
    CHECK(bad.out.find("column") != std::string::npos);
    // F (a & X^12 b) needs thousands of explored states: a cap of 50 stops it with advice.
    std::string nexts;
    for (int i = 0; i < 12; ++i) nexts += "X ";
    const Run capped = run("ltlf --max-states 50 'F (a & " + nexts + "b)' 2>&1");
    CHECK(capped.status == 1);
    CHECK(capped.out.find("more than 50 states explored") != std::string::npos);
    CHECK(capped.out.find("--max-states") != std::string::npos);
    CHECK(run("ltlf --max-states 0 a 2>/dev/null").status == 2);
  }

  TEST_CASE("--help of every command states every default and marks required options") {
    if (!have_cli()) return;
    for (const char* command : {"", "plan", "ltlf", "bench", "bench plot", "bench merge"}) {
      const Run r = run(std::string(command) + " --help");
      CAPTURE(command);
      CHECK(r.status == 0);
      const auto bad = entries_without_default(r.out);
      for (const std::string& e : bad) MESSAGE("no default and not required: ", e);
      CHECK(bad.empty());
    }
    // The checker itself: it flags an option without a default, and passes the three kinds.
    CHECK(entries_without_default("Options:\n  --a UINT:INT>=0     a limit\n").size() == 1);
    CHECK(entries_without_default("Options:\n  --a UINT:INT>=0=3  three\n  --b TEXT REQUIRED"
                                  "  b\n  --c TEXT  c (default: none)\n")
              .empty());
    const Run plan = run("plan --help");
    CHECK(plan.out.find("--prior TEXT:{paper,paper-b}=paper") != std::string::npos);
    CHECK(plan.out.find("the benchmark to solve (required unless --problem)") != std::string::npos);
    CHECK(plan.out.find("--k UINT:INT>=1=1000") != std::string::npos);  // 0 is invalid
  }

  TEST_CASE("ltlf --help lists the operators of both syntaxes") {
    if (!have_cli()) return;
    const Run r = run("ltlf --help");
    CHECK(r.status == 0);
    for (const char* op : {"!", "X (strong next)", "WX (weak next)", "F (eventually)", "G (always)",
                           "U (until)", "R (release)", "W (weak until)", "& or &&", "| or ||",
                           "-> (implies)", "<-> (equivalence)", "true  false", "--syntax standard",
                           "--syntax spot", "X is weak next, X[!] strong next", "1, 0"}) {
      CAPTURE(op);
      CHECK(r.out.find(op) != std::string::npos);
    }
  }

  TEST_CASE("plan --help exits 0") {
    if (!have_cli()) return;
    const Run r = run("plan --help");
    CHECK(r.status == 0);
    CHECK(r.out.find("--env") != std::string::npos);
    CHECK(r.out.find("door-key") != std::string::npos);
  }
}
