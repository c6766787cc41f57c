# `featherfold study` through the command line: distinct folders for values differing in the third decimal,
# a failed case keeping its row, --jobs 1 and 2 byte-identical tables, and resumption from the manifest
# (a rerun skips every finished case; a lost record reruns that case only; a baseline change reruns only the
# cases whose resolved inputs it changes). -DFEATHERFOLD=<cli> -DEXAMPLE_DIR=<examples/semispan> -DWORK=<dir>
include(${CMAKE_CURRENT_LIST_DIR}/same_files.cmake)
cmake_policy(SET CMP0007 NEW)  # keep empty CSV cells as list elements
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/case)
file(COPY ${EXAMPLE_DIR}/blade.yaml ${EXAMPLE_DIR}/aircraft.yaml DESTINATION ${WORK}/case)
# One solver and one collective per case: the study machinery is under test, not the modes (and the sanitizer
# pass runs this test: 18 cases are run in all).
file(READ ${WORK}/case/blade.yaml text)
string(REPLACE "solver: both" "solver: myklestad" text "${text}")
string(REPLACE "collective_deg: [0, 30, 60]\n  mode_sets" "collective_deg: [0]\n  mode_sets" text "${text}")
if(NOT text MATCHES "solver: myklestad" OR NOT text MATCHES "collective_deg: \\[0\\]\n  mode_sets")
  message(FATAL_ERROR "blade.yaml: no 'solver: both' or blade_modes 'collective_deg: [0, 30, 60]' to reduce")
endif()
file(WRITE ${WORK}/case/blade.yaml "${text}")
file(WRITE ${WORK}/case/study.yaml "baseline: blade.yaml
command: modes blade
sweeps:
  - {key: rotor.precone_deg, name: precone, set: [2, 2.001, 2.002], unit: deg}
cases:
  - {name: baseline}
  - name: bad
    overrides: {blade_modes.mode_count: -1}
collect:
  - {name: f2_817rpm, path: \"cases[rotor_speed_rpm=817].modes[1].frequency_hz\", unit: Hz}
")

# study(<out> <jobs> <expected 'N run, M finished before'>)
function(study out jobs expect)
  execute_process(COMMAND ${FEATHERFOLD} study ${WORK}/case/study.yaml --out ${WORK}/${out} --jobs ${jobs}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 7)  # 7: a case not ok (the `bad` one); the table is written all the same
    message(FATAL_ERROR "study --jobs ${jobs}: exit ${rc} (expected 7)\n${stdout}\n${stderr}")
  endif()
  if(NOT stdout MATCHES "5 cases \\(${expect}\\)")
    message(FATAL_ERROR "study --jobs ${jobs} into ${out}: expected '${expect}', got:\n${stdout}\n${stderr}")
  endif()
  if(NOT stderr MATCHES "study: 5 cases, ")
    message(FATAL_ERROR "no progress on stderr:\n${stderr}")
  endif()
endfunction()

function(same a b)
  expect_same_files(${WORK}/${a} ${WORK}/${b} study.csv study.json)
endfunction()

study(j1 1 "5 run, 0 finished before")
file(STRINGS ${WORK}/j1/study.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "study.csv: ${n} lines, expected a header and 5 rows:\n${rows}")
endif()
list(GET rows 0 header)
if(NOT header STREQUAL "case,precone [deg],f2_817rpm [Hz],status,message")
  message(FATAL_ERROR "study.csv header: ${header}")
endif()
foreach(folder precone=2 precone=2.001 precone=2.002 baseline)
  if(NOT EXISTS ${WORK}/j1/${folder}/summary.json)
    message(FATAL_ERROR "no ${folder}/summary.json: each case writes its own folder")
  endif()
endforeach()
# the collected value is the one in the case's own summary.json
file(READ ${WORK}/j1/precone=2.001/summary.json doc)
string(JSON ncase LENGTH "${doc}" cases)
math(EXPR last "${ncase} - 1")
foreach(c RANGE ${last})
  string(JSON rpm GET "${doc}" cases ${c} rotor_speed_rpm)
  if(rpm EQUAL 817)
    string(JSON f2 GET "${doc}" cases ${c} modes 1 frequency_hz)
    break()
  endif()
endforeach()
list(GET rows 2 row)
string(REPLACE "," ";" cells "${row}")
list(GET cells 2 collected)
if(NOT collected EQUAL f2)
  message(FATAL_ERROR "precone=2.001: collected ${collected}, summary.json has ${f2}")
endif()
list(GET rows 5 bad)
if(NOT bad MATCHES "^bad,,,input_error,.*study.yaml:8.*blade_modes.mode_count")
  message(FATAL_ERROR "the failed case keeps its row with its error (file:line:key): ${bad}")
endif()

study(j2 2 "5 run, 0 finished before")
same(j1 j2)
# rerun: every case finished before
study(j2 2 "0 run, 5 finished before")
same(j1 j2)
# a case whose record was lost (killed before it was written): that case only runs again
file(GLOB records ${WORK}/j2/manifest/*.json)
list(GET records 0 lost)
file(REMOVE ${lost})
file(WRITE ${WORK}/j2/manifest/partial.json.tmp "{\"hash\": ")  # a torn temporary is ignored
study(j2 2 "1 run, 4 finished before")
same(j1 j2)
# the baseline's precone changes: the swept cases set their own precone, so only `baseline` and `bad` rerun
file(READ ${WORK}/case/aircraft.yaml text)
string(REPLACE "  precone_deg: 3.0" "  precone_deg: 3.5" changed "${text}")
if(changed STREQUAL text)
  message(FATAL_ERROR "aircraft.yaml has no '  precone_deg: 3.0' line to change")
endif()
file(WRITE ${WORK}/case/aircraft.yaml "${changed}")
study(j2 2 "2 run, 3 finished before")
# a change every case sees: all rerun
file(READ ${WORK}/case/blade.yaml text)
string(REPLACE "segments: 60" "segments: 40" changed "${text}")
if(changed STREQUAL text)
  message(FATAL_ERROR "blade.yaml has no 'segments: 60' to change")
endif()
file(WRITE ${WORK}/case/blade.yaml "${changed}")
study(j2 1 "5 run, 0 finished before")
message(STATUS "study: folders, failed row, --jobs 1 = 2, resume and invalidation checked")
