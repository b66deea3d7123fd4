// SPDX-License-Identifier: MIT
// libFuzzer target: formula files, as `sabpi ltlf --file FILE` reads them.
//
// Input: the file's bytes. Any length goes to the parser in both syntaxes (a file has no
// length limit and may span lines: a ParseError is the only failure allowed); up to 48 bytes
// also go through the real command (`--file` on a scratch file, `--format dot`, a 256-state
// cap), which must give status 0, 1 (the cap) or 2 (a usage error), never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include <sabpi/ltlf/ltlf.hpp>

#include "command_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool parsed = false;
  for (const auto syntax : {sabpi::ltlf::Syntax::standard, sabpi::ltlf::Syntax::spot}) {
    try {
      const sabpi::ltlf::Formula f = sabpi::ltlf::parse(text, syntax);
      if (f.depth() > sabpi::ltlf::max_formula_depth) std::abort();
      parsed = true;
    } catch (const sabpi::ltlf::ParseError&) {
    }
  }
  if (size > 48) return parsed ? 0 : -1;
  const std::string path = "ltlf_file_fuzz_" + std::to_string(::getpid()) + ".ltlf";
  std::ofstream(path, std::ios::binary) << text;
  const std::vector<std::string> args{
      "sabpi", "ltlf",         "--file", path,       "--format",
      "dot",   "--max-states", "256",    "--syntax", size % 2 == 0 ? "spot" : "standard"};
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  std::streambuf* const saved = std::cout.rdbuf(out.rdbuf());
  const int status =
      sabpi::cli::registry().run(static_cast<int>(argv.size()), argv.data(), "0.0.0", out, err);
  std::cout.rdbuf(saved);
  std::remove(path.c_str());
  if (status < 0 || status > 2) std::abort();
  return 0;
}
