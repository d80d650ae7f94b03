# expect: 7 noise.seed
# expect-text: 9223372036854775808 is out of range [0, 9223372036854775807]
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
noise: {seed: 9223372036854775808}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
fft: {planner: estimate}
