# CTest check of the semispan example: every command on its cases; the full pass (QUICK=OFF) also asserts
# the report comparisons of docs/VALIDATION.md and compares every output with the stored answers (answers/).
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/example_checks.cmake)
ff_check_aircraft_example()
if(NOT QUICK)
  # Folding gust response (DFAL18): runs and writes its tables.
  ff_run(gust ${EXAMPLE_DIR}/gust.yaml --out ${OUT_DIR}/gust)
  ff_check_files(${OUT_DIR}/gust summary.json peaks.csv limits.csv history_030.0_1293_cosine25_state_space.csv)
endif()
# Feather-stop cases (quick pass: the first 0.05 s).
ff_check_featherstop(featherstop_feather 0.05)
ff_check_featherstop(featherstop_feather_locked 0.05)
ff_check_featherstop(featherstop_unfeather 0.05)
# Identification: the command runs on a feather-stop time history and writes its tables (the physics of
# the identification is checked in the unit tests).
ff_run(identify ${OUT_DIR}/featherstop_feather/time_history.csv --channels q1,q2 --out ${OUT_DIR}/identify)
ff_check_files(${OUT_DIR}/identify summary.json modes.csv)
# Determinism (full pass): one case of every command run twice gives byte-identical files.
ff_check_repeatable(modes_blade modes blade ${EXAMPLE_DIR}/blade.yaml)
ff_check_repeatable(fan fan ${EXAMPLE_DIR}/blade.yaml)
ff_check_repeatable(modes_airframe modes airframe ${EXAMPLE_DIR}/airframe.yaml)
ff_check_repeatable(identify identify ${OUT_DIR}/featherstop_feather/time_history.csv --channels q1,q2)
ff_check_repeatable(featherstop_feather featherstop ${EXAMPLE_DIR}/featherstop_feather.yaml)
ff_check_repeatable(flutter flutter ${EXAMPLE_DIR}/folding.yaml)
ff_check_repeatable(gust gust ${EXAMPLE_DIR}/gust.yaml)
if(NOT QUICK)
  # The feathered rotor stops (l. 2498): below 1 % of the initial 817 rpm (85.56 rad/s) after 1 s.
  ff_channel(${OUT_DIR}/featherstop_feather/summary.json rotor_speed final w)
  ff_expect_between("semispan feathering: final rotor speed [rad/s]" ${w} -0.856 0.856 "rotor stops, l. 2498")
  # Gimbal free: the tip-path plane tilts (Figure 56); locked out: no tilt at all.
  ff_channel(${OUT_DIR}/featherstop_feather/summary.json tpp_lateral peak_abs tilt_free)
  ff_expect_between("semispan gimbal free: peak lateral tip-path-plane tilt [deg]" ${tilt_free} 1 20 "Figure 56")
  ff_channel(${OUT_DIR}/featherstop_feather_locked/summary.json tpp_lateral peak_abs tilt_locked)
  ff_expect_between("semispan flapping locked: peak tilt [deg]" ${tilt_locked} 0 1e-9 "lockout")
  # Lockout leaves the wing/pylon response about the same (l. 2528): conversion-axis z excursion within 1.5 x.
  ff_excursion(${OUT_DIR}/featherstop_feather/time_history.csv "conversion_axis_z [in]" z_free)
  ff_excursion(${OUT_DIR}/featherstop_feather_locked/time_history.csv "conversion_axis_z [in]" z_locked)
  ff_ratio(${z_locked} ${z_free} z_ratio)
  ff_expect_between("semispan locked / free conversion-axis z excursion" ${z_ratio} 0.667 1.5 "about the same, l. 2528")
  # Slow unfeathering runs the free rotor up to the eq. 134 windmilling speed, 775 rpm (within 3 %: eq. 134's
  # 73 %-radius approximation and profile drag).
  ff_channel(${OUT_DIR}/featherstop_unfeather/summary.json rotor_speed final w)
  ff_expect_between("semispan unfeathering: final rotor speed [rad/s]" ${w} 78.76 83.64 "eq. 134: 775 rpm = 81.16 rad/s")
  # Zero-rpm flapping stability (Figures 34, 35; III.B.1.a, l. 2428-2432), rotor stopped, 40-360 kt. The basic
  # configuration (338 in-lb/rad, delta-3 -22.5 deg), the hub restraint varied at delta-3 -22.5 and delta-3
  # varied at 338 in-lb/rad.
  foreach(c "" _k0 _k450 _k543 _k700 _k900 _k1200 _d3_0 _d3_39)
    ff_run_stability(stability_zero_rpm${c})
  endforeach()
  # Minimum stability at K_HUB = 2500 ft-lb/deg full scale = 543 in-lb/rad model (l. 2432), in the rigid
  # flapping (l. 2428): the only flutter boundary of the hub-restrained cases (338 to 1200 in-lb/rad) is
  # there; the others are stable over the range (or, if one were not, its boundary must lie above 543's).
  ff_stability_boundary(${OUT_DIR}/stability_zero_rpm_k543/summary.json 0 k543)
  ff_expect_match("semispan 0 rpm, 543 in-lb/rad: boundary kind" ${k543_kind} "^flutter$" "minimum stability, l. 2432")
  ff_expect_match("semispan 0 rpm, 543 in-lb/rad: critical mode" "${k543_mode}" "^beta_1" "rigid flapping, l. 2428")
  ff_expect_between("semispan 0 rpm, 543 in-lb/rad: boundary [kt full scale]" ${k543_kt} 40 360 "unstable in the tested range")
  foreach(c "" _k450 _k700 _k900 _k1200)
    ff_stability_boundary(${OUT_DIR}/stability_zero_rpm${c}/summary.json 0 other)
    if(NOT other_kind STREQUAL "none")
      ff_expect_between("semispan 0 rpm${c}: boundary above the 543 in-lb/rad one [kt]" ${other_kt} ${k543_kt} 1e9
                        "minimum stability at 2500 ft-lb/deg, l. 2432")
    endif()
  endforeach()
  # Pitch-flap coupling destabilizing (l. 2432): delta-3 -39 deg loses stability in the range, delta-3 0 does not.
  ff_stability_boundary(${OUT_DIR}/stability_zero_rpm_d3_39/summary.json 0 d39)
  ff_expect_between("semispan 0 rpm, delta-3 -39 deg: boundary [kt full scale]" ${d39_kt} 40 360 "destabilizing, l. 2432")
  ff_stability_boundary(${OUT_DIR}/stability_zero_rpm_d3_0/summary.json 0 d0)
  ff_expect_match("semispan 0 rpm, delta-3 0: boundary kind" ${d0_kind} "^none$" "delta-3 destabilizing, l. 2432")
  ff_check_answers()
endif()
# The HTML report of every result above (rendered in headless Chromium by the report_render test).
if(NOT QUICK)
  ff_run(report ${OUT_DIR})
  ff_check_files(${OUT_DIR} report.html)
endif()
