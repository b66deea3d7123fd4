# SPDX-License-Identifier: MIT
# cmake -DSOURCE_DIR=<repo> -P CheckVizLayer.cmake
#
# The pictures sit on top of the library: no header outside include/sabpi/viz/ includes one of
# them (the umbrella sabpi.hpp excepted), and no viz header includes anything by a quoted path
# (such as a header of the tool): only <sabpi/...> and the standard library and Eigen.
include("${CMAKE_CURRENT_LIST_DIR}/ScriptHelpers.cmake")
sabpi_require_vars(SOURCE_DIR)
file(GLOB_RECURSE _headers "${SOURCE_DIR}/include/sabpi/*.hpp")
set(_bad "")
foreach(_h IN LISTS _headers)
  file(RELATIVE_PATH _rel "${SOURCE_DIR}/include" "${_h}")
  file(STRINGS "${_h}" _includes REGEX "^#include")
  foreach(_line IN LISTS _includes)
    if(_rel MATCHES "^sabpi/viz/")
      if(_line MATCHES "^#include \"")
        list(APPEND _bad "${_rel}: ${_line} (a viz header includes only <...> headers)")
      endif()
    elseif(NOT _rel STREQUAL "sabpi/sabpi.hpp" AND _line MATCHES "sabpi/viz/")
      list(APPEND _bad "${_rel}: ${_line} (only the umbrella may include viz/)")
    endif()
  endforeach()
endforeach()
if(_bad)
  list(JOIN _bad "\n  " _text)
  message(FATAL_ERROR "the viz layer is crossed:\n  ${_text}")
endif()
message(STATUS "viz/ is included by the umbrella only, and includes no tool header")
