units: in-lbf-s
aircraft: aircraft.yaml
overrides: {[a]: 1}
blade_modes: {mode_count: 3}
