# expect: 12 temperature
# expect-text: needs a fixed integrator.step
# inconsistent: thermal noise with adaptive steps
name: bad
units: paper
grid:
  N: 8
  dx: 11.25
fluid:
  viscosity: 6.0221e5
  density: 6.0221e2
temperature: 300  # <--
shear:
  protocol: steady
  rate: 0.1
  start: rest
integrator:
  method: imex
  rtol: 1.0e-6
  atol: 1.0e-9
run:
  duration: 0.1
output:
  every: 0.02
initial:
  type: modes
  modes:
    - m: [1, 0, 2]
      amplitude: [0.0, 1.0, 0.0]
fft:
  planner: estimate
