# SPDX-License-Identifier: MIT
# sabpi's variant of doctest 2.4.9's doctestAddTests.cmake, the script that
# doctest_discover_tests() runs after each build of a test executable (see tests/CMakeLists.txt).
#
# The upstream script splits the executable's --list-test-cases output as a CMake list, so a test
# case name with `;`, `[` or `]` (e.g. "uniform in [0.05, 0.95)") corrupts every later entry and
# the whole CTest file. This one splits lines without list semantics and writes every name as a
# bracket argument. It also labels each test `unit` and its component (TEST_PREFIX without the
# trailing dot), and fails a test whose filter runs no test case. Other inputs as upstream:
# TEST_TARGET, TEST_EXECUTABLE, TEST_EXECUTOR, TEST_WORKING_DIR, TEST_SPEC, TEST_EXTRA_ARGS,
# TEST_PROPERTIES, TEST_PREFIX, TEST_SUFFIX, TEST_LIST, CTEST_FILE (TEST_ADD_LABELS and
# TEST_JUNIT_OUTPUT_DIR are not supported).
if(NOT EXISTS "${TEST_EXECUTABLE}")
  message(FATAL_ERROR "Specified test executable '${TEST_EXECUTABLE}' does not exist")
endif()

set(_spec "")
if(TEST_SPEC)
  set(_spec "--test-case=${TEST_SPEC}")
endif()
execute_process(
  COMMAND ${TEST_EXECUTOR} "${TEST_EXECUTABLE}" ${_spec} --list-test-cases
  OUTPUT_VARIABLE _output
  RESULT_VARIABLE _result
  WORKING_DIRECTORY "${TEST_WORKING_DIR}")
if(NOT _result EQUAL 0)
  message(FATAL_ERROR "Error running test executable '${TEST_EXECUTABLE}':\n"
                      "  Result: ${_result}\n  Output: ${_output}\n")
endif()

# [==[...]==] quoting: nothing inside is interpreted.
function(_quote out value)
  set(${out} "[==[${value}]==]" PARENT_SCOPE)
endfunction()

set(_labels "unit")
string(REGEX REPLACE "\\.$" "" _component "${TEST_PREFIX}")
if(_component)
  string(APPEND _labels ";${_component}")
endif()
_quote(_q_labels "${_labels}")
_quote(_q_executable "${TEST_EXECUTABLE}")
_quote(_q_dir "${TEST_WORKING_DIR}")
_quote(_q_none "\\[doctest\\] test cases: 0 [|]")
set(_tail "")
foreach(_arg IN LISTS TEST_EXTRA_ARGS)
  _quote(_q "${_arg}")
  string(APPEND _tail " ${_q}")
endforeach()
set(_properties "")
foreach(_arg IN LISTS TEST_PROPERTIES)
  _quote(_q "${_arg}")
  string(APPEND _properties " ${_q}")
endforeach()
set(_executor "")
foreach(_arg IN LISTS TEST_EXECUTOR)
  _quote(_q "${_arg}")
  string(APPEND _executor "${_q} ")
endforeach()

set(_script "")
set(_names "")
string(LENGTH "${_output}" _length)
set(_at 0)
while(_at LESS _length)
  # One line of the output, taken by position: never through a CMake list.
  string(SUBSTRING "${_output}" ${_at} -1 _rest)
  string(FIND "${_rest}" "\n" _end)
  if(_end EQUAL -1)
    string(LENGTH "${_rest}" _end)
  endif()
  string(SUBSTRING "${_rest}" 0 ${_end} _line)
  math(EXPR _at "${_at} + ${_end} + 1")
  string(REGEX REPLACE "\r$" "" _line "${_line}")
  if(_line STREQUAL "" OR _line MATCHES "^===+$" OR _line MATCHES "^\\[doctest\\] ")
    continue()
  endif()
  # doctest's filters separate names with commas; a literal comma is escaped.
  string(REPLACE "," "\\," _filter "${_line}")
  _quote(_q_name "${TEST_PREFIX}${_line}${TEST_SUFFIX}")
  _quote(_q_filter "--test-case=${_filter}")
  string(APPEND _script "add_test(${_q_name} ${_executor}${_q_executable} ${_q_filter}${_tail})\n")
  # A filter that matched nothing would pass silently: doctest exits 0 with 0 test cases run.
  string(APPEND _script "set_tests_properties(${_q_name} PROPERTIES WORKING_DIRECTORY ${_q_dir}"
                        " LABELS ${_q_labels} FAIL_REGULAR_EXPRESSION ${_q_none}${_properties})\n")
  string(APPEND _names " ${_q_name}")
endwhile()

if(NOT TEST_LIST)
  set(TEST_LIST "${TEST_TARGET}_TESTS")
endif()
string(APPEND _script "set(${TEST_LIST}${_names})\n")
file(WRITE "${CTEST_FILE}" "${_script}")
