# featherfold example: the classical whirl-flutter model (Houbolt & Reed, NASA TR R-106; Reed & Bland, NASA
# TN D-659): a rigid four-bladed propeller on a nacelle pivoted behind the hub, with pitch and yaw springs.
# Illustrative numbers, not a published configuration (the published cases' data are not stored here):
# a turboprop-sized propeller, radius 2 m, uniform blades of 6 kg/m and 0.15 m chord from 0.3 m to the tip,
# linear twist 0 to -35 deg root to tip, the mass on the feathering axis (no pitch inertia, as the disc of
# the classical model); the hub 1 m ahead of the nacelle pivot (featherstop.rotor.mast_length
# of each case: this file has no airframe section to hold it). Only the rotor is typed here; the nacelle's two modes are given in
# the cases (featherstop.wing_pylon, source: table). Cases: stability_strips.yaml (blade strips, prints the
# rotor derivatives), stability_derivatives.yaml (the same rotor as derivative aerodynamics).
units: SI
title: rigid propeller on pitch and yaw springs (classical whirl-flutter model)
rotor:
  type: hingeless
  blade_count: 4
  radius: 2.0
  root_radius: 0.3
  airfoil: thin_airfoil     # thin-airfoil lift without drag (report_fig11 would stall the windmilling blade)
  blade:
    interpolation: linear
    stations: fraction
    sections:
      columns: [r, mass_per_length, ei_flap, ei_lag, gj, torsional_inertia, cg_offset, twist_deg, chord]
      rows:
        - [0.0, 6.0, 1.0e6, 1.0e7, 1.0e6, 0.0, 0.0, 0, 0.15]
        - [1.0, 6.0, 1.0e6, 1.0e7, 1.0e6, 0.0, 0.0, -35, 0.15]
