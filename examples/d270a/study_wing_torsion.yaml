# Study: wing torsional stiffness of the D270A (folding.yaml), report IV.B.3 (l. 3209-3211): "The divergence
# speed varied proportionally to the square root of the wing torsional stiffness ... The flutter velocity was
# not sensitive to nominal variation in the wing stiffness properties." The wing GJ column of aircraft.yaml
# (one table, aliased into airframe and folding) is scaled; each case runs `featherfold flutter` at fold 0
# (divergence, the first instability there) and 60 deg (the report's flutter case, Figures 79-80: the deck's
# p-k flutter near 923 kt, blade beam bending). Checked by
# the CTest test example.gj_square_root_law (tests/study_gj_law.cmake); results in docs/VALIDATION.md, Studies.
# Run: featherfold study examples/d270a/study_wing_torsion.yaml --out out/d270a-gj
title: D270A folding structure, wing torsional stiffness (report IV.B.3)
baseline: folding.yaml
command: flutter
overrides:
  folding.fold_angles_deg: [0, 60]
sweeps:
  - {key: folding.wing.sections.gj, name: gj, scale: [0.5, 1, 2, 4]}
collect:
  - {name: divergence_0, path: "fold_angles[fold_angle_deg=0].divergence.velocity", unit: in/s}
  - {name: divergence_60, path: "fold_angles[fold_angle_deg=60].divergence.velocity", unit: in/s}
  - {name: pk_flutter_60, path: "fold_angles[fold_angle_deg=60].pk.flutter.velocity", unit: in/s}
  - {name: pk_flutter_60_mode, path: "fold_angles[fold_angle_deg=60].pk.flutter.name"}
  - {name: k_flutter_60, path: "fold_angles[fold_angle_deg=60].k.flutter.velocity", unit: in/s}
