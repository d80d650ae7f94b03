# expect: 26 initial.modes
# expect-text: the initial fluid velocity's kinetic energy is inf: not finite
# inconsistent: a mode whose energy overflows a double (amplitude 1e200)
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
  type: modes
  modes:
    - m: [1, 0, 0]
      amplitude: [0.0, 1.0e200, 0.0]
fft:
  planner: estimate
