# Study: crew-station vibration during blade feathering, hingeless soft-inplane versus the gimballed D270A, both on
# the reconstructed elastic fuselage (report IV.B.2.c, Figure 96, l. 3171: "The pylon vibration levels during blade
# feathering are similar to those with the gimballed proprotor, but are more sensitive to load factor. Figure 96
# compares the vibration levels calculated for both types. The increased sensitivity of the hingeless proprotor is
# caused by the larger blade tip deflections associated with the blade flexibility"). Figure 96 is lost (caption:
# "Comparison of Crew Station Vibration During Blade Feathering"); the text gives no number, so the comparison is of
# the trend: similar levels at n = 1, the hingeless more sensitive to load factor. Baseline:
# ../hingeless/featherstop_feather_4s.yaml (feathered in 4 s at 175 kt, as Figure 98 and Table VIII) on
# ../hingeless/aircraft_elastic_fuselage.yaml (the hingeless rotor, the elastic fuselage: both reconstructions); the
# D270A: the same flight and feathering on ../elastic_fuselage/aircraft.yaml, gimbal locked out (as
# table8_load_factor_feathering.yaml). Load factor n by `featherstop.flight.load_factor` (the wing and shaft angles
# raised together, l. 3041). Four airframe modes (l. 3027: wing beam, chord, fuselage vertical, wing torsion here);
# the crew station moves with them (no rigid-body modes, as the report's model). Collected: the crew station's and
# the pylon's peak vertical acceleration, the peak out-of-plane tip deflection (blade 1), the trim.
# Results in docs/VALIDATION.md (Studies, Figure 96). About 0.3 s of CPU per case.
# Run: featherfold study examples/d270a/studies/fig96_crew_station_hingeless.yaml --out out/d270a-fig96
title: Hingeless versus gimballed D270A on the elastic fuselage, crew station during a 4-s feathering at 175 kt, n 1-2 (Figure 96)
baseline: ../hingeless/featherstop_feather_4s.yaml
command: featherstop
overrides:
  featherstop.wing_pylon.response_points:
    - {name: wing_tip, on: wing, span: 387.36}
    - {name: crew, on: crew_station}
cases:
  - name: hingeless_n1
    overrides: {aircraft: aircraft_elastic_fuselage.yaml}   # relative to the baseline's folder (hingeless/)
  - name: hingeless_n1.5
    overrides: {aircraft: aircraft_elastic_fuselage.yaml, featherstop.flight.load_factor: 1.5}
  - name: hingeless_n2
    overrides: {aircraft: aircraft_elastic_fuselage.yaml, featherstop.flight.load_factor: 2}
  - name: d270a_n1
    overrides:
      aircraft: ../elastic_fuselage/aircraft.yaml
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
  - name: d270a_n1.5
    overrides:
      aircraft: ../elastic_fuselage/aircraft.yaml
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
      featherstop.flight.load_factor: 1.5
  - name: d270a_n2
    overrides:
      aircraft: ../elastic_fuselage/aircraft.yaml
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
      featherstop.flight.load_factor: 2
collect:
  - {name: crew_acc_z, path: "channels[name=crew_acc_z].peak_abs", unit: in/s^2}
  - {name: crew_acc_z_time, path: "channels[name=crew_acc_z].time_of_peak", unit: s}
  - {name: ca_acc_z, path: "channels[name=conversion_axis_acc_z].peak_abs", unit: in/s^2}
  - {name: tip_out_1, path: "channels[name=blade1_tip_out_of_plane].peak_abs", unit: in}
  - {name: tip_in_1, path: "channels[name=blade1_tip_in_plane].peak_abs", unit: in}
  - {name: final_rotor_speed, path: "channels[name=rotor_speed].final", unit: rad/s}
  - {name: trim_n, path: load_factor_trim.achieved_load_factor}
  - {name: trim_angle, path: load_factor_trim.angle_deg, unit: deg}
