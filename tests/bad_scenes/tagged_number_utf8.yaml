# expect: 5 grid.dx
# expect-text: without a tag, not !!str
# a number tagged as a string, after multi-byte UTF-8 (é, §: marks count characters)
name: bad
grid: {N: 8, dx: !!str 1}
units: reduced
fluid: {viscosity: 1, density: 1}
temperature: 0
shear: {protocol: steady, rate: 0.1}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
output: {every: 0.5}
fft: {planner: estimate}
