// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// The robot models and integrators: `#include <sabpi/dynamics/dynamics.hpp>` brings them all.
/// See docs/dynamics.md for each model's equations, parameters and metric.

#include <sabpi/dynamics/continuous_model.hpp>
#include <sabpi/dynamics/double_integrator.hpp>
#include <sabpi/dynamics/fuel_car.hpp>
#include <sabpi/dynamics/integrated.hpp>
#include <sabpi/dynamics/integrators.hpp>
#include <sabpi/dynamics/metric.hpp>
#include <sabpi/dynamics/quadcopter.hpp>
#include <sabpi/dynamics/second_order_car.hpp>
#include <sabpi/dynamics/single_integrator.hpp>
#include <sabpi/dynamics/with_obstacles.hpp>
