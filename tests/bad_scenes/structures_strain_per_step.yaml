# expect: 19 integrator.step
# expect-text: the strain per step, max |rate| * step = 0.8, exceeds 0.25 (past it the structures' thermal motion is too slow: a step is taken on its remap branch, up to a lattice strain of 1/2 + the strain per step); use step <= 0.003125
# inconsistent: structures at T > 0 and a strain of 0.8 a step (exp allows 4 for the fluid alone)
name: bad
units: paper
grid:
  N: 8
  dx: 11.25
fluid:
  viscosity: 6.0221e5
  density: 6.0221e2
temperature: 300
noise: {scheme: exp}
shear:
  protocol: steady
  rate: 80
integrator:
  method: imex
  step: 0.01
run:
  duration: 0.1
fft:
  planner: estimate
structures: [{type: particles, positions: [[10, 20, 30]]}]
