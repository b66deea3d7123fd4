# SPDX-License-Identifier: MIT
# cmake -DSOURCE_DIR=<repo> -P CheckStandalone.cmake
#
# Fails if README.md or any file under docs/, include/ or tools/ cites a document that is not
# in the repository: the design notes ("DESIGN.md", "DESIGN §<n>") or the paper's source file
# ("paper/000..."). The documentation must say what it needs in its own words.
include("${CMAKE_CURRENT_LIST_DIR}/ScriptHelpers.cmake")
sabpi_require_vars(SOURCE_DIR)

file(GLOB_RECURSE _files LIST_DIRECTORIES FALSE "${SOURCE_DIR}/docs/*" "${SOURCE_DIR}/include/*"
     "${SOURCE_DIR}/tools/*")
list(APPEND _files "${SOURCE_DIR}/README.md")
set(_hits "")
foreach(_file IN LISTS _files)
  if(_file MATCHES "\\.(svg|png|csv)$")
    continue()
  endif()
  file(STRINGS "${_file}" _lines ENCODING UTF-8 REGEX "DESIGN\\.md|DESIGN §|DESIGN's|paper/000")
  file(RELATIVE_PATH _rel "${SOURCE_DIR}" "${_file}")
  foreach(_line IN LISTS _lines)
    string(STRIP "${_line}" _line)
    list(APPEND _hits "${_rel}: ${_line}")
  endforeach()
endforeach()
if(_hits)
  list(LENGTH _hits _count)
  list(JOIN _hits "\n  " _text)
  message(FATAL_ERROR "${_count} lines cite a document outside the repository (say it in the "
                      "project's own words, in docs/semantics.md or docs/benchmarks.md):\n  ${_text}")
endif()
list(LENGTH _files _count)
message(STATUS "none of ${_count} files cites a document outside the repository")
