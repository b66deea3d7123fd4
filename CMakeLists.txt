# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.23)

project(
  sabpi
  VERSION 0.1.0
  DESCRIPTION "Sampling-based task and kinodynamic motion planning under semantic uncertainty"
  HOMEPAGE_URL "https://github.com/sabpi/sabpi"
  LANGUAGES CXX)

# Everything but the library itself defaults on only when sabpi is the top-level project, so that
# a parent project's add_subdirectory() costs nothing beyond the INTERFACE target.
option(SABPI_BUILD_TESTS "Build the doctest suite and register it with CTest" ${PROJECT_IS_TOP_LEVEL})
option(SABPI_BUILD_BENCH "Build the Google Benchmark executables (bench/)" ${PROJECT_IS_TOP_LEVEL})
option(SABPI_BUILD_EXAMPLES "Build the examples and run each as a test" ${PROJECT_IS_TOP_LEVEL})
option(SABPI_BUILD_TOOLS "Build the sabpi command-line tool (bin/sabpi)" ${PROJECT_IS_TOP_LEVEL})
option(SABPI_INSTALL "Generate the install rules (headers, CMake package, pkg-config file)" ON)
include(CMakeDependentOption)
cmake_dependent_option(SABPI_QUALITY_TESTS
  "Register the quality gates: header checks, format, sanitizer build, consumer projects" ON
  "SABPI_BUILD_TESTS;PROJECT_IS_TOP_LEVEL" OFF)
cmake_dependent_option(SABPI_UNITY_TESTS
  "Compile each test executable as one translation unit: its files share one instantiation of the solver's templates" ON
  "SABPI_BUILD_TESTS" OFF)
cmake_dependent_option(SABPI_COMPILE_TESTS
  "Build tests/static and register the negative compile tests of tests/compile_fail" ON
  "SABPI_BUILD_TESTS" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# std::jthread: SolverParams::threads runs the Explore steps on a pool of threads.
find_package(Threads REQUIRED)

# The Python module (python/, docs/python.md): on by default at top level when Python's headers
# and pybind11 are found. Debian's /usr/bin/python3 unless Python_EXECUTABLE is given: Debian's
# numpy, pytest and matplotlib are installed for it, not for a pyenv or venv python3 on PATH.
set(_sabpi_python_default OFF)
if(PROJECT_IS_TOP_LEVEL)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(_sabpi_python_default ON)
  endif()
endif()
option(SABPI_BUILD_PYTHON "Build the Python module sabpi into <build>/python (needs pybind11)"
       ${_sabpi_python_default})

# --- the library: headers only, Eigen (and the platform's threads) its usage requirements ------
file(GLOB_RECURSE sabpi_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/sabpi/*.hpp")

add_library(sabpi_headers INTERFACE)
add_library(sabpi::sabpi ALIAS sabpi_headers)
set_target_properties(sabpi_headers PROPERTIES EXPORT_NAME sabpi)
target_compile_features(sabpi_headers INTERFACE cxx_std_20)
target_link_libraries(sabpi_headers INTERFACE Eigen3::Eigen Threads::Threads)
target_sources(
  sabpi_headers
  INTERFACE FILE_SET HEADERS
            BASE_DIRS "${PROJECT_SOURCE_DIR}/include"
            FILES ${sabpi_headers})

if(SABPI_INSTALL)
  include(cmake/SabpiInstall.cmake)
endif()
if(NOT PROJECT_IS_TOP_LEVEL)
  include(cmake/SabpiBuildTreePackage.cmake)
endif()

# --- everything else ----------------------------------------------------------------------------
if(SABPI_BUILD_TESTS OR SABPI_BUILD_EXAMPLES OR SABPI_BUILD_BENCH OR SABPI_BUILD_TOOLS
   OR SABPI_BUILD_PYTHON)
  include(cmake/SabpiTargets.cmake)
endif()
if(SABPI_BUILD_TESTS OR SABPI_BUILD_EXAMPLES)
  enable_testing()
endif()
if(PROJECT_IS_TOP_LEVEL)
  include(cmake/SabpiDocs.cmake)  # the `docs` target: the API reference, by Doxygen
endif()
if(SABPI_BUILD_TOOLS OR SABPI_BUILD_PYTHON)
  add_subdirectory(tools/solvers)  # every solver on every problem type, compiled once
endif()
if(SABPI_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(SABPI_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SABPI_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SABPI_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SABPI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
