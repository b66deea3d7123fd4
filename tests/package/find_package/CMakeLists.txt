# SPDX-License-Identifier: MIT
# A project that uses an installed sabpi.
cmake_minimum_required(VERSION 3.23)
project(sabpi_find_package_consumer LANGUAGES CXX)

find_package(sabpi 0.1 CONFIG REQUIRED)
if(SABPI_EXPECTED_PREFIX)
  cmake_path(IS_PREFIX SABPI_EXPECTED_PREFIX "${sabpi_DIR}" NORMALIZE _from_prefix)
  if(NOT _from_prefix)
    message(FATAL_ERROR "found sabpi in ${sabpi_DIR}, not under ${SABPI_EXPECTED_PREFIX}")
  endif()
endif()

add_executable(consumer ../consumer_main.cpp)
target_link_libraries(consumer PRIVATE sabpi::sabpi)
