// SPDX-License-Identifier: MIT
// The code block of README.md: the lines between the markers, verbatim. Built and run as a test
// so that the README's sample always compiles and runs.
// README-BEGIN
#include <cstdio>
#include <sabpi/sabpi.hpp>
int main() {  // Door-Key: find the correct one of three keys, then go through the door
  auto solver = sabpi::make_sabpi(sabpi::door_key(), {.seed = 1});
  auto result = solver.solve({.seconds = 10.0});  // anytime; stops at a sure success
  auto check = sabpi::evaluate_policy(solver.problem(), solver.policy(), 10000, sabpi::Rng(1));
  std::printf("P(success) = %.3f, Monte-Carlo %.3f\n", result.value, check.success_rate);
}
// README-END
