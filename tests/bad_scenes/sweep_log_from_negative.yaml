# expect: 16 sweep.from
# expect-text: must be positive
# a log range from a negative value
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
  from: -0.1  # <--
  to: 1
  points: 3
