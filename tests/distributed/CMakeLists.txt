# SPDX-License-Identifier: MIT
# The distributed recipes of docs/experiments.md run for real, labelled `quality;distributed`:
#   quality.distributed.slurm_grid     a private single-node Slurm (munged, slurmctld, slurmd)
#                                      runs the job array; merged == the unsharded grid
#   quality.distributed.parallel_grid  GNU parallel, -j 2 and --sshloginfile with `:`; merged ==
#                                      the unsharded grid; merge refuses mismatched shards
# Each script checks its tools itself and fails with a message naming scripts/install-deps.sh.
find_program(SABPI_BASH bash DOC "bash, for the tests/distributed scripts")
foreach(_name slurm_grid parallel_grid)
  add_test(NAME quality.distributed.${_name}
           COMMAND "${SABPI_BASH}" "${CMAKE_CURRENT_SOURCE_DIR}/${_name}.sh" "$<TARGET_FILE:sabpi>")
  set_tests_properties(quality.distributed.${_name} PROPERTIES LABELS "quality;distributed"
                                                              TIMEOUT 300)
endforeach()
# Each runs two `sabpi bench` processes at a time (the Slurm node offers both cores; parallel
# runs -j 2).
set_tests_properties(quality.distributed.slurm_grid quality.distributed.parallel_grid
                     PROPERTIES PROCESSORS 2)
