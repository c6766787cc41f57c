# featherfold example: D270A blade feathering in 1 s at 175 kt, flapping locked (AFFDL-TR-71-7 section
# IV.A.5, Figures 81-83). Line numbers refer to shared/reference/AFFDL-TR-71-7-vol1.txt.
#
# Sources: rotor (with delta-3 and the mast) and airframe: aircraft.yaml (reconstructed blade, symmetric
#   free-free wing-pylon-fuselage model, every assumption and the READING OF THE TIP TORSIONAL SPRING RATE); 175 kt (l. 2941), flapping locked
#   (l. 2947, 3029), shaft at zero angle of attack (l. 2943), delta-3 -25 deg and 2.5-deg precone (l. 2935),
#   four coupled airframe modes and the first collective and two cyclic blade modes (l. 3027), symmetric
#   response only (interconnected rotors, l. 3027), airplane-mode 225 rpm (l. 2989), tip chord 107 in, tip
#   airfoil 64X15, root incidence 3.7 deg, conversion axis at 35.75 % MAC (Table II-I, l. 3970-4002).
# Derived: windmilling collective from eq. 134 (52.6 deg root pitch at 225 rpm); feathered collective at zero
#   aerodynamic torque at rest: 106.1 deg (see Review below).
# Assumed (the report is silent): sea-level density; wing angle of attack = root incidence (no washout);
#   L = 38.3 in from the tip chord (0.3575 x 107 in); the Figure 11 airfoil on the blade; no induced
#   velocity; 1 % blade and 2 % airframe modal damping; in aircraft.yaml: drive shaft inertia
#   5e4 lbf*s^2*in (about 10 % of the blades' polar inertia), wing strips tapering 157 -> 107 in,
#   lift slope 5.73 /rad, CD 0.008, aerodynamic centre 5 % chord ahead of the 30 %-chord elastic axis
#   (5.35 in at the mean chord); the gravity force of the free-free modes leaves out the fuselage (gravity
#   is off here); this deck's fuselage is rigid: the crew-station response of Figure 83 is run on the
#   reconstructed elastic fuselage by elastic_fuselage/study_fig83_crew_station.yaml (docs/VALIDATION.md).
# Review (docs/THEORY.md, Feather-stop analysis: the examples against the report), two inputs changed from the first version:
#   * wing GJ x 12 (root 4.027e10, tip 2.014e10 lb-in^2): the tip torsional spring rate of l. 2923 read as
#     6.25e6 ft-lb/rad = 7.5e7 in-lb/rad (the reading airframe.yaml adopts, with its evidence). As printed
#     (in-lb) the symmetric wing torsion (1.5 Hz without the blades, ~0.9 Hz with them) falls below the
#     beam mode, against Table V (beam, chord, torsion) and l. 3500 (largest crew response at ~2 cps, the
#     wing beam mode), and the wing-pylon runs close to static divergence (pylon pitch up to 16 deg). With
#     the ft-lb reading: beam 2.6, chord 5.0, torsion 8.0 Hz without the blades, beam ~1.8-1.9 Hz with them,
#     Table V's order. Froude-scaling the semispan's 9610 in-lb/rad (Table I-I, 0.133^4) to full scale and
#     on to the D270A's 50-ft rotor (x (50/38.5)^4) gives 8.7e7 in-lb/rad, within 17 % of 7.5e7.
#   * feathered collective 106.1 deg (was 90 - twist(0.73 R) = 108.1): the test procedure sets the collective
#     limit at the "zero rpm collective pitch setting" (l. 2498); 106.1 deg is where this model's blade
#     (twist, Figure 11 airfoil) has zero aerodynamic torque at rest at 175 kt (computed: -3.9e4 lbf*in at
#     106.0, +7.0e5 at 108.1). At 108.1 the rotor ran on backward at -5..-7 rpm instead of stopping.
units: in-lbf-s
aircraft: aircraft.yaml   # rotor, airframe (typed once; the mast length and delta-3 are there)
title: "D270A feathering, 1 s, 175 kt, flapping locked"
featherstop:
  title: D270A, blade feathering in 1 s at 175 kt, flapping locked (as Figures 81-83)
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
    mode: free
    rpm: 225                  # airplane-mode rpm (IV.A.3.b, l. 2989)
    drive:
      engine_torque: 0        # power off: the rotor windmills and stops as the blades feather
  controls:
    collective:
      type: ramp
      t1: 0.2
      t2: 1.2                   # Delta T = 1 s
      from_deg: windmilling   # eq. 134 at 225 rpm, 175 kt: 52.6 deg
      to_deg: 106.1           # feathered: zero aerodynamic torque at rest (the test's zero-rpm setting, l. 2498)
  flight:
    airspeed_kt: 175          # IV.A.2, l. 2941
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
    rigid_body_modes: []      # none, as the report's model (l. 3027); elastic_fuselage/study_fig83_rigid_body.yaml keeps them
    element_count: 20
    damping_ratio: 0.02       # assumed
    response_points:
      - {name: wing_tip, on: wing, span: 387.36}
  run:
    end_time: 2.2
    sample_rate: 200
    relative_tolerance: 1.0e-5
    absolute_tolerance: 1.0e-6
    start: trimmed             # static equilibrium at the initial speed (the report started undeflected)
