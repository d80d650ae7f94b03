# expect: 4 grid
# expect-text: is required
# missing required section grid
name: bad  # <-- errors about the root point at its first key
units: paper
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
