# expect: 16 sweep.values
# expect-text: a list (values) and a range (from, to, points, spacing) exclude each other
# a list and a range at once
units: reduced
regime: overdamped
grid: {N: 8, dx: 1}
fluid: {viscosity: 1}
temperature: 1
shear: {protocol: steady, rate: 0.1}
integrator: {method: em, step: 0.5}
run: {duration: 10}
structures:
  - {type: dimers, count: 2, bond: {type: harmonic, K: 1, rest: 0}}
sweep:
  parameter: shear.rate
  values: [0.1, 0.2]  # <--
  from: 0.1
