# featherfold example: D270A proprotor/pylon stability in proprotor (cruise) mode, gimbal free on the hub
# spring, delta-3 -20 deg (report IV.A.4.a, Figure 73, l. 2997-3003).
# Model: the D270A feather-stop deck examples/d270a/featherstop_feather_1s.yaml (rotor with delta-3 and the
#   mast, reconstructed blade, symmetric free-free wing-pylon-fuselage modes, wing strips, interference; every
#   source and assumption is listed there and in aircraft.yaml) at constant rotor speed and windmilling
#   collective (zero rotor torque) at every point. Assumed: windmilling (the report does not say how the
#   proprotor-mode points were trimmed; zero torque is the ARAP06 deck's start, eq. 134); sea-level density;
#   symmetric modes only (the report found them the less stable, l. 2999; the deck's airframe is symmetric).
# This case: hub restraint 3840 ft-lb/deg (aircraft.yaml, l. 4048; section IV says 3850, l. 2997: 0.3 % apart),
#   delta-3 -20 deg by override (the reduced coupling of l. 3003); blade modes with the gimbal's root conditions.
# Rotor speeds 225 (airplane mode, l. 2989), 262 and 298 rpm (conversion, 95 % rpm, l. 4188): the proprotor
#   range of Figure 73 in three points; airspeeds 200-600 kt in 25-kt steps. V_L is not given: the limit
#   speed is taken as the proprotor-mode maximum speed, 324 kt (Table II-II, l. 4032), so 1.15 V_L = 373 kt
#   (assumed; a dive-speed V_L would be higher).
units: in-lbf-s
aircraft: aircraft.yaml   # rotor (hub restraint, delta-3, mast), airframe
overrides:
  rotor.delta3_deg: -20       # reduced pitch-flap coupling (l. 3003)
title: "D270A proprotor mode, gimbal free, delta-3 -20 deg (Figure 73)"
featherstop:
  title: "D270A proprotor mode, gimbal free on the 3840 ft-lb/deg hub spring, delta-3 -20 deg (Figure 73)"
  rotor:
    strip_count: 10           # the report's maximum number of strips
    flapping: gimbal
    inflow: none
    blade_modes:              # first collective, first and second cyclic (IV.A.5.a, l. 3027)
      source: computed
      rotor_speed_rpm: 225
      collective_deg: 52.6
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
  rotor_speed_rpm: [225, 262, 298]
  airspeed_kt: [200, 225, 250, 275, 300, 325, 350, 375, 400, 425, 450, 475, 500, 525, 550, 575, 600]
  collective: windmilling
  method: automatic
  damping_threshold: 0.0
  boundary_tolerance_kt: 0.5
  limit_speed_kt: 324         # assumed V_L: proprotor-mode maximum speed (Table II-II, l. 4032)
  limit_factor: 1.15          # MIL-A-8870 (l. 3003)
