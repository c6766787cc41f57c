# CTest check of the d270a example: every command on its cases; the full pass (QUICK=OFF) also asserts the
# report comparisons of docs/VALIDATION.md and compares every output with the stored answers (answers/).
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/example_checks.cmake)
ff_check_aircraft_example()
if(NOT QUICK)
  # Folding gust response (DFAL18): runs and writes its tables.
  ff_run(gust ${EXAMPLE_DIR}/gust.yaml --out ${OUT_DIR}/gust)
  ff_check_files(${OUT_DIR}/gust summary.json peaks.csv limits.csv history_000.0_3544.4_cosine25_state_space.csv
                 history_000.0_3544.4_sharp_transfer_function.csv)
endif()
if(NOT QUICK)
  # Gust and maneuver limits during feathering (ARAP06 at constant rpm, l. 3057): every rotor speed trims and
  # runs; the report calls the feathering maneuver limits of the fold-hinge lug "too low" (l. 3071): below 2 g at
  # 40-80 % hover rpm (the endurance-limit range of the schedule, l. 3069).
  ff_run(limits ${EXAMPLE_DIR}/limits_feathering.yaml --out ${OUT_DIR}/limits_feathering)
  ff_check_files(${OUT_DIR}/limits_feathering summary.json limits.csv runs.csv)
  file(READ ${OUT_DIR}/limits_feathering/summary.json doc)
  foreach(i 0 1 2 3 4)
    string(JSON st GET "${doc}" points ${i} status)
    if(NOT st STREQUAL "ok")
      message(FATAL_ERROR "D270A feathering limits: point ${i} status ${st}")
    endif()
  endforeach()
  foreach(i 2 3 4)
    string(JSON n GET "${doc}" points ${i} maneuver limit_load_factor)
    ff_expect_between("D270A feathering limit load factor, point ${i}" ${n} 1.0 2.0 "maneuver limits too low, l. 3071")
  endforeach()
endif()
if(NOT QUICK)
  # Proprotor stability with the flapping locked at 0-300 rpm (Floquet at the rotating points): a stored answer of
  # the rotating-rotor stability path (the semispan's stored cases are at 0 rpm).
  ff_run_stability(stability_locked)
endif()
# Feather-stop cases (quick pass: the first 0.05 s).
ff_check_featherstop(featherstop_feather_1s 0.05)
ff_check_featherstop(featherstop_feather_5s 0.05)
if(NOT QUICK)
  # Report l. 3035: wing tip beamwise excursion +-1.6 in when feathering in 1 s (band 25 %: reconstructed
  # airframe, see docs/VALIDATION.md); feathering in 5 s excites less (l. 3033).
  ff_excursion(${OUT_DIR}/featherstop_feather_1s/time_history.csv "wing_tip_z [in]" tip1)
  ff_excursion(${OUT_DIR}/featherstop_feather_5s/time_history.csv "wing_tip_z [in]" tip5)
  ff_expect_between("D270A 1 s: wing tip beamwise excursion [in]" ${tip1} 1.2 2.0 "report +-1.6 in, l. 3035")
  ff_expect_between("D270A 5 s: wing tip excursion / 1 s excursion" "${tip5}" 0 ${tip1} "slower feathering excites less, l. 3033")
  # The rotor stops (l. 2498): final speed below 1 % of the initial 225 rpm (23.56 rad/s) either way.
  foreach(c featherstop_feather_1s featherstop_feather_5s)
    ff_channel(${OUT_DIR}/${c}/summary.json rotor_speed final w)
    ff_expect_between("D270A ${c}: final rotor speed [rad/s]" ${w} -0.2356 0.2356 "rotor stops, l. 2498")
  endforeach()
  # Conversion-axis acceleration smaller with the slower feathering (l. 3033-3035).
  ff_channel(${OUT_DIR}/featherstop_feather_1s/summary.json conversion_axis_acc_z peak_abs acc1)
  ff_channel(${OUT_DIR}/featherstop_feather_5s/summary.json conversion_axis_acc_z peak_abs acc5)
  ff_expect_between("D270A 5 s: peak conversion-axis acceleration [in/s^2]" ${acc5} 0 ${acc1} "below the 1 s peak")
  ff_check_answers()
endif()
# The HTML report of every result above (rendered in headless Chromium by the report_render test).
if(NOT QUICK)
  ff_run(report ${OUT_DIR})
  ff_check_files(${OUT_DIR} report.html)
endif()
