# An adaptive run (ARKStep IMEX, error-controlled steps) with structures, shear and
# remaps, checkpointed every 5 time units, killed (SIGTERM, SIGKILL) and resumed by
# tests/trust/kill_resume.sh: the integrator restarts from the checkpoint with its
# step-size controller's state, so the continuation is bit for bit the uninterrupted
# run (integrators/controller.h).
units: reduced
grid: {N: 16, dx: 1.0}
fluid: {viscosity: 1.0, density: 1.0}
temperature: 0
shear: {protocol: steady, rate: 0.05}
integrator: {method: imex, rtol: 1.0e-9, atol: 1.0e-12}
run: {duration: 200}
output: {every: 2.5, snapshot_every: 50}
checkpoint: {every: 5}
structures:
  - {type: dimers, count: 40, bond: {type: fene, K: 5.0, r0: 4.0}}
initial:
  type: modes
  modes:
    - {m: [1, 0, 1], amplitude: [0.05, 0.0, -0.05]}
fft: {planner: estimate}
