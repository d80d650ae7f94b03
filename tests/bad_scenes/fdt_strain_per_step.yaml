# expect: 18 integrator.step
# expect-text: the strain per step, max |rate| * step = 2, exceeds 1 (past it noise.scheme fdt does not keep the equilibrium covariance under shear; noise.scheme exp allows 4); use step <= 0.005
# inconsistent: fdt (the default scheme) at a strain of 2 a step (exp allows up to 4)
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
  rate: 200
integrator:
  method: imex
  step: 0.01
run:
  duration: 0.1
fft:
  planner: estimate
