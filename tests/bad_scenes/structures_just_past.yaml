# expect: 10 integrator.step
# expect-text: the strain per step, max |rate| * step = 0.51, exceeds 0.5 (past it the structures diffuse too slowly, by about 0.6% at 1/2, 1% at 1 and 2% at 4: the noise that moves them freezes the shear over a step); use step <= 0.980392
# inconsistent: structures at T > 0 just past their bound of 1/2 strain a step (fdt, the default)
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1

shear: {protocol: steady, rate: 0.51}
integrator: {method: imex, step: 1}
run: {steps: 4}
fft: {planner: estimate}
structures: [{type: particles, positions: [[1, 2, 3]]}]
