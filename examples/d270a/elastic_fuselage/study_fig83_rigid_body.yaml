# Study: the crew-station vibration of Figure 83 (report IV.A.5.b, l. 3033-3037, 3500: "+-0.65 g" at "approximately two
# cycles per second, the wing beam bending natural frequency") with the free-free aircraft's rigid-body plunge and
# pitch in the airframe basis, beside the elastic modes. The report's feather-stop model had the first four elastic
# modes only (l. 3027; its gust analysis of IV.A.6.b kept the rigid-body plunge and neglected the pitching, l. 3055);
# study_fig83_crew_station.yaml here is that model. Baseline: the D270A's 1-s feathering at 175 kt, flapping locked
# (../featherstop_feather_1s.yaml), on the reconstructed elastic fuselage (aircraft.yaml here, Figure II-4 lost),
# run to 4 s after the collective stops as study_fig83_crew_station.yaml; `rigid_body_modes` keeps the plunge (a
# uniform translation: its generalized mass the half aircraft's without the blades, which are the simulation's own)
# and the pitch about the cg (a largest translation of 1), zero stiffness, and with them the deck's horizontal tail (250 ft^2,
# downwash 0.49) on the modes: plunge damped by the wing strips' and the tail's lift, pitch held by the tail. The
# start is balanced (the steady loads on the rigid-body modes: weight and trim). Cases: plunge and pitch, 1 s and 5 s;
# plunge alone (the report's gust assumption), 1 s. Results in docs/VALIDATION.md (Elastic fuselage, rigid-body modes).
# Run: featherfold study examples/d270a/elastic_fuselage/study_fig83_rigid_body.yaml --out out/d270a-fig83-rigid
title: D270A with an elastic fuselage and rigid-body plunge and pitch, crew station during feathering in 1 s and 5 s at 175 kt (Figure 83)
baseline: ../featherstop_feather_1s.yaml   # relative to this folder; the aircraft key below, to the baseline's
command: featherstop
overrides:
  aircraft: elastic_fuselage/aircraft.yaml
  featherstop.wing_pylon.rigid_body_modes: [plunge, pitch]
  featherstop.wing_pylon.response_points:
    - {name: wing_tip, on: wing, span: 387.36}
    - {name: crew, on: crew_station}
    - {name: cg, on: fuselage_cg}
cases:
  - name: feather_1s
    overrides: {featherstop.run.end_time: 5.2}
  - name: feather_5s
    overrides: {featherstop.controls.collective.t2: 5.2, featherstop.run.end_time: 9.2}
  - name: feather_1s_plunge
    overrides: {featherstop.run.end_time: 5.2, featherstop.wing_pylon.rigid_body_modes: [plunge]}
collect:
  - {name: crew_acc_z, path: "channels[name=crew_acc_z].peak_abs", unit: in/s^2}
  - {name: crew_acc_z_time, path: "channels[name=crew_acc_z].time_of_peak", unit: s}
  - {name: crew_acc_x, path: "channels[name=crew_acc_x].peak_abs", unit: in/s^2}
  - {name: cg_acc_z, path: "channels[name=cg_acc_z].peak_abs", unit: in/s^2}
  - {name: ca_acc_z, path: "channels[name=conversion_axis_acc_z].peak_abs", unit: in/s^2}
  - {name: tip_z, path: "channels[name=wing_tip_z].peak_abs", unit: in}
  - {name: plunge, path: "channels[name=q1].peak_abs", unit: in}   # the plunge coordinate (a unit translation)
  - {name: final_rotor_speed, path: "channels[name=rotor_speed].final", unit: rad/s}
