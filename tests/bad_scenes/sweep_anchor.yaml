# expect: 14 sweep.parameter
# expect-text: carries an anchor
# a swept value with an anchor (the points rewrite its bytes)
name: bad
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: &mu 1, density: 1}
temperature: 0
shear: {protocol: steady, rate: 0.1}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
output: {every: 0.5}
fft: {planner: estimate}
sweep: {parameter: fluid.viscosity, values: [1, 2]}
