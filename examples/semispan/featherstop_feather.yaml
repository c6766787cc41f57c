# featherfold example: semispan model, rapid feathering (0.42 s model time), 175 kt simulated, gimbal free (as Figure 49)
# AFFDL-TR-71-7 section III.C (Figures 48-50, 56) and Appendix I.
#
# Sources (line numbers in shared/reference/AFFDL-TR-71-7-vol1.txt):
#   rotor and airframe: aircraft.yaml (Table I-II blade, l. 3646, feather/stop configuration, Tables I-III,
#     I-V, every assumption listed there; the mast length 12.5 in is the airframe's hub.mast_length);
#   flight: 175 kt simulated airspeed (Figures 48-50) at model scale with the Table I-I velocity factor 0.365
#     (l. 3578): 63.9 kt; sea-level density (the model is Froude and Lock scaled at full-scale density,
#     l. 3569); wing angle of attack 3.6 deg and mast angle 0.6 deg (Figure 48 legend, l. 2790); real speed of
#     sound (the Mach number is not scaled, Table I-I);
#   rotor speed: Omega_0 = 283 rpm (Figure 48 legend) read as full-scale-equivalent, times the Table I-I
#     frequency factor 2.738: 775 model rpm (the blade example's 817 rpm is the 600 ft/s tip speed);
#   collective: windmilling from eq. 134 at 775 rpm (55.5 deg root pitch); feathered at zero aerodynamic torque at rest,
#     108.0 deg (Review below), a 52.5-deg travel within the model's ~65-deg collective range (l. 3599);
#     0.42 s over it is 125 deg/s, below the 150-deg/s motor limit (l. 2486);
#   hub restraint 338 in-lb/rad (basic configuration, l. 3836), gimballed three-bladed rotor.
# Assumed (the report is silent): 10 strips (the report's maximum); the Figure 11 airfoil table at every
#   station (the four report tables are lost); no induced velocity (windmilling to stopped); the first
#   collective and first elastic cyclic blade modes, computed at 775 rpm and 55 deg; 1 % damping in every
#   mode; in aircraft.yaml: flapping stops at +-12 deg, 1e5 in-lb/rad, drive train: hub and shaft
#   inertia 0.2 lbf*s^2*in (about 10 % of the blades' polar inertia), wing strips: 12-in chord,
#   lift slope 2 pi, CD 0.008, aerodynamic centre 0.6 in ahead of the elastic axis (25 % vs 30 % chord);
#   interference: t/c 0.15, the conversion axis over the elastic axis at 30 % chord (L = 3.6 in), no sweep;
#   four wing-pylon modes computed with the blades taken out of the 8.8-lb pylon (they are the simulation's
#   own mass points) at the hub.
# This case: gimbal free during feathering (the flapping transient of Figure 56).
# Review (fs-review, docs/parts/featherstop_review.md): feathered collective 108.0 deg (was 90 deg minus the
#   twist at 0.73 R, 110.9): the test set the collective limit at the "zero rpm collective pitch setting"
#   (l. 2498); 108.0 deg is where this blade (twist, Figure 11 airfoil) has zero aerodynamic torque at rest at
#   63.9 kt (computed: -1.1 lbf*in at 108.0, +134 at 110.9). Eq. 222 normalises the feathering rate on 108.8 deg,
#   0.8 deg from it. At 110.9 the rotor stopped at 0.48 s and then ran backward to -34 rpm.
units: in-lbf-s
aircraft: aircraft.yaml   # rotor, airframe (typed once; the mast length and delta-3 are there)
title: "semispan model, rapid feathering (0.42 s model time), 175 kt simulated, gimbal free (as Figure 49)"
featherstop:
  title: semispan model, rapid feathering (0.42 s model time) at 175 kt simulated, gimbal free (as Figure 49)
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
    mode: free
    rpm: 775                  # 283 rpm full-scale (Figure 48) x 2.738 (Table I-I frequency factor)
    drive:
      engine_torque: 0        # windmilling, no drive
  controls:
    collective:
      type: ramp
      t1: 0.05
      t2: 0.47                # Delta T = 0.42 s (Figure 49)
      from_deg: windmilling   # eq. 134 at 775 rpm: ~55 deg
      to_deg: 108.0           # feathered: zero aerodynamic torque at rest (zero-rpm setting, l. 2498)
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
  run:
    end_time: 1.0
    sample_rate: 2000
    loads_evaluation_rate: 1000   # loads evaluated every other sample, cubic between (within 4e-4 of a
                                  # channel's peak; the run's own error 1.8e-3: docs/VALIDATION.md, Benchmarks)
    integrator: cvode_bdf
    relative_tolerance: 1.0e-5
    absolute_tolerance: 1.0e-7
    start: trimmed             # static equilibrium at the initial speed (the report started undeflected)
