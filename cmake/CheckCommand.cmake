# SPDX-License-Identifier: MIT
# cmake -DCOMMAND=<exe> -DARGS=<arg;...> -DSTATUS=<n> -DREGEX=<regex> -P CheckCommand.cmake
# Passes iff the command exits with STATUS and its stdout+stderr match the CMake regex REGEX.
execute_process(COMMAND "${COMMAND}" ${ARGS} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out
                ERROR_VARIABLE _out)
message(STATUS "${COMMAND} ${ARGS} -> ${_rc}\n${_out}")
if(NOT _rc STREQUAL STATUS)
  message(FATAL_ERROR "exit status ${_rc}, expected ${STATUS}")
endif()
if(NOT _out MATCHES "${REGEX}")
  message(FATAL_ERROR "the output does not match /${REGEX}/")
endif()
