# Bonds breaking one after another between rows and checkpoints (overdamped, sheared,
# thermal), killed and resumed by tests/trust/kill_resume.sh: the events must come
# out identical to the uninterrupted run's, none lost at a checkpoint.
units: reduced
regime: overdamped
grid: {N: 16, dx: 1}
fluid: {viscosity: 1}
temperature: 1
shear: {protocol: steady, rate: 0.1}
integrator: {method: trapezoidal, step: 0.02}
noise: {seed: 4}
run: {duration: 50}
output: {every: 5}
checkpoint: {every: 0.3}
structures:
  - {type: file, path: breaks.yaml}
fft: {planner: estimate}
