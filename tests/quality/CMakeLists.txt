# SPDX-License-Identifier: MIT
# Quality gates, all labelled `quality` (a fast loop skips them: ctest -LE quality).
#   quality.header.<path>    each header compiles alone, warnings as errors
#   quality.umbrella.gcc     <sabpi/sabpi.hpp> under g++ 12, warnings as errors
#   quality.umbrella.clang   the same under clang++ 14
#   quality.format           every tracked C++ file is in the .clang-format style, and every
#                            source file starts with its SPDX licence line
#   quality.docs_standalone  README, docs/, include/, tools/ cite no document outside the repo
#   quality.docs_outputs     the deterministic command outputs quoted in the docs are current
#   quality.viz_layer        only the umbrella includes viz/; viz/ includes no tool header
#   quality.sanitizers       a nested ASan+UBSan build (<build>/sanitize) runs the doctest suite
#   quality.tsan             a nested ThreadSanitizer build (<build>/tsan) runs tests/parallel
#   quality.doxygen          the API reference (the `docs` target) builds without a warning
set(_strict -std=c++20 -Wall -Wextra -Wpedantic -Werror -fdiagnostics-color=never)
set(_includes "-I${PROJECT_SOURCE_DIR}/include")
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
foreach(_inc IN LISTS _eigen_includes)
  list(APPEND _includes -isystem "${_inc}")
endforeach()

# A test that fails with a message, for a gate whose tool is missing: a missing tool must not
# silently turn a gate green.
function(_sabpi_missing_tool_test name tool)
  add_test(NAME ${name} COMMAND "${CMAKE_COMMAND}" -E echo "${tool} not found: run scripts/install-deps.sh")
  set_tests_properties(${name} PROPERTIES LABELS quality WILL_FAIL TRUE)
endfunction()

