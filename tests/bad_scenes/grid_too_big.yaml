# expect: 5 grid.N
# expect-text: grid needs more than
# a grid no machine here can hold
name: bad
grid: {N: 4096, dx: 1}
units: reduced
fluid: {viscosity: 1, density: 1}
temperature: 0
shear: {protocol: steady, rate: 0.1}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
output: {every: 0.5}
fft: {planner: estimate}
