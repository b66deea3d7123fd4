# SPDX-License-Identifier: MIT
# Fails unless the first ```cpp block of README.md, and that of docs/getting-started.md (its
# copy, "Ten lines"), is exactly the lines of examples/readme_sample.cpp between
# "// README-BEGIN" and "// README-END".
# Usage: cmake -DSOURCE_DIR=<repo> -P CheckReadmeSample.cmake
file(READ "${SOURCE_DIR}/examples/readme_sample.cpp" sample)
string(FIND "${sample}" "// README-BEGIN\n" begin)
string(FIND "${sample}" "// README-END" end)
if(begin EQUAL -1 OR end EQUAL -1)
  message(FATAL_ERROR "examples/readme_sample.cpp lacks the README-BEGIN/README-END markers")
endif()
math(EXPR begin "${begin} + 16")
math(EXPR length "${end} - ${begin}")
string(SUBSTRING "${sample}" ${begin} ${length} expected)
foreach(_doc README.md docs/getting-started.md)
  file(READ "${SOURCE_DIR}/${_doc}" readme)
  string(FIND "${readme}" "```cpp\n" open)
  if(open EQUAL -1)
    message(FATAL_ERROR "${_doc} has no ```cpp block")
  endif()
  math(EXPR open "${open} + 7")
  string(SUBSTRING "${readme}" ${open} -1 rest)
  string(FIND "${rest}" "```" close)
  string(SUBSTRING "${rest}" 0 ${close} actual)
  if(NOT actual STREQUAL expected)
    message(FATAL_ERROR "${_doc}'s code sample differs from examples/readme_sample.cpp:\n"
                        "--- ${_doc}\n${actual}--- examples/readme_sample.cpp\n${expected}")
  endif()
endforeach()
