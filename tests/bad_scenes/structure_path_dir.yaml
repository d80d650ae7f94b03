# expect: 14 structures[0].path
# expect-text: it is a directory
# a structure file that is a directory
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
structures: [{type: file, path: .}]
