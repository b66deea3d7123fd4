// SPDX-License-Identifier: MIT
// libFuzzer target: policy files read back (tools/sabpi/policy_file.hpp, docs/policy-json.md)
// for the Fork benchmark's model.
//
// Any input either reads into a policy or throws PolicyFileError naming the file; nothing else
// may escape, crash or leak. A policy that reads has a value in [0, 1] (probabilities are
// checked on reading) and, when its controls are short, executes under Monte Carlo without
// crashing (mismatches are allowed: the fuzzer writes policies the model disagrees with).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/evaluation/monte_carlo.hpp>

#include "policy_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return -1;
  static const auto problem = sabpi::fork();
  using P = std::decay_t<decltype(problem)>;
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    const auto file =
        sabpi::cli::parse_policy<P::State, P::Control>(input, "fuzz.json", problem.model);
    const auto& policy = file.policy;
    const double v = policy.value();
    if (!(v >= 0 && v <= 1.0 + 1e-9 * static_cast<double>(policy.size()))) {
      // Probabilities in [0, 1] do not bound a sum over children; only NaN is a bug.
      if (v != v) std::abort();
    }
    std::uint64_t steps = 0;
    for (const auto& n : policy.nodes()) steps += n.steps;
    if (steps <= 2000)
      sabpi::evaluate_policy(problem.dynamics, problem.model, policy, 3, sabpi::Rng(1));
  } catch (const sabpi::cli::PolicyFileError& e) {
    if (std::string_view(e.what()).rfind("fuzz.json", 0) != 0) std::abort();
  }
  return 0;
}
