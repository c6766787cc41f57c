# Study: hub type against proprotor/pylon stability, Table IX's "Proprotor Blade Stiffness and Hub Type: Stability"
# (report IV.C (2), l. 3505: "A proprotor type which combines stiff blades with the capability to lock out flapping
# freedom ... is desirable. Highly flexible, or freely flapping or lightly restrained in flapping blades are
# susceptible to instability at low rotor speeds"; the stability column of scripts/table_ix.py for hub type).
# Baseline: ../hingeless/stability.yaml (Figure 92's case: the hingeless soft-inplane proprotor, a reconstruction,
# flapping through its blade modes) at 225 rpm, 100-600 kt in 50-kt steps, boundary to 2 kt; the D270A case: the
# same options with the D270A's aircraft and its gimbal free on the 3840 ft-lb/deg hub spring, i.e. Figure 73's case
# (../stability_proprotor.yaml differs from the baseline only in these two keys) at the same rotor speed and
# airspeeds. One rotor speed: the D270A's proprotor-mode case has no low-rpm points (its flapping is locked below
# them), so the report's low-rpm statement is not what this row compares; Figure 92's rotor speeds are the hingeless
# case itself (docs/VALIDATION.md, the hingeless table). 2 cases, about 3 s of CPU. Not in CTest; run by
# scripts/run_section4.sh. Results in docs/VALIDATION.md (Section IV in one command and Table IX).
# Run: featherfold study examples/d270a/studies/table9_hub_type_stability.yaml --out out/d270a-table9-hub-stability
title: Hingeless soft-inplane versus gimballed D270A, proprotor stability at 225 rpm (Table IX, hub type)
baseline: ../hingeless/stability.yaml
command: stability
overrides:
  stability.rotor_speed_rpm: [225]
  stability.airspeed_kt: [100, 150, 200, 250, 300, 350, 400, 450, 500, 550, 600]
  stability.boundary_tolerance_kt: 2
cases:
  - name: hingeless   # to 400 kt: unstable from 100 kt, and at 450 kt no windmilling collective (statically divergent)
    overrides: {stability.airspeed_kt: [100, 150, 200, 250, 300, 350, 400]}
  - name: d270a
    overrides: {aircraft: ../aircraft.yaml, featherstop.rotor.flapping: gimbal}   # relative to the baseline's folder
collect:
  - {name: boundary_225, path: "sweeps[rotor_speed_rpm=225].boundary.airspeed_kt", unit: kt}
  - {name: kind_225, path: "sweeps[rotor_speed_rpm=225].boundary.kind"}
  - {name: mode_225, path: "sweeps[rotor_speed_rpm=225].boundary.critical_mode"}
  - {name: f_225, path: "sweeps[rotor_speed_rpm=225].boundary.frequency_hz", unit: Hz}
