# expect: 19 integrator.step
# expect-text: the strain per step, max |rate| * step = 0.8, exceeds 0.5 (past it the structures diffuse too slowly, by about 0.6% at 1/2, 1% at 1 and 2% at 4: the noise that moves them freezes the shear over a step); use step <= 0.00625
# inconsistent: structures at T > 0 and a strain of 0.8 a step (the fluid alone is allowed 4)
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
