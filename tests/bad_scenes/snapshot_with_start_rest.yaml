# expect: 25 initial.type
# expect-text: subtracted twice
# inconsistent: a snapshot holds w' already; start: rest would subtract U again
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
  every: 0.02
initial:
  type: snapshot
  file: earlier.h5
fft:
  planner: estimate
