# expect: 14 structures[0]
# expect-text: is not below half the box
# a FENE r0 beyond half the box (minimum images would be ambiguous)
name: bad
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
shear: {protocol: steady, rate: 0.1}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
output: {every: 0.5}
fft: {planner: estimate}
structures: [{type: dimers, count: 2, bond: {type: fene, K: 1, r0: 4.5}}]
