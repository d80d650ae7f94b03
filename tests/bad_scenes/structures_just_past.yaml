# expect: 10 integrator.step
# expect-text: the strain per step, max |rate| * step = 0.26, exceeds 0.25 (past it the structures' thermal motion is too slow: a step is taken on its remap branch, up to a lattice strain of 1/2 + the strain per step); use step <= 0.961538
# inconsistent: structures at T > 0 just past their bound of 1/4 strain a step (fdt, the default)
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1

shear: {protocol: steady, rate: 0.26}
integrator: {method: imex, step: 1}
run: {steps: 4}
fft: {planner: estimate}
structures: [{type: particles, positions: [[1, 2, 3]]}]
