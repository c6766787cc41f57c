# Study: the gust and maneuver limits during feathering (ARAP06 at constant rpm, report IV.A.6) against Table IX's
# design parameters (report IV.C, Table IX, the "limits" column of scripts/table_ix.py; the folding half is
# table9_limits_folding.yaml). What the report says of the limits per parameter: hub type, Table IX names the "Gust,
# Maneuver Limits" for "Proprotor Blade Stiffness and Hub Type" (l. 3548), and of feathering (l. 3179): "An increase
# in the limit maneuver load factor during feathering might appear to be a benefit of using the hingeless prop rotor
# ... However, the very large deflections at low rpm indicate that high, low cycle, blade loads may result in maneuver
# limit during feathering, in the same range as those of the stiffer, gimbaled semirigid prop rotor" (of the gust
# limit during feathering it says nothing); disc loading, "no significant influence ... on the gust and maneuver
# limits" (l. 3107, 3117); wing stiffness, "The influence on gust and maneuver limits is small, since in general the
# blade loads are more critical" (l. 3201); wing-rotor spacing (mast length and wing sweep, "two means of varying the
# spacing"), "The influence on gust and maneuver limits is small since the blade is critical" (l. 3225); pylon
# incidence, "+-5 degrees of incidence reduces the response by about 25 percent. However this approach to reducing
# response is limited by blade load considerations" (l. 3243).
# Baseline: ../limits_feathering.yaml (fold-hinge bending, the 50-ft/s 25-chord 1-cosine gust, the n = 2 trim, the
# fold hinge lug's allowables: the same lug strength for every deck, as the folding study), at 20-80 % hover rpm (the
# rotating range: the limits at rest are 3-8 times higher and never govern), without the sharp-edged gust, the
# push-over and the linearity run (the Table IX rows compare the 1-cosine gust's and the pull-up's limits; about 4 s
# of CPU per case). Cases: the D270A; the Table VII decks of disc loading 12 and 20 psf (../disc_loading_*/, their
# rotor speeds as fig89_disc_loading_feathering.yaml, the hover rpm of the D270A's 822-ft/s hover tip speed on their
# radii, 314 x 300 / R, the fold hinge at 26.75 x R / 300 in as their folding decks); the wing torsional stiffness
# x 0.5 and x 2; the mast 100 and 144 in; the wing sweep 0 and 12 deg forward (as fig105); the pylon incidence -5, 0
# (the D270A) and +5 deg (as fig106); the hingeless soft-inplane proprotor (../hingeless/aircraft.yaml, flapping
# through its blade modes, as fig97_99; the same fold hinge and hover rpm). Collected per rpm: the limit gust and
# the limit load factor (Table IX takes the smallest over rpm). Results in docs/VALIDATION.md (Section IV in one
# command and Table IX). Not in CTest (about 50 s of CPU); run by scripts/run_section4.sh.
# Run: featherfold study examples/d270a/studies/table9_limits_feathering.yaml --out out/d270a-table9-limits-feathering
title: D270A gust and maneuver limits during feathering versus Table IX's parameters (hub type, disc loading, wing torsion, spacing, incidence)
baseline: ../limits_feathering.yaml
command: limits
overrides:
  limits.rpm_percent: [20, 40, 60, 80]
  limits.sharp_edged: false
  limits.push_over: false
  limits.linearity_ratio: 0
cases:
  - name: d270a
  - name: dl12
    overrides:
      aircraft: disc_loading_12/aircraft.yaml
      featherstop.speed.rpm: 170.455
      featherstop.rotor.blade_modes.rotor_speed_rpm: 170.455
      featherstop.wing_pylon.response_points: [{name: wing_tip, on: wing, span: 483.823}]
      limits.hover_rpm: 237.879          # 314 x 300 / 396
      limits.load_station_radius: 35.31  # 26.75 x 1.32 (folding.hub.fold_hinge_radius of the deck)
  - name: dl20
    overrides:
      aircraft: disc_loading_20/aircraft.yaml
      featherstop.speed.rpm: 239.362
      featherstop.rotor.blade_modes.rotor_speed_rpm: 239.362
      featherstop.wing_pylon.response_points: [{name: wing_tip, on: wing, span: 369.273}]
      limits.hover_rpm: 334.043          # 314 x 300 / 282
      limits.load_station_radius: 25.145 # 26.75 x 0.94
  - name: gj0.5
    overrides: {airframe.wing.sections.gj: {scale: 0.5}}
  - name: gj2
    overrides: {airframe.wing.sections.gj: {scale: 2}}
  - name: mast100
    overrides: {airframe.hub.mast_length: 100.0}
  - name: mast144
    overrides: {airframe.hub.mast_length: 144.0}
  - name: sweep0
    overrides: {airframe.wing.sweep_deg: 0}
  - name: sweep12
    overrides: {airframe.wing.sweep_deg: -12}
  - name: inc-5
    overrides: {airframe.pylon.incidence_deg: -5}
  - name: inc5
    overrides: {airframe.pylon.incidence_deg: 5}
  - name: hingeless
    overrides:
      aircraft: hingeless/aircraft.yaml
      featherstop.rotor.flapping: rigid_hub
      featherstop.rotor.lockout: {locked: false}
collect:
  - {name: limit_gust_20, path: "points[rpm_percent=20].gust.limit_gust", unit: in/s}
  - {name: limit_gust_40, path: "points[rpm_percent=40].gust.limit_gust", unit: in/s}
  - {name: limit_gust_60, path: "points[rpm_percent=60].gust.limit_gust", unit: in/s}
  - {name: limit_gust_80, path: "points[rpm_percent=80].gust.limit_gust", unit: in/s}
  - {name: limit_n_20, path: "points[rpm_percent=20].maneuver.limit_load_factor"}
  - {name: limit_n_40, path: "points[rpm_percent=40].maneuver.limit_load_factor"}
  - {name: limit_n_60, path: "points[rpm_percent=60].maneuver.limit_load_factor"}
  - {name: limit_n_80, path: "points[rpm_percent=80].maneuver.limit_load_factor"}
  - {name: per_unit_gust_40, path: "points[rpm_percent=40].gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
  - {name: load_per_g_40, path: "points[rpm_percent=40].maneuver.load_per_g", unit: lbf*in}
