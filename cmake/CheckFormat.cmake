# SPDX-License-Identifier: MIT
# cmake -DSOURCE_DIR=<repo> -DCLANG_FORMAT=<clang-format-14> [-DGIT=<git>] -P CheckFormat.cmake
#
# Fails if any C++ file (*.hpp, *.cpp, *.h) is not in the style of SOURCE_DIR/.clang-format,
# or if any source file lacks the SPDX licence line at its top (scripts/spdx.sh --check).
# In a git work tree the files are the tracked ones (`git ls-files`); elsewhere (an exported
# tarball) every such file outside build directories.
include("${CMAKE_CURRENT_LIST_DIR}/ScriptHelpers.cmake")
sabpi_require_vars(SOURCE_DIR CLANG_FORMAT)

set(_files "")
set(_in_git FALSE)
if(GIT)
  execute_process(
    COMMAND "${GIT}" -C "${SOURCE_DIR}" rev-parse --is-inside-work-tree
    RESULT_VARIABLE _rc
    OUTPUT_QUIET ERROR_QUIET)
  if(_rc EQUAL 0)
    set(_in_git TRUE)
  endif()
endif()
if(_in_git)
  execute_process(
    COMMAND "${GIT}" -C "${SOURCE_DIR}" -c core.quotepath=off ls-files -- *.hpp *.cpp *.h
    RESULT_VARIABLE _rc
    OUTPUT_VARIABLE _listing)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "git ls-files failed")
  endif()
  string(REGEX REPLACE "\n$" "" _listing "${_listing}")
  string(REPLACE "\n" ";" _listing "${_listing}")
  foreach(_file IN LISTS _listing)
    # A tracked file deleted in the work tree is not ours to format.
    if(EXISTS "${SOURCE_DIR}/${_file}")
      list(APPEND _files "${SOURCE_DIR}/${_file}")
    endif()
  endforeach()
else()
  file(GLOB_RECURSE _candidates "${SOURCE_DIR}/*.hpp" "${SOURCE_DIR}/*.cpp" "${SOURCE_DIR}/*.h")
  foreach(_file IN LISTS _candidates)
    file(RELATIVE_PATH _rel "${SOURCE_DIR}" "${_file}")
    if(NOT _rel MATCHES "(^|/)(build[^/]*|\\.[^/]+)/")
      list(APPEND _files "${_file}")
    endif()
  endforeach()
endif()

list(LENGTH _files _count)
if(_count EQUAL 0)
  message(FATAL_ERROR "no C++ files found under ${SOURCE_DIR}")
endif()

# One clang-format process per batch; its diagnostics name every offending file.
set(_bad "")
set(_batch "")
set(_index 0)
foreach(_file IN LISTS _files)
  list(APPEND _batch "${_file}")
  math(EXPR _index "${_index} + 1")
  list(LENGTH _batch _batch_size)
  if(_batch_size EQUAL 64 OR _index EQUAL _count)
    execute_process(
      COMMAND "${CLANG_FORMAT}" --dry-run --Werror "--style=file" ${_batch}
      WORKING_DIRECTORY "${SOURCE_DIR}"
      RESULT_VARIABLE _rc
      OUTPUT_VARIABLE _out
      ERROR_VARIABLE _out)
    if(NOT _rc EQUAL 0)
      foreach(_candidate IN LISTS _batch)
        string(FIND "${_out}" "${_candidate}:" _at)
        if(NOT _at EQUAL -1)
          list(APPEND _bad "${_candidate}")
        endif()
      endforeach()
      if(NOT _bad)
        message(FATAL_ERROR "clang-format failed:\n${_out}")
      endif()
    endif()
    set(_batch "")
  endif()
endforeach()

# The licence line: the script is the one list of what a source file is, shared with --fix.
find_program(_bash NAMES bash)
if(NOT _bash)
  message(FATAL_ERROR "bash not found, so the SPDX lines could not be checked")
endif()
execute_process(
  COMMAND "${_bash}" "${SOURCE_DIR}/scripts/spdx.sh" --check
  RESULT_VARIABLE _spdx_rc
  OUTPUT_VARIABLE _spdx_out
  ERROR_VARIABLE _spdx_out)
if(NOT _spdx_rc EQUAL 0)
  message(SEND_ERROR "${_spdx_out}")
else()
  message(STATUS "${_spdx_out}")
endif()

if(_bad)
  list(LENGTH _bad _bad_count)
  string(REPLACE ";" "\n  " _bad_lines "${_bad}")
  message(FATAL_ERROR "${_bad_count} of ${_count} files are not in the .clang-format style "
                      "(fix: clang-format-14 -i <file>):\n  ${_bad_lines}")
endif()
if(NOT _spdx_rc EQUAL 0)
  message(FATAL_ERROR "source files lack the SPDX line (fix: bash scripts/spdx.sh --fix)")
endif()
message(STATUS "all ${_count} C++ files are in the .clang-format style")
