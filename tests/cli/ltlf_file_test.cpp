// SPDX-License-Identifier: MIT
// `sabpi ltlf --file`: a formula from a file or standard input, of any length (beyond the
// 128 KB an argument may have), and the atoms beyond a planner's 32.

#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "sabpi_process.hpp"

namespace {

using sabpi::test::run;
using sabpi::test::scratch;

}  // namespace

TEST_SUITE("cli") {
  TEST_CASE("ltlf --file: a file, standard input, a 200 KB formula, 40 atoms") {
    if (!sabpi::test::have_cli()) return;
    const auto small = scratch("ltlf_file_small.ltlf");
    std::ofstream(small) << "(!door U correctkey)\n  & F door\n";
    const sabpi::test::Run from_file = run("ltlf --file '" + small.string() + "'");
    CHECK(from_file.status == 0);
    CHECK(from_file.out.find("states: 4") != std::string::npos);
    const sabpi::test::Run from_stdin = run("ltlf --file - < '" + small.string() + "'");
    CHECK(from_stdin.out == from_file.out);
    // G(p0 | p1 | ... ) over 40 atoms, padded with blanks past 200 KB: 2 states (the
    // disjunction holds everywhere, or the trap).
    std::string wide = "G(p0";
    for (int i = 1; i < 40; ++i) wide += " | p" + std::to_string(i);
    wide += std::string(200'000, ' ') + ")";
    const auto big = scratch("ltlf_file_big.ltlf");
    std::ofstream(big) << wide;
    const sabpi::test::Run dot = run("ltlf --format dot --file '" + big.string() + "'");
    CHECK(dot.status == 0);
    CHECK(dot.out.find("0 -> 1") != std::string::npos);
    CHECK(dot.out.find("2 ->") == std::string::npos);
    CHECK(run("ltlf --file /nonexistent/f.ltlf 2>&1").out.find("cannot open") != std::string::npos);
    CHECK(run("ltlf --file '" + small.string() + "' a 2>/dev/null").status == 2);
    CHECK(run("ltlf 2>/dev/null").status == 2);
  }
}
