# expect: 5 regime
# expect-text: the overdamped regime moves structur
name: bad
units: paper
regime: overdamped
grid: {N: 8, dx: 11.25}
fluid: {viscosity: 6.0221e5}
temperature: 300
shear: {protocol: steady, rate: 0.05}
integrator: {method: em, step: 100}
noise: {seed: 1}
run: {duration: 1000}
output: {every: 500}
fft: {planner: estimate}
