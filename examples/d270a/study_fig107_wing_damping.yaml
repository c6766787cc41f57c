# Study: wing structural damping of the D270A during feathering, report Figure 107 (IV.B.5.b, l. 3247): "The
# wing structural damping was assumed to be one percent of critical throughout the dynamic analysis. An
# increase in structural damping ... was investigated to determine if that could be used to reduce dynamic
# response. The results, shown in Figure 107 indicate that a reasonable increase in damping is ineffective."
# Figure 107's curves are lost (caption only). Baseline: the 1-s feathering at 175 kt
# (featherstop_feather_1s.yaml, whose wing-pylon modes assume 2 %); the damping ratio of the four wing-pylon
# modes set to 1 % (the report's), 2 % and 4 %; collected: the peak vibration of the conversion axis and the
# wing tip. Checked by the CTest test example.d270a_fig107 (tests/study_fig107.cmake).
# Run: featherfold study examples/d270a/study_fig107_wing_damping.yaml --out out/d270a-fig107
title: D270A feathering in 1 s at 175 kt, wing structural damping (Figure 107)
baseline: featherstop_feather_1s.yaml
command: featherstop
sweeps:
  - {key: featherstop.wing_pylon.damping_ratio, name: wing_damping, set: [0.01, 0.02, 0.04]}
collect:
  - {name: ca_acc_z, path: "channels[name=conversion_axis_acc_z].peak_abs", unit: in/s^2}
  - {name: ca_acc_z_time, path: "channels[name=conversion_axis_acc_z].time_of_peak", unit: s}
  - {name: ca_acc_x, path: "channels[name=conversion_axis_acc_x].peak_abs", unit: in/s^2}
  - {name: tip_acc_z, path: "channels[name=wing_tip_acc_z].peak_abs", unit: in/s^2}
  - {name: tip_z, path: "channels[name=wing_tip_z].peak_abs", unit: in}
  - {name: hub_moment_Y, path: "channels[name=hub_moment_Y].peak_abs", unit: lbf*in}
  - {name: rotor_thrust, path: "channels[name=rotor_thrust].peak_abs", unit: lbf}
