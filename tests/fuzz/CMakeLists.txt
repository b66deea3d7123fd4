# SPDX-License-Identifier: MIT
# libFuzzer targets, one CTest test each: quality.fuzz.<target>, labelled `quality;fuzz`.
#   tests/fuzz/<target>.cpp            LLVMFuzzerTestOneInput, compiled by clang++ 14 at test time
#                                      (cmake/RunFuzz.cmake) with fuzzer+ASan+UBSan, -O1
#   tests/fuzz/corpus/<target>/        its seed corpus, copied to the build tree before each run
#   tests/fuzz/regressions/<target>/   inputs that once crashed, replayed before fuzzing
# Each test fuzzes for SABPI_FUZZ_SECONDS (15) and fails on any crash, leak, sanitizer report,
# 2 GB of memory or a 25 s input (generous: CI shares its cores).
set(SABPI_FUZZ_SECONDS 15 CACHE STRING "How long each quality.fuzz.<target> test fuzzes, seconds")
set(_fuzz_targets ltlf_parse ltlf_to_dfa bench_csv cli_args ltlf_file problem_file policy_json)
# cli_args drives the real `sabpi ltlf` through the tool's registry.
set(_extra_sources_cli_args "${PROJECT_SOURCE_DIR}/tools/sabpi/ltlf_command.cpp")
# ltlf_file drives `sabpi ltlf --file` the same way.
set(_extra_sources_ltlf_file "${PROJECT_SOURCE_DIR}/tools/sabpi/ltlf_command.cpp")
# problem_file reads YAML with yaml-cpp (tools/sabpi/problem_file.hpp).
set(_extra_flags_problem_file -lyaml-cpp)

find_program(SABPI_FUZZ_CLANGXX NAMES clang++-14 DOC "clang++ 14, with libFuzzer (libclang-rt-14-dev)")
if(NOT SABPI_FUZZ_CLANGXX)
  foreach(_target IN LISTS _fuzz_targets)
    add_test(NAME quality.fuzz.${_target}
             COMMAND "${CMAKE_COMMAND}" -E echo "clang++-14 not found: run scripts/install-deps.sh")
    set_tests_properties(quality.fuzz.${_target} PROPERTIES LABELS "quality;fuzz" WILL_FAIL TRUE)
  endforeach()
  return()
endif()

set(_flags -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
           -fno-sanitize-recover=all -DSABPI_FUZZING "-I${PROJECT_SOURCE_DIR}/include"
           "-I${PROJECT_SOURCE_DIR}/tests" "-I${PROJECT_SOURCE_DIR}/tools/sabpi")
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(_cli11_includes CLI11::CLI11 INTERFACE_INCLUDE_DIRECTORIES)
# /usr/include as -isystem would break #include_next in libstdc++.
foreach(_inc IN LISTS _eigen_includes _cli11_includes)
  if(_inc AND NOT _inc STREQUAL "/usr/include")
    list(APPEND _flags -isystem "${_inc}")
  endif()
endforeach()
list(JOIN _flags "|" _flags)

foreach(_target IN LISTS _fuzz_targets)
  set(_sources "${CMAKE_CURRENT_SOURCE_DIR}/${_target}.cpp" ${_extra_sources_${_target}})
  list(JOIN _sources "|" _sources)
  set(_target_flags "${_flags}")
  foreach(_extra IN LISTS _extra_flags_${_target})
    string(APPEND _target_flags "|${_extra}")
  endforeach()
  add_test(NAME quality.fuzz.${_target}
           COMMAND "${CMAKE_COMMAND}" "-DCXX=${SABPI_FUZZ_CLANGXX}" "-DSOURCES=${_sources}"
                   "-DFLAGS=${_target_flags}" "-DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}"
                   "-DNAME=${_target}" "-DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_target}"
                   "-DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_target}"
                   "-DSECONDS=${SABPI_FUZZ_SECONDS}" -P "${PROJECT_SOURCE_DIR}/cmake/RunFuzz.cmake")
  set_tests_properties(quality.fuzz.${_target} PROPERTIES LABELS "quality;fuzz" TIMEOUT 600)
endforeach()
