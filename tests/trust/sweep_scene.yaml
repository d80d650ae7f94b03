# A small oscillatory sweep (overdamped Hookean dimers, three frequencies) with
# periodic checkpoints, killed and re-run by tests/trust/sweep_resume.sh.
units: reduced
regime: overdamped
grid: {N: 8, dx: 1}
fluid: {viscosity: 1}
temperature: 1
shear: {protocol: oscillatory, amplitude: 1, omega: 0.1}
integrator: {method: trapezoidal, step: 0.5}
noise: {seed: 5}
run: {duration: 4000}
output: {every: 2}
checkpoint: {every: 250}
structures:
  - {type: dimers, count: 16, seed: 3, bond: {type: harmonic, K: 1, rest: 0}}
fft: {planner: estimate}
sweep: {parameter: shear.omega, values: [0.05, 0.1, 0.2]}
