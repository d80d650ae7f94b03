# expect: 23 output.every
# expect-text: is longer than the run
# inconsistent: output.every longer than the run
name: bad
units: paper
grid:
  N: 8
  dx: 11.25
fluid:
  viscosity: 6.0221e5
  density: 6.0221e2
temperature: 0
shear:
  protocol: steady
  rate: 0.1
  start: rest
integrator:
  method: imex
  step: 0.01
run:
  duration: 0.1
output:
  every: 0.2  # <--
initial:
  type: modes
  modes:
    - m: [1, 0, 2]
      amplitude: [0.0, 1.0, 0.0]
fft:
  planner: estimate
