# SPDX-License-Identifier: MIT
# Helpers for sabpi's cmake -P scripts (the test drivers).

# sabpi_require_vars(<var>...): fails unless each variable was given as -D<var>=...
function(sabpi_require_vars)
  foreach(_var IN LISTS ARGN)
    if(NOT DEFINED ${_var})
      message(FATAL_ERROR "${CMAKE_CURRENT_LIST_FILE}: -D${_var}=... is required")
    endif()
  endforeach()
endfunction()

# sabpi_run(<command>...): runs it with its output on ours, echoes it, and fails the script on
# a non-zero exit status.
function(sabpi_run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc COMMAND_ECHO STDOUT)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "failed (${_rc})")
  endif()
endfunction()
