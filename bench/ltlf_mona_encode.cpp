// SPDX-License-Identifier: MIT
// Writes the MONA program (M2L-Str, the encoding of tests/ltlf/mona_oracle.hpp) of an LTLf
// formula file in Spot syntax to standard output; used by bench/bench_ltlf.sh.
#include <fstream>
#include <iostream>
#include <sstream>

#include <ltlf/mona_oracle.hpp>
#include <sabpi/ltlf/ltlf.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: ltlf_mona_encode FORMULA_FILE\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  try {
    const sabpi::ltlf::Formula f = sabpi::ltlf::parse(text.str(), sabpi::ltlf::Syntax::spot);
    sabpi_test::MonaEncoder encoder(sabpi::ltlf::atoms(f));
    std::cout << encoder.program(f);
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  return 0;
}
