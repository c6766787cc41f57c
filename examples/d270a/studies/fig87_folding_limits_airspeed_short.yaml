# Study: the short version of fig87_folding_limits_airspeed.yaml (the folding half of report Figure 87, IV.A.6.c,
# l. 3065; its header quotes the report), run by the CTest test example.d270a_fig87 (tests/study_fig87.cmake).
# Baseline ../gust.yaml at zero fold only, the airspeeds 175 and 230 kt (V_LR). What the shortening costs: the 30,
# 60 and 90 deg fold angles and the 150 and 200 kt cases (docs/VALIDATION.md gives them from the full version).
# Run: featherfold study examples/d270a/studies/fig87_folding_limits_airspeed_short.yaml --out out/d270a-fig87-folding-short
title: D270A gust and maneuver limits during folding at zero fold, 175 and 230 kt (Figure 87, folding, short)
baseline: ../gust.yaml
command: gust
overrides:
  gust.fold_angles_deg: [0]
cases:
  - name: v175                 # the baseline (3544.4 in/s)
  - name: v230
    overrides: {gust.airspeeds: [4658.35]}
collect:
  - {name: limit_gust_f0_b1, path: "points[0].runs[0].peaks[station=fold hinge lug blade 1].limit_gust", unit: in/s}
  - {name: limit_gust_f0_b2, path: "points[0].runs[0].peaks[station=fold hinge lug blade 2].limit_gust", unit: in/s}
  - {name: limit_gust_f0_b3, path: "points[0].runs[0].peaks[station=fold hinge lug blade 3].limit_gust", unit: in/s}
  - {name: limit_n_f0_b1, path: "points[0].maneuver.stations[station=fold hinge lug blade 1].limit_load_factor"}
  - {name: limit_n_f0_b2, path: "points[0].maneuver.stations[station=fold hinge lug blade 2].limit_load_factor"}
  - {name: limit_n_f0_b3, path: "points[0].maneuver.stations[station=fold hinge lug blade 3].limit_load_factor"}
