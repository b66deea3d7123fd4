# SPDX-License-Identifier: MIT
# cmake -DCOMPILER=<c++> -DSOURCE=<file.cpp> -DFLAGS=<flag|flag|...> -P CompileFail.cmake
#
# A negative compile test: passes iff compiling SOURCE fails and the compiler's diagnostics match
# the CMake regular expression on SOURCE's first line after its SPDX line,
# `// expect-error: <regex>`. The regex
# guards against the test passing for the wrong reason (a typo, a missing include).
include("${CMAKE_CURRENT_LIST_DIR}/ScriptHelpers.cmake")
sabpi_require_vars(COMPILER SOURCE FLAGS)

file(STRINGS "${SOURCE}" _lines LIMIT_COUNT 2)
list(GET _lines 0 _first)
if(_first MATCHES "SPDX-License-Identifier" AND _lines MATCHES ";")
  list(GET _lines 1 _first)  # the licence line comes first
endif()
if(NOT _first MATCHES "^[ \t]*//[ \t]*expect-error:[ \t]*(.*[^ \t\r])[ \t\r]*$")
  message(FATAL_ERROR "${SOURCE}: the first line after the SPDX line must read `// expect-error: <regex>`")
endif()
set(_regex "${CMAKE_MATCH_1}")

string(REPLACE "|" ";" _flags "${FLAGS}")
execute_process(
  COMMAND "${COMPILER}" ${_flags} -fdiagnostics-color=never "${SOURCE}"
  RESULT_VARIABLE _rc
  OUTPUT_VARIABLE _out
  ERROR_VARIABLE _out)

if(_rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but it must not (expected an error matching /${_regex}/)")
endif()
if(NOT _out MATCHES "${_regex}")
  message(FATAL_ERROR "${SOURCE} failed to compile, but no diagnostic matches /${_regex}/:\n${_out}")
endif()
message(STATUS "${SOURCE} failed to compile as expected (/${_regex}/ matched)")
