# accepted: fdt at T > 0 at 3.9 strain a step (under 4: its steps are split at the remaps)
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
noise: {scheme: fdt}
shear: {protocol: steady, rate: 3.9}
integrator: {method: imex, step: 1}
run: {steps: 4}
fft: {planner: estimate}

