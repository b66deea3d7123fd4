# SPDX-License-Identifier: MIT
# Install sabpi to a prefix, then consume it with find_package(sabpi CONFIG) and pkg-config.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
set(_prefix "${WORK_DIR}/prefix")

# A headers-only configuration of the source tree; --prefix differs from the configured
# CMAKE_INSTALL_PREFIX on purpose: the installed package files must be relocatable.
sabpi_run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/sabpi-build" ${GENERATOR_ARGS}
    -DSABPI_BUILD_TESTS=OFF -DSABPI_BUILD_BENCH=OFF -DSABPI_BUILD_EXAMPLES=OFF
    -DSABPI_BUILD_TOOLS=OFF -DSABPI_BUILD_PYTHON=OFF
    "-DCMAKE_INSTALL_PREFIX=${WORK_DIR}/not-the-prefix")
sabpi_run("${CMAKE_COMMAND}" --install "${WORK_DIR}/sabpi-build" --prefix "${_prefix}")
foreach(_file include/sabpi/sabpi.hpp include/sabpi/concepts/concepts.hpp
              share/cmake/sabpi/sabpiConfig.cmake share/cmake/sabpi/sabpiConfigVersion.cmake
              share/cmake/sabpi/sabpiTargets.cmake share/pkgconfig/sabpi.pc
              share/doc/sabpi/LICENSE)
  if(NOT EXISTS "${_prefix}/${_file}")
    message(FATAL_ERROR "the install lacks ${_file}")
  endif()
endforeach()
file(READ "${_prefix}/share/doc/sabpi/LICENSE" _licence)
if(NOT _licence MATCHES "^MIT License\n\nCopyright \\(c\\) 2026 the sabpi authors")
  message(FATAL_ERROR "share/doc/sabpi/LICENSE is not the MIT licence of the sabpi authors")
endif()
file(STRINGS "${_prefix}/share/pkgconfig/sabpi.pc" _pc_licence REGEX "^License: ")
if(NOT _pc_licence STREQUAL "License: MIT")
  message(FATAL_ERROR "sabpi.pc says '${_pc_licence}', not 'License: MIT'")
endif()

# find_package: the consumer checks that it found this prefix and no other copy.
sabpi_run("${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}/find_package" -B "${WORK_DIR}/consumer"
    ${GENERATOR_ARGS} "-DCMAKE_PREFIX_PATH=${_prefix}" "-DSABPI_EXPECTED_PREFIX=${_prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
sabpi_run("${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer")
run_consumer("${WORK_DIR}/consumer/consumer")

# pkg-config: the flags name the installed include directory and Eigen's.
if(NOT PKG_CONFIG)
  message(FATAL_ERROR "pkg-config not found: run scripts/install-deps.sh")
endif()
set(ENV{PKG_CONFIG_PATH} "${_prefix}/share/pkgconfig")
execute_process(COMMAND "${PKG_CONFIG}" --modversion sabpi OUTPUT_VARIABLE _version
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0 OR NOT _version STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "pkg-config --modversion sabpi gave '${_version}', not ${PROJECT_VERSION}")
endif()
execute_process(COMMAND "${PKG_CONFIG}" --cflags sabpi OUTPUT_VARIABLE _cflags
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
message(STATUS "pkg-config --cflags sabpi: ${_cflags}")
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags sabpi failed")
endif()
separate_arguments(_cflags UNIX_COMMAND "${_cflags}")
file(REAL_PATH "${_prefix}/include" _want_include)
set(_found_sabpi FALSE)
set(_found_eigen FALSE)
foreach(_flag IN LISTS _cflags)
  if(_flag MATCHES "^-I(.+)$")
    file(REAL_PATH "${CMAKE_MATCH_1}" _dir)
    if(_dir STREQUAL _want_include)
      set(_found_sabpi TRUE)
    endif()
    if(EXISTS "${_dir}/Eigen/Core")
      set(_found_eigen TRUE)
    endif()
  endif()
endforeach()
if(NOT _found_sabpi OR NOT _found_eigen)
  message(FATAL_ERROR "pkg-config --cflags sabpi lacks -I${_want_include} or Eigen's directory")
endif()
sabpi_run("${CXX}" -std=c++20 ${_cflags} "${CMAKE_CURRENT_LIST_DIR}/consumer_main.cpp"
    -o "${WORK_DIR}/pkg-config-consumer")
run_consumer("${WORK_DIR}/pkg-config-consumer")
