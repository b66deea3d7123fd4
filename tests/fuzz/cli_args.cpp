// SPDX-License-Identifier: MIT
// libFuzzer target: the option strings of the `sabpi` tool.
//
// Input: NUL-separated arguments. They go (1) to `sabpi ltlf` through the tool's own registry
// and CLI11 (parse errors must give status 2, never a crash; the formula is capped at 40 bytes
// so that a translation stays small), and (2) each to the parsers of `bench`'s options
// (--envs/--algorithms lists, --shard i/n, integers and numbers).
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "bench_files.hpp"
#include "command_registry.hpp"

namespace bench = sabpi::cli::bench;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 160) return -1;
  std::vector<std::string> args{"sabpi"};
  std::string arg;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(arg);
      arg.clear();
    } else {
      arg += static_cast<char>(data[i]);
    }
  }
  args.push_back(arg);

  const std::vector<std::string> known{"door-key", "fork", "rock-sample", "fire-detection"};
  for (const std::string& a : args) {
    try {
      (void)bench::select(a, known, "--envs");
    } catch (const sabpi::cli::UsageError&) {
    }
    bench::Shard shard;
    if (bench::shard_error(a, &shard).empty() && (shard.index < 1 || shard.index > shard.count))
      std::abort();
    (void)bench::parse_uint(a);
    (void)bench::parse_double(a);
  }

  for (const std::string& a : args)
    if (a.size() > 40) return 0;
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  std::streambuf* const saved = std::cout.rdbuf(out.rdbuf());
  const int status =
      sabpi::cli::registry().run(static_cast<int>(argv.size()), argv.data(), "0.0.0", out, err);
  std::cout.rdbuf(saved);
  if (status < 0 || status > 2) std::abort();
  return 0;
}
