units: in-lbf-s
aircraft: aircraft.yaml
blade_modes: {mode_count: 3, [q]: 2}
? [zz]
: 1
