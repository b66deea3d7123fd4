# SPDX-License-Identifier: MIT
# cmake -DCXX=<clang++-14> -DSOURCES=<a.cpp|b.cpp> -DFLAGS=<flag|...> -DBINARY_DIR=<dir>
#       -DNAME=<target> -DCORPUS=<dir> [-DREGRESSIONS=<dir>] [-DSECONDS=60] -P RunFuzz.cmake
#
# One libFuzzer target: builds BINARY_DIR/NAME from SOURCES (again only when a source or a
# header it includes changed, read from the compiler's depfile), replays every file in
# REGRESSIONS (inputs that once crashed), then fuzzes for SECONDS on a fresh copy of CORPUS,
# so that the source tree is never written. A crash leaves its input in BINARY_DIR/NAME.crashes/
# and fails the test.
include("${CMAKE_CURRENT_LIST_DIR}/ScriptHelpers.cmake")
sabpi_require_vars(CXX SOURCES FLAGS BINARY_DIR NAME CORPUS)
if(NOT DEFINED SECONDS)
  set(SECONDS 60)
endif()
string(REPLACE "|" ";" SOURCES "${SOURCES}")
string(REPLACE "|" ";" FLAGS "${FLAGS}")
set(_exe "${BINARY_DIR}/${NAME}")
set(_depfile "${BINARY_DIR}/${NAME}.d")
file(MAKE_DIRECTORY "${BINARY_DIR}")

# Up to date iff the executable is newer than every file the depfile lists.
set(_stale TRUE)
if(EXISTS "${_exe}" AND EXISTS "${_depfile}")
  set(_stale FALSE)
  file(READ "${_depfile}" _deps)
  string(REGEX REPLACE "\\\\\n" " " _deps "${_deps}")
  string(REGEX REPLACE "[^\n]*: " " " _deps "${_deps}")
  string(REGEX MATCHALL "[^ \n]+" _deps "${_deps}")
  foreach(_dep IN LISTS _deps SOURCES)
    if(NOT EXISTS "${_dep}" OR "${_dep}" IS_NEWER_THAN "${_exe}")
      set(_stale TRUE)
      break()
    endif()
  endforeach()
endif()
if(_stale)
  # Each source to an object (with its depfile), then one link.
  set(_objects)
  file(WRITE "${_depfile}" "")
  foreach(_source IN LISTS SOURCES)
    get_filename_component(_base "${_source}" NAME_WE)
    set(_object "${BINARY_DIR}/${NAME}.${_base}.o")
    sabpi_run("${CXX}" ${FLAGS} -MD -MF "${_object}.d" -c "${_source}" -o "${_object}")
    file(READ "${_object}.d" _d)
    file(APPEND "${_depfile}" "${_d}\n")
    list(APPEND _objects "${_object}")
  endforeach()
  sabpi_run("${CXX}" ${FLAGS} ${_objects} -o "${_exe}")
endif()

# Any sanitizer report is fatal; leaks count too.
set(ENV{ASAN_OPTIONS} "detect_leaks=1:allocator_may_return_null=1")
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
set(_run_flags -rss_limit_mb=2048 -timeout=25 -print_final_stats=1)

if(DEFINED REGRESSIONS AND IS_DIRECTORY "${REGRESSIONS}")
  file(GLOB _regressions "${REGRESSIONS}/*")
  if(_regressions)
    sabpi_run("${_exe}" ${_run_flags} ${_regressions})
  endif()
endif()

set(_work "${BINARY_DIR}/${NAME}.corpus")
set(_crashes "${BINARY_DIR}/${NAME}.crashes/")
file(REMOVE_RECURSE "${_work}")
file(MAKE_DIRECTORY "${_work}" "${_crashes}")
file(GLOB _seeds "${CORPUS}/*")
if(_seeds)
  file(COPY ${_seeds} DESTINATION "${_work}")
endif()
sabpi_run("${_exe}" ${_run_flags} "-max_total_time=${SECONDS}" "-artifact_prefix=${_crashes}"
          "${_work}")
