# SPDX-License-Identifier: MIT
# The test tree. Conventions (docs/building.md), picked up without editing this file:
#   tests/<component>/**/*_test.cpp  -> one doctest executable test_<component> (one translation
#                                       unit: SABPI_UNITY_TESTS; names in the files' anonymous
#                                       namespaces must differ), one CTest entry
#                                       per TEST_CASE, named "<component>.<test case>"
#   tests/static/*.cpp               -> compile-only checks (static_assert), part of the build
#   tests/compile_fail/*.cpp         -> must not compile; first line `// expect-error: <regex>`
#   tests/quality/, tests/package/   -> the quality gates and the consumer projects
#   tests/fuzz/, tests/memcheck/     -> libFuzzer targets, the tool under Valgrind (quality gates)
#   tests/distributed/               -> the Slurm and GNU parallel recipes run for real (quality)
find_package(doctest 2.4 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
include(doctest) # doctestConfig.cmake put its directory on CMAKE_MODULE_PATH
# Discovery through sabpi's variant of doctest's script (cmake/DoctestAddTests.cmake): it copes
# with any test case name and labels each test `unit` and its component.
set(_DOCTEST_DISCOVER_TESTS_SCRIPT "${PROJECT_SOURCE_DIR}/cmake/DoctestAddTests.cmake")

# The one doctest main every test executable links.
add_library(sabpi_doctest_main STATIC doctest_main.cpp)
target_link_libraries(sabpi_doctest_main PUBLIC doctest::doctest)
target_compile_features(sabpi_doctest_main PUBLIC cxx_std_20)

find_program(SABPI_MONA_EXECUTABLE mona DOC "MONA, the LTLf oracle of the automaton tests")
if(NOT SABPI_MONA_EXECUTABLE)
  set(SABPI_MONA_EXECUTABLE "")
endif()

set(_special_folders package quality compile_fail static fuzz memcheck distributed)
set(_tool_components cli bench_cli)
file(GLOB _children LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_dir IN LISTS _children)
  if(NOT IS_DIRECTORY "${_dir}")
    continue()
  endif()
  get_filename_component(_component "${_dir}" NAME)
  if(_component IN_LIST _special_folders)
    continue()
  endif()
  # tests/cli and tests/bench_cli test the tool through its process: a tree without the tool
  # (the sanitizer build) would only compile them (the library parts they touch, the JSON and
  # CSV readers, are fuzzed under the sanitizers: tests/fuzz).
  if(NOT SABPI_BUILD_TOOLS AND _component IN_LIST _tool_components)
    continue()
  endif()
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS "${_dir}/*_test.cpp")
  if(NOT _sources)
    continue()
  endif()
  set(_target "test_${_component}")
  set(_scratch "${CMAKE_CURRENT_BINARY_DIR}/${_component}")
  file(MAKE_DIRECTORY "${_scratch}")
  add_executable(${_target} ${_sources})
  if(SABPI_UNITY_TESTS)
    # One translation unit per executable: most of a test file's compile time is the solver's
    # templates, instantiated for the same problem types by its neighbours (docs/building.md).
    set_target_properties(${_target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  target_link_libraries(${_target} PRIVATE sabpi::sabpi sabpi_doctest_main sabpi_warnings
                                           nlohmann_json::nlohmann_json CLI11::CLI11)
  # Tests may include helpers next to them ("tests/<component>/...") or across components
  # (<tests/...>), and the CLI's registry ("command_registry.hpp").
  target_include_directories(${_target} PRIVATE "${_dir}" "${CMAKE_CURRENT_SOURCE_DIR}"
                                                "${PROJECT_SOURCE_DIR}/tools/sabpi")
  target_compile_definitions(
    ${_target}
    PRIVATE "SABPI_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
            "SABPI_TEST_DIR=\"${_dir}\""
            "SABPI_TEST_BINARY_DIR=\"${_scratch}\""
            "SABPI_MONA_EXECUTABLE=\"${SABPI_MONA_EXECUTABLE}\"")
  doctest_discover_tests(${_target} TEST_PREFIX "${_component}." WORKING_DIRECTORY "${_scratch}")
  # Discovery runs after linking: relink (and so rediscover) when the script changes.
  set_property(TARGET ${_target} APPEND PROPERTY LINK_DEPENDS "${_DOCTEST_DISCOVER_TESTS_SCRIPT}")
endforeach()

# tests/scenario reads problem files with the tool's YAML reader (tools/sabpi/problem_file.hpp).
if(TARGET test_scenario)
  find_package(yaml-cpp REQUIRED)
  target_link_libraries(test_scenario PRIVATE yaml-cpp)
endif()

# tests/render renders the tool's SVG pictures with rsvg-convert and decodes the PNGs with zlib.
# Either one missing fails those tests with a message to run scripts/install-deps.sh.
if(TARGET test_render)
  find_program(SABPI_RSVG_CONVERT rsvg-convert DOC "rsvg-convert (librsvg2-bin), for tests/render")
  if(NOT SABPI_RSVG_CONVERT)
    set(SABPI_RSVG_CONVERT "")
  endif()
  find_package(ZLIB)
  if(ZLIB_FOUND)
    target_link_libraries(test_render PRIVATE ZLIB::ZLIB)
  endif()
  target_compile_definitions(test_render PRIVATE "SABPI_RSVG_CONVERT=\"${SABPI_RSVG_CONVERT}\""
                                                 "SABPI_HAVE_ZLIB=$<BOOL:${ZLIB_FOUND}>")
endif()

if(SABPI_COMPILE_TESTS)
  # Compile-only checks: a failing static_assert fails the build itself.
  file(GLOB _static_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/static/*.cpp")
  if(_static_sources)
    add_library(sabpi_static_checks OBJECT ${_static_sources})
    target_link_libraries(sabpi_static_checks PRIVATE sabpi::sabpi sabpi_warnings)
  endif()

  # Negative compile tests: run the compiler at test time, pass iff it fails with diagnostics
  # matching the file's `// expect-error: <regex>` (a CMake regular expression).
  get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  set(_flags -std=c++20 -fsyntax-only "-I${PROJECT_SOURCE_DIR}/include")
  foreach(_inc IN LISTS _eigen_includes)
    list(APPEND _flags -isystem "${_inc}")
  endforeach()
  list(JOIN _flags "|" _flags)
  file(GLOB _compile_fail_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp")
  foreach(_source IN LISTS _compile_fail_sources)
    get_filename_component(_name "${_source}" NAME_WE)
    add_test(
      NAME compile_fail.${_name}
      COMMAND "${CMAKE_COMMAND}" "-DCOMPILER=${CMAKE_CXX_COMPILER}" "-DSOURCE=${_source}"
              "-DFLAGS=${_flags}" -P "${PROJECT_SOURCE_DIR}/cmake/CompileFail.cmake")
    set_tests_properties(compile_fail.${_name} PROPERTIES LABELS compile_fail)
  endforeach()
endif()
if(SABPI_QUALITY_TESTS)
  add_subdirectory(quality)
  add_subdirectory(package)
  add_subdirectory(fuzz)
  if(SABPI_BUILD_TOOLS)
    add_subdirectory(memcheck)
    add_subdirectory(distributed)
  endif()
endif()
