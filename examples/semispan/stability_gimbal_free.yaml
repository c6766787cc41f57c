# featherfold example: semispan model, proprotor/pylon stability with the gimbal free (report III.B.1.a, Figure 32)
# AFFDL-TR-71-7 section III.B.1 and Appendix I.
#
# The model is that of examples/semispan/featherstop_feather.yaml (rotor, blade modes, airframe, wing strips,
# interference; every source and assumption is listed there), at constant rotor speed and windmilling
# collective (zero rotor torque) at every point. Rotor speeds and airspeeds are written full-scale
# equivalent as the report quotes them and scaled to the model by the Table I-I factors (frequency 2.738,
# velocity 0.365, l. 3578). 0 to 300 rpm full scale covers the report's findings (rigid flapping near
# 0 rpm, wing torsion 50-250 rpm, wing beam 250-350 rpm); 298 rpm is the 600 ft/s tip speed.
# Hub restraint 338 in-lb/rad and delta-3 -22.5 deg (basic configuration, l. 3833-3836). Interference is on: the coefficients are
# periodic and the analysis is Floquet's (the summary says so, with the multiblade periodic residual).
units: in-lbf-s
aircraft: aircraft_basic.yaml   # rotor, airframe (typed once: aircraft.yaml) with the basic delta-3 -22.5 deg
title: "semispan model, proprotor stability, gimbal free (Figure 32)"
featherstop:
  title: semispan model, proprotor stability, gimbal free (Figure 32)
  rotor:
    strip_count: 10           # the report's maximum number of strips
    flapping: gimbal
    inflow: none              # windmilling to stopped: the report's choice
    blade_modes:
      source: computed
      rotor_speed_rpm: 775
      collective_deg: 55
      collective_modes: 1
      cyclic_modes: 1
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
  rotor_speed_rpm: [0, 25, 50, 75, 100, 150, 200, 250, 275, 298]
  rotor_speed_scale: 2.738    # Table I-I frequency factor: model rpm = 2.738 x full-scale rpm
  airspeed_kt: [40, 60, 80, 100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 300, 320, 340, 360, 380, 400, 420]
  velocity_scale: 0.365       # Table I-I velocity factor
  collective: windmilling
  method: automatic
  damping_threshold: 0.0
  boundary_tolerance_kt: 0.5
