# expect: 26 initial.file
# expect-text: cannot read
# initial snapshot file that does not exist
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
  start: sheared
integrator:
  method: imex
  step: 0.01
run:
  duration: 0.1
output:
  every: 0.02
initial:
  type: snapshot
  file: no-such-snapshot.h5  # <-- relative to this file's directory
fft:
  planner: estimate
