# Found by fuzz_study: a collect selector that is neither an index nor field=value passed study::check_path and
# threw std::invalid_argument from study::find_in_summary when the table was collected (after every case ran).
baseline: folding.yaml
command: flutter
sweeps:
  - {key: folding.wing.sections.gj, name: gj, scale: [0.5, 1]}
collect:
  - {name: divergence_0, path: "fold_angles[fold_angle_deg00].divergence.velocity", unit: in/s}
