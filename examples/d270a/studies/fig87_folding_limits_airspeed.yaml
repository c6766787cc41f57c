# Study: airspeed and the D270A's gust and maneuver limits during blade folding, the folding half of report Figure 87
# (IV.A.6.c, l. 3063-3065: "The influence of airspeed on the limits is shown in Figure 87. As shown, the gust limit
# and the maneuver limit during blade folding are acceptable"; the methods, l. 3059: "The limits during folding were
# determined neglecting stall and are thus conservative ... The allowable limit loads were used to define both gust
# and maneuver limits"). The curves are lost (captions only). Baseline: ../gust.yaml (DFAL18 at 175 kt: the fold
# hinge lug allowable 2.2e6 in-lb, 25-chord 1-cosine and sharp-edged 50-ft/s gusts, the fuselage plunge, the
# quasi-static maneuver; its assumptions), at fold angles 0, 30, 60 and 90 deg; the airspeeds 150 (l. 2941), 175,
# 200 and 230 kt (V_LR), sea-level density as the baseline. The folding model is linear about the unloaded structure
# (no steady 1-g loads: the baseline's `steady` 0), so the limit gust is the allowable over the peak per unit gust and
# the limit load factor 1 + the allowable over the load per g. Collected per fold angle and blade (the three folded
# blades stand at different azimuths): the fold hinge lug's limit gust of the 1-cosine gust by the report's
# transfer-function method (runs[0]) and its maneuver limit load factor. The feathering half is
# fig87_limits_airspeed.yaml. Checked by example.d270a_fig87 (tests/study_fig87.cmake, on the _short version); results
# in docs/VALIDATION.md (Gust and maneuver limits during feathering, the folding half).
# Run: featherfold study examples/d270a/studies/fig87_folding_limits_airspeed.yaml --out out/d270a-fig87-folding
title: D270A gust and maneuver limits during folding, airspeed 150-230 kt (Figure 87, folding)
baseline: ../gust.yaml
command: gust
overrides:
  gust.fold_angles_deg: [0, 30, 60, 90]
cases:
  - name: v150
    overrides: {gust.airspeeds: [3038.06]}
  - name: v175                 # the baseline (3544.4 in/s)
  - name: v200
    overrides: {gust.airspeeds: [4050.74]}
  - name: v230
    overrides: {gust.airspeeds: [4658.35]}
collect:
  - {name: limit_gust_f0_b1, path: "points[0].runs[0].peaks[station=fold hinge lug blade 1].limit_gust", unit: in/s}
  - {name: limit_gust_f0_b2, path: "points[0].runs[0].peaks[station=fold hinge lug blade 2].limit_gust", unit: in/s}
  - {name: limit_gust_f0_b3, path: "points[0].runs[0].peaks[station=fold hinge lug blade 3].limit_gust", unit: in/s}
  - {name: limit_gust_f30_b1, path: "points[1].runs[0].peaks[station=fold hinge lug blade 1].limit_gust", unit: in/s}
  - {name: limit_gust_f30_b2, path: "points[1].runs[0].peaks[station=fold hinge lug blade 2].limit_gust", unit: in/s}
  - {name: limit_gust_f30_b3, path: "points[1].runs[0].peaks[station=fold hinge lug blade 3].limit_gust", unit: in/s}
  - {name: limit_gust_f60_b1, path: "points[2].runs[0].peaks[station=fold hinge lug blade 1].limit_gust", unit: in/s}
  - {name: limit_gust_f60_b2, path: "points[2].runs[0].peaks[station=fold hinge lug blade 2].limit_gust", unit: in/s}
  - {name: limit_gust_f60_b3, path: "points[2].runs[0].peaks[station=fold hinge lug blade 3].limit_gust", unit: in/s}
  - {name: limit_gust_f90_b1, path: "points[3].runs[0].peaks[station=fold hinge lug blade 1].limit_gust", unit: in/s}
  - {name: limit_gust_f90_b2, path: "points[3].runs[0].peaks[station=fold hinge lug blade 2].limit_gust", unit: in/s}
  - {name: limit_gust_f90_b3, path: "points[3].runs[0].peaks[station=fold hinge lug blade 3].limit_gust", unit: in/s}
  - {name: limit_n_f0_b1, path: "points[0].maneuver.stations[station=fold hinge lug blade 1].limit_load_factor"}
  - {name: limit_n_f0_b2, path: "points[0].maneuver.stations[station=fold hinge lug blade 2].limit_load_factor"}
  - {name: limit_n_f0_b3, path: "points[0].maneuver.stations[station=fold hinge lug blade 3].limit_load_factor"}
  - {name: limit_n_f30_b1, path: "points[1].maneuver.stations[station=fold hinge lug blade 1].limit_load_factor"}
  - {name: limit_n_f30_b2, path: "points[1].maneuver.stations[station=fold hinge lug blade 2].limit_load_factor"}
  - {name: limit_n_f30_b3, path: "points[1].maneuver.stations[station=fold hinge lug blade 3].limit_load_factor"}
  - {name: limit_n_f60_b1, path: "points[2].maneuver.stations[station=fold hinge lug blade 1].limit_load_factor"}
  - {name: limit_n_f60_b2, path: "points[2].maneuver.stations[station=fold hinge lug blade 2].limit_load_factor"}
  - {name: limit_n_f60_b3, path: "points[2].maneuver.stations[station=fold hinge lug blade 3].limit_load_factor"}
  - {name: limit_n_f90_b1, path: "points[3].maneuver.stations[station=fold hinge lug blade 1].limit_load_factor"}
  - {name: limit_n_f90_b2, path: "points[3].maneuver.stations[station=fold hinge lug blade 2].limit_load_factor"}
  - {name: limit_n_f90_b3, path: "points[3].maneuver.stations[station=fold hinge lug blade 3].limit_load_factor"}
