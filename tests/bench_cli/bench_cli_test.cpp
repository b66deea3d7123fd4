// SPDX-License-Identifier: MIT
// The `sabpi bench` command on the real binary (docs/experiments.md): the CSV of a tiny grid,
// the shared prior of a trial, shards merged back into the unsharded grid, usage errors, the
// reproduction of a row by `sabpi plan`, and the SVG figures of `bench plot`.
//
// The binary is found as tests/cli/cli_test.cpp finds it: <dirname of this executable>/../bin/
// sabpi, or $SABPI_EXECUTABLE. This executable does not depend on the `sabpi` target: build
// both (a full build does). A tree configured with SABPI_BUILD_TOOLS=OFF has no binary: the
// tests then pass with a message saying so.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include <set>
#include <sstream>
#include <string>
#include <vector>
#include "cli/sabpi_process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sabpi::test;  // NOLINT: a test file

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// A CSV as a header and rows of named fields.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

Csv read_csv(const fs::path& p) {
  std::ifstream in(p);
  REQUIRE_MESSAGE(in, "cannot read ", p.string());
  Csv csv;
  std::string line;
  REQUIRE(std::getline(in, line));
  csv.header = split(line);
  while (std::getline(in, line)) {
    const auto fields = split(line);
    REQUIRE_MESSAGE(fields.size() == csv.header.size(), "row: ", line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < fields.size(); ++i) row[csv.header[i]] = fields[i];
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

// The file without the column `drop` (by name), as lines.
std::vector<std::string> without_column(const fs::path& p, const std::string& drop) {
  const Csv csv = read_csv(p);
  std::vector<std::string> lines;
  for (const auto& row : csv.rows) {
    std::string line;
    for (const auto& c : csv.header)
      if (c != drop) line += row.at(c) + ",";
    lines.push_back(line);
  }
  return lines;
}

const std::vector<std::string> columns = {
    "env",         "algorithm",  "trial", "seed",    "prior_seed",      "time_limit", "value",
    "upper_bound", "iterations", "nodes", "seconds", "iteration_limit", "base_seed",  "version"};

const std::string tiny_grid =
    "bench --envs door-key,fork --algorithms sabpi,rrt --trials 2 "
    "--iterations 3 -q";

// A small XML well-formedness check: one root element, every tag closed in order, quoted
// attribute values, only the five predefined entities.
std::string xml_error(const std::string& text) {
  std::vector<std::string> open;
  bool root_seen = false;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '&') {
      const std::size_t semi = text.find(';', i);
      if (semi == std::string::npos) return "unterminated entity";
      const std::string e = text.substr(i, semi - i + 1);
      if (e != "&amp;" && e != "&lt;" && e != "&gt;" && e != "&quot;" && e != "&apos;")
        return "unknown entity " + e;
      i = semi + 1;
      continue;
    }
    if (text[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(text[i])))
        return "text outside the root";
      ++i;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0) {
      const std::size_t end = text.find("?>", i);
      if (end == std::string::npos) return "unterminated declaration";
      i = end + 2;
      continue;
    }
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (!tag.empty() && tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return "mismatched </" + tag.substr(1);
      open.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    const std::string name = tag.substr(0, tag.find_first_of(" \n\t"));
    if (name.empty()) return "empty tag name";
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) return "unbalanced quotes in <" + name;
    if (open.empty()) {
      if (root_seen) return "a second root element <" + name;
      root_seen = true;
    }
    if (!self_closing) open.push_back(name);
  }
  if (!open.empty()) return "unclosed <" + open.back();
  return root_seen ? "" : "no root element";
}

}  // namespace

