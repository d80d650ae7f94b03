# expect: 10 sweep.directory
# expect-text: /dev/null exists and is not a directory
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: imex, step: 0.1}
run: {duration: 1}
fft: {planner: estimate}
sweep: {parameter: run.duration, values: [0.5, 1], directory: /dev/null}
