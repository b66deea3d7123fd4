// SPDX-License-Identifier: MIT
// The two reference evaluators of LTLf semantics agree: the recursive one (which follows the
// definitions) and the one pass per subformula that the fuzz target uses on deep formulas.

#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <ltlf/reference.hpp>

TEST_SUITE("ltlf") {
  TEST_CASE("reference: holds_everywhere agrees with holds at every position") {
    std::mt19937_64 rng(20261216);
    const std::vector<std::string> atoms{"a", "b", "c"};
    int compared = 0;
    for (int k = 0; k < 400; ++k) {
      const auto f = sabpi_test::random_formula(rng, 1 + static_cast<int>(rng() % 10), 3);
      std::vector<std::uint32_t> trace(1 + rng() % 6);
      for (auto& letter : trace) letter = static_cast<std::uint32_t>(rng() % 8);
      const std::vector<bool> all = sabpi_test::holds_everywhere(f, trace, atoms);
      REQUIRE(all.size() == trace.size());
      for (std::size_t i = 0; i < trace.size(); ++i, ++compared) {
        CAPTURE(i);
        CHECK(all[i] == sabpi_test::holds(f, trace, i, atoms));
      }
    }
    CHECK(compared > 1000);
  }
}