TEST_SUITE("bench_cli") {
  TEST_CASE("bench: a tiny grid, one row per run, the same prior within a trial") {
    if (!have_cli()) return;
    const fs::path csv = scratch("tiny.csv"), err = scratch("tiny_progress.txt");
    fs::remove(csv);
    const Run r = run(tiny_grid.substr(0, tiny_grid.size() - 3) + " --csv " + shell_path(csv) +
                      " 2>" + shell_path(err));
    REQUIRE(r.status == 0);
    const Csv c = read_csv(csv);
    CHECK(c.header == columns);
    REQUIRE(c.rows.size() == 8);
    // Grid order: for trial, for env, for algorithm.
    const std::vector<std::string> order = {"door-key", "fork"};
    for (std::size_t i = 0; i < 8; ++i) {
      const auto& row = c.rows[i];
      CAPTURE(i);
      CHECK(row.at("trial") == std::to_string(i / 4));
      CHECK(row.at("env") == order[(i / 2) % 2]);
      CHECK(row.at("algorithm") == (i % 2 == 0 ? "sabpi" : "rrt"));
      CHECK(row.at("time_limit").empty());
      CHECK(row.at("iterations") == "3");
      const double value = std::stod(row.at("value"));
      CHECK(value >= 0);
      CHECK(value <= 1);
      if (!row.at("upper_bound").empty()) CHECK(value <= std::stod(row.at("upper_bound")) + 1e-9);
      CHECK(std::stoull(row.at("nodes")) > 0);
      CHECK(std::stod(row.at("seconds")) >= 0);
    }
    std::set<std::string> trial_priors;
    for (std::size_t t = 0; t < 2; ++t) {
      std::set<std::string> priors, seeds;
      for (std::size_t i = 4 * t; i < 4 * t + 4; ++i) {
        priors.insert(c.rows[i].at("prior_seed"));
        seeds.insert(c.rows[i].at("seed"));
      }
      CHECK(priors.size() == 1);  // every algorithm and environment of a trial
      CHECK(seeds.size() == 1);
      trial_priors.insert(*priors.begin());
    }
    CHECK(trial_priors.size() == 2);  // trials differ
    // The bound depends on (env, prior) only.
    CHECK(c.rows[0].at("upper_bound") == c.rows[1].at("upper_bound"));
    CHECK(c.rows[2].at("upper_bound") == c.rows[3].at("upper_bound"));

    // Progress: plain lines (stderr is a file), one per run.
    const std::string progress = file_text(err);
    INFO("stderr: ", progress);
    CHECK(progress.find('\r') == std::string::npos);
    CHECK(progress.find("run 1/8 door-key sabpi trial 0  value ") != std::string::npos);
    CHECK(progress.find("run 8/8 fork rrt trial 1  value ") != std::string::npos);

    // The same command gives the same rows (but for the seconds).
    const fs::path again = scratch("tiny_again.csv");
    REQUIRE(run(tiny_grid + " --csv " + shell_path(again) + " 2>/dev/null").status == 0);
    CHECK(without_column(csv, "seconds") == without_column(again, "seconds"));
  }

  TEST_CASE("bench: shards 1/2 and 2/2 merged are the unsharded grid") {
    if (!have_cli()) return;
    const fs::path all = scratch("all.csv"), all_trace = scratch("all_trace.csv");
    REQUIRE(
        run(tiny_grid + " --csv " + shell_path(all) + " --trace " + shell_path(all_trace)).status ==
        0);
    std::vector<fs::path> shards, traces;
    for (int i = 1; i <= 2; ++i) {
      shards.push_back(scratch("shard" + std::to_string(i) + ".csv"));
      traces.push_back(scratch("shard" + std::to_string(i) + "_trace.csv"));
      REQUIRE(run(tiny_grid + " --shard " + std::to_string(i) + "/2 --csv " +
                  shell_path(shards.back()) + " --trace " + shell_path(traces.back()))
                  .status == 0);
      CHECK(read_csv(shards.back()).rows.size() == 4);
    }
    const fs::path merged = scratch("merged.csv"), merged_trace = scratch("merged_trace.csv");
    // Inputs in any order.
    const Run m = run("bench merge -o " + shell_path(merged) + " " + shell_path(shards[1]) + " " +
                      shell_path(shards[0]));
    INFO("merge: ", m.out);
    REQUIRE(m.status == 0);
    CHECK(read_csv(merged).header == columns);
    CHECK(without_column(merged, "seconds") == without_column(all, "seconds"));
    REQUIRE(run("bench merge -o " + shell_path(merged_trace) + " " + shell_path(traces[0]) + " " +
                shell_path(traces[1]))
                .status == 0);
    CHECK(without_column(merged_trace, "seconds") == without_column(all_trace, "seconds"));

    // A run in two inputs is rejected.
    const Run dup = run("bench merge -o " + shell_path(scratch("dup.csv")) + " " +
                        shell_path(shards[0]) + " " + shell_path(shards[0]) + " 2>&1");
    CHECK(dup.status == 2);
    CHECK(dup.out.find("duplicate") != std::string::npos);
    // So is a mix of a runs CSV and a trace.
    CHECK(run("bench merge -o " + shell_path(scratch("mix.csv")) + " " + shell_path(shards[0]) +
              " " + shell_path(traces[1]) + " 2>/dev/null")
              .status == 2);
  }

  TEST_CASE("bench merge: the output is required, never an input, settings must agree") {
    if (!have_cli()) return;
    std::vector<fs::path> shards;
    for (int i = 1; i <= 2; ++i) {
      shards.push_back(scratch("guard" + std::to_string(i) + ".csv"));
      REQUIRE(
          run(tiny_grid + " --shard " + std::to_string(i) + "/2 --csv " + shell_path(shards.back()))
              .status == 0);
    }
    const std::string first = file_text(shards[0]);
    // The old mistake: the output name forgotten, the first shard taken for it.
    const Run forgot =
        run("bench merge " + shell_path(shards[0]) + " " + shell_path(shards[1]) + " 2>&1");
    CHECK(forgot.status == 2);
    CHECK(forgot.out.find("the output is required") != std::string::npos);
    CHECK(file_text(shards[0]) == first);
    const Run self = run("bench merge -o " + shell_path(shards[0]) + " " + shell_path(shards[0]) +
                         " " + shell_path(shards[1]) + " 2>&1");
    CHECK(self.status == 2);
    CHECK(self.out.find("is also an input") != std::string::npos);
    CHECK(file_text(shards[0]) == first);
    // A shard run with another iteration limit, or another base seed: refused.
    const fs::path other = scratch("guard_other.csv");
    REQUIRE(run("bench --envs door-key,fork --algorithms sabpi,rrt --trials 2 --iterations 4 -q "
                "--shard 2/2 --csv " +
                shell_path(other))
                .status == 0);
    const Run mixed = run("bench merge -o " + shell_path(scratch("guard_out.csv")) + " " +
                          shell_path(shards[0]) + " " + shell_path(other) + " 2>&1");
    CHECK(mixed.status == 2);
    CHECK(mixed.out.find("iteration_limit '4'") != std::string::npos);
    CHECK(!fs::exists(scratch("guard_out.csv")));
    REQUIRE(run(tiny_grid + " --base-seed 9 --shard 2/2 --csv " + shell_path(other)).status == 0);
    CHECK(run("bench merge -o " + shell_path(scratch("guard_out.csv")) + " " +
              shell_path(shards[0]) + " " + shell_path(other) + " 2>&1")
              .out.find("base_seed") != std::string::npos);
    // Files of sabpi 0.1 (no settings columns) still merge and plot.
    const fs::path v1 = scratch("guard_v1.csv");
    std::ofstream(v1) << "env,algorithm,trial,seed,prior_seed,time_limit,value,upper_bound,"
                         "iterations,nodes,seconds\nfork,sabpi,0,1,2,1,0.5,0.9,10,100,1.0\n";
    CHECK(run("bench merge -o " + shell_path(scratch("guard_v1_out.csv")) + " " + shell_path(v1) +
              " >/dev/null")
              .status == 0);
    CHECK(file_text(scratch("guard_v1_out.csv")) == file_text(v1));
  }

  TEST_CASE("bench merge: traces carry the settings; those of other experiments are refused") {
    if (!have_cli()) return;
    const fs::path a = scratch("trace_a.csv"), b = scratch("trace_b.csv");
    REQUIRE(run(tiny_grid + " --shard 1/2 --csv " + shell_path(scratch("trace_a_runs.csv")) +
                " --trace " + shell_path(a))
                .status == 0);
    REQUIRE(run("bench --envs door-key,fork --algorithms sabpi,rrt --trials 2 --iterations 4 -q "
                "--no-bound --shard 2/2 --csv " +
                shell_path(scratch("trace_b_runs.csv")) + " --trace " + shell_path(b))
                .status == 0);
    const std::string text = file_text(a);
    CHECK(text.rfind("env,algorithm,trial,seconds,value,time_limit,iteration_limit,base_seed,"
                     "version\n",
                     0) == 0);
    const Run mixed = run("bench merge -o " + shell_path(scratch("trace_out.csv")) + " " +
                          shell_path(a) + " " + shell_path(b) + " 2>&1");
    CHECK(mixed.status == 2);
    CHECK(mixed.out.find("iteration_limit '4'") != std::string::npos);
    CHECK(!fs::exists(scratch("trace_out.csv")));
    // A trace of sabpi 0.1 (no settings) still merges.
    const fs::path v1 = scratch("trace_v1.csv");
    std::ofstream(v1) << "env,algorithm,trial,seconds,value\nfork,sabpi,0,0.5,0.25\n";
    CHECK(run("bench merge -o " + shell_path(scratch("trace_v1_out.csv")) + " " + shell_path(v1) +
              " >/dev/null")
              .status == 0);
    CHECK(file_text(scratch("trace_v1_out.csv")) == file_text(v1));
  }

  /// The header of a runs CSV, for the hand-written ones of the plot tests.
  constexpr const char* runs_header =
      "env,algorithm,trial,seed,prior_seed,time_limit,value,upper_bound,iterations,nodes,"
      "seconds,iteration_limit,base_seed,version\n";

  TEST_CASE("bench plot: values outside [0, 1], unknown envs and empty CSVs are errors") {
    if (!have_cli()) return;
    struct Case {
      const char* name;
      std::string rows;
      const char* message;
    };
    for (const Case& c :
         {Case{"value", "fork,sabpi,0,1,2,,1.7,0.9,10,100,1.0,10,1,x\n", "not a probability"},
          Case{"bound", "fork,sabpi,0,1,2,,0.5,-0.1,10,100,1.0,10,1,x\n", "not a probability"},
          Case{"env", "forks,sabpi,0,1,2,,0.5,0.9,10,100,1.0,10,1,x\n", "unknown env 'forks'"},
          Case{"empty", "", "no rows"}}) {
      CAPTURE(c.name);
      const fs::path csv = scratch(std::string("plot_bad_") + c.name + ".csv"),
                     out = scratch(std::string("plot_bad_") + c.name);
      fs::remove_all(out);
      std::ofstream(csv) << runs_header << c.rows;
      const Run r =
          run("bench plot --csv " + shell_path(csv) + " --out " + shell_path(out) + " 2>&1");
      INFO("output: ", r.out);
      CHECK(r.status == 2);
      CHECK(r.out.find(c.message) != std::string::npos);
      CHECK(!fs::exists(out / "values.svg"));
    }
  }

  TEST_CASE("bench plot: a probability off [0, 1] by rounding alone is plotted") {
    if (!have_cli()) return;
    // A normalised prior can sum to 1 + 2^-52 (the 30-trial grid of docs/results.md had two
    // Door-Key trials worth 1.0000000000000002); 1e-9 and more is an error (above).
    const fs::path csv = scratch("plot_rounding.csv"), out = scratch("plot_rounding");
    fs::remove_all(out);
    std::ofstream(csv) << runs_header
                       << "door-key,sabpi,0,1,2,,1.0000000000000002,1.0000000000000002,10,100,"
                          "1.0,10,1,x\nfork,sabpi,0,1,2,,-1e-17,0.9,10,100,1.0,10,1,x\n";
    const Run r =
        run("bench plot --csv " + shell_path(csv) + " --out " + shell_path(out) + " 2>&1");
    INFO("output: ", r.out);
    CHECK(r.status == 0);
    CHECK(fs::exists(out / "values.svg"));
  }

  TEST_CASE("bench: SIGINT ends the grid with the finished runs written, status 130") {
    if (!have_cli()) return;
    const fs::path csv = scratch("interrupted.csv");
    fs::remove(csv);
    // Runs of 1 s each; the signal comes during the third.
    const Run r =
        run("bench --envs fork --algorithms sabpi --trials 5 --time 1 --no-bound -q "
            "--csv " +
            shell_path(csv) + " & pid=$!; sleep 2.5; kill -INT $pid; wait $pid; echo $?");
    CHECK(r.out == "130\n");
    const Csv c = read_csv(csv);
    CHECK(c.header == columns);
    CHECK(c.rows.size() >= 1);
    CHECK(c.rows.size() <= 2);  // the interrupted run is not recorded
  }

  TEST_CASE("bench: usage errors are status 2") {
    if (!have_cli()) return;
    const std::string csv = " --csv " + shell_path(scratch("bad.csv"));
    for (const char* args :
         {"--shard 3/2", "--shard 0/2", "--shard 1/0", "--shard x", "--envs nope",
          "--algorithms sabpi,nope", "--trials 0", "--iterations 0", "--time -1"}) {
      CAPTURE(args);
      const std::string extra = std::string(args).find("--iterations") != std::string::npos ||
                                        std::string(args).find("--time") != std::string::npos
                                    ? ""
                                    : " --iterations 1";
      const Run r = run("bench --trials 1 " + std::string(args) + extra + csv + " -q 2>&1");
      INFO("output: ", r.out);
      CHECK(r.status == 2);
      CHECK(r.out.find("run 'sabpi bench --help'") != std::string::npos);
    }
    CHECK(run("bench --trials 1 --iterations 1 --time 1" + csv + " -q 2>/dev/null").status == 2);
    CHECK(run("bench --trials 1" + csv + " -q 2>/dev/null").status == 2);      // no limit
    CHECK(run("bench --iterations 1" + csv + " -q 2>/dev/null").status == 2);  // no --trials
    CHECK(run("bench --trials 1 --iterations 1 -q 2>/dev/null").status == 2);  // no --csv
    CHECK(run("bench --help").status == 0);
    // An unwritable output is a failed request, status 1.
    CHECK(run("bench --trials 1 --iterations 1 --envs fork --algorithms rrt -q --csv "
              "/nonexistent-dir/x.csv 2>/dev/null")
              .status == 1);
  }

  TEST_CASE("bench: all algorithms, in canonical order whatever the list's order") {
    if (!have_cli()) return;
    const fs::path all = scratch("algorithms_all.csv"), listed = scratch("algorithms_listed.csv");
    REQUIRE(run("bench --envs fork --algorithms all --trials 1 --iterations 1 -q --no-bound "
                "--csv " +
                shell_path(all))
                .status == 0);
    const Csv c = read_csv(all);
    std::vector<std::string> names;
    for (const auto& row : c.rows) names.push_back(row.at("algorithm"));
    CHECK(names == std::vector<std::string>{"sabpi", "rrt", "sabrs", "mcts"});
    REQUIRE(run("bench --envs fork --algorithms mcts,sabrs,rrt,sabpi,rrt --trials 1 "
                "--iterations 1 -q --no-bound --csv " +
                shell_path(listed))
                .status == 0);
    CHECK(without_column(all, "seconds") == without_column(listed, "seconds"));
  }

  TEST_CASE("bench: sabpi plan reproduces a row from its seeds") {
    if (!have_cli()) return;
    const fs::path csv = scratch("reproduce.csv");
    REQUIRE(run("bench --envs fork --algorithms rrt --trials 1 --iterations 4 --base-seed 5 -q "
                "--no-bound --csv " +
                shell_path(csv))
                .status == 0);
    const Csv c = read_csv(csv);
    REQUIRE(c.rows.size() == 1);
    const auto& row = c.rows[0];
    CHECK(row.at("upper_bound").empty());
    const Run p = run("plan --env fork --algorithm rrt --iterations 4 --report json -q --seed " +
                      row.at("seed") + " --prior-seed " + row.at("prior_seed"));
    REQUIRE(p.status == 0);
    const auto j = nlohmann::json::parse(p.out);
    CHECK(j["value"].get<double>() == std::stod(row.at("value")));
    CHECK(std::to_string(j["nodes"].get<std::size_t>()) == row.at("nodes"));
  }

  TEST_CASE("bench plot: well-formed SVG figures") {
    if (!have_cli()) return;
    const fs::path csv = scratch("plot.csv"), trace = scratch("plot_trace.csv"),
                   out = scratch("plots");
    fs::remove_all(out);
    REQUIRE(run(tiny_grid + " --csv " + shell_path(csv) + " --trace " + shell_path(trace)).status ==
            0);
    const Run r = run("bench plot --csv " + shell_path(csv) + " --trace " + shell_path(trace) +
                      " --out " + shell_path(out));
    INFO("stdout: ", r.out);
    REQUIRE(r.status == 0);
    for (const char* name : {"values.svg", "ratio.svg", "anytime.svg"}) {
      CAPTURE(name);
      const fs::path file = out / name;
      REQUIRE(fs::exists(file));
      const std::string svg = file_text(file);
      CHECK(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\"") != std::string::npos);
      CHECK(xml_error(svg).empty());
      CHECK(svg.find("door-key") != std::string::npos);  // a panel per environment
      CHECK(svg.find("fork") != std::string::npos);
      if (std::string(name) != "anytime.svg") CHECK(svg.find("rrt") != std::string::npos);
    }
    // With a system XML parser at hand, ask it too.
    if (std::system("python3 -c 'import xml.dom.minidom' >/dev/null 2>&1") == 0) {
      for (const char* name : {"values.svg", "ratio.svg", "anytime.svg"}) {
        CAPTURE(name);
        CHECK(std::system(("python3 -c 'import sys, xml.dom.minidom; "
                           "xml.dom.minidom.parse(sys.argv[1])' " +
                           shell_path(out / name))
                              .c_str()) == 0);
      }
    }
    // Without the bound and the trace: values.svg only.
    const fs::path bare_csv = scratch("plot_bare.csv"), bare = scratch("plots_bare");
    fs::remove_all(bare);
    REQUIRE(run("bench --envs fork --algorithms rrt --trials 1 --iterations 1 -q --no-bound "
                "--csv " +
                shell_path(bare_csv))
                .status == 0);
    REQUIRE(run("bench plot --csv " + shell_path(bare_csv) + " --out " + shell_path(bare)).status ==
            0);
    CHECK(fs::exists(bare / "values.svg"));
    CHECK(!fs::exists(bare / "ratio.svg"));
    CHECK(!fs::exists(bare / "anytime.svg"));
    CHECK(
        run("bench plot --csv " + shell_path(trace) + " --out " + shell_path(bare) + " 2>/dev/null")
            .status == 2);

    // A value that parses but cannot be placed (nan, inf) is refused with its row.
    std::string rows = file_text(bare_csv);
    const auto header_end = rows.find('\n') + 1;
    std::string header = rows.substr(0, header_end), row = rows.substr(header_end);
    const auto columns = [](const std::string& line) {
      std::vector<std::string> out;
      std::size_t at = 0;
      for (std::size_t comma; (comma = line.find(',', at)) != std::string::npos; at = comma + 1)
        out.push_back(line.substr(at, comma - at));
      out.push_back(line.substr(at, line.find('\n', at) - at));
      return out;
    };
    const auto names = columns(header), values = columns(row);
    const auto value_at = std::find(names.begin(), names.end(), "value") - names.begin();
    REQUIRE(value_at < static_cast<std::ptrdiff_t>(values.size()));
    for (const char* bad : {"nan", "inf"}) {
      CAPTURE(bad);
      std::string line;
      for (std::size_t i = 0; i < values.size(); ++i)
        line += (i ? "," : "") + (static_cast<std::ptrdiff_t>(i) == value_at ? bad : values[i]);
      const fs::path bad_csv = scratch(std::string("plot_") + bad + ".csv");
      std::ofstream(bad_csv) << header << line << '\n';
      const Run r =
          run("bench plot --csv " + shell_path(bad_csv) + " --out " + shell_path(bare) + " 2>&1");
      CHECK(r.status == 2);
      CHECK(r.out.find("bad number '" + std::string(bad) + "' in column value") !=
            std::string::npos);
    }
  }
}
