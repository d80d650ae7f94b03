# expect: 14 checkpoint.file
# expect-text: does not exist
# a checkpoint in a directory that does not exist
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
checkpoint: {every: 0.5, file: nodir/x.ckpt}
