# The example study of report Figure 107 (examples/d270a/study_fig107_wing_damping.yaml): the D270A's vibration
# during feathering in 1 s at 175 kt with the wing-pylon modes' damping at 1 % (the report's), 2 % and 4 %.
# The report (IV.B.5.b, l. 3247): "a reasonable increase in damping is ineffective". Results in
# docs/VALIDATION.md, Studies. -DFEATHERFOLD=<cli> -DANSWERS_TOOL=<answers tool> -DEXAMPLE_DIR=<examples/d270a>
# -DOUT_DIR=<dir>
set(QUICK OFF)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/example_checks.cmake)  # empties OUT_DIR; ff_expect_between, ff_ratio
execute_process(COMMAND ${FEATHERFOLD} study ${EXAMPLE_DIR}/study_fig107_wing_damping.yaml --out ${OUT_DIR} --jobs 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "study: exit ${rc}:\n${stdout}\n${stderr}")
endif()
file(READ ${OUT_DIR}/study.csv csv)
message(STATUS "${csv}")
file(READ ${OUT_DIR}/study.json doc)
string(JSON n LENGTH "${doc}" cases)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "${n} rows, expected 3 (damping 1, 2, 4 %)")
endif()
# More damping, less vibration: each doubling lowers the peak conversion-axis and wing-tip vertical
# accelerations (a sign or unit error in the modal damping would not).
foreach(q ca_acc_z tip_acc_z)
  foreach(i 0 1)
    math(EXPR j "${i} + 1")
    string(JSON a GET "${doc}" cases ${i} values ${q})
    string(JSON b GET "${doc}" cases ${j} values ${q})
    ff_ratio(${b} ${a} r)
    ff_expect_between("${q}: peak at case ${j} / case ${i} (damping doubled)" ${r} 0 0.999999 "damping dissipates")
  endforeach()
endforeach()
# Ineffective (l. 3247): four times the damping (1 -> 4 %) would quarter a steady resonant vibration (amplitude
# proportional to 1/zeta); the feathering transient peaks 0.71 s after feathering starts (t = 0.91 s), within
# two cycles of the coupled wing beam mode (1.75-1.9 Hz, docs/VALIDATION.md), and keeps more than 0.75 of its
# peak: a free vibration started with the feathering keeps exp(-0.03 x 2 pi x 1.9 Hz x 0.71 s) = 0.78 of its
# amplitude (the bound's reason), one forced through the 1-s ramp more.
foreach(q ca_acc_z tip_acc_z)
  string(JSON a GET "${doc}" cases 0 values ${q})
  string(JSON b GET "${doc}" cases 2 values ${q})
  ff_ratio(${b} ${a} r)
  ff_expect_between("${q}: peak with 4 % / with 1 % damping" ${r} 0.75 1 "ineffective, report l. 3247; 1/zeta: 0.25")
endforeach()
