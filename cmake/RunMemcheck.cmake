# SPDX-License-Identifier: MIT
# cmake -DVALGRIND=<valgrind> -DCOMMAND=<exe> -DARGS=<arg|...> -DSTATUS=<n> -DWORKING_DIR=<dir>
#       -P RunMemcheck.cmake
#
# Runs COMMAND ARGS under Valgrind memcheck and passes iff it exits with STATUS: any memory
# error or definite/indirect leak makes Valgrind exit with 99 instead. WORKING_DIR is emptied
# first (the command's scratch outputs go there).
include("${CMAKE_CURRENT_LIST_DIR}/ScriptHelpers.cmake")
sabpi_require_vars(VALGRIND COMMAND ARGS STATUS WORKING_DIR)
string(REPLACE "|" ";" ARGS "${ARGS}")
file(REMOVE_RECURSE "${WORKING_DIR}")
file(MAKE_DIRECTORY "${WORKING_DIR}")
execute_process(
  COMMAND "${VALGRIND}" --tool=memcheck --error-exitcode=99 --leak-check=full
          --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
          --track-origins=yes "${COMMAND}" ${ARGS}
  WORKING_DIRECTORY "${WORKING_DIR}" RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
string(LENGTH "${_out}" _out_length)
message(STATUS "${COMMAND} ${ARGS} -> ${_rc} (${_out_length} bytes on stdout)\n${_err}")
if(NOT _rc STREQUAL STATUS)
  if(_rc STREQUAL "99")
    message(FATAL_ERROR "Valgrind found memory errors or leaks (above)")
  endif()
  message(FATAL_ERROR "exit status ${_rc}, expected ${STATUS}")
endif()
