# SPDX-License-Identifier: MIT
# cmake -DSOURCE_DIR=<repo> -DBINARY_DIR=<dir> -DGENERATOR=<gen> [-DMAKE_PROGRAM=<ninja>]
#       [-DCXX=<c++>] [-DSANITIZER=address|thread] [-DTARGET=<test target> -DLABEL=<ctest label>]
#       -P RunSanitizers.cmake
#
# Configures BINARY_DIR (nested in the main build, so there is one top-level build directory)
# as a sanitizer build of the doctest suite only, builds it with two jobs and runs its ctest.
# SANITIZER=address (the default): AddressSanitizer + UndefinedBehaviorSanitizer, every test.
# SANITIZER=thread: ThreadSanitizer, on TARGET alone (the tests that run code on several
# threads; the rest of the suite is single-threaded and has nothing to race), its tests picked
# by LABEL. Incremental: a second run rebuilds only what changed.
# -O1 keeps the doubled compile cost down while leaving the sanitizers' reports readable.
include("${CMAKE_CURRENT_LIST_DIR}/ScriptHelpers.cmake")
sabpi_require_vars(SOURCE_DIR BINARY_DIR GENERATOR)
if(NOT SANITIZER)
  set(SANITIZER address)
endif()

if(SANITIZER STREQUAL "address")
  set(_sanitize "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all")
  set(_link "-fsanitize=address,undefined")
elseif(SANITIZER STREQUAL "thread")
  set(_sanitize "-fsanitize=thread -fno-omit-frame-pointer")
  set(_link "-fsanitize=thread")
else()
  message(FATAL_ERROR "SANITIZER must be address or thread, not '${SANITIZER}'")
endif()
set(_configure
    "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Sanitize
    "-DCMAKE_CXX_FLAGS_SANITIZE=-O1 -g1 ${_sanitize}"
    "-DCMAKE_EXE_LINKER_FLAGS_SANITIZE=${_link}"
    -DSABPI_BUILD_TESTS=ON -DSABPI_BUILD_BENCH=OFF -DSABPI_BUILD_EXAMPLES=OFF
    -DSABPI_BUILD_TOOLS=OFF -DSABPI_QUALITY_TESTS=OFF -DSABPI_COMPILE_TESTS=OFF
    -DSABPI_BUILD_PYTHON=OFF -DSABPI_INSTALL=OFF)
if(MAKE_PROGRAM)
  list(APPEND _configure "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(CXX)
  list(APPEND _configure "-DCMAKE_CXX_COMPILER=${CXX}")
endif()

# Any sanitizer report is fatal; leaks count too. A developer's own settings win.
if(NOT DEFINED ENV{ASAN_OPTIONS})
  set(ENV{ASAN_OPTIONS} "detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1")
endif()
if(NOT DEFINED ENV{UBSAN_OPTIONS})
  set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
endif()
if(NOT DEFINED ENV{TSAN_OPTIONS})
  set(ENV{TSAN_OPTIONS} "halt_on_error=1:second_deadlock_stack=1")
endif()

sabpi_run(${_configure})
if(TARGET)
  sabpi_run("${CMAKE_COMMAND}" --build "${BINARY_DIR}" --parallel 2 --target "${TARGET}")
  sabpi_run("${CMAKE_CTEST_COMMAND}" --test-dir "${BINARY_DIR}" --output-on-failure
       --no-tests=error --parallel 2 -L "^${LABEL}$")
else()
  sabpi_run("${CMAKE_COMMAND}" --build "${BINARY_DIR}" --parallel 2)
  sabpi_run("${CMAKE_CTEST_COMMAND}" --test-dir "${BINARY_DIR}" --output-on-failure
       --no-tests=error --parallel 2)
endif()
