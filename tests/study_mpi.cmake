# The same small study (semispan blade modes: three precone values and a failing case) run with --jobs 1,
# --jobs 2 and under mpirun with 2 and 3 ranks: byte-identical study.csv, study.json and manifest records, the
# failed case's exit code 7 through mpirun, and a rerun under MPI skipping every finished case.
# -DFEATHERFOLD=<cli> -DMPIEXEC=<mpirun, empty: skipped> -DEXAMPLE_DIR=<examples/semispan> -DWORK=<dir>
include(${CMAKE_CURRENT_LIST_DIR}/same_files.cmake)
if(NOT MPIEXEC)
  message(STATUS "study-mpi: skipped (featherfold built without MPI: FEATHERFOLD_MPI=OFF or no MPI found)")
  return()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/case)
file(COPY ${EXAMPLE_DIR}/blade.yaml ${EXAMPLE_DIR}/aircraft.yaml DESTINATION ${WORK}/case)
file(WRITE ${WORK}/case/study.yaml "baseline: blade.yaml
command: modes blade
overrides: {blade_modes.solver: myklestad, blade_modes.collective_deg: [0]}
sweeps:
  - {key: rotor.precone_deg, name: precone, set: [1, 2.5, 4], unit: deg}
cases:
  - name: bad
    overrides: {blade_modes.mode_count: -1}
collect:
  - {name: f2_817rpm, path: \"cases[rotor_speed_rpm=817].modes[1].frequency_hz\", unit: Hz}
  - {name: f3_817rpm, path: \"cases[rotor_speed_rpm=817].modes[2].frequency_hz\", unit: Hz}
")

# run(<out> <expected 'N run, M finished before'> <stderr pattern> [launcher...]), options in ${opts}
function(run out expect pattern)
  execute_process(COMMAND ${ARGN} ${FEATHERFOLD} study ${WORK}/case/study.yaml --out ${WORK}/${out} ${opts}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 7)  # 7: a case not ok (`bad`), from rank 0 through mpirun
    message(FATAL_ERROR "${out}: exit ${rc} (expected 7)\n${stdout}\n${stderr}")
  endif()
  if(NOT stdout MATCHES "4 cases \\(${expect}\\)")
    message(FATAL_ERROR "${out}: expected '${expect}' once (rank 0 alone prints it), got:\n${stdout}\n${stderr}")
  endif()
  string(REGEX MATCHALL "table written" once "${stdout}")
  list(LENGTH once n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "${out}: the table announced ${n} times (rank 0 alone writes it):\n${stdout}")
  endif()
  if(NOT stderr MATCHES "${pattern}")
    message(FATAL_ERROR "${out}: stderr does not say '${pattern}' (where the cases ran):\n${stderr}")
  endif()
  if(expect MATCHES "^4 run" AND pattern MATCHES "MPI" AND NOT stderr MATCHES "ok \\(rank [1-9]\\)|error \\(rank [1-9]\\)")
    message(FATAL_ERROR "${out}: no case ran on a rank other than 0:\n${stderr}")
  endif()
  file(WRITE ${WORK}/${out}.stderr "${stderr}")
endfunction()

function(same a b)
  file(GLOB records RELATIVE ${WORK}/${a} ${WORK}/${a}/manifest/*)
  file(GLOB records_b RELATIVE ${WORK}/${b} ${WORK}/${b}/manifest/*)
  if(NOT records STREQUAL records_b)
    message(FATAL_ERROR "manifest records of ${a} and ${b} differ:\n${records}\n${records_b}")
  endif()
  expect_same_files(${WORK}/${a} ${WORK}/${b} study.csv study.json ${records})
endfunction()

set(mpirun ${MPIEXEC} --allow-run-as-root --oversubscribe)
set(opts --jobs 1)
run(j1 "4 run, 0 finished before" "on 1 thread")
file(GLOB records ${WORK}/j1/manifest/*.json)
list(LENGTH records n)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "j1: ${n} manifest records, expected 4")
endif()
set(opts --jobs 2)
run(j2 "4 run, 0 finished before" "on 2 thread")
same(j1 j2)
set(opts "")
run(mpi2 "4 run, 0 finished before" "on 2 MPI rank" ${mpirun} -n 2)
same(j1 mpi2)
run(mpi3 "4 run, 0 finished before" "on 3 MPI rank" ${mpirun} -n 3)
same(j1 mpi3)
run(mpi3 "0 run, 4 finished before" "on 3 MPI rank" ${mpirun} -n 3)
same(j1 mpi3)
message(STATUS "study-mpi: --jobs 1, --jobs 2, 2 and 3 MPI ranks: identical tables and records; MPI rerun skips all")
