# expect: 10 structures[0]
# expect-text: particle 0 starts at (1e+300, 2, 3), more than 1e6 box lengths from the box
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: imex, step: 0.1}
run: {duration: 1}
fft: {planner: estimate}
structures: [{type: particles, positions: [[1.0e300, 2, 3]]}]
