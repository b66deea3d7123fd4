# SPDX-License-Identifier: MIT
# The command-line tool: every tools/sabpi/*.cpp is compiled into <build>/bin/sabpi. A file adds a
# subcommand by registering it (tools/sabpi/command_registry.hpp); nothing here changes. The
# solvers come compiled from tools/solvers (shared with the Python module).
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sabpi/*.cpp")
add_executable(sabpi ${_sources})
target_link_libraries(sabpi PRIVATE sabpi::sabpi sabpi_solvers sabpi_warnings CLI11::CLI11
                                    nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(sabpi PRIVATE "SABPI_VERSION=\"${PROJECT_VERSION}\"")
set_target_properties(sabpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${SABPI_BIN_DIR}")
if(SABPI_INSTALL)
  install(TARGETS sabpi RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

# The exit-status contract of tools/sabpi/command_registry.hpp, on the real binary.
if(SABPI_BUILD_TESTS)
  set(_check "${PROJECT_SOURCE_DIR}/cmake/CheckCommand.cmake")
  foreach(_case "version|0|^sabpi ${PROJECT_VERSION}\n$|--version"
                "help|0|Usage:.*--version|--help"
                "bad_option|2|run 'sabpi --help'|--no-such-option")
    string(REPLACE "|" ";" _case "${_case}")
    list(GET _case 0 _name)
    list(GET _case 1 _status)
    list(GET _case 2 _regex)
    list(SUBLIST _case 3 -1 _args)
    add_test(NAME cli.${_name}
             COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=$<TARGET_FILE:sabpi>" "-DARGS=${_args}"
                     "-DSTATUS=${_status}" "-DREGEX=${_regex}" -P "${_check}")
    set_tests_properties(cli.${_name} PROPERTIES LABELS cli)
  endforeach()
endif()
