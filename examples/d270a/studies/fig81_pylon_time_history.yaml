# Study: the time history of the D270A's pylon conversion-axis vibration during blade feathering, report
# Figure 81 (IV.A.5.a, l. 3029): "A time history of the pylon response during blade feathering is shown in
# Figure 81. The flight condition follows the procedure discussed earlier; airspeed 175 knots, flapping freedom
# locked out." The plot is lost (caption only) and its feathering time is not given; the text around it: the
# peak wing tip deflection "is +-1.6 inches" (l. 3035) and the largest response "at a frequency of approximately
# two cycles per second, the wing beam bending natural frequency" (l. 3500, the crew station's). Baseline: the
# 1-s feathering at 175 kt, flapping locked (../featherstop_feather_1s.yaml); cases: that feathering (Figure 51's
# fast stop, the rate the l. 3035 deflection is compared at) and the 3-s one (eq. 225's 3.13 s, the report's
# recommended 3-5 s, l. 3033), each run to 5 s after the stop so that the conversion axis rings down at the
# coupled wing beam mode. The histories are each case's time_history.csv (conversion_axis_x / _z and their
# accelerations, wing_tip_z). Checked by the CTest test example.d270a_fig81 (tests/study_fig81.py, which also
# runs ../stability_locked.yaml at 0 rpm and 175 kt for the stopped rotor's wing beam mode); results in
# docs/VALIDATION.md (Feather-stop analysis, Examples against the report). About 0.5 s of CPU.
# Run: featherfold study examples/d270a/studies/fig81_pylon_time_history.yaml --out out/d270a-fig81
title: D270A pylon conversion-axis vibration during feathering at 175 kt, flapping locked (Figure 81)
baseline: ../featherstop_feather_1s.yaml
command: featherstop
cases:
  - name: t1s
    overrides: {featherstop.run.end_time: 6.2}
  - name: t3s
    overrides: {featherstop.controls.collective.t2: 3.2, featherstop.run.end_time: 8.2}
collect:
  - {name: ca_z, path: "channels[name=conversion_axis_z].peak_change", unit: in}
  - {name: ca_x, path: "channels[name=conversion_axis_x].peak_change", unit: in}
  - {name: ca_acc_z, path: "channels[name=conversion_axis_acc_z].peak_abs", unit: in/s^2}
  - {name: ca_acc_z_time, path: "channels[name=conversion_axis_acc_z].time_of_peak", unit: s}
  - {name: ca_acc_x, path: "channels[name=conversion_axis_acc_x].peak_abs", unit: in/s^2}
  - {name: tip_z_change, path: "channels[name=wing_tip_z].peak_change", unit: in}
  - {name: final_rotor_speed, path: "channels[name=rotor_speed].final", unit: rad/s}
