# SPDX-License-Identifier: MIT
# Shared pieces for sabpi's own executables (tests, examples, benchmarks, the CLI).

# The warning set every sabpi translation unit compiles with. Warnings are errors only in the
# header-quality tests (tests/quality), so that a new warning never blocks a developer's build.
if(NOT TARGET sabpi_warnings)
  add_library(sabpi_warnings INTERFACE)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(sabpi_warnings INTERFACE -Wall -Wextra -Wpedantic)
  elseif(MSVC)
    target_compile_options(sabpi_warnings INTERFACE /W4 /permissive-)
  endif()
endif()

# Runnable artefacts (the CLI, benchmarks, examples) land in <build>/bin.
set(SABPI_BIN_DIR "${PROJECT_BINARY_DIR}/bin")

# sabpi_first_line_marker(<file> <key> <out-var>): if the first line of <file> after its SPDX
# licence line reads `// <key>: <value>`, sets <out-var> to <value>, else to the empty string.
function(sabpi_first_line_marker file key out_var)
  file(STRINGS "${file}" _lines LIMIT_COUNT 2)
  list(GET _lines 0 _first)
  if(_first MATCHES "SPDX-License-Identifier" AND _lines MATCHES ";")
    list(GET _lines 1 _first)
  endif()
  set(_value "")
  if(_first MATCHES "^[ \t]*//[ \t]*${key}:[ \t]*(.*[^ \t\r])[ \t\r]*$")
    set(_value "${CMAKE_MATCH_1}")
  endif()
  set(${out_var} "${_value}" PARENT_SCOPE)
endfunction()
