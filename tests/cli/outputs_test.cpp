// SPDX-License-Identifier: MIT
// The tool's outputs survive mistakes and interrupts (docs/reliability.md): a bad path fails
// before anything is replaced, SIGINT and SIGTERM end with the policy so far written and
// status 130, and options that do not apply or do not exist are usage errors naming them.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/sabpi_process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sabpi::test;  // NOLINT: a test file

// An empty scratch directory of its own.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = scratch(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Temporary files (".<name>.tmp-<pid>-<n>") left in `dir`.
int temporaries_in(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
  return n;
}

// Runs `sabpi <args>` in the background, sends `signals` (e.g. "-INT") after `seconds`, and
// returns the exit status that `wait` reports.
int run_and_signal(const std::string& args, const std::string& signals, double seconds) {
  const Run r = run(args + " & pid=$!; sleep " + std::to_string(seconds) + "; for s in " + signals +
                    "; do kill $s $pid; done; wait $pid; echo $?");
  return std::stoi(r.out.substr(r.out.find_last_not_of("0123456789\n") + 1));
}

}  // namespace

TEST_SUITE("cli") {
  TEST_CASE("plan: an unknown option is named with the closest valid one") {
    if (!have_cli()) return;
    const Run r = run("plan --envv door-key 2>&1");
    CHECK(r.status == 2);
    CHECK(r.out.find("unknown option '--envv' (did you mean '--env'?)") != std::string::npos);
    CHECK(r.out.find("--env is required") == std::string::npos);
    const Run b = run("bench merge --output x.csv a.csv 2>&1");
    CHECK(b.status == 2);
    CHECK(b.out.find("unknown option '--output' (did you mean '--out'?)") != std::string::npos);
    // Values that look like options are left to the option's own check.
    CHECK(run("plan --env door-key --c -1 --iterations 1 -q 2>&1").out.find("unknown") ==
          std::string::npos);
  }

  TEST_CASE("plan: options that do not apply are usage errors naming them") {
    if (!have_cli()) return;
    const Run prior = run("plan --env fork --prior paper-b --iterations 1 -q 2>&1");
    CHECK(prior.status == 2);
    CHECK(prior.out.find("--prior paper-b does not apply") != std::string::npos);
    CHECK(run("plan --env rock-sample --prior paper-b --iterations 1 -q >/dev/null").status == 0);
    const Run k = run("plan --env fork --algorithm mcts --k 5 --iterations 1 -q 2>&1");
    CHECK(k.status == 2);
    CHECK(k.out.find("--k does not apply: --algorithm mcts") != std::string::npos);
    CHECK(run("plan --env fork --algorithm rrt --c 0.5 --iterations 1 -q 2>/dev/null").status == 2);
    const Run threads = run("plan --env fork --algorithm mcts --threads 2 --iterations 1 -q 2>&1");
    CHECK(threads.status == 2);
    CHECK(threads.out.find("--threads does not apply: --algorithm mcts") != std::string::npos);
    const Run trees = run("plan --env fork --algorithm mcts --trees 2 --iterations 1 -q 2>&1");
    CHECK(trees.status == 2);
    CHECK(trees.out.find("--trees does not apply: --algorithm mcts") != std::string::npos);
    const Run share =
        run("plan --env fork --algorithm mcts --share-every 5 --iterations 1 -q 2>&1");
    CHECK(share.status == 2);
    CHECK(share.out.find("--share-every does not apply: --algorithm mcts") != std::string::npos);
  }

  TEST_CASE("plan --threads and --trees: the same solve for any thread count, both sound") {
    if (!have_cli()) return;
    const auto json = [](const std::string& args) {
      const Run r = run("plan --env rock-sample --iterations 6 --report json -q " + args);
      REQUIRE(r.status == 0);
      return r.out;
    };
    const auto field = [](const std::string& out, const std::string& key) {
      const auto at = out.find("\"" + key + "\":");
      REQUIRE(at != std::string::npos);
      return out.substr(at, out.find(',', at) - at);
    };
    const auto same = [&](const std::string& a, const std::string& b) {
      for (const char* key : {"value", "nodes", "expansions", "beliefs", "policy_nodes"})
        CHECK(field(a, key) == field(b, key));
    };
    // One shared tree: any thread count from 2 on.
    const std::string two = json("--threads 2 --trees 1"), three = json("--threads 3 --trees 1");
    CHECK(field(two, "threads") == "\"threads\":2");
    CHECK(field(three, "threads") == "\"threads\":3");
    CHECK(field(two, "trees") == "\"trees\":1");
    same(two, three);
    // Several trees (by default one per thread): the tree count decides, not the threads.
    const std::string forest = json("--threads 3");
    CHECK(field(forest, "trees") == "\"trees\":3");
    CHECK(field(forest, "share_every") == "\"share_every\":20");
    CHECK(field(json("--threads 3 --share-every 1"), "share_every") == "\"share_every\":1");
    same(forest, json("--threads 1 --trees 3"));
    same(forest, json("--threads 2 --trees 3"));
    CHECK(field(json("--threads 1"), "threads") == "\"threads\":1");
    CHECK(field(json("--threads 1"), "trees") == "\"trees\":1");
    // The text report names the thread and tree counts when they are not 1.
    const Run text = run("plan --env fork --iterations 2 --threads 2 -q");
    CHECK(text.out.find(", threads 2, trees 2)") != std::string::npos);
    // and says that the iterations and nodes are all the trees'
    CHECK(text.out.find(" over 2 trees\nnodes        ") != std::string::npos);
    CHECK(text.out.find(" over 2 trees (policy: ") != std::string::npos);
    const Run evaluated = run("plan --env fork --iterations 20 --threads 2 --evaluate 2000 -q");
    CHECK(evaluated.status == 0);  // status 1 if Monte Carlo left the policy
    const Run shared =
        run("plan --env fork --iterations 20 --threads 2 --trees 1 --evaluate 2000 -q");
    CHECK(shared.status == 0);
  }

  TEST_CASE("plan: a bad output path fails before anything is replaced") {
    if (!have_cli()) return;
    const fs::path dir = fresh_dir("outputs_bad_path");
    const fs::path old = dir / "old.json";
    std::ofstream(old) << "{\"old\": 1}\n";
    const Run r = run("plan --env fork --iterations 3 -q --policy-json " + shell_path(old) +
                      " --svg /nonexistent-dir/x.svg 2>&1");
    CHECK(r.status == 1);
    CHECK(r.out.find("/nonexistent-dir/x.svg") != std::string::npos);
    CHECK(file_text(old) == "{\"old\": 1}\n");
    CHECK(temporaries_in(dir) == 0);
    // A successful run replaces it whole.
    REQUIRE(
        run("plan --env fork --iterations 3 -q --policy-json " + shell_path(old) + " >/dev/null")
            .status == 0);
    CHECK(nlohmann::json::parse(file_text(old)).contains("nodes"));
    CHECK(temporaries_in(dir) == 0);
  }

  TEST_CASE("plan: SIGINT during --evaluate reports and writes the policy, status 130") {
    if (!have_cli()) return;
    const fs::path dir = fresh_dir("outputs_sigint");
    const fs::path policy = dir / "p.json", report = dir / "report.json";
    // 10^8 Monte-Carlo runs take minutes: the signal arrives during the evaluation.
    const int status = run_and_signal(
        "plan --env door-key --iterations 3 -q --evaluate 100000000 "
        "--report json --policy-json " +
            shell_path(policy) + " > " + shell_path(report),
        "-INT", 1.5);
    CHECK(status == 130);
    const auto j = nlohmann::json::parse(file_text(report));
    CHECK(j["interrupted"] == true);
    CHECK(j["mc_runs"].get<std::size_t>() < 100000000);
    const auto p = nlohmann::json::parse(file_text(policy));
    CHECK(p["value"].get<double>() == j["value"].get<double>());
    CHECK(temporaries_in(dir) == 0);
  }

  TEST_CASE("plan: SIGTERM during a solve stops it with the policy so far") {
    if (!have_cli()) return;
    const fs::path dir = fresh_dir("outputs_sigterm");
    const fs::path policy = dir / "p.json", report = dir / "report.json";
    const int status =
        run_and_signal("plan --env rock-sample --time 60 -q --report json --policy-json " +
                           shell_path(policy) + " > " + shell_path(report),
                       "-TERM", 1.5);
    CHECK(status == 130);
    const auto j = nlohmann::json::parse(file_text(report));
    CHECK(j["stop_reason"] == "stop_request");
    CHECK(j["seconds"].get<double>() < 30);
    CHECK(nlohmann::json::parse(file_text(policy))["value"].get<double>() ==
          j["value"].get<double>());
    // A second signal ends it at once, or finds it done: either way no partial policy file
    // and no temporary file. (Which one happens is a race: writing the policy takes
    // milliseconds.)
    fs::remove(policy);
    const int twice = run_and_signal(
        "plan --env rock-sample --time 60 -q --policy-json " + shell_path(policy) + " > /dev/null",
        "-INT -INT", 1.5);
    CHECK(twice == 130);
    if (fs::exists(policy)) CHECK(nlohmann::json::parse(file_text(policy)).contains("value"));
    CHECK(temporaries_in(dir) == 0);
  }
}
