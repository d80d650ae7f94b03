# expect: 21 integrator.max_order
# expect-text: out of range [1, 5]
# out of range: max_order 6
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
  method: cvode
  rtol: 1.0e-6
  atol: 1.0e-8
  max_order: 6  # <--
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
