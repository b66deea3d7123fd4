# SPDX-License-Identifier: MIT
# Helpers for the consumer-project drivers (cmake -P). Each driver starts in an empty WORK_DIR.
include("${CMAKE_CURRENT_LIST_DIR}/../../cmake/ScriptHelpers.cmake")
sabpi_require_vars(SOURCE_DIR WORK_DIR GENERATOR CXX)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

set(GENERATOR_ARGS -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX}")
if(MAKE_PROGRAM)
  list(APPEND GENERATOR_ARGS "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
string(REPLACE "|" ";" EIGEN_INCLUDES "${EIGEN_INCLUDES}")

# run_consumer(<exe>): runs the built consumer, which must exit 0 and say "sabpi consumer: ok".
function(run_consumer exe)
  execute_process(COMMAND "${exe}" RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  message(STATUS "${exe}: ${_out}")
  if(NOT _rc EQUAL 0 OR NOT _out MATCHES "sabpi consumer: ok")
    message(FATAL_ERROR "the consumer ${exe} failed (${_rc})")
  endif()
endfunction()
