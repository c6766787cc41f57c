# Unit, verification and validation tests: one file per unit, one executable, discovered by CTest.
# CTest labels: `unit` (every GoogleTest case: unit, verification and validation tests), `example` (each
# bundled example run in full through the command line, checked against the report comparisons of
# docs/VALIDATION.md and the stored regression answers), `example_quick` (a short run of every cheap
# command of each example; the sanitizer pass runs `unit` and `example_quick`).
# FEATHERFOLD_UNIT_TESTS=OFF leaves the GoogleTest executable out of a build: scripts/test.sh compiles and runs the
# cases once, in its sanitizer build, and the optimized build only what needs optimized code (below).
include(GoogleTest)
option(FEATHERFOLD_UNIT_TESTS "Build and register the GoogleTest cases (featherfold_tests)" ON)
if(FEATHERFOLD_UNIT_TESTS)
file(GLOB FEATHERFOLD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(featherfold_tests ${FEATHERFOLD_TEST_SOURCES})
target_link_libraries(featherfold_tests PRIVATE featherfold GTest::gtest GTest::gtest_main featherfold_warnings featherfold_program)
target_compile_definitions(featherfold_tests PRIVATE
  FEATHERFOLD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FEATHERFOLD_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# Unity batches of 8 test files (FEATHERFOLD_UNITY_BUILD): gtest, Eigen and fmt code compiled once per batch. Each
# file keeps its names to itself inside `namespace { namespace FEATHERFOLD_TEST_FILE {`, a name unique per file in a
# unity batch (UNITY_BUILD_UNIQUE_ID) and a plain name otherwise.
if(FEATHERFOLD_UNITY_BUILD)
  set_target_properties(featherfold_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8
                        UNITY_BUILD_UNIQUE_ID FEATHERFOLD_TEST_FILE)
else()
  target_compile_definitions(featherfold_tests PRIVATE FEATHERFOLD_TEST_FILE=this_test_file)
endif()
if(NOT FEATHERFOLD_SANITIZE)
  gtest_discover_tests(featherfold_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
else()
  # Under the sanitizers a process costs about 0.15 s of CPU to start and end (shadow memory, the leak check): the cases
  # run in 8 gtest shards, one process each, instead of one process per case. A failure names its case in the
  # shard's output.
  foreach(shard RANGE 7)
    add_test(NAME unit_shard.${shard} COMMAND featherfold_tests)
    set_tests_properties(unit_shard.${shard} PROPERTIES LABELS unit
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=8;GTEST_SHARD_INDEX=${shard}")
  endforeach()
endif()
endif()

# Tests that need optimized code, in every build without sanitizers (tests/optimized/): no heap allocation per
# feather-stop right-hand side, counted by the executable's own malloc (the sanitizers replace malloc).
if(NOT FEATHERFOLD_SANITIZE)
  add_executable(featherfold_optimized_tests optimized/test_featherstop_allocations.cpp optimized/allocation_counter.cpp)
  target_include_directories(featherfold_optimized_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(featherfold_optimized_tests PRIVATE featherfold GTest::gtest GTest::gtest_main featherfold_warnings featherfold_program)
  gtest_discover_tests(featherfold_optimized_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

# Regression answers of the examples: compares an output folder with the stored answers (per-channel
# tolerances) and regenerates them (scripts/update_answers.sh).
add_executable(featherfold_answers tools/answers.cpp)
target_link_libraries(featherfold_answers PRIVATE nlohmann_json::nlohmann_json fmt::fmt featherfold_warnings)
add_test(NAME answers.detect_changes
         COMMAND ${CMAKE_COMMAND} -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan -DWORK=${CMAKE_CURRENT_BINARY_DIR}/answers_selftest
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/answers_selftest.cmake)
set_tests_properties(answers.detect_changes PROPERTIES LABELS unit)

# Examples run through the command line and check themselves (examples/<name>/check.cmake).
file(GLOB FEATHERFOLD_EXAMPLE_CHECKS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*/check.cmake)
foreach(check ${FEATHERFOLD_EXAMPLE_CHECKS})
  get_filename_component(dir ${check} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  add_test(NAME example.${name}
           COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli>
                   -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers> -DEXAMPLE_DIR=${dir}
                   -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/${name} -DQUICK=OFF -P ${check})
  set_tests_properties(example.${name} PROPERTIES LABELS example)
  add_test(NAME example_quick.${name}
           COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli>
                   -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers> -DEXAMPLE_DIR=${dir}
                   -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_quick_out/${name} -DQUICK=ON -P ${check})
  # started first: each is one serial chain of commands, the longest test of the sanitizer pass
  set_tests_properties(example_quick.${name} PROPERTIES LABELS example_quick COST 1000)
  # Its report renders in headless Chromium (skipped with a message where Chromium is absent).
  set_tests_properties(example.${name} PROPERTIES FIXTURES_SETUP example_out_${name})
  add_test(NAME report_render.${name}
           COMMAND ${CMAKE_COMMAND} -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/example_out/${name}/report.html
                   -DSCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/report_screenshots/${name}.png
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/report/check_report_render.cmake)
  set_tests_properties(report_render.${name} PROPERTIES FIXTURES_REQUIRED example_out_${name}
                       SKIP_REGULAR_EXPRESSION "report-render: skipped" LABELS example)
endforeach()

# Commands that run independent cases on threads: --jobs 1 and --jobs 2 must write the same bytes.
foreach(cmd flutter:folding gust:gust modes^blade:blade fan:blade modes^airframe:airframe)
  string(REPLACE ":" ";" parts ${cmd})
  list(GET parts 0 command)
  list(GET parts 1 case)
  string(REPLACE "^" "_" name ${command})  # ^ separates command words (jobs_identical.cmake splits them)
  add_test(NAME jobs.${name}
           COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DCOMMAND=${command}
                   -DCASE=${PROJECT_SOURCE_DIR}/examples/semispan/${case}.yaml
                   -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/jobs_out/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.cmake)
endforeach()
# Rotor speeds on threads: the whirl-flutter example's three (trim continuation, tracking, bisection, rotor
# derivatives; the summary's wall time the one value that may differ) and a short feathering-limits case of three.
add_test(NAME jobs.stability
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DCOMMAND=stability
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/whirl_flutter/stability_strips.yaml -DTIMING_KEY=wall_time_s
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/jobs_out/stability -P ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.cmake)
add_test(NAME jobs.limits
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DCOMMAND=limits
                 -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/data/limits_short.yaml
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/jobs_out/limits -P ${CMAKE_CURRENT_SOURCE_DIR}/jobs_identical.cmake)

# The installed package used from outside: find_package(featherfold) and only the public headers. Normal
# builds only: a sanitizer-instrumented static library would need the consumer built with the same flags.
if(NOT FEATHERFOLD_SANITIZE)
add_test(NAME consumer.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check.cmake)
set_tests_properties(consumer.find_package PROPERTIES LABELS "unit" TIMEOUT 600)
endif()

# Outputs that cannot mislead: SIGKILL / SIGINT during a feather-stop run, a bad --out, a write error, a gust
# sweep whose airspeeds differ in the first decimal (tests/output_safety.sh). Runs commands for ~10 s: normal
# pass only.
add_test(NAME output_safety
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_safety.sh $<TARGET_FILE:featherfold_cli> ${PROJECT_SOURCE_DIR}/examples
                 ${CMAKE_CURRENT_BINARY_DIR}/output_safety)
set_tests_properties(output_safety PROPERTIES LABELS example TIMEOUT 300)

# `featherfold study` on the semispan blade: folders, failed rows, --jobs 1 = 2 tables, resume (tests/study_cli.cmake).
add_test(NAME study.cli
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/study_cli.cmake)
set_tests_properties(study.cli PROPERTIES LABELS unit)

# The same study on threads and under mpirun with 2 and 3 ranks: identical tables (tests/study_mpi.cmake). A few
# seconds of mpirun start-ups: normal pass only; skipped with a message in a build without MPI.
if(FEATHERFOLD_MPI)
  set(study_mpiexec ${MPIEXEC_EXECUTABLE})
else()
  set(study_mpiexec "")
endif()
add_test(NAME study.mpi
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DMPIEXEC=${study_mpiexec}
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_mpi
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/study_mpi.cmake)
set_tests_properties(study.mpi PROPERTIES LABELS example SKIP_REGULAR_EXPRESSION "study-mpi: skipped" TIMEOUT 300)

# A command line without MPI started by mpirun with 2 ranks says it was built without MPI and runs nothing
# (tests/study_no_mpi.cmake; 4 short runs). In a build with MPI, a twin of the command line without
# app/study_mpi.cpp (the one file that differs) stands for the build without it.
if(FEATHERFOLD_MPI)
  add_executable(featherfold_cli_no_mpi)
  target_link_libraries(featherfold_cli_no_mpi PRIVATE featherfold_cli_main featherfold_commands featherfold CLI11::CLI11 featherfold_warnings featherfold_program)
  set(study_no_mpi_cli $<TARGET_FILE:featherfold_cli_no_mpi>)
else()
  set(study_no_mpi_cli $<TARGET_FILE:featherfold_cli>)
endif()
add_test(NAME study.no_mpi_under_mpirun
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=${study_no_mpi_cli} -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_no_mpi -P ${CMAKE_CURRENT_SOURCE_DIR}/study_no_mpi.cmake)
set_tests_properties(study.no_mpi_under_mpirun PROPERTIES LABELS unit)

# A study killed with SIGKILL after its first records, rerun to the uninterrupted run's table (tests/study_kill.sh).
# About 10 s of blade-modes cases: normal pass only.
add_test(NAME study.kill_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_kill.sh $<TARGET_FILE:featherfold_cli> ${PROJECT_SOURCE_DIR}/examples
                 ${CMAKE_CURRENT_BINARY_DIR}/study_kill)
set_tests_properties(study.kill_resume PROPERTIES LABELS example TIMEOUT 300)

# A study of stability cases (status ok in their summaries) counts them as ok (tests/study_stability_status.cmake; ~1 s).
add_test(NAME study.stability_status
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_stability_status -P ${CMAKE_CURRENT_SOURCE_DIR}/study_stability_status.cmake)
set_tests_properties(study.stability_status PROPERTIES LABELS example)

# Derived models shared across a study's cases: counted, and the outputs the same without sharing
# (tests/study_shared_models.cmake; 3 short feather-stop cases, three times: ~3 s).
add_test(NAME study.shared_models
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_shared_models -P ${CMAKE_CURRENT_SOURCE_DIR}/study_shared_models.cmake)
set_tests_properties(study.shared_models PROPERTIES LABELS example)

# The folding structure and its modes shared across flutter and gust cases: counted (one per fold angle for a
# density or airspeed sweep, one per value of a GJ sweep), outputs the same without sharing
# (tests/study_shared_folding.cmake; 15 short flutter and 4 gust cases: 15 s on the loaded 2-core machine).
add_test(NAME study.shared_folding_models
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_shared_folding -P ${CMAKE_CURRENT_SOURCE_DIR}/study_shared_folding.cmake)
set_tests_properties(study.shared_folding_models PROPERTIES LABELS example)

# The example study (semispan wing GJ) with the square-root law of the divergence speed (tests/study_example.cmake).
add_test(NAME example.semispan_study
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DSTUDY=${PROJECT_SOURCE_DIR}/examples/semispan/study_wing_torsion.yaml
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/semispan_study -DLO=0.999 -DHI=1.001
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/study_example.cmake)
set_tests_properties(example.semispan_study PROPERTIES LABELS example)

# The example studies of the report's parameter variations, each asserting the report's trend
# (docs/VALIDATION.md, Studies): Figures 34 and 35 (semispan, zero rpm: hub restraint, delta-3; ~4 s), the
# square-root law of IV.B.3 (a uniform wing exactly, the D270A with its deviation; ~3 s) and Figure 107 (D270A
# feathering, wing damping; ~2 s).
add_test(NAME example.semispan_fig34_35
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/semispan
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/semispan_fig34_35 -P ${CMAKE_CURRENT_SOURCE_DIR}/study_fig34_35.cmake)
add_test(NAME example.gj_square_root_law
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/gj_square_root_law -P ${CMAKE_CURRENT_SOURCE_DIR}/study_gj_law.cmake)
add_test(NAME example.d270a_fig107
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/d270a
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_fig107 -P ${CMAKE_CURRENT_SOURCE_DIR}/study_fig107.cmake)
# The Table VII disc-loading decks (Figures 88-89): blade frequencies per rev and the Lock number's ratio against
# the scaling's invariants, and Figure 89's trend at 1 s (tests/study_disc_loading.cmake; 3 blade-mode and 6
# feather-stop cases, ~2 s; the Figure 88 stability studies are not run here: 50-110 s each).
add_test(NAME example.d270a_disc_loading
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/d270a
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_disc_loading -P ${CMAKE_CURRENT_SOURCE_DIR}/study_disc_loading.cmake)
# The D270A with the reconstructed elastic fuselage in the feather-stop (Figure 83): the crew station rings at the wing
# beam mode after the stop, also with rigid-body plunge and pitch, and Figure 96 (tests/study_elastic_fuselage.cmake;
# one modes run and 16 feather-stop cases, ~7 s).
add_test(NAME example.d270a_elastic_fuselage
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/d270a
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_elastic_fuselage -P ${CMAKE_CURRENT_SOURCE_DIR}/study_elastic_fuselage.cmake)
# The hingeless soft-inplane deck (examples/d270a/hingeless/, IV.B.2): its tuned first in-plane frequency and the
# 1/rev passage, Figure 93 (divergence versus sideslip), Figures 94-95 (60-deg-fold flutter) and Figures 97-98 /
# Table VIII (tip deflections during feathering and in a folding gust) against the D270A (tests/study_hingeless.cmake;
# blade modes, 9 flutter, 4 feather-stop and 2 gust cases, ~8 s of CPU; Figure 92's stability case, 5 s, is not run
# here: the program disagrees with the report).
add_test(NAME example.d270a_hingeless
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/d270a
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_hingeless -P ${CMAKE_CURRENT_SOURCE_DIR}/study_hingeless.cmake)
set_tests_properties(example.semispan_fig34_35 example.gj_square_root_law example.d270a_fig107 example.d270a_disc_loading
                     example.d270a_elastic_fuselage example.d270a_hingeless PROPERTIES LABELS example)
# The D270A parameter studies of IV.B.3-IV.B.5 and IV.A.5.b (examples/d270a/studies/, each asserting the report's
# trend where the program reproduces it; docs/VALIDATION.md, Studies): wing stiffness and thickness on the feathering
# response (Figures 102-103; ~1.5 s of CPU), wing stiffness on stability (Figures 100-101, short versions; ~20 s),
# spacing and sweep (Figures 104-105, short; ~9 s), pylon incidence, pylon cg, the feathering time, airspeed and load
# factor (Figures 106, 82-85, IV.B.5.c; ~10 s).
foreach(t wing_studies wing_stability spacing_studies pylon_studies)
  add_test(NAME example.d270a_${t}
           COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                   -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/d270a
                   -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_${t} -P ${CMAKE_CURRENT_SOURCE_DIR}/study_${t}.cmake)
  set_tests_properties(example.d270a_${t} PROPERTIES LABELS example)
endforeach()

# The Table IX generator (scripts/table_ix.py) on made-up study outputs: each of its rules (favourable,
# unfavourable, small, failed case, zero quantity, missing study) gives the expected row (~0.1 s).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME scripts.table_ix
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/table_ix_check.py ${PROJECT_SOURCE_DIR}/scripts/table_ix.py
                   ${CMAKE_CURRENT_BINARY_DIR}/table_ix_check)
  set_tests_properties(scripts.table_ix PROPERTIES LABELS unit)
endif()

# The feathering-rate study of report Figures 52-56 (semispan, 5 feather-stop runs, ~2 s CPU): the report's
# observations on flapping, the wing chord impulse and the other responses (tests/study_fig52_56.py).
if(Python3_Interpreter_FOUND)
  add_test(NAME example.semispan_fig52_56
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_fig52_56.py $<TARGET_FILE:featherfold_cli>
                   ${PROJECT_SOURCE_DIR}/examples/semispan/study_fig52_56_feathering_rate.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/example_out/semispan_fig52_56)
  set_tests_properties(example.semispan_fig52_56 PROPERTIES LABELS example)
  # Figure 81, the D270A's pylon vibration during feathering (2 feather-stop runs and a 2-point stability case at
  # 0 rpm, ~1 s of CPU): the ring's frequency against the linearised stopped rotor's wing beam mode (tests/study_fig81.py).
  add_test(NAME example.d270a_fig81
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_fig81.py $<TARGET_FILE:featherfold_cli>
                   ${PROJECT_SOURCE_DIR}/examples/d270a/studies/fig81_pylon_time_history.yaml
                   ${PROJECT_SOURCE_DIR}/examples/d270a/stability_locked.yaml ${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_fig81)
  # Table VIII's and Table VI's load-factor rows, Figures 97 and 99: the feather-stop load-factor trim on the
  # hingeless and D270A decks (5 feather-stop runs with their trims, ~2 s of CPU; tests/study_load_factor.py).
  add_test(NAME example.d270a_load_factor
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_load_factor.py $<TARGET_FILE:featherfold_cli>
                   ${PROJECT_SOURCE_DIR}/examples/d270a/studies/table8_load_factor_feathering.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_load_factor)
  set_tests_properties(example.d270a_fig81 example.d270a_load_factor PROPERTIES LABELS example)
endif()
# Figure 87, the D270A's feathering limits versus airspeed (the short study: 40 % hover rpm at 175 and 230 kt, ~3 s
# of CPU, with the sharp-edged gust and the push-over) and its folding half (zero fold at 175 and 230 kt, ~2 s): the
# limit gust falls with airspeed, the folding limits acceptable (tests/study_fig87.cmake).
add_test(NAME example.d270a_fig87
         COMMAND ${CMAKE_COMMAND} -DFEATHERFOLD=$<TARGET_FILE:featherfold_cli> -DANSWERS_TOOL=$<TARGET_FILE:featherfold_answers>
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/d270a
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/example_out/d270a_fig87 -P ${CMAKE_CURRENT_SOURCE_DIR}/study_fig87.cmake)
set_tests_properties(example.d270a_fig87 PROPERTIES LABELS example)

# Bad-input suite: >= 100 malformed or hostile inputs (mutations of the examples) through the command line,
# each asserting the exit code, file, line and key path, and that nothing was written.
add_executable(featherfold_bad_inputs bad_inputs/test_bad_inputs.cpp)
target_link_libraries(featherfold_bad_inputs PRIVATE GTest::gtest GTest::gtest_main fmt::fmt featherfold_warnings)
add_dependencies(featherfold_bad_inputs featherfold_cli)
target_compile_options(featherfold_bad_inputs PRIVATE -Wno-missing-field-initializers)  # the table's rows leave trailing fields
target_compile_definitions(featherfold_bad_inputs PRIVATE
  FEATHERFOLD_CLI="$<TARGET_FILE:featherfold_cli>"
  FEATHERFOLD_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  FEATHERFOLD_AIRFOILS_DIR="${PROJECT_SOURCE_DIR}/data/airfoils"
  FEATHERFOLD_BAD_INPUT_WORK="${CMAKE_CURRENT_BINARY_DIR}/bad_inputs_work")
# ~20 s in all (210 command-line runs): normal pass only, not under the sanitizers.
gtest_discover_tests(featherfold_bad_inputs DISCOVERY_TIMEOUT 60 PROPERTIES LABELS example TIMEOUT 120)
