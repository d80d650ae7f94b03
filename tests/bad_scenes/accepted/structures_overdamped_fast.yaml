# accepted: overdamped structures at T > 0, 3.9 strain a step (the bound is for the fluctuating regime)
units: reduced
regime: overdamped
grid: {N: 8, dx: 1}
fluid: {viscosity: 1}
temperature: 1
shear: {protocol: steady, rate: 3.9}
integrator: {method: em, step: 1}
run: {steps: 4}
fft: {planner: estimate}
structures: [{type: particles, positions: [[1, 2, 3]]}]
