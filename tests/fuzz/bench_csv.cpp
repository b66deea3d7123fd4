// SPDX-License-Identifier: MIT
// libFuzzer target: the files `sabpi bench merge` and `sabpi bench plot` read.
//
// Input: two CSV files separated by the first NUL byte. Both are parsed, merged, and the
// first is drawn as `bench plot` would (runs or trace, by its header). Every malformed input
// must be a UsageError (status 2 in the tool); anything else escaping, or a crash, is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "bench_files.hpp"

namespace bench = sabpi::cli::bench;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = std::min(input.find('\0'), input.size());
  const bench::KnownNames known{{"door-key", "fork", "rock-sample", "fire-detection"},
                                {"sabpi", "rrt", "sabrs", "mcts"}};
  std::size_t bytes = 0;
  const bench::EmitFigure emit = [&](const std::string&, const std::string& svg) {
    bytes += svg.size();
  };
  try {
    std::istringstream first{std::string(input.substr(0, nul))};
    std::vector<bench::CsvFile> files{bench::parse_csv(first, "a.csv")};
    if (nul < input.size()) {
      std::istringstream second{std::string(input.substr(nul + 1))};
      files.push_back(bench::parse_csv(second, "b.csv"));
    }
    try {
      bench::merge_csv(files, known);
    } catch (const sabpi::cli::UsageError&) {
    }
    if (bench::is_runs_header(files[0].header)) bench::plot_runs(files[0], known, emit);
    if (bench::is_trace_header(files[0].header)) bench::plot_trace(files[0], known, emit);
  } catch (const sabpi::cli::UsageError&) {
  }
  return 0;
}
