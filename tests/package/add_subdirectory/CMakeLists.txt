# SPDX-License-Identifier: MIT
# A project that carries sabpi's source tree and add_subdirectory()s it.
cmake_minimum_required(VERSION 3.23)
project(sabpi_add_subdirectory_consumer LANGUAGES CXX)

set(SABPI_SOURCE_DIR "" CACHE PATH "sabpi's source tree")
add_subdirectory("${SABPI_SOURCE_DIR}" sabpi)
# As a subproject, sabpi builds nothing but its INTERFACE target by default.
foreach(_option SABPI_BUILD_TESTS SABPI_BUILD_BENCH SABPI_BUILD_EXAMPLES SABPI_BUILD_TOOLS
                SABPI_BUILD_PYTHON)
  if(${_option})
    message(FATAL_ERROR "${_option} is ON in a subproject; it must default to OFF")
  endif()
endforeach()

# Harmless after add_subdirectory(): finds the existing target, defines nothing twice.
find_package(sabpi 0.1 CONFIG REQUIRED)
if(NOT sabpi_FOUND OR NOT TARGET sabpi::sabpi)
  message(FATAL_ERROR "find_package(sabpi) after add_subdirectory() did not succeed")
endif()

add_executable(consumer ../consumer_main.cpp)
target_link_libraries(consumer PRIVATE sabpi::sabpi)
