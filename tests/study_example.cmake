# The example study examples/semispan/study_wing_torsion.yaml: every case ok, one row each, --jobs 1 and 2
# byte-identical tables, and the divergence speed at fold 0 against the square-root law of report IV.B.3
# (V_D proportional to sqrt(GJ), exact for a wing whose torsion alone carries the aerodynamic moment).
# -DFEATHERFOLD=<cli> -DANSWERS_TOOL=<answers tool, for `ratio`> -DSTUDY=<study.yaml> -DOUT_DIR=<dir>
# -DLO=<lowest> -DHI=<highest> V_D / V_D(gj x 1) / sqrt(scale) allowed
include(${CMAKE_CURRENT_LIST_DIR}/same_files.cmake)
file(REMOVE_RECURSE ${OUT_DIR})
foreach(j 1 2)
  execute_process(COMMAND ${FEATHERFOLD} study ${STUDY} --out ${OUT_DIR}/jobs${j} --jobs ${j}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "study --jobs ${j} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endforeach()
expect_same_files(${OUT_DIR}/jobs1 ${OUT_DIR}/jobs2 study.csv)
file(READ ${OUT_DIR}/jobs2/study.json doc)
string(JSON n LENGTH "${doc}" cases)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "${n} rows, expected 4 (gj x 0.5, 1, 2, 4)")
endif()
string(JSON v1 GET "${doc}" cases 1 values divergence_0)  # gj x 1
set(sqrt_scale 0.70710678 1 1.41421356 2)
foreach(i 0 1 2 3)
  string(JSON status GET "${doc}" cases ${i} status)
  if(NOT status STREQUAL "ok")
    message(FATAL_ERROR "case ${i}: status ${status}")
  endif()
  string(JSON v GET "${doc}" cases ${i} values divergence_0)
  list(GET sqrt_scale ${i} r)
  execute_process(COMMAND ${ANSWERS_TOOL} ratio ${v} ${v1} OUTPUT_VARIABLE ratio OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${ANSWERS_TOOL} ratio ${ratio} ${r} OUTPUT_VARIABLE dev OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(JSON s GET "${doc}" cases ${i} parameters gj)
  # gj x 4 is reported, not asserted: there another flexibility takes over (docs/VALIDATION.md, Studies)
  if(NOT i EQUAL 3 AND (NOT dev MATCHES "^[0-9][0-9.eE+-]*$" OR dev LESS LO OR dev GREATER HI))
    message(FATAL_ERROR "gj x ${s}: V_D / V_D(1) / sqrt(${s}) = ${dev}, expected in [${LO}, ${HI}] (report IV.B.3)")
  endif()
  message(STATUS "gj x ${s}: divergence ${v} in/s, V_D / V_D(1) / sqrt(scale) = ${dev}")
endforeach()
