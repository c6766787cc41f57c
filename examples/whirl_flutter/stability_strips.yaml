# featherfold example: whirl flutter of a rigid propeller on pitch and yaw springs with blade strips
# (aircraft.yaml). The nacelle: pitch and yaw modes about the pivot, each 6 Hz without the rotor on a
# generalized inertia of 200 kg m^2, 1 % structural damping. Windmilling at 900, 1200 and 1500 rpm from
# 40 to 240 m/s; sea level, thin-airfoil lift without drag (aircraft.yaml; report_fig11 would stall the windmilling blade
# at the low airspeeds). `rotor_derivatives: true` writes rotor_derivatives.csv: the pitch and yaw moment
# derivatives about the pivot (K, C and the K/q, C U/q forms stability_derivatives.yaml takes).
units: SI
aircraft: aircraft.yaml
title: rigid propeller on pitch and yaw springs, blade strips
featherstop:
  rotor:
    strip_count: 10
    mast_length: 1.0          # hub ahead of the nacelle pivot (aircraft.yaml)
    flapping: rigid_hub       # rigid propeller: no flapping freedom, no blade modes
    inflow: none
  speed:
    mode: prescribed
    rpm: 1200
  controls:
    collective:
      type: constant
      value_deg: 30           # first guess only: windmilling collective solved at every point
  flight:
    airspeed: 100
    density: 1.225
    speed_of_sound: 340.3
    gravity: false
  wing_pylon:
    source: table
    damping_ratio: 0.01
    modes:
      - {name: nacelle pitch, frequency_hz: 6, generalized_mass: 200, ca: {phi_theta: 1.0}}
      - {name: nacelle yaw, frequency_hz: 6, generalized_mass: 200, ca: {phi_psi: 1.0}}
stability:
  rotor_speed_rpm: [900, 1200, 1500]
  airspeed: [40, 60, 80, 100, 120, 140, 160, 180, 200, 220, 240]
  collective: windmilling
  rotor_derivatives: true
