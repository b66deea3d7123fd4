# SPDX-License-Identifier: MIT
# bench/bench_<topic>.cpp -> executable bench_<topic> in <build>/bin, linked to Google Benchmark's
# main; a file whose first line is `// sabpi-bench: main` provides its own main() instead.
find_package(benchmark REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ompl QUIET)
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")

# SABPI_BENCH_SYNTAX_ONLY (scripts/test.sh turns it on): instead of building the benchmarks,
# which costs a fifth of the whole build at -O3 and runs in no test, check that each one
# compiles (templates instantiated, warnings as errors) with -fsyntax-only, as the tests
# quality.bench_syntax.<name>: about an eighth of the compile time. Off (the default): build
# them, for measurements.
option(SABPI_BENCH_SYNTAX_ONLY "Check bench/ with -fsyntax-only tests instead of building it" OFF)
if(SABPI_BENCH_SYNTAX_ONLY)
  set(_flags -std=c++20 -Wall -Wextra -Wpedantic -Werror -fdiagnostics-color=never
             "-I${PROJECT_SOURCE_DIR}/include")
  foreach(_target Eigen3::Eigen nlohmann_json::nlohmann_json benchmark::benchmark)
    get_target_property(_dirs ${_target} INTERFACE_INCLUDE_DIRECTORIES)
    foreach(_dir IN LISTS _dirs)
      # The compiler's own directories (/usr/include) must stay last: -isystem on them breaks
      # the standard library's #include_next.
      if(_dir AND NOT _dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
        list(APPEND _flags -isystem "${_dir}")
      endif()
    endforeach()
  endforeach()
  if(ompl_FOUND OR OMPL_FOUND)
    foreach(_dir IN LISTS OMPL_INCLUDE_DIRS)
      if(NOT _dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
        list(APPEND _flags -isystem "${_dir}")
      endif()
    endforeach()
  endif()
  foreach(_source IN LISTS _sources)
    get_filename_component(_name "${_source}" NAME_WE)
    add_test(NAME quality.bench_syntax.${_name}
             COMMAND "${CMAKE_CXX_COMPILER}" ${_flags} -fsyntax-only "${_source}")
    set_tests_properties(quality.bench_syntax.${_name} PROPERTIES LABELS "quality;bench_syntax")
  endforeach()
  return()
endif()

foreach(_source IN LISTS _sources)
  get_filename_component(_name "${_source}" NAME_WE)
  sabpi_first_line_marker("${_source}" "sabpi-bench" _marker)
  add_executable(${_name} "${_source}")
  if(_marker STREQUAL "main")
    target_link_libraries(${_name} PRIVATE benchmark::benchmark)
  elseif(_marker STREQUAL "")
    target_link_libraries(${_name} PRIVATE benchmark::benchmark_main)
  else()
    message(FATAL_ERROR "${_source}: unknown marker `// sabpi-bench: ${_marker}` (known: main)")
  endif()
  target_link_libraries(${_name} PRIVATE sabpi::sabpi sabpi_warnings nlohmann_json::nlohmann_json)
  set_target_properties(${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${SABPI_BIN_DIR}")
endforeach()

# bench_vs_ompl compares with OMPL's control::RRT when OMPL is installed (optional: Debian
# libompl-dev, scripts/install-deps.sh --bench); without it, it measures sabpi alone.
if(ompl_FOUND OR OMPL_FOUND)
  target_include_directories(bench_vs_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # libompl itself only: OMPL_LIBRARIES also lists Boost libraries whose -dev links Debian does
  # not install with libompl-dev, and libompl.so already records its own runtime dependencies.
  list(GET OMPL_LIBRARIES 0 _ompl_library)
  target_link_libraries(bench_vs_ompl PRIVATE "${_ompl_library}")
  message(STATUS "bench_vs_ompl: comparing with OMPL ${OMPL_VERSION}")
else()
  message(STATUS "bench_vs_ompl: OMPL not found, sabpi side only")
endif()
