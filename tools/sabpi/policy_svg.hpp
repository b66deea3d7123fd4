// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The pictures of `sabpi plan --svg` and `--svg-tree`: the library's own
/// (<sabpi/viz/policy_svg.hpp>), under the names the tool uses.

#include <sabpi/viz/policy_svg.hpp>

namespace sabpi::cli::svg {

using viz::max_branches;
using viz::PictureInfo;
using viz::policy_svg;
using viz::policy_tree_svg;

}  // namespace sabpi::cli::svg
