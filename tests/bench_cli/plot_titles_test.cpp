// SPDX-License-Identifier: MIT
// `sabpi bench plot`'s figures say what grid they show (trials and time limit in the titles),
// and curves that stay at 0 are drawn clear of the frame, each visible where they coincide.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>
#include "cli/sabpi_process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sabpi::test;  // NOLINT: a test file

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_SUITE("bench_cli") {
  TEST_CASE("bench plot: titles name the trials and the time limit") {
    if (!have_cli()) return;
    const fs::path csv = scratch("titles.csv"), trace = scratch("titles_trace.csv"),
                   out = scratch("titles_plots");
    fs::remove_all(out);
    REQUIRE(run("bench --envs fork --algorithms sabpi --trials 2 --time 0.05 -q --no-bound --csv " +
                shell_quote(csv.string()) + " --trace " + shell_quote(trace.string()))
                .status == 0);
    REQUIRE(run("bench plot --csv " + shell_quote(csv.string()) + " --trace " +
                shell_quote(trace.string()) + " --out " + shell_quote(out.string()))
                .status == 0);
    CHECK(read_all(out / "values.svg").find("(2 trials, 0.05 s per run)") != std::string::npos);
    CHECK(read_all(out / "anytime.svg").find("(2 trials, 0.05 s per run)") != std::string::npos);
  }

  TEST_CASE("bench plot: curves at 0 run above the frame's bottom, coinciding ones all visible") {
    if (!have_cli()) return;
    const fs::path csv = scratch("zero.csv"), trace = scratch("zero_trace.csv"),
                   out = scratch("zero_plots");
    fs::remove_all(out);
    // One iteration of Door-Key reaches no key: every value is 0.
    REQUIRE(run("bench --envs door-key --algorithms sabpi,rrt --trials 1 --iterations 1 -q "
                "--no-bound --csv " +
                shell_quote(csv.string()) + " --trace " + shell_quote(trace.string()))
                .status == 0);
    REQUIRE(run("bench plot --csv " + shell_quote(csv.string()) + " --trace " +
                shell_quote(trace.string()) + " --out " + shell_quote(out.string()))
                .status == 0);
    const std::string svg = read_all(out / "anytime.svg");
    // The panel spans y = 90 .. 320 px (svg_plot.hpp's Layout) over values -0.03 .. 1.03, so 0
    // is at 320 - 230 * 0.03 / 1.06 = 313.49 px, 6.5 px above the frame.
    const std::regex line(
        R"re(<polyline fill="none" stroke="([^"]+)" stroke-width="([0-9.]+)"[^>]*points="([^"]+)")re");
    std::vector<double> widths;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator();
         ++it) {
      widths.push_back(std::stod((*it)[2]));
      std::istringstream pts((*it)[3]);
      for (std::string p; pts >> p;) {
        const double y = std::stod(p.substr(p.find(',') + 1));
        CHECK(y == doctest::Approx(313.49).epsilon(0.001));
      }
    }
    // Two algorithms, two curves, the first one drawn wider: both show.
    REQUIRE(widths.size() == 2);
    CHECK(widths[0] == doctest::Approx(4.5));
    CHECK(widths[1] == doctest::Approx(2));
  }
}
