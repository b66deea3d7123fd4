# SPDX-License-Identifier: MIT
# The Python module `sabpi` (docs/python.md), built into <build>/python so that
# `PYTHONPATH=build/python python3 -c "import sabpi"` works after the build.
# The interpreter is chosen in the top-level CMakeLists.txt.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation of the binding code, which only converts (it cost a
# 12 s link and a warning), and no stripping.
pybind11_add_module(sabpi_python MODULE NO_EXTRAS sabpi_module.cpp)
set_target_properties(sabpi_python PROPERTIES OUTPUT_NAME sabpi LIBRARY_OUTPUT_DIRECTORY
                                                                 "${PROJECT_BINARY_DIR}/python")
target_link_libraries(sabpi_python PRIVATE sabpi_solvers sabpi_warnings)
target_include_directories(sabpi_python PRIVATE "${PROJECT_SOURCE_DIR}/tools/sabpi")
target_compile_definitions(sabpi_python PRIVATE "SABPI_VERSION=\"${PROJECT_VERSION}\"")

# `cmake --install` puts the module where this interpreter looks for packages under the
# install prefix (Debian: lib/python3.X/dist-packages, which /usr/local's python3 reads).
execute_process(
  COMMAND
    "${Python_EXECUTABLE}" -c
    "import os, sysconfig
scheme = sysconfig.get_default_scheme()
path = os.path.relpath(sysconfig.get_path('platlib', scheme, vars={'base': '/', 'platbase': '/'}), '/')
print(path[len('local/'):] if scheme == 'posix_local' and path.startswith('local/') else path, end='')"
  OUTPUT_VARIABLE _site RESULT_VARIABLE _status)
if(NOT _status EQUAL 0)
  message(FATAL_ERROR "could not ask ${Python_EXECUTABLE} for its package directory")
endif()
set(SABPI_PYTHON_INSTALL_DIR "${_site}" CACHE STRING
    "Where `cmake --install` puts the Python module, relative to the install prefix")
if(SABPI_INSTALL)
  install(TARGETS sabpi_python LIBRARY DESTINATION "${SABPI_PYTHON_INSTALL_DIR}")
endif()
message(STATUS "sabpi: Python module for ${Python_EXECUTABLE} (installs to <prefix>/${SABPI_PYTHON_INSTALL_DIR})")

# The pytest suite (tests/python), one CTest test per file, against the built module and tool.
if(SABPI_BUILD_TESTS AND SABPI_BUILD_TOOLS)  # the tests compare with the tool
  file(GLOB _python_tests CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/python/test_*.py")
  foreach(_file IN LISTS _python_tests)
    get_filename_component(_name "${_file}" NAME_WE)
    string(REGEX REPLACE "^test_" "" _name "${_name}")
    add_test(NAME python.${_name}
             COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${_file}"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}/tests/python")
    set_tests_properties(
      python.${_name}
      PROPERTIES LABELS python TIMEOUT 600
                 ENVIRONMENT
                 "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SABPI_TOOL=$<TARGET_FILE:sabpi>;PYTHONDONTWRITEBYTECODE=1;SABPI_BUILD_DIR=${PROJECT_BINARY_DIR};SABPI_PYTHON_INSTALL_DIR=${SABPI_PYTHON_INSTALL_DIR};SABPI_CMAKE=${CMAKE_COMMAND}")
  endforeach()
endif()
