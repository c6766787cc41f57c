# Study: the short version of fig87_limits_airspeed.yaml (report Figure 87, IV.A.6.c, l. 3065; its header quotes
# the report), run by the CTest test example.d270a_fig87 (tests/study_fig87.cmake). Baseline ../limits_feathering.yaml
# at 40 % hover rpm only (125.6 rpm: the endurance-limit range, where the full study's smallest limit gust lies) and
# the airspeeds 175 and 230 kt (V_LR, the required 50 ft/s of l. 3065), the wing at the same lift (3.7 (175 / V)^2
# deg). What the shortening costs: the 0, 20, 60 and 80 % points and the 150 and 200 kt cases (docs/VALIDATION.md
# gives them from the full version).
# Run: featherfold study examples/d270a/studies/fig87_limits_airspeed_short.yaml --out out/d270a-fig87-short
title: D270A gust and maneuver limits during feathering at 40 % hover rpm, 175 and 230 kt (Figure 87, short)
baseline: ../limits_feathering.yaml
command: limits
overrides:
  limits.rpm_percent: [40]
cases:
  - name: v175                 # the baseline
  - name: v230
    overrides: {featherstop.flight.airspeed_kt: 230, featherstop.flight.wing_alpha_deg: 2.142}
collect:
  - {name: airspeed, path: airspeed, unit: in/s}
  - {name: wing_alpha, path: wing_alpha_deg, unit: deg}
  - {name: limit_gust_40, path: "points[rpm_percent=40].gust.limit_gust", unit: in/s}
  - {name: limit_gust_up_40, path: "points[rpm_percent=40].gust.limit_gust_up", unit: in/s}
  - {name: per_unit_gust_40, path: "points[rpm_percent=40].gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
  - {name: steady_peak_40, path: "points[rpm_percent=40].gust.steady_peak", unit: lbf*in}
  - {name: limit_n_40, path: "points[rpm_percent=40].maneuver.limit_load_factor"}
  - {name: wing_lift_1g_40, path: "points[rpm_percent=40].maneuver.wing_lift_1g", unit: lbf}
  - {name: sharp_limit_gust_40, path: "points[rpm_percent=40].sharp_gust.limit_gust", unit: in/s}
  - {name: limit_n_down_40, path: "points[rpm_percent=40].push_over.limit_load_factor"}
  - {name: sharp_per_unit_gust_40, path: "points[rpm_percent=40].sharp_gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
