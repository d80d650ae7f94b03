# expect: 15 sweep.parameter
# expect-text: is not in the scene
# a sweep over a key the scene does not set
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
  parameter: shear.omega  # <--
  values: [0.1, 0.2]
