# Study: plunge relief in the D270A's gust and maneuver limits during feathering (report IV.A.6, the feathering half of
# Figures 86-87; l. 3055: "The rigid body vertical motion of fuselage was included in the analysis to introduce
# inertia and aerodynamic relief. However, rigid body pitching was neglected"). Baseline: ../limits_feathering.yaml
# (fold-hinge bending, the 50-ft/s 25-chord 1-cosine gust and the sharp-edged one, the n = 2 trim, the lug's
# allowables) on the reconstructed elastic fuselage
# (aircraft.yaml here: free-free, with its horizontal tail), at 40 and 80 % hover rpm. Cases: the elastic modes only
# (the aircraft held: the report's ARAP06 model of l. 3027); the rigid-body plunge kept (the report's gust assumption);
# plunge and pitch (with the tail). With the plunge the aircraft is free: the gust's lift accelerates it (inertia and
# aerodynamic relief), and the maneuver's load factor is its acceleration, each run in the frame accelerating with it
# (the blades' apparent weight; docs/THEORY.md, Gust and maneuver limits during feathering). With the pitch free as
# well the 1-g state is not steady (the start's balance leaves out the wing-rotor interference): that case's gust
# increments stand, its maneuver numbers do not describe a steady pull-up. Results in
# docs/VALIDATION.md (Gust and maneuver limits during feathering, plunge relief), beside the folding analysis's plunge
# relief and the quasi-steady closed form. Not in CTest (about 10 s of CPU; the physics is tested on closed forms in
# tests/test_feathering_limits.cpp); run by scripts/run_section4.sh.
# Run: featherfold study examples/d270a/elastic_fuselage/study_limits_plunge_relief.yaml --out out/d270a-plunge-relief
title: D270A plunge relief in the gust and maneuver limits during feathering (elastic fuselage, 175 kt)
baseline: ../limits_feathering.yaml
command: limits
overrides:
  aircraft: elastic_fuselage/aircraft.yaml     # relative to the feather-stop case's folder (examples/d270a)
  limits.rpm_percent: [40, 80]
  limits.push_over: false
  limits.linearity_ratio: 0
cases:
  - name: held
    overrides: {featherstop.wing_pylon.rigid_body_modes: []}
  - name: plunge
    overrides: {featherstop.wing_pylon.rigid_body_modes: [plunge]}
  - name: plunge_pitch
    overrides: {featherstop.wing_pylon.rigid_body_modes: [plunge, pitch]}
collect:
  - {name: per_unit_gust_40, path: "points[rpm_percent=40].gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
  - {name: per_unit_gust_80, path: "points[rpm_percent=80].gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
  - {name: limit_gust_40, path: "points[rpm_percent=40].gust.limit_gust", unit: in/s}
  - {name: limit_gust_80, path: "points[rpm_percent=80].gust.limit_gust", unit: in/s}
  - {name: sharp_per_unit_gust_40, path: "points[rpm_percent=40].sharp_gust.increment_per_unit_gust", unit: lbf*in/(in/s)}
  - {name: sharp_limit_gust_40, path: "points[rpm_percent=40].sharp_gust.limit_gust", unit: in/s}
  - {name: alpha_per_g_40, path: "points[rpm_percent=40].maneuver.alpha_per_g_deg", unit: deg}
  - {name: load_per_g_40, path: "points[rpm_percent=40].maneuver.load_per_g", unit: lbf*in}
  - {name: limit_n_40, path: "points[rpm_percent=40].maneuver.limit_load_factor"}
  - {name: limit_n_80, path: "points[rpm_percent=80].maneuver.limit_load_factor"}
