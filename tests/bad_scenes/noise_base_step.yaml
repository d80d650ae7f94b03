# expect: 22 noise.base_step
# expect-text: whole multiple of base_step
# inconsistent: the step is not a multiple of the Brownian path's base step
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
  step: 0.01
noise:
  scheme: fdt
  base_step: 0.003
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
