# SPDX-License-Identifier: MIT
# Install rules and the CMake/pkg-config package files. Included from the root CMakeLists.txt.
#
# Layout under the prefix (header-only, so everything is architecture independent):
#   include/sabpi/...                       the headers (the FILE_SET of sabpi_headers)
#   share/cmake/sabpi/sabpiConfig*.cmake    find_package(sabpi CONFIG)
#   share/pkgconfig/sabpi.pc                pkg-config --cflags sabpi
#   share/doc/sabpi/LICENSE                 the licence (MIT), which a copy must carry
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SABPI_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/sabpi"
    CACHE STRING "Where sabpiConfig.cmake is installed, relative to the prefix")
set(SABPI_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig"
    CACHE STRING "Where sabpi.pc is installed, relative to the prefix")

install(
  TARGETS sabpi_headers
  EXPORT sabpiTargets
  FILE_SET HEADERS DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(
  EXPORT sabpiTargets
  NAMESPACE sabpi::
  DESTINATION "${SABPI_INSTALL_CMAKEDIR}")

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/sabpiConfig.cmake.in" "${PROJECT_BINARY_DIR}/sabpiConfig.cmake"
  INSTALL_DESTINATION "${SABPI_INSTALL_CMAKEDIR}")
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(
  "${PROJECT_BINARY_DIR}/sabpiConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion
  ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/sabpiConfig.cmake"
              "${PROJECT_BINARY_DIR}/sabpiConfigVersion.cmake"
        DESTINATION "${SABPI_INSTALL_CMAKEDIR}")

# The .pc file locates the prefix from its own directory, so `cmake --install --prefix <dir>`
# (which overrides CMAKE_INSTALL_PREFIX after configuration) still yields a correct file.
if(IS_ABSOLUTE "${SABPI_INSTALL_PKGCONFIGDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(SABPI_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _sabpi_pc_up "/prefix/${SABPI_INSTALL_PKGCONFIGDIR}" "/prefix")
  set(SABPI_PC_PREFIX "\${pcfiledir}/${_sabpi_pc_up}")
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/sabpi.pc.in" "${PROJECT_BINARY_DIR}/sabpi.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/sabpi.pc" DESTINATION "${SABPI_INSTALL_PKGCONFIGDIR}")

# The MIT licence asks that every copy carry the notice: the installed package does too.
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}")
