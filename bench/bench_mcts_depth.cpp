// SPDX-License-Identifier: MIT
// sabpi-bench: main
// MCTS-PW's tree with the old knobs (k_a = 10, alpha_a = 0.5, c = 1 unscaled, rollouts of 20
// controls) and with MctsParams' defaults, on Fork and Rock-Sample (the paper's priors): the
// depth it reaches, its nodes, how many hold accepted mass, and the exact value of its policy
// (docs/baselines.md, "Why not the common defaults").
//
//     bench_mcts_depth [ITERATIONS=100] [SEED=1]

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "sabpi/baselines/mcts_pw.hpp"
#include "sabpi/benchmarks/fork.hpp"
#include "sabpi/benchmarks/rock_sample.hpp"

namespace {

template <class P>
void run(const char* name, const char* knobs, P problem, const sabpi::MctsParams& m,
         std::uint64_t iterations, std::uint64_t seed) {
  sabpi::MctsPw<typename P::DynamicsType, typename P::ModelType> mcts(std::move(problem),
                                                                      {.seed = seed}, m);
  const auto r = mcts.solve({.iterations = iterations});
  std::size_t accepted = 0;
  for (sabpi::NodeId n = 0; n < mcts.tree().num_nodes(); ++n)
    if (mcts.problem().model.accepted_mass(mcts.tree().node(n).data.belief) > 0) ++accepted;
  std::printf("%-12s %-4s simulations %llu depth %u nodes %zu with_accepted_mass %zu value %.4f\n",
              name, knobs,
              static_cast<unsigned long long>(mcts.statistics().iterations * m.simulations),
              mcts.max_depth(), mcts.tree().num_nodes(), accepted, r.value);
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint64_t iterations = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const sabpi::MctsParams old{
      .k_a = 10, .alpha_a = 0.5, .c = 1, .normalise_c = false, .rollout_depth = 20};
  const sabpi::MctsParams now{};
  run("fork", "old", sabpi::fork(), old, iterations, seed);
  run("fork", "new", sabpi::fork(), now, iterations, seed);
  run("rock-sample", "old", sabpi::rock_sample(), old, iterations, seed);
  run("rock-sample", "new", sabpi::rock_sample(), now, iterations, seed);
}
