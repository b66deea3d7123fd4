# SPDX-License-Identifier: MIT
# Vendor sabpi: copy include/ elsewhere and compile with plain `c++ -std=c++20 -I...`, no CMake.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
file(COPY "${SOURCE_DIR}/include" DESTINATION "${WORK_DIR}/vendor")
set(_includes "-I${WORK_DIR}/vendor/include")
foreach(_inc IN LISTS EIGEN_INCLUDES)
  list(APPEND _includes "-I${_inc}")
endforeach()
sabpi_run("${CXX}" -std=c++20 ${_includes} "${CMAKE_CURRENT_LIST_DIR}/consumer_main.cpp"
    -o "${WORK_DIR}/consumer")
run_consumer("${WORK_DIR}/consumer")
