# expect: 8 coupling.kernel_width
# expect-text: 3 spans 12 nodes, more than the grid's 8 in its smallest direction
units: reduced
grid: {N: [8, 16, 16], dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
coupling:
  kernel_width: 3
integrator: {method: imex, step: 0.1}
run: {duration: 1}
structures: [{type: particles, positions: [[1, 2, 3]], force: [1, 0, 0]}]
fft: {planner: estimate}