# --- every header on its own -------------------------------------------------------------------
# Each check includes the header twice: the second include must be a no-op (#pragma once).
file(GLOB_RECURSE _headers RELATIVE "${PROJECT_SOURCE_DIR}/include" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/include/sabpi/*.hpp")
foreach(_header IN LISTS _headers)
  set(_tu "${CMAKE_CURRENT_BINARY_DIR}/headers/${_header}.cpp")
  file(CONFIGURE OUTPUT "${_tu}" CONTENT "#include <${_header}>\n#include <${_header}>\n")
  string(REGEX REPLACE "^sabpi/" "" _name "${_header}")
  add_test(NAME quality.header.${_name} COMMAND "${CMAKE_CXX_COMPILER}" ${_strict} ${_includes}
                                                -fsyntax-only "${_tu}")
  set_tests_properties(quality.header.${_name} PROPERTIES LABELS "quality;header")
endforeach()

# --- the umbrella header under both compilers ---------------------------------------------------
set(_umbrella_tu "${CMAKE_CURRENT_BINARY_DIR}/umbrella.cpp")
file(CONFIGURE OUTPUT "${_umbrella_tu}" CONTENT "#include <sabpi/sabpi.hpp>\nint main() { return 0; }\n")
find_program(SABPI_GXX NAMES g++-12 g++ DOC "g++ 12 for the umbrella-header check")
find_program(SABPI_CLANGXX NAMES clang++-14 clang++ DOC "clang++ 14 for the umbrella-header check")
foreach(_pair "gcc;SABPI_GXX" "clang;SABPI_CLANGXX")
  list(GET _pair 0 _name)
  list(GET _pair 1 _var)
  if(${_var})
    add_test(NAME quality.umbrella.${_name}
             COMMAND "${${_var}}" ${_strict} ${_includes} -c "${_umbrella_tu}"
                     -o "${CMAKE_CURRENT_BINARY_DIR}/umbrella.${_name}.o")
    set_tests_properties(quality.umbrella.${_name} PROPERTIES LABELS "quality;header")
  else()
    _sabpi_missing_tool_test(quality.umbrella.${_name} ${_var})
  endif()
endforeach()

# --- formatting ---------------------------------------------------------------------------------
find_program(SABPI_CLANG_FORMAT NAMES clang-format-14 clang-format DOC "clang-format 14")
find_package(Git QUIET)
if(SABPI_CLANG_FORMAT)
  add_test(NAME quality.format
           COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   "-DCLANG_FORMAT=${SABPI_CLANG_FORMAT}" "-DGIT=${GIT_EXECUTABLE}"
                   -P "${PROJECT_SOURCE_DIR}/cmake/CheckFormat.cmake")
  set_tests_properties(quality.format PROPERTIES LABELS quality)
else()
  _sabpi_missing_tool_test(quality.format clang-format-14)
endif()

# --- the sanitizer build ------------------------------------------------------------------------
add_test(NAME quality.sanitizers
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "-DBINARY_DIR=${PROJECT_BINARY_DIR}/sanitize" "-DGENERATOR=${CMAKE_GENERATOR}"
                 "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}" "-DCXX=${CMAKE_CXX_COMPILER}"
                 -P "${PROJECT_SOURCE_DIR}/cmake/RunSanitizers.cmake")
# It runs its own `-j2` build and ctest, so it takes both of CI's cores.
set_tests_properties(quality.sanitizers PROPERTIES LABELS "quality;sanitizers" PROCESSORS 2
                                                   TIMEOUT 1500)

# ThreadSanitizer on the tests that run the solvers on several threads (tests/parallel), in a
# nested build of that one test executable (<build>/tsan): ThreadSanitizer cannot share a build
# with AddressSanitizer, and the rest of the suite runs on one thread.
add_test(NAME quality.tsan
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "-DBINARY_DIR=${PROJECT_BINARY_DIR}/tsan" "-DGENERATOR=${CMAKE_GENERATOR}"
                 "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}" "-DCXX=${CMAKE_CXX_COMPILER}"
                 -DSANITIZER=thread -DTARGET=test_parallel -DLABEL=parallel
                 -P "${PROJECT_SOURCE_DIR}/cmake/RunSanitizers.cmake")
set_tests_properties(quality.tsan PROPERTIES LABELS "quality;sanitizers" PROCESSORS 2 TIMEOUT 900)

# The documentation stands alone: no citation of the design notes or the paper's source file.
add_test(NAME quality.docs_standalone
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" -P
                 "${PROJECT_SOURCE_DIR}/cmake/CheckStandalone.cmake")
set_tests_properties(quality.docs_standalone PROPERTIES LABELS quality)

# The pictures (include/sabpi/viz) sit above the rest of the library and below nothing in it.
add_test(NAME quality.viz_layer
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" -P
                 "${PROJECT_SOURCE_DIR}/cmake/CheckVizLayer.cmake")
set_tests_properties(quality.viz_layer PROPERTIES LABELS quality)

# The command outputs quoted in the docs are what the commands print now: scripts/update_docs.py
# reruns every deterministic one (fixed seeds and iteration budgets; time figures masked) and
# names the document, line and command of each that differs. Needs the tool and the examples.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND AND TARGET sabpi)
  add_test(NAME quality.docs_outputs
           COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/update_docs.py" --check
                   --bin "${SABPI_BIN_DIR}")
  set_tests_properties(quality.docs_outputs PROPERTIES LABELS quality TIMEOUT 600)
elseif(TARGET sabpi)
  _sabpi_missing_tool_test(quality.docs_outputs python3)
endif()

# The README's ten-line sample is the example the suite builds and runs, line for line.
add_test(NAME quality.readme_sample
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" -P
                 "${PROJECT_SOURCE_DIR}/cmake/CheckReadmeSample.cmake")
set_tests_properties(quality.readme_sample PROPERTIES LABELS quality)

# --- the API reference --------------------------------------------------------------------------
# Doxygen with the `docs` target's configuration (cmake/SabpiDocs.cmake), which fails on any
# warning; the regex catches a warning even if that setting were lost.
if(SABPI_DOXYFILE)
  add_test(NAME quality.doxygen COMMAND "${DOXYGEN_EXECUTABLE}" "${SABPI_DOXYFILE}"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(quality.doxygen PROPERTIES LABELS "quality;docs"
                                                  FAIL_REGULAR_EXPRESSION "warning:|error:")
else()
  _sabpi_missing_tool_test(quality.doxygen doxygen)
endif()

# --- fault injection ----------------------------------------------------------------------------
# The tool killed at random points (tests/quality/fault_injection.cpp): every output file is
# absent, the old version or complete; a graceful signal leaves no temporary file.
if(TARGET sabpi)
  add_executable(sabpi_fault_injection fault_injection.cpp)
  target_link_libraries(sabpi_fault_injection PRIVATE nlohmann_json::nlohmann_json)
  target_compile_features(sabpi_fault_injection PRIVATE cxx_std_20)
  add_test(NAME quality.fault_injection
           COMMAND sabpi_fault_injection "$<TARGET_FILE:sabpi>" "${CMAKE_CURRENT_BINARY_DIR}" 1)
  set_tests_properties(quality.fault_injection PROPERTIES LABELS quality TIMEOUT 300)
endif()
