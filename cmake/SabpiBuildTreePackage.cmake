# SPDX-License-Identifier: MIT
# When sabpi is add_subdirectory()'d, make a later find_package(sabpi) in the parent succeed on
# the existing target instead of looking for (or failing to find) an installed copy.
include(CMakePackageConfigHelpers)

if(DEFINED CMAKE_FIND_PACKAGE_REDIRECTS_DIR)
  # CMake >= 3.24 searches this directory first in every find_package() call.
  set(_sabpi_pkg_dir "${CMAKE_FIND_PACKAGE_REDIRECTS_DIR}")
else()
  set(_sabpi_pkg_dir "${PROJECT_BINARY_DIR}/build-tree-package")
  if(NOT sabpi_DIR)
    set(sabpi_DIR "${_sabpi_pkg_dir}" CACHE PATH "Directory of sabpiConfig.cmake" FORCE)
  endif()
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/sabpiBuildTreeConfig.cmake.in"
               "${_sabpi_pkg_dir}/sabpiConfig.cmake" @ONLY)
write_basic_package_version_file(
  "${_sabpi_pkg_dir}/sabpiConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
unset(_sabpi_pkg_dir)
