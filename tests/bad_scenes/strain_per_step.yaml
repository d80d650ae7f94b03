# expect: 8 integrator.step
# expect-text: the strain per step, max |rate| * step = 1e+08, exceeds 4
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
shear: {protocol: steady, rate: 1.0e9}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
fft: {planner: estimate}
