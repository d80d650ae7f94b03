# accepted: structures at T = 0 at 3.9 strain a step (the bound of 1/2 is for T > 0)
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0

shear: {protocol: steady, rate: 3.9}
integrator: {method: imex, step: 1}
run: {steps: 4}
fft: {planner: estimate}
structures: [{type: particles, positions: [[1, 2, 3]]}]
