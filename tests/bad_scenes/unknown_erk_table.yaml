# expect: 19 integrator.table
# expect-text: is not an ARKODE ERK table
# build time: unknown ARKODE ERK table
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
  method: erk
  table: RUNGE_KUTTA_99  # <--
  step: 0.001
run:
  duration: 0.01
output:
  every: 0.002
initial:
  type: modes
  modes:
    - m: [1, 0, 2]
      amplitude: [0.0, 1.0, 0.0]
fft:
  planner: estimate
