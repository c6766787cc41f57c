# The example study of report Figure 87, the D270A's gust and maneuver limits during feathering versus airspeed
# (examples/d270a/studies/fig87_limits_airspeed_short.yaml: 40 % hover rpm at 175 and 230 kt, the wing at the same
# lift; the full version, fig87_limits_airspeed.yaml, is run by scripts/run_section4.sh). The report (IV.A.6.c,
# l. 3065): "A small increase in fold hinge strength would result in meeting the required 50 foot per second gust at
# V_LR, 230 knots". Also the sharp-edged gust and the push-over of the same runs, and the folding half
# (fig87_folding_limits_airspeed_short.yaml: zero fold at 175 and 230 kt). Results in docs/VALIDATION.md (Gust and
# maneuver limits during feathering).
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
# The sharp-edged gust (the same amplitude, a step held over the window): "the loads imposed were about 15 percent
# higher than those using the 1-cosine shaped gust" (l. 3055). Measured at 40 % hover: the increment per unit gust
# x 1.129 at 175 kt, so the limit gust is lower (63.4 against 70.1 ft/s). Bounds: the sharp-edged increment above
# the 1-cosine one (a step holds the full gust while the 1-cosine passes it once; the strips are quasi-steady, so
# there is no Kussner growth to offset that: docs/THEORY.md) and within x 1.5 (the report's 15 % with a margin for
# the reconstructed deck; a wrong gust shape or window gives x 0 or x > 2).
pst_value("${fig87_limits_airspeed_short_doc}" v175 sharp_per_unit_gust_40 s175)
pst_value("${fig87_limits_airspeed_short_doc}" v175 per_unit_gust_40 c175)
ff_ratio(${s175} ${c175} rs)
ff_expect_between("sharp-edged / 1-cosine load per unit gust, 40 % hover, 175 kt" ${rs} 1.0 1.5 "about 15 % higher, l. 3055")
# The push-over limit load factor (n < 1) of the same trim: below 1 and above -1 at 40 % hover (measured 0.584 at 175
# kt): the oscillatory fold-hinge load of the 1-g run is within the endurance allowable, so some push-over is allowed;
# the linear part alone would put it at 1 - (n_up - 1) only with no 1-g oscillation (the triangle inequality bound
# of the unit test), so no closer bound.
pst_value("${fig87_limits_airspeed_short_doc}" v175 limit_n_down_40 nd)
ff_expect_between("push-over limit load factor, 40 % hover, 175 kt" ${nd} -1 1 "a limit below 1 g")

# The folding half (DFAL18, zero fold, fold hinge lug allowable 2.2e6 in-lb): "the gust limit and the maneuver limit
# during blade folding are acceptable" (l. 3065), read against the requirements the report names (l. 3528: the
# 50-ft/s gust of MIL-A-8860 and its 2.0 maneuver load factor). Measured: the smallest limit gust over the three
# blades 153.1 ft/s at 175 kt, 114.2 at 230 kt; the limit load factor 4.41 and 4.34. Bounds: above 600 in/s and 2.0.
# The limit gust falls with airspeed: the quasi-steady gust load grows as V (x 230 / 175), the plunge relief and the
# 25-chord gust's shorter time move it a little: the ratio 0.746 within 10 % of the 1 / U law's 0.761.
pst_run(fig87_folding_limits_airspeed_short 2 0)
foreach(v v175 v230)
  set(g_${v} 1e30)
  set(n_${v} 1e30)
  foreach(b 1 2 3)
    pst_value("${fig87_folding_limits_airspeed_short_doc}" ${v} limit_gust_f0_b${b} g)
    pst_value("${fig87_folding_limits_airspeed_short_doc}" ${v} limit_n_f0_b${b} n)
    if(g LESS g_${v})
      set(g_${v} ${g})
    endif()
    if(n LESS n_${v})
      set(n_${v} ${n})
    endif()
  endforeach()
  ff_expect_between("folding limit gust at zero fold, ${v} [in/s]" ${g_${v}} 600 1e9 "acceptable: above 50 ft/s, l. 3065, 3528")
  ff_expect_between("folding limit load factor at zero fold, ${v}" ${n_${v}} 2.0 1e9 "acceptable: above 2.0, l. 3065, 3528")
endforeach()
ff_ratio(${g_v230} ${g_v175} rf)
ff_expect_between("folding limit gust, 230 / 175 kt" ${rf} 0.685 0.837 "1 / U within 10 %")
