# featherfold example: semispan model, zero-rpm flapping stability (Figure 34, report III.B.1.a, l. 2428-2432)
# This case: hub restraint 450 in-lb/rad, delta-3 -22.5 deg.
# Same model as examples/semispan/stability_gimbal_free.yaml (rotor, blade modes, airframe, wing strips,
# interference; every source and assumption is listed there and in featherstop_feather.yaml), rotor stopped
# (0 rpm), windmilling collective (zero aerodynamic torque at rest: the feathered blade, the test's
# zero-rpm collective setting, l. 2498), 17 airspeeds 40-360 kt full-scale equivalent (Table I-I velocity
# factor 0.365, l. 3578), Figure 33's flight condition (mast 0.6 deg, wing 3.6 deg, l. 2690).
units: in-lbf-s
aircraft: aircraft_basic.yaml   # rotor, airframe (typed once: aircraft.yaml) with the basic delta-3 -22.5 deg
title: "semispan model, zero-rpm flapping stability, hub restraint 450 in-lb/rad, delta-3 -22.5 deg"
featherstop:
  title: "semispan model, zero-rpm flapping stability, hub restraint 450 in-lb/rad, delta-3 -22.5 deg"
  rotor:
    strip_count: 10           # the report's maximum number of strips
    flapping: gimbal
    hub_restraint: {k_a: 450}  # tested range 0 to 1200 in-lb/rad (l. 3841)
    inflow: none              # windmilling to stopped: the report's choice
    blade_modes:
      source: computed
      rotor_speed_rpm: 775
      collective_deg: 55
      collective_modes: 1
      cyclic_modes: 1
      damping_ratio: 0.01     # assumed structural damping
  speed:
    mode: prescribed          # the stability section's rotor speed replaces this one
    rpm: 775
  controls:
    collective:
      type: constant
      value_deg: 55           # first guess only: windmilling collective solved at every point
  flight:
    airspeed_kt: 175          # simulated (full-scale) airspeed ...
    velocity_scale: 0.365     # ... times the Table I-I velocity factor: 63.9 kt in the tunnel
    density: 1.1463e-7        # sea level (Froude and Lock scaled at full-scale density, l. 3569)
    speed_of_sound: 13397     # 340.3 m/s
    wing_alpha_deg: 3.6       # Figure 48 legend
    gravity: false
  interference:
    enabled: true   # geometry (eq. 132) from aircraft.yaml: the airframe wing tip section, sweep, ca_offset_x
  wing_pylon:
    source: computed
    conversion_angle_deg: 0.6 # mast angle of attack (Figure 48 legend)
    blades_in: pylon          # the 8.8-lb pylon includes the proprotor (Table I-V note 2)
    mode_count: 4
    damping_ratio: 0.01       # assumed
    response_points:
      - {name: hub, on: pylon, offset: [12.5, 0, 0]}
      - {name: wing_mid, on: wing, span: 16.5}
stability:
  rotor_speed_rpm: [0]        # rotor stopped: constant coefficients (no Floquet), one eigen-solution per airspeed
  airspeed_kt: [40, 60, 80, 100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 300, 320, 340, 360]
  velocity_scale: 0.365       # Table I-I velocity factor: the airspeeds are full-scale equivalent
  collective: windmilling     # at 0 rpm: the collective of zero aerodynamic torque at rest (the feathered blade)
  damping_threshold: 0.0
  boundary_tolerance_kt: 0.5
