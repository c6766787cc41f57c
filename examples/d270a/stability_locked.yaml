# featherfold example: D270A proprotor/pylon stability with the gimbal flapping locked out, as during blade
# feathering (report IV.A.4.a, Figures 75 and 76, l. 3005-3007).
# Model: the D270A feather-stop deck examples/d270a/featherstop_feather_1s.yaml (rotor with delta-3 and the
#   mast, reconstructed blade, symmetric free-free wing-pylon-fuselage modes, wing strips, interference; every
#   source and assumption is listed there and in aircraft.yaml) at constant rotor speed and windmilling
#   collective (zero rotor torque) at every point. Assumed: windmilling (the report does not say how the
#   proprotor-mode points were trimmed; zero torque is the ARAP06 deck's start, eq. 134); sea-level density;
#   symmetric modes only (the report found them the less stable, l. 2999; the deck's airframe is symmetric).
# This case: flapping locked (l. 2997), cyclic blade modes cantilevered (hingeless root conditions, as the
#   feathering deck); rotor speeds 0, 25, 100, 200 and 300 rpm (Figure 75 spans 0-300 rpm: fewer points);
#   airspeeds 200-800 kt in 50-kt steps (divergence at very low rpm is expected above 400 kt: the folding
#   analysis puts the zero-fold wing divergence at 488 kt, docs/VALIDATION.md).
units: in-lbf-s
aircraft: aircraft.yaml   # rotor (hub restraint, delta-3, mast), airframe
title: "D270A proprotor stability, flapping locked out (Figures 75, 76)"
featherstop:
  title: "D270A proprotor stability, flapping locked out (Figures 75, 76)"
  rotor:
    strip_count: 10           # the report's maximum number of strips
    flapping: gimbal
    lockout: {locked: true}   # flapping locked out before feathering (IV.A.2, l. 2947)
    inflow: none
    blade_modes:              # first collective, first and second cyclic (IV.A.5.a, l. 3027)
      source: computed
      rotor_speed_rpm: 225
      collective_deg: 52.6
      root_conditions_of: hingeless   # locked gimbal: cyclic flap cantilevered
      collective_modes: 1
      cyclic_modes: 2
      damping_ratio: 0.01     # assumed
  speed:
    mode: prescribed          # the stability section's rotor speeds replace this one
    rpm: 225
  controls:
    collective:
      type: constant
      value_deg: 52.6         # first guess only: windmilling collective solved at every point
  flight:
    airspeed_kt: 175          # replaced by the stability section's airspeeds
    density: 1.1463e-7        # sea level (assumed; the report gives no altitude)
    speed_of_sound: 13397
    wing_alpha_deg: 3.7       # root incidence (Table II-I) at zero fuselage angle of attack (l. 2943)
    gravity: false
  interference:
    enabled: true   # geometry (eq. 132) from aircraft.yaml: the airframe wing tip section, sweep, ca_offset_x
  wing_pylon:
    source: computed
    conversion_angle_deg: 0   # shaft at zero angle of attack (l. 2943)
    blades_in: rotor          # the 3760.5-lb rotor group: blades out, the rest kept at the hub
    mode_count: 4             # the first four coupled wing-pylon-fuselage modes (l. 3027)
    element_count: 20
    damping_ratio: 0.02       # assumed
    response_points:
      - {name: wing_tip, on: wing, span: 387.36}
stability:
  rotor_speed_rpm: [0, 25, 100, 200, 300]
  airspeed_kt: [200, 250, 300, 350, 400, 450, 500, 550, 600, 650, 700, 750, 800]
  collective: windmilling
  method: automatic
  damping_threshold: 0.0
  boundary_tolerance_kt: 0.5
  limit_speed_kt: 324         # assumed V_L: proprotor-mode maximum speed (Table II-II, l. 4032)
  limit_factor: 1.15          # MIL-A-8870 (l. 3003)
