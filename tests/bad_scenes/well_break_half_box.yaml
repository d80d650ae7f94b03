# expect: 12 structures[0]
# expect-text: a gaussian_well's break length r0 + break sigma = 4.5 is not below half the box (4)
# a well that would break only past half the box (another image takes it before)
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: imex, step: 0.1}
run: {duration: 1}
output: {every: 0.5}
fft: {planner: estimate}
structures: [{type: file, path: files/far_breaking_well.yaml}]
