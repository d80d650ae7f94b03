# accepted: structures at T > 0 at their bound, 1/2 strain a step
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
noise: {scheme: exp}
shear: {protocol: steady, rate: 0.5}
integrator: {method: imex, step: 1}
run: {steps: 4}
fft: {planner: estimate}
structures: [{type: particles, positions: [[1, 2, 3]]}]
