// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// `make_sabpi`: a SaBPI solver whose dynamics and belief model types are deduced from the
/// problem, so that user code never spells them.

#include <utility>

#include "sabpi/concepts/concepts.hpp"
#include "sabpi/expander/rrt_expander.hpp"
#include "sabpi/problem/problem.hpp"
#include "sabpi/sampler/uniform_sampler.hpp"
#include "sabpi/solver/sabpi.hpp"

namespace sabpi {

/// The SaBPI solver of a `Problem` type, e.g. for a member: `SaBPIFor<decltype(problem)>`.
template <class P, class S = UniformSampler<typename P::DynamicsType>,
          class E = RrtExpander<typename P::DynamicsType>>
using SaBPIFor = SaBPI<typename P::DynamicsType, typename P::ModelType, S, E>;

/// \brief The SaBPI solver of `problem`, its types deduced:
/// `auto solver = sabpi::make_sabpi(std::move(problem), {.seed = 7});`.
///
/// The solver can be neither copied nor moved (its expander refers to the dynamics it owns),
/// so it is returned as a prvalue: initialise a variable from the call (guaranteed copy
/// elision), do not assign it to an existing solver. Throws ValidationError for invalid
/// params or problem, as the constructor does.
template <Dynamics D, BeliefModel M>
SaBPI<D, M> make_sabpi(Problem<D, M> problem, SolverParams params = {}) {
  return SaBPI<D, M>(std::move(problem), params);
}

}  // namespace sabpi
