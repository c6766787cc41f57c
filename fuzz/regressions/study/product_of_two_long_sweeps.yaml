# Two sweeps whose product (400 x 400 = 160000 cases) exceeds study::kMaxStudyCases: an error at the first sweep.
# Sweeps of 100000 values each (the largest `count`) expanded to 1e10 cases without end before the limit.
baseline: folding.yaml
command: flutter
sweeps:
  - {key: folding.wing.sections.gj, name: gj, scale: {from: 1, to: 2, count: 400}}
  - {key: flutter.density, name: rho, set: {from: 1e-7, to: 2e-7, count: 400}}
