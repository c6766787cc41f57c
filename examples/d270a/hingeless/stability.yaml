# featherfold example: proprotor/pylon stability of the hingeless soft-inplane proprotor on the D270A airframe
# versus rotor speed (AFFDL-TR-71-7 IV.B.2.b, Figure 92, l. 3157-3161). The rotor and airframe: aircraft.yaml
# (a reconstruction: Figure 90 is lost). The case: the D270A's stability decks (../stability_proprotor.yaml,
# ../stability_locked.yaml: strips, airfoil, wing strips, interference, sea level, windmilling collective at
# every point; their assumptions) with the hingeless hub: no flapping freedom (`flapping: rigid_hub`), the blade
# modes with the hingeless root conditions (Table I: cyclic flap and in-plane cantilevered), computed at 225 rpm
# and the windmilling collective 52.6 deg as the D270A's: the first collective and two cyclic modes
# (l. 3027). Rotor speeds 0 to 298 rpm: Figure 92's abscissa is rpm ("Below 150 rpm the mode of instability
# changes", "a minimum near zero rpm", l. 3157-3159); airspeeds 100-350 kt, where every point trims (extended to
# 600 kt, 17 of 99 points find no windmilling collective at 400-600 kt and the command exits with code 5;
# docs/VALIDATION.md gives both).
# Run: featherfold stability examples/d270a/hingeless/stability.yaml --out out/hingeless-fig92
units: in-lbf-s
aircraft: aircraft.yaml
title: "Hingeless soft-inplane proprotor on the D270A: stability boundary versus rpm (Figure 92)"
featherstop:
  title: "Hingeless soft-inplane proprotor on the D270A: stability versus rpm (Figure 92)"
  rotor:
    strip_count: 10           # the report's maximum number of strips
    flapping: rigid_hub       # hingeless: flapping through the blade modes only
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
    blades_in: rotor          # the rotor group: blades out, the rest kept at the hub
    mode_count: 4             # the first four coupled wing-pylon-fuselage modes (l. 3027)
    element_count: 20
    damping_ratio: 0.02       # assumed
    response_points:
      - {name: wing_tip, on: wing, span: 387.36}
stability:
  rotor_speed_rpm: [0, 50, 80, 100, 150, 200, 225, 262, 298]
  airspeed_kt: [100, 150, 200, 250, 300, 350]
  collective: windmilling
  method: automatic
  damping_threshold: 0.0
  boundary_tolerance_kt: 0.5
  limit_speed_kt: 324         # assumed V_L as the D270A decks (Table II-II, l. 4032)
  limit_factor: 1.15          # MIL-A-8870 (l. 3003)
