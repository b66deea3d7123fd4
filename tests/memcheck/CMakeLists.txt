# SPDX-License-Identifier: MIT
# The `sabpi` tool under Valgrind memcheck, one test per subcommand and per error path:
# quality.memcheck.<case>, labelled `quality;memcheck`. A test passes iff the tool exits with
# the expected status and Valgrind saw no memory error and no definite or indirect leak
# (cmake/RunMemcheck.cmake). Iteration counts are tiny: memcheck runs the tool ~30x slower.
find_program(SABPI_VALGRIND valgrind DOC "Valgrind, for the quality.memcheck.* tests")
set(_bench_csv "${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/bench_csv")
# name | expected status | arguments...
set(_cases
    "ltlf_table|0|ltlf|(!door U correctkey) & F door"
    "ltlf_dot_spot|0|ltlf|--format|dot|--syntax|spot|G fuel & (!sample U X[!] (sample & good))"
    "ltlf_parse_error|2|ltlf|(a U"
    "plan_door_key|0|plan|--env|door-key|--iterations|5|-q|--evaluate|3|--policy-json|p.json"
    "plan_fork|0|plan|--env|fork|--iterations|5|-q|--report|json"
    "plan_rock_sample|0|plan|--env|rock-sample|--iterations|5|-q"
    "plan_fire_detection|0|plan|--env|fire-detection|--iterations|3|-q"
    "plan_bad_dt|2|plan|--env|fork|--dt|-1"
    "bench_grid|0|bench|--envs|fork|--trials|1|--iterations|2|--csv|runs.csv|--trace|trace.csv|-q"
    "bench_merge|0|bench|merge|-o|out.csv|${_bench_csv}/runs_1.csv|${_bench_csv}/runs_2.csv"
    "bench_plot|0|bench|plot|--csv|${_bench_csv}/runs_1.csv|--trace|${_bench_csv}/trace.csv|--out|fig"
    "bench_merge_bad_trial|2|bench|merge|-o|out.csv|${_bench_csv}/bad_trial.csv|${_bench_csv}/bad_trial.csv")
foreach(_case IN LISTS _cases)
  string(REPLACE "|" ";" _fields "${_case}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _status)
  list(SUBLIST _fields 2 -1 _args)
  list(JOIN _args "|" _args)
  if(SABPI_VALGRIND)
    add_test(NAME quality.memcheck.${_name}
             COMMAND "${CMAKE_COMMAND}" "-DVALGRIND=${SABPI_VALGRIND}"
                     "-DCOMMAND=$<TARGET_FILE:sabpi>" "-DARGS=${_args}" "-DSTATUS=${_status}"
                     "-DWORKING_DIR=${CMAKE_CURRENT_BINARY_DIR}/${_name}"
                     -P "${PROJECT_SOURCE_DIR}/cmake/RunMemcheck.cmake")
    set_tests_properties(quality.memcheck.${_name} PROPERTIES LABELS "quality;memcheck" TIMEOUT 300)
  else()
    add_test(NAME quality.memcheck.${_name}
             COMMAND "${CMAKE_COMMAND}" -E echo "valgrind not found: run scripts/install-deps.sh")
    set_tests_properties(quality.memcheck.${_name} PROPERTIES LABELS "quality;memcheck" WILL_FAIL TRUE)
  endif()
endforeach()
