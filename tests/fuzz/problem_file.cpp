// SPDX-License-Identifier: MIT
// libFuzzer target: problem files (tools/sabpi/problem_file.hpp, docs/problem-files.md).
//
// Any input either parses into a Scenario whose problem builds, or throws ProblemFileError
// with a message that names the file; nothing else may escape, crash or leak. A file that
// parses is built a second time and its problem is checked against the scenario (regions,
// observation regions, environment size). Under SABPI_FUZZING the reader caps the task at
// 24 formula nodes and 6 atoms and the hidden booleans at 10, so that one input stays fast.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "problem_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 8192) return -1;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  sabpi::cli::ProblemFile file;
  try {
    file = sabpi::cli::parse_problem(input, "fuzz.yaml");
  } catch (const sabpi::cli::ProblemFileError& e) {
    if (std::string_view(e.what()).rfind("fuzz.yaml", 0) != 0) std::abort();
    return 0;
  }
  const auto& s = file.scenario;
  sabpi::with_problem(s, [&](auto problem) {
    if (problem.model.labeled_regions().size() != s.regions.size()) std::abort();
    if (problem.model.observation_regions().size() != s.observations.size()) std::abort();
    if (problem.model.environment().size() != s.environment.size()) std::abort();
    if (!problem.dynamics.is_valid(problem.start)) std::abort();
    return 0;
  });
  return 0;
}
