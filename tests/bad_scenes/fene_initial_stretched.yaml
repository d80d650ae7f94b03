# expect: 14 structures[0]
# expect-text: FENE bond (0, 1) at r = 1 >= r0 = 0.5
# a FENE bond stretched past r0 from the start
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
structures: [{type: file, path: files/stretched_fene.yaml}]
