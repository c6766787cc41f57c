# The D270A family at disc loading 12 psf (AFFDL-TR-71-7 IV.B.1, Table VII l. 3135-3151), a derived aircraft
# file: examples/d270a/aircraft.yaml (the D270A, DL 16.8: every source and assumption in its header) with the
# overrides below. Written by scripts/make_disc_loading_decks.py (change it there); the scaling is documented
# in docs/THEORY.md (Disc-loading family). Line numbers refer to shared/reference/AFFDL-TR-71-7-vol1.txt.
#
# FROM TABLE VII (used as tabulated): gross weight 82500 lb (rotor.design_gross_weight, two rotors);
#   rotor radius 33 ft; blade chord 30.3 in; wing span 80.25 ft between rotor
#   centrelines (wing area 1101 ft^2: mean chord 1.2486 x the D270A's, the span ratio
#   1.2490 within 0.2 %: the planform is similar, aspect ratio 5.85 in all three); wing root and tip beamwise
#   stiffness 1.33e+11 and 1.56e+10 lb-in^2; rotor, pylon and wing weights 9005, 4601,
#   8016 lb, whole-aircraft values as the D270A deck reads them (per side 4502.5, 2300.5, 4008).
# SCALED (Table VII does not give it; "design factors such as placement of the blade natural frequencies were
#   the same regardless of disc loading", l. 3109). Scales: rotor lambda = R / 25 ft = 1.32000, blade chord
#   kappa = c / 40 in = 0.75750, wing sigma = span / 64.25 ft = 1.24903. Same tip speed (589 ft/s at the D270A's
#   225 rpm), so Omega ~ 1/lambda.
#   Blade: weight per length x mu = (rotor weight ratio 1.19731) / lambda = 0.90706 (the blades keep their
#     62 % share of the rotor group); EI_flap, EI_lag x mu lambda^2 (bending frequencies per rev kept: EI / (m R^4
#     Omega^2) fixed at a fixed tip speed); chord, cg offset and torsional gyration radius x kappa; GJ x mu
#     kappa^2 (torsion per rev kept); pitch control stiffness x mu kappa^2 / lambda (the control-system torsion
#     mode at 4.5/rev kept); hub restraint x mu lambda (the gimbal's flap frequency per rev kept); twist,
#     stations (fractions of R), elastic axis, precone and delta-3 unchanged. Lock number x kappa lambda / mu
#     = 1.1024 (kappa lambda = 0.9999: the blade area N c R is the same in the three designs).
#   Wing: length (elastic axis) x sigma = 483.823 in; chord, cg offset, conversion-axis offset and engine
#     positions x sigma; GJ / EI_beam of the D270A kept at the root and at the tip (a torque box of the same
#     proportions: GJ 7.876e+10 and 3.142e+10 lb-in^2); EI_chord = 4 EI_beam as the D270A; weight per length
#     x (wing weight ratio) / sigma = 1.24933, proportional to the chord; torsional inertia per length
#     x that / sigma^2 (radius of gyration 0.25 chord); engines as the D270A's (two of 1100 lb per side).
#   Pylon: weight as tabulated; cg offset 30 in and radius of gyration 40 in x lambda (the pylon carries the
#     rotor); mast length (conversion axis to flap axis) x lambda (wing-rotor spacing / R kept).
#   Rotor group: weight as tabulated; diametral inertia x mu lambda^3 (half the blades' polar inertia).
#   Fuselage: the rest of the gross weight, 56478 lb; its length kept (same payload): inertias x weight
#     ratio 1.25248.
#   Folding structure: hub weight = rotor group per side - three blades outboard of the fold hinge (577.4 lb
#     x mu lambda) = 2428.5 lb; fold hinge radius x lambda; fold spring and mast torsion spring x mu lambda
#     (their frequencies per rev kept: mast GJ x mu lambda^2 over the lambda-longer mast).
# CASE VALUES (not in an aircraft file; the studies of examples/d270a/studies/ type them per deck): rotor speed
#   170.455 rpm (the D270A's 225 at the same tip speed), stability rotor speeds 170.455, 198.485, 225.758
#   (the D270A's 225, 262, 298) and, locked, 0, 18.9394, 75.7576, 151.515, 227.273; wing tip at span 483.823 in.
# FEATHER-STOP HARDWARE (below): drive shaft inertia 104310 lbf*s^2*in (x mu lambda^3: 10 % of the blades'
#   polar inertia); wing strips chord 196.097 -> 133.646 in (the airframe wing's chords),
#   aerodynamic centre 6.6823 in ahead of the elastic axis (airframe.wing.strip_ac_offset x sigma).
# LOCK NUMBER: 5.357 (`featherfold show`, sea level, a 5.7 /rad; the D270A deck's 4.860 x 1.1024); report
#   8.7 (l. 3113; its D270A 6.2): the report's ratio would need blade weight per length x
#   0.7126 instead of x 0.9071 (docs/VALIDATION.md, Rotor summary quantities).
units: in-lbf-s
title: D270A family, disc loading 12 psf (Table VII), derived
aircraft: ../aircraft.yaml
overrides:
  rotor.radius: 396.0
  rotor.design_gross_weight: 82500
  rotor.hub_restraint: {scale: 1.19731}                 # mu lambda
  rotor.pitch_control_stiffness: {scale: 0.394299}       # mu kappa^2 / lambda (also folding's outboard spring)
  rotor.blade.sections.weight_per_length: {scale: 0.907056}   # mu
  rotor.blade.sections.ei_flap: {scale: 1.58045}              # mu lambda^2
  rotor.blade.sections.ei_lag: {scale: 1.58045}
  rotor.blade.sections.gj: {scale: 0.520475}                  # mu kappa^2
  rotor.blade.sections.torsional_gyration_radius: {scale: 0.7575}  # kappa
  rotor.blade.sections.cg_offset: {scale: 0.7575}
  rotor.blade.sections.chord: {scale: 0.7575}
  airframe.name: D270A family (DL 12), symmetric
  airframe.wing.length: 483.823                       # sigma x 387.36 (also the folding wing)
  airframe.wing.sections:                        # also the folding wing (one table, aliased in the base)
    columns: [span, ei_beam, ei_chord, gj, weight_per_length, cg_offset, torsional_inertia, chord, elastic_axis, thickness_ratio]
    rows:
      - [0, 1.33e+11, 5.32e+11, 7.876e+10, 9.85719, -19.6097, 71.1398, 196.097, 0.3, 0.15]
      - [483.823, 1.56e+10, 6.24e+10, 3.142e+10, 6.72138, -13.3646, 22.6088, 133.646, 0.3, 0.15]
  airframe.wing.lumped_masses:                   # also the folding wing's
    - {name: inboard engine, span: 217.705, weight: 1100, cg_offset: 37.4708, torsional_inertia: 0}
    - {name: outboard engine, span: 338.736, weight: 1100, cg_offset: 37.4708, torsional_inertia: 0}
  airframe.wing.strip_ac_offset: {scale: 1.24903}          # sigma (the feather-stop wing strips' aerodynamic centre)
  drive.shaft_inertia: 104310                     # 5.0e4 x mu lambda^3 (10 % of the blades' polar inertia)
  airframe.fuselage.weight: 56478
  airframe.fuselage.pitch_inertia: {scale: 1.25248}
  airframe.fuselage.yaw_inertia: {scale: 1.25248}
  airframe.fuselage.roll_inertia: {scale: 1.25248}
  airframe.pylon.weight: 2300.5                   # also the folding pylon
  airframe.pylon.z_p: {scale: 1.32}                     # lambda (also the folding pylon's cg_ahead)
  airframe.pylon.pitch_inertia: {scale: 2.08282}          # weight ratio x lambda^2 (also yaw, folding)
  airframe.pylon.ca_offset_x: {scale: 1.24903}             # sigma (also the folding pylon)
  airframe.hub.mast_length: {scale: 1.32}               # lambda (also the folding mast)
  airframe.rotor.weight: 4502.5
  airframe.rotor.diametral_inertia: {scale: 2.0862}         # mu lambda^3
  folding.name: D270A family (DL 12)
  folding.hub.weight: 2428.5
  folding.hub.fold_hinge_radius: {scale: 1.32}          # lambda
  folding.hub.fold_spring: {scale: 1.19731}                # mu lambda
  folding.mast.gj: {scale: 1.58045}                      # mu lambda^2
