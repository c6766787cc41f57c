# The example study of report Figure 87, the D270A's gust and maneuver limits during feathering versus airspeed
# (examples/d270a/studies/fig87_limits_airspeed_short.yaml: 40 % hover rpm at 175 and 230 kt, the wing at the same
# lift; the full version, fig87_limits_airspeed.yaml, is run by scripts/run_section4.sh). The report (IV.A.6.c,
# l. 3065): "A small increase in fold hinge strength would result in meeting the required 50 foot per second gust at
# V_LR, 230 knots". Results in docs/VALIDATION.md (Gust and maneuver limits during feathering).
# -DFEATHERFOLD=<cli> -DANSWERS_TOOL=<answers tool> -DEXAMPLE_DIR=<examples/d270a> -DOUT_DIR=<dir>
include(${CMAKE_CURRENT_LIST_DIR}/study_params_helpers.cmake)  # pst_run, pst_value; empties OUT_DIR
pst_run(fig87_limits_airspeed_short 2 0)
foreach(v v175 v230)
  pst_status("${fig87_limits_airspeed_short_doc}" ${v} st)
  if(NOT st STREQUAL "ok")
    message(FATAL_ERROR "Figure 87 study: case ${v} status ${st}")
  endif()
  pst_value("${fig87_limits_airspeed_short_doc}" ${v} limit_gust_40 g_${v})
  pst_value("${fig87_limits_airspeed_short_doc}" ${v} wing_lift_1g_40 l_${v})
endforeach()
# The same wing lift at both airspeeds (3.7 (175 / V)^2 deg): the strips' lift is linear in the angle with zero lift
# at zero, so the rigid wing's lift is the same; the elastic wing's twist (q-dependent) and the interference move it
# by a little: within 5 %.
ff_ratio(${l_v230} ${l_v175} rl)
ff_expect_between("no-gust wing lift, 230 / 175 kt" ${rl} 0.95 1.05 "the same lift, wing at 3.7 (175 / V)^2 deg")
# The limit gust falls with airspeed: in quasi-steady strip theory the gust's load increment is rho/2 a c V w per
# section of speed V, so with V the airspeed the limit gust goes as 1 / U (x 175 / 230 = 0.761 with the same steady
# load); measured 0.727 (the rotating blades' section speed is only partly the airspeed, and the shorter gust, 0.84 s
# against 1.1 s, nearer the 1.8-Hz wing beam mode; not traced): within 20 % of the 1 / U law.
ff_ratio(${g_v230} ${g_v175} rg)
ff_expect_between("limit gust, 230 / 175 kt" ${rg} 0.61 0.91 "the gust load grows with airspeed: 1 / U within 20 %")
# l. 3065: at V_LR the required 50 ft/s (600 in/s) is nearly met ("a small increase in fold hinge strength"): the
# limit gust at 230 kt within 10 % of 600 in/s (the reading of "small"; the program's 40-% limit is 2 % above it,
# the report's below: docs/VALIDATION.md).
ff_expect_between("limit gust at 230 kt, 40 % hover [in/s]" ${g_v230} 540 660 "50 ft/s nearly met at V_LR, l. 3065")
