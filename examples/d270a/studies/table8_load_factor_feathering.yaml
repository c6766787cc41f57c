# Study: load factor and the blade tip deflections during feathering, hingeless soft-inplane versus the gimballed
# D270A (report IV.B.2.c-d, Table VIII's and Table VI's feathering rows and Figures 97 and 99, l. 3171-3190: "The
# pylon vibration levels during blade feathering are similar to those with the gimballed proprotor, but are more
# sensitive to load factor ... The increased sensitivity of the hingeless proprotor is caused by the larger blade tip
# deflections associated with the blade flexibility. Figure 97 compares the blade tip peak out-of-plane deflections
# during feathering for the two proprotor types as a function of load factors"; l. 3179: "Figure 99 shows the blade
# tip peak deflection envelope versus rpm for a load factor of 1.5"). Table VIII (hingeless, 175 kt, inches):
# feathering n = 1 in-plane 15.5, out-of-plane 9.8; n = 1.5 65.0 and 22.5. Table VI (the D270A): n = 1 5.5 and 2.4;
# n = 2 20.1 and 4.8. The figures are lost (captions only). Baseline: ../hingeless/featherstop_feather_4s.yaml (the
# hingeless deck, feathered in 4 s at 175 kt as Figure 98); the D270A: the same with its rotor, gimbal locked out
# (as fig97_99_hingeless_feathering.yaml). Load factor n: `featherstop.flight.load_factor`, the wing and shaft
# angles raised together until the wing strips and the rotor carry (n - 1) W more lift (W = 66,000 lb, the rotor's
# design gross weight; the limits' maneuver trim, "the shaft angle of attack was increased along with the wing angle
# of attack", l. 3041), at the start's 225 rpm and windmilling collective; the feathering then runs at that
# attitude. n = 1 is the case as typed (wing at 3.7 deg). Collected: each blade's peak tip deflection in and out of
# plane, the pylon vertical acceleration, the trim. Checked by example.d270a_load_factor (tests/study_load_factor.py,
# which also bins the hingeless n = 1.5 in-plane envelope by rpm for Figure 99); results in docs/VALIDATION.md
# (Studies). About 0.2 s of CPU per case.
# Run: featherfold study examples/d270a/studies/table8_load_factor_feathering.yaml --out out/d270a-load-factor
title: Hingeless versus gimballed D270A, 4-s feathering at 175 kt, load factor 1-2 (Table VIII, Figures 97, 99)
baseline: ../hingeless/featherstop_feather_4s.yaml
command: featherstop
cases:
  - name: hingeless_n1           # the baseline as it is
  - name: hingeless_n1.5
    overrides: {featherstop.flight.load_factor: 1.5}
  - name: d270a_n1
    overrides:
      aircraft: ../aircraft.yaml         # relative to the baseline's folder (hingeless/)
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
  - name: d270a_n1.5
    overrides:
      aircraft: ../aircraft.yaml
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
      featherstop.flight.load_factor: 1.5
  - name: d270a_n2
    overrides:
      aircraft: ../aircraft.yaml
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
      featherstop.flight.load_factor: 2
collect:
  - {name: tip_out_1, path: "channels[name=blade1_tip_out_of_plane].peak_abs", unit: in}
  - {name: tip_out_2, path: "channels[name=blade2_tip_out_of_plane].peak_abs", unit: in}
  - {name: tip_out_3, path: "channels[name=blade3_tip_out_of_plane].peak_abs", unit: in}
  - {name: tip_in_1, path: "channels[name=blade1_tip_in_plane].peak_abs", unit: in}
  - {name: tip_in_2, path: "channels[name=blade2_tip_in_plane].peak_abs", unit: in}
  - {name: tip_in_3, path: "channels[name=blade3_tip_in_plane].peak_abs", unit: in}
  - {name: ca_acc_z, path: "channels[name=conversion_axis_acc_z].peak_abs", unit: in/s^2}
  - {name: final_rotor_speed, path: "channels[name=rotor_speed].final", unit: rad/s}
  - {name: trim_n, path: load_factor_trim.achieved_load_factor}
  - {name: trim_angle, path: load_factor_trim.angle_deg, unit: deg}
  - {name: wing_lift_1g, path: load_factor_trim.wing_lift_1g, unit: lbf}
  - {name: wing_lift_increment, path: load_factor_trim.wing_lift_increment, unit: lbf}
  - {name: rotor_lift_increment, path: load_factor_trim.rotor_lift_increment, unit: lbf}
  - {name: weight, path: load_factor_trim.weight, unit: lbf}
