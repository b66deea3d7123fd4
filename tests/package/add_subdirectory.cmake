# SPDX-License-Identifier: MIT
# Consume the source tree with add_subdirectory(), then find_package() it too.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")
sabpi_run("${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}/add_subdirectory" -B "${WORK_DIR}/consumer"
    ${GENERATOR_ARGS} "-DSABPI_SOURCE_DIR=${SOURCE_DIR}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
sabpi_run("${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer")
run_consumer("${WORK_DIR}/consumer/consumer")
