# featherfold example: semispan model, proprotor/pylon stability with flapping locked out (report III.B.1.b,
# Figures 36-38, l. 2436-2442). AFFDL-TR-71-7 section III.B.1 and Appendix I.
#
# The model of examples/semispan/stability_gimbal_free.yaml (rotor, blade modes, airframe, wing strips,
# interference; every source and assumption is listed there and in featherstop_feather.yaml) with the gimbal
# locked out over the whole rpm range (the model's lockout could be set for all rpm, l. 3604) and the cyclic
# blade modes computed with the flap cantilevered at the hub (the Table I hingeless root conditions, as the
# D270A locked deck does). Rotor speeds full-scale equivalent, scaled by the Table I-I frequency factor
# (2.738, l. 3578): 0 (Figure 38), 100, 200, 298 rpm (600 ft/s tip speed, Figure 37: "300 RPM"); airspeeds
# 40-420 kt full-scale equivalent (velocity factor 0.365). Fewer rotor speeds than Figure 36 (which spans
# 0-350 rpm) to keep the run short. Delta-3 -22.5 deg (basic configuration) has no effect with flapping locked.
units: in-lbf-s
aircraft: aircraft_basic.yaml   # rotor, airframe (typed once: aircraft.yaml) with the basic delta-3 -22.5 deg
title: "semispan model, proprotor stability, flapping locked out (Figures 36-38)"
featherstop:
  title: "semispan model, proprotor stability, flapping locked out (Figures 36-38)"
  rotor:
    strip_count: 10           # the report's maximum number of strips
    flapping: gimbal
    lockout: {locked: true}   # flapping locked out over the whole rpm range (l. 3604, III.B.1.b)
    inflow: none              # windmilling to stopped: the report's choice
    blade_modes:
      source: computed
      rotor_speed_rpm: 775
      collective_deg: 55
      root_conditions_of: hingeless   # locked gimbal: cyclic flap cantilevered at the hub (first elastic flap ~1.8/rev, l. 2410)
      collective_modes: 1
      cyclic_modes: 2          # first cyclic lag and first elastic cyclic flap (cantilevered: ~1.8/rev, l. 2410)
      damping_ratio: 0.01     # assumed structural damping
  speed:
    mode: prescribed          # the stability section's rotor speeds replace this one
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
  rotor_speed_rpm: [0, 100, 200, 298]
  rotor_speed_scale: 2.738    # Table I-I frequency factor: model rpm = 2.738 x full-scale rpm
  airspeed_kt: [40, 60, 80, 100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 300, 320, 340, 360, 380, 400, 420]
  velocity_scale: 0.365       # Table I-I velocity factor
  collective: windmilling
  method: automatic
  damping_threshold: 0.0
  boundary_tolerance_kt: 0.5
