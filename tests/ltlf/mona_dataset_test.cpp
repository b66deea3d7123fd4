// SPDX-License-Identifier: MIT
// The LTLf translation against MONA on formulas of the public LTLf synthesis benchmarks
// (tests/ltlf/data/README.md): the same language on non-empty traces and the same minimal size,
// for the automatic method and for the compositional and product translations alone.

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sabpi/ltlf/ltlf.hpp>

#include "../sanitized.hpp"
#include "mona_oracle.hpp"

namespace {

using sabpi::ltlf::Formula;

std::vector<std::string> dataset_files() {
  const std::string dir = std::string(SABPI_TEST_DIR) + "/data/synthesis/";
  std::ifstream index(dir + "index.txt");
  REQUIRE_MESSAGE(index.good(), "missing ", dir, "index.txt");
  std::vector<std::string> out;
  for (std::string line; std::getline(index, line);) {
    if (!line.empty()) out.push_back(dir + line);
  }
  return out;
}

Formula read_formula(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return sabpi::ltlf::parse(text.str(), sabpi::ltlf::Syntax::spot);
}

// Checks every `stride`-th file; returns the number checked.
std::size_t check_dataset(std::size_t stride) {
  const std::vector<std::string> files = dataset_files();
  CHECK(files.size() == 302);
  std::vector<std::string> picked;
  std::vector<Formula> formulas;
  for (std::size_t i = 0; i < files.size(); i += stride) {
    picked.push_back(files[i]);
    formulas.push_back(read_formula(files[i]));
  }
  const std::vector<sabpi_test::TableDfa> mona = sabpi_test::mona_dfas(formulas);
  REQUIRE(mona.size() == formulas.size());
  for (std::size_t i = 0; i < formulas.size(); ++i) {
    INFO("file: ", picked[i]);
    const std::size_t expected = sabpi_test::minimal_size_nonempty(mona[i]);
    for (const auto method :
         {sabpi::ltlf::TranslationMethod::automatic, sabpi::ltlf::TranslationMethod::compositional,
          sabpi::ltlf::TranslationMethod::product}) {
      INFO("method: ", method == sabpi::ltlf::TranslationMethod::automatic       ? "automatic"
                       : method == sabpi::ltlf::TranslationMethod::compositional ? "compositional"
                                                                                 : "product");
      const sabpi::ExplicitDfa dfa = sabpi::ltlf::to_dfa(formulas[i], {.method = method});
      const sabpi_test::TableDfa ours = sabpi_test::to_table(dfa);
      CHECK(sabpi_test::distinguishing_trace(ours, mona[i]).empty());
      CHECK(dfa.num_states() == expected);
    }
  }
  return formulas.size();
}

}  // namespace

TEST_SUITE("ltlf") {
  TEST_CASE("MONA: every sixth synthesis benchmark formula (51 of 302)") {
    // every 30th under the sanitizers (11 formulas): most of the time is MONA's
    if (sabpi::test::sanitized)
      CHECK(check_dataset(30) == 11);
    else
      CHECK(check_dataset(6) == 51);
  }

  // All 302 take MONA about two minutes on a loaded machine: run with SABPI_LTLF_FULL=1.
  TEST_CASE("MONA: all 302 synthesis benchmark formulas (SABPI_LTLF_FULL=1)") {
    if (std::getenv("SABPI_LTLF_FULL") == nullptr) return;
    CHECK(check_dataset(1) == 302);
  }
}
