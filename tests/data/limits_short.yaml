# A short variant of examples/d270a/limits_feathering.yaml for the test jobs.limits (--jobs 1 and 2 write the same
# bytes): the same model (featherstop_feather_1s.yaml), three rotor speeds so that one thread of two runs two of
# them, a 5-chord gust and short settling and ringing, two search steps per limit. Its numbers are not the report's.
units: in-lbf-s
title: D270A feathering limits, short (the --jobs test)
limits:
  featherstop_case: ../../examples/d270a/featherstop_feather_1s.yaml
  hover_rpm: 314
  rpm_percent: [0, 40, 80]
  load_station_radius: 26.75
  amplitude: 600
  gust_chords: 5
  settle_time: 0.1
  ring_time: 0.2
  aircraft: {weight: 66000}
  load_factor: 2
  push_over: true
  sharp_edged: true
  limit_iterations: 2
  allowable: {values: 2.2e6}
  maneuver_allowable: {rpm_percent: [0, 20, 40, 80], values: [2.2e6, 7.62e5, 4.06e5, 4.06e5]}
