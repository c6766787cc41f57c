# The D270A family at disc loading 20 psf (AFFDL-TR-71-7 IV.B.1, Table VII l. 3135-3151), a derived aircraft
# file: examples/d270a/aircraft.yaml (the D270A, DL 16.8: every source and assumption in its header) with the
# overrides below. Written by scripts/make_disc_loading_decks.py (change it there); the scaling is documented
# in docs/THEORY.md (Disc-loading family). Line numbers refer to shared/reference/AFFDL-TR-71-7-vol1.txt.
#
# FROM TABLE VII (used as tabulated): gross weight 69300 lb (rotor.design_gross_weight, two rotors);
#   rotor radius 23.5 ft; blade chord 42.5 in; wing span 61.25 ft between rotor
#   centrelines (wing area 641 ft^2: mean chord 0.9524 x the D270A's, the span ratio
#   0.9533 within 0.2 %: the planform is similar, aspect ratio 5.85 in all three); wing root and tip beamwise
#   stiffness 6.5e+10 and 1e+10 lb-in^2; rotor, pylon and wing weights 7819, 4002,
#   4963 lb, whole-aircraft values as the D270A deck reads them (per side 3909.5, 2001, 2481.5).
# SCALED (Table VII does not give it; "design factors such as placement of the blade natural frequencies were
#   the same regardless of disc loading", l. 3109). Scales: rotor lambda = R / 25 ft = 0.94000, blade chord
#   kappa = c / 40 in = 1.06250, wing sigma = span / 64.25 ft = 0.95331. Same tip speed (589 ft/s at the D270A's
#   225 rpm), so Omega ~ 1/lambda.
#   Blade: weight per length x mu = (rotor weight ratio 1.03962) / lambda = 1.10598 (the blades keep their
#     62 % share of the rotor group); EI_flap, EI_lag x mu lambda^2 (bending frequencies per rev kept: EI / (m R^4
#     Omega^2) fixed at a fixed tip speed); chord, cg offset and torsional gyration radius x kappa; GJ x mu
#     kappa^2 (torsion per rev kept); pitch control stiffness x mu kappa^2 / lambda (the control-system torsion
#     mode at 4.5/rev kept); hub restraint x mu lambda (the gimbal's flap frequency per rev kept); twist,
#     stations (fractions of R), elastic axis, precone and delta-3 unchanged. Lock number x kappa lambda / mu
#     = 0.9030 (kappa lambda = 0.9987: the blade area N c R is the same in the three designs).
#   Wing: length (elastic axis) x sigma = 369.273 in; chord, cg offset, conversion-axis offset and engine
#     positions x sigma; GJ / EI_beam of the D270A kept at the root and at the tip (a torque box of the same
#     proportions: GJ 3.849e+10 and 2.014e+10 lb-in^2); EI_chord = 4 EI_beam as the D270A; weight per length
#     x (wing weight ratio) / sigma = 1.01345, proportional to the chord; torsional inertia per length
#     x that / sigma^2 (radius of gyration 0.25 chord); engines as the D270A's (two of 1100 lb per side).
#   Pylon: weight as tabulated; cg offset 30 in and radius of gyration 40 in x lambda (the pylon carries the
#     rotor); mast length (conversion axis to flap axis) x lambda (wing-rotor spacing / R kept).
#   Rotor group: weight as tabulated; diametral inertia x mu lambda^3 (half the blades' polar inertia).
#   Fuselage: the rest of the gross weight, 48116 lb; its length kept (same payload): inertias x weight
#     ratio 1.06704.
#   Folding structure: hub weight = rotor group per side - three blades outboard of the fold hinge (577.4 lb
#     x mu lambda) = 2108.7 lb; fold hinge radius x lambda; fold spring and mast torsion spring x mu lambda
#     (their frequencies per rev kept: mast GJ x mu lambda^2 over the lambda-longer mast).
# CASE VALUES (not in an aircraft file; the studies of examples/d270a/studies/ type them per deck): rotor speed
#   239.362 rpm (the D270A's 225 at the same tip speed), stability rotor speeds 239.362, 278.723, 317.021
#   (the D270A's 225, 262, 298) and, locked, 0, 26.5957, 106.383, 212.766, 319.149; wing tip at span 369.273 in.
# FEATHER-STOP HARDWARE (below): drive shaft inertia 45930.5 lbf*s^2*in (x mu lambda^3: 10 % of the blades'
#   polar inertia); wing strips chord 149.669 -> 102.004 in (the airframe wing's chords),
#   aerodynamic centre 5.10019 in ahead of the elastic axis (airframe.wing.strip_ac_offset x sigma).
# LOCK NUMBER: 4.389 (`featherfold show`, sea level, a 5.7 /rad; the D270A deck's 4.860 x 0.9030); report
#   5.0 (l. 3113; its D270A 6.2): the report's ratio would need blade weight per length x
#   1.2384 instead of x 1.1060 (docs/VALIDATION.md, Rotor summary quantities).
units: in-lbf-s
title: D270A family, disc loading 20 psf (Table VII), derived
aircraft: ../aircraft.yaml
overrides:
  rotor.radius: 282.0
  rotor.design_gross_weight: 69300
  rotor.hub_restraint: {scale: 1.03962}                 # mu lambda
  rotor.pitch_control_stiffness: {scale: 1.32824}       # mu kappa^2 / lambda (also folding's outboard spring)
  rotor.blade.sections.weight_per_length: {scale: 1.10598}   # mu
  rotor.blade.sections.ei_flap: {scale: 0.977245}              # mu lambda^2
  rotor.blade.sections.ei_lag: {scale: 0.977245}
  rotor.blade.sections.gj: {scale: 1.24855}                  # mu kappa^2
  rotor.blade.sections.torsional_gyration_radius: {scale: 1.0625}  # kappa
  rotor.blade.sections.cg_offset: {scale: 1.0625}
  rotor.blade.sections.chord: {scale: 1.0625}
  airframe.name: D270A family (DL 20), symmetric
  airframe.wing.length: 369.273                       # sigma x 387.36 (also the folding wing)
  airframe.wing.sections:                        # also the folding wing (one table, aliased in the base)
    columns: [span, ei_beam, ei_chord, gj, weight_per_length, cg_offset, torsional_inertia, chord, elastic_axis, thickness_ratio]
    rows:
      - [0, 6.5e+10, 2.6e+11, 3.849e+10, 7.99611, -14.9669, 33.6171, 149.669, 0.3, 0.15]
      - [369.273, 1e+10, 4e+10, 2.014e+10, 5.45235, -10.2004, 10.6838, 102.004, 0.3, 0.15]
  airframe.wing.lumped_masses:                   # also the folding wing's
    - {name: inboard engine, span: 166.161, weight: 1100, cg_offset: 28.5992, torsional_inertia: 0}
    - {name: outboard engine, span: 258.537, weight: 1100, cg_offset: 28.5992, torsional_inertia: 0}
  airframe.wing.strip_ac_offset: {scale: 0.953307}          # sigma (the feather-stop wing strips' aerodynamic centre)
  drive.shaft_inertia: 45930.5                     # 5.0e4 x mu lambda^3 (10 % of the blades' polar inertia)
  airframe.fuselage.weight: 48116
  airframe.fuselage.pitch_inertia: {scale: 1.06704}
  airframe.fuselage.yaw_inertia: {scale: 1.06704}
  airframe.fuselage.roll_inertia: {scale: 1.06704}
  airframe.pylon.weight: 2001                   # also the folding pylon
  airframe.pylon.z_p: {scale: 0.94}                     # lambda (also the folding pylon's cg_ahead)
  airframe.pylon.pitch_inertia: {scale: 0.918724}          # weight ratio x lambda^2 (also yaw, folding)
  airframe.pylon.ca_offset_x: {scale: 0.953307}             # sigma (also the folding pylon)
  airframe.hub.mast_length: {scale: 0.94}               # lambda (also the folding mast)
  airframe.rotor.weight: 3909.5
  airframe.rotor.diametral_inertia: {scale: 0.91861}         # mu lambda^3
  folding.name: D270A family (DL 20)
  folding.hub.weight: 2108.7
  folding.hub.fold_hinge_radius: {scale: 0.94}          # lambda
  folding.hub.fold_spring: {scale: 1.03962}                # mu lambda
  folding.mast.gj: {scale: 0.977245}                      # mu lambda^2
