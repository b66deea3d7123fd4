# SPDX-License-Identifier: MIT
# The three ways to consume sabpi, each a consumer project built and run by a test:
#   package.find_package      install to a prefix, find_package(sabpi CONFIG), and pkg-config
#   package.add_subdirectory  add_subdirectory() the source tree, then find_package() as well
#   package.vendored          copy include/ and compile with plain c++ -I, no CMake
# The consumers share consumer_main.cpp. Each test works in its own directory under
# <build>/tests/package/, from scratch on every run.
find_package(PkgConfig QUIET)
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(JOIN _eigen_includes "|" _eigen_includes)

set(_common
    "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}" "-DCXX=${CMAKE_CXX_COMPILER}"
    "-DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE}" "-DEIGEN_INCLUDES=${_eigen_includes}"
    "-DPROJECT_VERSION=${PROJECT_VERSION}")
foreach(_way find_package add_subdirectory vendored)
  add_test(NAME package.${_way}
           COMMAND "${CMAKE_COMMAND}" ${_common} "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${_way}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/${_way}.cmake")
  set_tests_properties(package.${_way} PROPERTIES LABELS "quality;package" TIMEOUT 600)
endforeach()
