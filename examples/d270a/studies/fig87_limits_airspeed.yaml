# Study: airspeed and the D270A's gust and maneuver limits during feathering, report Figure 87 (IV.A.6.c,
# l. 3063-3065): "Figure 86 shows the gust and maneuver limits versus rpm and fold angle. The influence of
# airspeed on the limits is shown in Figure 87. As shown, the gust limit and the maneuver limit during blade
# folding are acceptable. A small increase in fold hinge strength would result in meeting the required 50 foot
# per second gust at V_LR, 230 knots." The curves are lost (captions only). Baseline: the feathering limits at
# 175 kt (../limits_feathering.yaml: fold-hinge bending, 1-cosine 25-chord gust, n = 2 trim, the allowable
# schedules, 0-80 % hover rpm); the airspeed 150 (l. 2941: "typically between 150 and 200 knots"), 175, 200 and
# 230 kt (V_LR). The flight stays unaccelerated (l. 3057) at the baseline's wing lift, as in Figure 84's study:
# the wing's angle of attack 3.7 (175 / V)^2 deg (lift proportional to the angle), the shaft at zero (flaps,
# l. 2943); both are the feather-stop case's keys (a limits study's overrides outside `limits.` apply to the
# case file named by limits.featherstop_case, docs/CASE_FILES.md, Studies). The
# folding half of Figure 87 is fig87_folding_limits_airspeed.yaml. Also collected: the sharp-edged gust's limit gust
# ("about 15 percent higher" loads than the 1-cosine gust's, l. 3055) and the push-over limit load factor (n < 1). Checked by the CTest test example.d270a_fig87
# (tests/study_fig87.cmake, on the _short version); results in docs/VALIDATION.md (Gust and maneuver limits
# during feathering). About 11 s of CPU per case (with the sharp-edged gust and the push-over).
# Run: featherfold study examples/d270a/studies/fig87_limits_airspeed.yaml --out out/d270a-fig87
title: D270A gust and maneuver limits during feathering, airspeed 150-230 kt (Figure 87)
baseline: ../limits_feathering.yaml
command: limits
cases:
  - name: v150
    overrides: {featherstop.flight.airspeed_kt: 150, featherstop.flight.wing_alpha_deg: 5.0361}
  - name: v175                 # the baseline
  - name: v200
    overrides: {featherstop.flight.airspeed_kt: 200, featherstop.flight.wing_alpha_deg: 2.8328}
  - name: v230
    overrides: {featherstop.flight.airspeed_kt: 230, featherstop.flight.wing_alpha_deg: 2.142}
collect:
  - {name: airspeed, path: airspeed, unit: in/s}
  - {name: wing_alpha, path: wing_alpha_deg, unit: deg}
  - {name: limit_gust_0, path: "points[rpm_percent=0].gust.limit_gust", unit: in/s}
  - {name: limit_gust_20, path: "points[rpm_percent=20].gust.limit_gust", unit: in/s}
  - {name: limit_gust_40, path: "points[rpm_percent=40].gust.limit_gust", unit: in/s}
  - {name: limit_gust_60, path: "points[rpm_percent=60].gust.limit_gust", unit: in/s}
  - {name: limit_gust_80, path: "points[rpm_percent=80].gust.limit_gust", unit: in/s}
  - {name: limit_n_0, path: "points[rpm_percent=0].maneuver.limit_load_factor"}
  - {name: limit_n_20, path: "points[rpm_percent=20].maneuver.limit_load_factor"}
  - {name: limit_n_40, path: "points[rpm_percent=40].maneuver.limit_load_factor"}
  - {name: limit_n_60, path: "points[rpm_percent=60].maneuver.limit_load_factor"}
  - {name: limit_n_80, path: "points[rpm_percent=80].maneuver.limit_load_factor"}
  - {name: per_unit_gust_40, path: "points[rpm_percent=40].gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
  - {name: wing_lift_1g_40, path: "points[rpm_percent=40].maneuver.wing_lift_1g", unit: lbf}
  - {name: sharp_limit_gust_0, path: "points[rpm_percent=0].sharp_gust.limit_gust", unit: in/s}
  - {name: sharp_limit_gust_20, path: "points[rpm_percent=20].sharp_gust.limit_gust", unit: in/s}
  - {name: sharp_limit_gust_40, path: "points[rpm_percent=40].sharp_gust.limit_gust", unit: in/s}
  - {name: sharp_limit_gust_60, path: "points[rpm_percent=60].sharp_gust.limit_gust", unit: in/s}
  - {name: sharp_limit_gust_80, path: "points[rpm_percent=80].sharp_gust.limit_gust", unit: in/s}
  - {name: limit_n_down_0, path: "points[rpm_percent=0].push_over.limit_load_factor"}
  - {name: limit_n_down_20, path: "points[rpm_percent=20].push_over.limit_load_factor"}
  - {name: limit_n_down_40, path: "points[rpm_percent=40].push_over.limit_load_factor"}
  - {name: limit_n_down_60, path: "points[rpm_percent=60].push_over.limit_load_factor"}
  - {name: limit_n_down_80, path: "points[rpm_percent=80].push_over.limit_load_factor"}
  - {name: sharp_per_unit_gust_40, path: "points[rpm_percent=40].sharp_gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
