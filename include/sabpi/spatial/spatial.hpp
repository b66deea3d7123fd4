// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The spatial component: metrics and nearest-neighbour indices.

#include "sabpi/spatial/brute_force_index.hpp"
#include "sabpi/spatial/metric.hpp"
#include "sabpi/spatial/neighbor.hpp"
#include "sabpi/spatial/spatial_index.hpp"
