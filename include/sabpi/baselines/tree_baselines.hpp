// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The baselines (docs/baselines.md) that grow the same belief tree as SaBPI: kinodynamic RRT and
/// SaBRS. They reuse the tree, the propagation with guards, the expander and the belief
/// model, and differ only in what an iteration grows and how values back up.

#include "sabpi/expander/rrt_expander.hpp"
#include "sabpi/sampler/uniform_sampler.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace sabpi {

/// \brief Kinodynamic RRT (LaValle and Kuffner, 2001) on the belief tree: every iteration
/// grows the whole tree from one nearest-neighbour index over all nodes that can still
/// improve, with no bandit selection; values are the same exact expectations as SaBPI's.
template <Dynamics D, BeliefModel M, class S = UniformSampler<D>, class E = RrtExpander<D>>
using KinodynamicRrt = BeliefTreePlanner<D, M, S, E, ExpectedSuccess, WholeTree>;

/// \brief SaBRS (Ho, Sunberg and Lahijanian, RA-L 2024): UCB-ST and RRT-style growth under
/// worst-case semantics (`WorstCase`); `value()` is the exact success probability of the
/// policy it returns (its winning policy if found, else its best heuristic one).
template <Dynamics D, BeliefModel M, class S = UniformSampler<D>, class E = RrtExpander<D>>
using SaBRS = BeliefTreePlanner<D, M, S, E, WorstCase, BanditSubtree>;

}  // namespace sabpi
