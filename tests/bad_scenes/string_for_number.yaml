# expect: 8 grid.dx
# expect-text: is not a number
# wrong type: string where a number is expected
name: bad
units: paper
grid:
  N: 8
  dx: eleven  # <--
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
  every: 0.02
initial:
  type: modes
  modes:
    - m: [1, 0, 2]
      amplitude: [0.0, 1.0, 0.0]
fft:
  planner: estimate
