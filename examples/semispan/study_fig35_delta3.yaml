# Study: pitch-flap coupling of the semispan model at zero rpm, report Figure 35 (III.B.1.a, l. 2428-2432):
# the basic configuration (stability_zero_rpm.yaml: hub restraint 338 in-lb/rad, rotor stopped, windmilling
# collective, 17 airspeeds 40-360 kt full-scale equivalent) with delta-3 over the tested range, 0 to -39 deg
# (l. 3842). The same cases as stability_zero_rpm.yaml and the stability_zero_rpm_d3_*.yaml files, as one
# study. Checked by the CTest test example.semispan_fig34_35 (tests/study_fig34_35.cmake).
# Run: featherfold study examples/semispan/study_fig35_delta3.yaml --out out/semispan-fig35
title: semispan model, zero-rpm flapping stability versus pitch-flap coupling (Figure 35)
baseline: stability_zero_rpm.yaml
command: stability
sweeps:
  - {key: rotor.delta3_deg, name: delta3, set: [0, -22.5, -39], unit: deg}
collect:   # airspeeds in kt as the case writes them: model (tunnel) values, the full-scale ones times 0.365
  - {name: boundary, path: "sweeps[0].boundary.kind"}
  - {name: boundary_airspeed, path: "sweeps[0].boundary.airspeed_kt", unit: kt}
  - {name: critical_mode, path: "sweeps[0].boundary.critical_mode"}
  - {name: frequency, path: "sweeps[0].boundary.frequency_hz", unit: Hz}
  - {name: velocity_scale, path: "velocity_scale"}
  - {name: points_failed, path: "points_failed"}
