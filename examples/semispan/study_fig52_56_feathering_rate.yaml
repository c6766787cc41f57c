# Study: the semispan model's response during feathering versus feathering rate, report Figures 52-56 (III.C.1,
# l. 2504-2512): "Sensitivity to rate was evaluated by plotting the response occurring at the system natural
# frequencies, versus feathering rate. Figures 52 through 56 compare the calculated and measured rate
# sensitivity to the inverse of the time to feather". Observations (l. 2510-2512): the wing chordwise peak
# transient bending moment "varied almost linearly with rate" (Figure 54); "faster feathering rates do not
# provide a significant reduction in other system responses" (Figures 52, 53); faster rates reduce the resonant
# buildup in blade loads (Figure 55); "faster rates increase the transient flapping" (Figure 56). The figures'
# curves and the measured points are lost (captions only).
# Baseline: featherstop_feather.yaml (gimbal free, 175 kt simulated, trimmed start, as Figure 49: Delta T =
# 0.42 s model time). Swept: the time to feather Delta T = t2 - t1 (the collective ramp from the windmilling
# pitch to 108 deg), 0.42 s (Figure 49, the tunnel's fastest 0.4 s) to 6.72 s in factors of 2, each run to
# 0.55 s after the ramp ends (3.6 cycles of the wing beam mode, 6.6 Hz). Collected: each wing-pylon mode's
# largest excursion from the trimmed start (`peak_change`: the transient response, without the steady deflection
# under it), the blade root flap moment's, and the tip-path-plane tilt. Modes: q1 wing 1st beam (6.6 Hz), q2
# wing 1st chord (11.0 Hz), q3 wing 1st torsion (21.5 Hz). Checked by the CTest test example.semispan_fig52_56
# (tests/study_fig52_56.cmake); results in docs/VALIDATION.md, Studies.
# Run: featherfold study examples/semispan/study_fig52_56_feathering_rate.yaml --out out/semispan-fig52-56
title: semispan model, feathering rate, gimbal free, 175 kt simulated (Figures 52-56)
baseline: featherstop_feather.yaml
command: featherstop
combine: zip
sweeps:
  - {key: featherstop.controls.collective.t2, name: t2, set: [0.47, 0.89, 1.73, 3.41, 6.77], unit: s}
  - {key: featherstop.run.end_time, name: end_time, set: [1.02, 1.44, 2.28, 3.96, 7.32], unit: s}
collect:
  - {name: beam_q1, path: "channels[name=q1].peak_change", unit: in}
  - {name: chord_q2, path: "channels[name=q2].peak_change", unit: in}
  - {name: torsion_q3, path: "channels[name=q3].peak_change", unit: in}
  - {name: blade_flap_moment, path: "channels[name=blade1_root_flap_moment].peak_change", unit: lbf*in}
  - {name: tpp_lateral, path: "channels[name=tpp_lateral].peak_change", unit: deg}
  - {name: tpp_longitudinal, path: "channels[name=tpp_longitudinal].peak_change", unit: deg}
  - {name: chord_q2_time, path: "channels[name=q2].time_of_peak_change", unit: s}
  - {name: blade_flap_moment_time, path: "channels[name=blade1_root_flap_moment].time_of_peak_change", unit: s}
  - {name: hub_acc_z, path: "channels[name=hub_acc_z].peak_change", unit: in/s^2}
