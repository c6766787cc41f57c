# Study: disc loading and the pylon vibration during blade feathering (report IV.B.1, Figure 89, l. 3115: "lower
# disc loading leads to a higher response ... partially explained by the higher Lock number, and partially by the
# lower wing loading"). Figure 89's curves are lost (caption: "Influence of Disc Loading on Pylon Vibration During
# Feathering"). Baseline: the D270A's 5-s feathering at 175 kt, flapping locked (../featherstop_feather_5s.yaml);
# each deck also feathered in 1 s (t2 and end time of ../featherstop_feather_1s.yaml). The DL 12 and DL 20 decks
# with their case values (scripts/make_disc_loading_decks.py): 225 rpm x 25 ft / R (the same tip speed) and the
# wing-tip point scaled with the span (sigma); the drive shaft inertia (x mu lambda^3, 10 % of the blades' polar
# inertia) and the strips' chords and aerodynamic centre are each deck's aircraft's. The wing angle of attack is the D270A's 3.7 deg in all (the cases fly no load-factor trim,
# so the wing loading enters only through the wing's size and mass). Collected: the pylon (conversion-axis) and
# wing-tip vibration peaks, the hub moment and the rotor thrust. Results in docs/VALIDATION.md (Studies); the
# CTest check example.d270a_disc_loading asserts the 1-s ordering (tests/study_disc_loading.cmake).
# Run: featherfold study examples/d270a/studies/fig89_disc_loading_feathering.yaml --out out/d270a-fig89
title: D270A family, disc loading 12 / 16.8 / 20 psf, feathering in 5 s and 1 s at 175 kt (Figure 89)
baseline: ../featherstop_feather_5s.yaml
command: featherstop
cases:
  - name: dl12_5s
    overrides:
      aircraft: &dl12 disc_loading_12/aircraft.yaml
      featherstop.speed.rpm: &rpm12 170.455
      featherstop.rotor.blade_modes.rotor_speed_rpm: *rpm12
      featherstop.wing_pylon.response_points: &tip12 [{name: wing_tip, on: wing, span: 483.823}]
  - name: dl16.8_5s            # the D270A (the 5-s case as it is)
  - name: dl20_5s
    overrides:
      aircraft: &dl20 disc_loading_20/aircraft.yaml
      featherstop.speed.rpm: &rpm20 239.362
      featherstop.rotor.blade_modes.rotor_speed_rpm: *rpm20
      featherstop.wing_pylon.response_points: &tip20 [{name: wing_tip, on: wing, span: 369.273}]
  - name: dl12_1s
    overrides:
      aircraft: *dl12
      featherstop.speed.rpm: *rpm12
      featherstop.rotor.blade_modes.rotor_speed_rpm: *rpm12
      featherstop.wing_pylon.response_points: *tip12
      featherstop.controls.collective.t2: &t2_1s 1.2      # Delta T = 1 s
      featherstop.run.end_time: &end_1s 2.2
  - name: dl16.8_1s            # the D270A (as ../featherstop_feather_1s.yaml)
    overrides: {featherstop.controls.collective.t2: *t2_1s, featherstop.run.end_time: *end_1s}
  - name: dl20_1s
    overrides:
      aircraft: *dl20
      featherstop.speed.rpm: *rpm20
      featherstop.rotor.blade_modes.rotor_speed_rpm: *rpm20
      featherstop.wing_pylon.response_points: *tip20
      featherstop.controls.collective.t2: *t2_1s
      featherstop.run.end_time: *end_1s
collect:
  - {name: lock_number, path: rotor_summary.lock_number_sea_level}
  - {name: ca_acc_z, path: "channels[name=conversion_axis_acc_z].peak_abs", unit: in/s^2}
  - {name: ca_acc_z_time, path: "channels[name=conversion_axis_acc_z].time_of_peak", unit: s}
  - {name: ca_acc_x, path: "channels[name=conversion_axis_acc_x].peak_abs", unit: in/s^2}
  - {name: tip_acc_z, path: "channels[name=wing_tip_acc_z].peak_abs", unit: in/s^2}
  - {name: tip_z, path: "channels[name=wing_tip_z].peak_abs", unit: in}
  - {name: hub_moment_Y, path: "channels[name=hub_moment_Y].peak_abs", unit: lbf*in}
  - {name: rotor_thrust, path: "channels[name=rotor_thrust].peak_abs", unit: lbf}
  - {name: final_rotor_speed, path: "channels[name=rotor_speed].final", unit: rad/s}
