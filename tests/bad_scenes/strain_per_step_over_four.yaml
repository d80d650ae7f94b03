# expect: 18 integrator.step
# expect-text: the strain per step, max |rate| * step = 4.4, exceeds 4 (more than four remaps in a step); use step <= 0.00909091
# inconsistent: a fixed step at a strain of 4.4 a step (more than four remaps inside a step)
name: bad
units: paper
grid:
  N: 8
  dx: 11.25
fluid:
  viscosity: 6.0221e5
  density: 6.0221e2
temperature: 300
shear:
  protocol: steady
  rate: 440
integrator:
  method: imex
  step: 0.01
run:
  duration: 0.1
fft:
  planner: estimate
