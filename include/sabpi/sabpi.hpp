// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The umbrella header: `#include <sabpi/sabpi.hpp>` brings the whole library.
///
/// A hand-written list, one include per public header; internals under `sabpi/detail/` are
/// never listed. Every header listed here also compiles on its own (tests/quality).

#include <sabpi/automaton/atom_binding.hpp>
#include <sabpi/automaton/explicit_dfa.hpp>
#include <sabpi/bandit/ucb_st.hpp>
#include <sabpi/baselines/mcts_pw.hpp>
#include <sabpi/baselines/tree_baselines.hpp>
#include <sabpi/belief/environment.hpp>
#include <sabpi/belief/po_hmm.hpp>
#include <sabpi/belief/propositions.hpp>
#include <sabpi/benchmarks/door_key.hpp>
#include <sabpi/benchmarks/fire_detection.hpp>
#include <sabpi/benchmarks/fork.hpp>
#include <sabpi/benchmarks/priors.hpp>
#include <sabpi/benchmarks/rock_sample.hpp>
#include <sabpi/concepts/concepts.hpp>
#include <sabpi/core/validation.hpp>
#include <sabpi/dynamics/dynamics.hpp>
#include <sabpi/evaluation/monte_carlo.hpp>
#include <sabpi/expander/est_expander.hpp>
#include <sabpi/expander/rrt_expander.hpp>
#include <sabpi/geometry/angles.hpp>
#include <sabpi/geometry/region.hpp>
#include <sabpi/io/json_writer.hpp>
#include <sabpi/io/policy_json.hpp>
#include <sabpi/ltlf/ltlf.hpp>
#include <sabpi/oracle/upper_bound.hpp>
#include <sabpi/policy/policy.hpp>
#include <sabpi/problem/problem.hpp>
#include <sabpi/random/rng.hpp>
#include <sabpi/sampler/uniform_sampler.hpp>
#include <sabpi/scenario/scenario.hpp>
#include <sabpi/solver/make_sabpi.hpp>
#include <sabpi/solver/sabpi.hpp>
#include <sabpi/spatial/spatial.hpp>
#include <sabpi/tree/and_or_tree.hpp>
#include <sabpi/viz/policy_svg.hpp>
#include <sabpi/viz/svg.hpp>
#include <sabpi/viz/workspace.hpp>
