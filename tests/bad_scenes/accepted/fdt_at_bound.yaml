# accepted: fdt at T > 0 at its bound, 1 strain a step
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
noise: {scheme: fdt}
shear: {protocol: steady, rate: 1}
integrator: {method: imex, step: 1}
run: {steps: 4}
fft: {planner: estimate}

