# SPDX-License-Identifier: MIT
# examples/<name>.cpp -> executable example_<name> in <build>/bin, and a test example.<name> that
# runs it and passes iff it exits 0.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_source IN LISTS _sources)
  get_filename_component(_name "${_source}" NAME_WE)
  add_executable(example_${_name} "${_source}")
  target_link_libraries(example_${_name} PRIVATE sabpi::sabpi sabpi_warnings
                                                 nlohmann_json::nlohmann_json)
  set_target_properties(example_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${SABPI_BIN_DIR}")
  add_test(NAME example.${_name} COMMAND example_${_name}
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example.${_name} PROPERTIES LABELS example TIMEOUT 300)
endforeach()
