# expect: 14 checkpoint.file
# expect-text: would also be the output file
# the checkpoint written over the output (-o out.h5)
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
checkpoint: {every: 0.5, file: out.h5}
