# SPDX-License-Identifier: MIT
# sabpi_solvers: every algorithm on every problem type behind one interface (any_solver.hpp),
# for the Python module. One generated translation unit per problem type, so the build compiles
# each type's solvers once and two at a time.
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

# name | the factory's input | the problem it builds from `in`
set(_instances
    "door_key|cli::EnvOptions|cli::DoorKeyEnv::problem(in)"
    "fork|cli::EnvOptions|cli::ForkEnv::problem(in)"
    "rock_sample|cli::EnvOptions|cli::RockSampleEnv::problem(in)"
    "fire_detection|cli::EnvOptions|cli::FireDetectionEnv::problem(in)"
    "single_integrator_2|Scenario|make_problem<SingleIntegrator<2>>(in)"
    "single_integrator_3|Scenario|make_problem<SingleIntegrator<3>>(in)"
    "double_integrator_2|Scenario|make_problem<DoubleIntegrator<2>>(in)"
    "double_integrator_3|Scenario|make_problem<DoubleIntegrator<3>>(in)"
    "second_order_car|Scenario|make_problem<SecondOrderCar>(in)"
    "fuel_car|Scenario|make_problem<FuelCar>(in)"
    "quadcopter|Scenario|make_problem<Quadcopter>(in)")
set(_sources "${CMAKE_CURRENT_SOURCE_DIR}/registry.cpp")
foreach(_instance IN LISTS _instances)
  string(REPLACE "|" ";" _fields "${_instance}")
  list(GET _fields 0 INSTANCE_NAME)
  list(GET _fields 1 INSTANCE_INPUT)
  list(GET _fields 2 INSTANCE_PROBLEM)
  set(_file "${CMAKE_CURRENT_BINARY_DIR}/instance_${INSTANCE_NAME}.cpp")
  configure_file(instance.cpp.in "${_file}" @ONLY)
  list(APPEND _sources "${_file}")
endforeach()

add_library(sabpi_solvers STATIC ${_sources})
target_include_directories(sabpi_solvers PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sabpi_solvers PUBLIC sabpi::sabpi CLI11::CLI11 nlohmann_json::nlohmann_json
                                            yaml-cpp PRIVATE sabpi_warnings)
# The Python module is a shared object: position-independent code, hidden symbols.
set_target_properties(sabpi_solvers PROPERTIES POSITION_INDEPENDENT_CODE ON
                                               CXX_VISIBILITY_PRESET hidden
                                               VISIBILITY_INLINES_HIDDEN ON)
