// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// What the belief-tree planners share: the tree's payloads, propagation of a control
/// with guards (docs/semantics.md), the statistics, and the extraction of a policy.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/core/packed.hpp"
#include "sabpi/policy/policy.hpp"
#include "sabpi/tree/and_or_tree.hpp"

namespace sabpi {

/// What the solver counted.
struct Statistics {
  std::uint64_t iterations = 0;
  std::uint64_t expansions = 0;         ///< Explore steps that added an action
  std::uint64_t zero_length = 0;        ///< propagations invalid from the first step
  std::uint64_t non_finite = 0;         ///< propagations discarded for NaN/Inf dynamics
  std::uint64_t truncated = 0;          ///< propagations stopped early by an invalid state
  std::uint64_t skipped = 0;            ///< selected nodes that had meanwhile reached value 1
  std::uint64_t replays = 0;            ///< Explore steps that replayed a witness (SaBPI)
  std::uint64_t witnesses = 0;          ///< nodes filed as witnesses (SaBPI)
  std::uint64_t integration_steps = 0;  ///< calls to the dynamics' step
  std::size_t nodes = 0;
  std::size_t actions = 0;
  std::size_t beliefs = 0;
  std::size_t bytes = 0;  ///< tree, beliefs and index

  /// Adds another solve's counts (a forest's trees: docs/parallel.md).
  Statistics& operator+=(const Statistics& o) {
    iterations += o.iterations;
    expansions += o.expansions;
    zero_length += o.zero_length;
    non_finite += o.non_finite;
    truncated += o.truncated;
    skipped += o.skipped;
    replays += o.replays;
    witnesses += o.witnesses;
    integration_steps += o.integration_steps;
    nodes += o.nodes;
    actions += o.actions;
    beliefs += o.beliefs;
    bytes += o.bytes;
    return *this;
  }
};

/// Node and action payloads of the belief tree. Vectors are stored `Packed` (without
/// Eigen's alignment padding): a tree holds millions of them.
/// A node holds its state and belief only: its occupied regions are the model's
/// `occupancy(x)`, recomputed where needed (once per propagation, against one per integration
/// step), and its observation outcome is the tree's label of it (`AndOrTree::label`): the
/// outcome code with bit 31 (`observed_bit`) set when it is an observation's outcome, 0 when it
/// observed nothing, which most nodes do, so the tree stores no label for them. 48 bytes for
/// Rock-Sample's 5-D state where the two fields took 64.
template <class State>
struct BeliefNode {
  Packed<State> x;
  BeliefId belief;
};

template <class Control>
struct ControlAction {
  using ControlType = Control;
  Packed<Control> u;
  std::uint32_t steps;
};

inline constexpr std::uint32_t observed_bit = 0x80000000U;

/// The number of integration steps for a duration t in (0, T_prop]: ceil(t / dt), at least 1.
inline std::uint32_t steps_for(double t, double dt) {
  return static_cast<std::uint32_t>(std::max(1.0, std::ceil(t / dt - 1e-9)));
}

/// Where a propagation ended; `steps` = 0 means it was discarded.
template <class State>
struct Propagated {
  State x;
  RegionMask occupancy;
  RegionMask observations;  ///< observation regions entered with their memory bit 0
  std::uint32_t steps;
  RegionMask from_occupancy;  ///< the regions occupied where it started
};

/// \brief Holds u from `from` for up to `max_steps` steps of dt, stopping at the first
/// guard (a change of the occupied labeled regions, or a first observation). An invalid
/// state stops it at the last valid one; a non-finite state discards it (steps = 0).
template <Dynamics D, BeliefModel M>
Propagated<typename D::State> propagate(const D& dynamics, const M& model,
                                        const BeliefNode<typename D::State>& from,
                                        const typename D::Control& u, std::uint32_t max_steps,
                                        double dt, Statistics& stats) {
  using State = typename D::State;
  const RegionMask from_occupancy = model.occupancy(from.x);
  Propagated<State> out{from.x, from_occupancy, 0, 0, from_occupancy};
  for (std::uint32_t i = 1; i <= max_steps; ++i) {
    const State next = dynamics.step(out.x, u, dt);
    ++stats.integration_steps;
    if (!next.allFinite()) {
      ++stats.non_finite;
      out.steps = 0;
      return out;
    }
    if (!dynamics.is_valid(next)) {
      ++stats.truncated;
      break;
    }
    out.x = next;
    out.steps = i;
    out.occupancy = model.occupancy(out.x);
    out.observations = model.pending_observations(out.x, from.belief);
    if (out.occupancy != from_occupancy || out.observations != 0) break;  // a guard
  }
  if (out.steps == 0) ++stats.zero_length;
  return out;
}

/// \brief The policy that follows `choose(n)` (an action id, or no_id to stop) from the root
/// of a belief tree, with every outcome of each chosen action.
template <class Tree, class M, class State, class Choose>
auto extract_policy(const Tree& tree, const M& model, const State& start, double dt,
                    Choose choose) {
  using Control = typename std::remove_cvref_t<decltype(tree.action(0).data)>::ControlType;
  Policy<State, Control> out(start, dt);
  auto& nodes = out.nodes();
  auto make = [&](NodeId id) {
    const auto& tn = tree.node(id);
    const BeliefView view = model.belief(tn.data.belief);
    typename Policy<State, Control>::Node pn;
    pn.x = tn.data.x;
    pn.probability = tree.weight(id);
    pn.accepted = view.accepted;
    pn.trapped = view.trapped;
    pn.memory = view.memory;
    const std::uint32_t label = tree.label(id);
    pn.observed = (label & observed_bit) != 0;
    pn.outcome = label & ~observed_bit;
    pn.belief_offset = static_cast<std::uint32_t>(out.beliefs().size());
    pn.belief_count = static_cast<std::uint32_t>(view.entries.size());
    out.beliefs().insert(out.beliefs().end(), view.entries.begin(), view.entries.end());
    pn.u = Control::Zero();
    return pn;
  };
  std::vector<NodeId> source{0};
  nodes.push_back(make(0));
  for (std::size_t i = 0; i < source.size(); ++i) {
    const ActionId a = choose(source[i]);
    if (a == no_id) continue;
    const auto& act = tree.action(a);
    const auto [first, last] = tree.children(a);
    nodes[i].acts = true;
    nodes[i].u = act.data.u;
    nodes[i].steps = act.data.steps;
    nodes[i].first_child = static_cast<std::uint32_t>(nodes.size());
    nodes[i].num_children = last - first;
    for (NodeId c = first; c < last; ++c) {
      source.push_back(c);
      nodes.push_back(make(c));
    }
  }
  return out;
}

}  // namespace sabpi
