// SPDX-License-Identifier: MIT
// libFuzzer target: the LTLf parser on arbitrary text, in both syntaxes.
//
// Properties: parse either returns a formula or throws ParseError (nothing else, no crash);
// a parsed formula respects max_formula_depth, and its printed form reads back as the same
// formula (to_string is documented to be parse's inverse, in the standard syntax).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <sabpi/ltlf/ltlf.hpp>

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void parse_one(std::string_view text, sabpi::ltlf::Syntax syntax) {
  sabpi::ltlf::Formula f;
  try {
    f = sabpi::ltlf::parse(text, syntax);
  } catch (const sabpi::ltlf::ParseError&) {
    return;
  }
  check(f.depth() <= sabpi::ltlf::max_formula_depth);
  const std::string printed = f.to_string();
  check(sabpi::ltlf::parse(printed, sabpi::ltlf::Syntax::standard) == f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  parse_one(text, sabpi::ltlf::Syntax::standard);
  parse_one(text, sabpi::ltlf::Syntax::spot);
  return 0;
}
