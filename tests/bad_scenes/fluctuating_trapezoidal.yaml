# expect: 9 integrator.method
# expect-text: em and trapezoidal are for regime: overdamp
name: bad
units: paper
grid: {N: 8, dx: 11.25}
fluid: {viscosity: 6.0221e5, density: 602.21}
temperature: 300
shear: {protocol: steady, rate: 0.05}
integrator: {method: trapezoidal, step: 100}
noise: {scheme: exp, seed: 1}
run: {duration: 1000}
output: {every: 500}
structures:
  - type: dimers
    count: 2
    seed: 2
    bond: {type: harmonic, K: 8.9796e3}
fft: {planner: estimate}
