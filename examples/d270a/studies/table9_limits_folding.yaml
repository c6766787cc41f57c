# Study: the gust and maneuver limits during folding against Table IX's design parameters (report IV.C, Table IX, the
# "limits" column of scripts/table_ix.py). The report's Table IX names the gust and maneuver limits as affected by
# "Proprotor Blade Stiffness and Hub Type" only (l. 3548), and the text (l. 3177): "The associated fold hinge loads
# are somewhat lower, due to the relieving effect of the blade motion. Thus slightly higher gust and maneuver limits
# (during folding) could result with the hingeless prop rotor." The other parameters, whose rows of Table IX do not
# name the limits: disc loading, "no significant influence ... on the gust and maneuver limits" (l. 3107; l. 3117:
# "the wing and blade strength to airload ratio remains a design constant regardless of disc loading"); wing
# stiffness, "The influence on gust and maneuver limits is small, since in general the blade loads are more
# critical" (l. 3201); wing-rotor spacing, "The influence on gust and maneuver limits is small since the blade is
# critical" (l. 3225). Baseline: ../gust.yaml (DFAL18 at 175 kt: the fold hinge lug allowable 2.2e6 in-lb for every deck, 50-ft/s
# 25-chord 1-cosine gust of each deck's wing root chord, the fuselage plunge, the quasi-static maneuver at 66,000 lb:
# Table VII keeps the gross weight), at fold angles 0, 30, 60, 90 deg, the 1-cosine gust by the transfer-function
# method only (the report's; runs[0] as in the full baseline). Cases: the D270A; the Table VII decks of disc loading
# 12 and 20 psf (../disc_loading_*/, as the Figure 88-89 studies); the wing torsional stiffness x 0.5 and x 2 (as
# Figures 100-102); the mast 100 and 144 in (the D270A's 122, as Figures 104-105; `folding.mast.length`); the hingeless soft-inplane proprotor (../hingeless/folding.yaml, as Table VIII). Collected per
# fold angle and blade: the fold hinge lug's limit gust and maneuver limit load factor (Table IX takes the smallest
# over fold angles and blades). Results in docs/VALIDATION.md (Section IV in one command and Table IX). About 3 s of
# CPU per case.
# Run: featherfold study examples/d270a/studies/table9_limits_folding.yaml --out out/d270a-table9-limits
title: D270A gust and maneuver limits during folding versus Table IX's parameters (disc loading, wing torsion, mast, hub type)
baseline: ../gust.yaml
command: gust
overrides:
  gust.fold_angles_deg: [0, 30, 60, 90]
  gust.shapes: [one_minus_cosine]
  gust.methods: [transfer_function]
cases:
  - name: d270a
  - name: dl12
    overrides: {aircraft: disc_loading_12/aircraft.yaml}
  - name: dl20
    overrides: {aircraft: disc_loading_20/aircraft.yaml}
  - name: gj0.5
    overrides: {folding.wing.sections.gj: {scale: 0.5}}
  - name: gj2
    overrides: {folding.wing.sections.gj: {scale: 2}}
  - name: mast100
    overrides: {folding.mast.length: 100.0}
  - name: mast144
    overrides: {folding.mast.length: 144.0}
  - name: hingeless
    overrides: {gust.folding_case: hingeless/folding.yaml}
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
