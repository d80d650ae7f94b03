# expect: 19 integrator.step
# expect-text: is unstable at this step
# build time: explicit ERK fixed step beyond the stability limit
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
  step: 0.05  # <-- a_max*h = 5.1, the limit is 3.66
run:
  duration: 0.1
output:
  every: 0.05
initial:
  type: modes
  modes:
    - m: [1, 0, 2]
      amplitude: [0.0, 1.0, 0.0]
fft:
  planner: estimate
