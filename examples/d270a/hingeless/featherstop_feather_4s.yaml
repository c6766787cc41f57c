# featherfold example: blade feathering of the hingeless soft-inplane proprotor on the D270A airframe in 4 s at
# 175 kt (AFFDL-TR-71-7 IV.B.2.c-d, Figures 97-99, Table VIII, l. 3171-3200). The rotor: aircraft.yaml (a
# reconstruction: Figure 90 is lost). The case: the D270A's ../featherstop_feather_5s.yaml (every source and
# assumption of the flight condition, strips, airfoil, wing-pylon modes, interference and drive train is listed
# there) with the hingeless hub (no flapping freedom: `flapping: rigid_hub`; its blades flap and lag through
# their modes, which keep their cantilevered root) and feathering in 4 s (Figure 98, l. 3173). Windmilling
# start (eq. 134) and the D270A's feathered collective 106.1 deg (same chord, twist and airfoil).
# Blade tip deflections (channels blade<k>_tip_out_of_plane, blade<k>_tip_in_plane, docs/THEORY.md) are
# Figures 97-98's and Table VIII's quantities; load factor 1 only (the wing at its root incidence, as the D270A
# decks): Table VIII's n = 1.5 rows need a maneuver trim during feathering, which the feather-stop case lacks.
# Run: featherfold featherstop examples/d270a/hingeless/featherstop_feather_4s.yaml --out out/hingeless-feather
units: in-lbf-s
aircraft: aircraft.yaml   # the hingeless rotor on the D270A airframe (a reconstruction)
title: "Hingeless soft-inplane proprotor on the D270A: feathering in 4 s at 175 kt"
featherstop:
  title: hingeless soft-inplane proprotor on the D270A, blade feathering in 4 s at 175 kt (Figures 97-99, Table VIII)
  rotor:
    strip_count: 10           # the report's maximum number of strips
    flapping: rigid_hub       # hingeless: no flapping freedom, flap through the blade modes ("flapping freedom
                              # is retained during feathering", l. 3179: the blades' own)
    lockout: {locked: false}  # no gimbal to lock (typed so that the D270A case of a study can lock its gimbal)
    inflow: none
    blade_modes:              # first collective, first and second cyclic (IV.A.5.a, l. 3027)
      source: computed
      rotor_speed_rpm: 225
      collective_deg: 52.6
      root_conditions_of: hingeless   # the rotor's own (Table I), typed so that the D270A case can share it
      collective_modes: 1
      cyclic_modes: 2
      damping_ratio: 0.01     # assumed
  speed:
    mode: free
    rpm: 225                  # airplane-mode rpm (IV.A.3.b, l. 2989)
    drive:
      engine_torque: 0        # power off: the rotor windmills and stops as the blades feather
  controls:
    collective:
      type: ramp
      t1: 0.2
      t2: 4.2                   # Delta T = 4 s (Figure 98: "during a four second blade feathering", l. 3173)
      from_deg: windmilling   # eq. 134 at 225 rpm, 175 kt: 52.6 deg
      to_deg: 106.1           # feathered: zero aerodynamic torque at rest (the test's zero-rpm setting, l. 2498)
  flight:
    airspeed_kt: 175          # IV.A.2, l. 2941
    density: 1.1463e-7        # sea level (assumed; the report gives no altitude)
    speed_of_sound: 13397
    wing_alpha_deg: 3.7       # root incidence (Table II-I) at zero fuselage angle of attack (l. 2943)
    gravity: false
    load_factor: 1            # the flight as typed; studies set 1.5, 2 (Table VIII, Figure 99: the wing and shaft trimmed)
  excitation:                 # none: a zero-amplitude gust, which the gust cases of a study set to 50 ft/s
    gust: {vertical: {shape: one_minus_cosine, amplitude: 0, start_time: 1.2, length: 3925}}
  interference:
    enabled: true   # geometry (eq. 132) from aircraft.yaml: the airframe wing tip section, sweep, ca_offset_x
  wing_pylon:
    source: computed
    conversion_angle_deg: 0   # shaft at zero angle of attack (l. 2943)
    blades_in: rotor          # the rotor group (aircraft.yaml): blades out, the rest kept at the hub
    mode_count: 4             # the first four coupled wing-pylon-fuselage modes (l. 3027)
    element_count: 20
    damping_ratio: 0.02       # assumed
    response_points:
      - {name: wing_tip, on: wing, span: 387.36}
  run:
    end_time: 5.2
    sample_rate: 200
    relative_tolerance: 1.0e-5
    absolute_tolerance: 1.0e-6
    start: trimmed             # static equilibrium at the initial speed (the report started undeflected)
