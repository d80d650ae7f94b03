# A fluctuating scene with structures, remaps (inside steps: 0.047 is incommensurate
# with the step, so steps are split at them) and checkpoints every 10 steps, used to
# kill runs (SIGTERM, SIGKILL) and resume them (tests/trust/kill_resume.sh).
units: reduced
grid: {N: 16, dx: 1.0}
fluid: {viscosity: 1.0, density: 1.0}
temperature: 1.0
shear: {protocol: steady, rate: 0.047}
integrator: {method: imex, step: 0.5}
noise: {scheme: exp, seed: 9}
run: {steps: 400}
output: {every: 2.5, snapshot_every: 50}
checkpoint: {every: 5}
structures:
  - {type: dimers, count: 10, bond: {type: fene, K: 1.0, r0: 4.0}}
initial: {type: zero, thermal: true}
fft: {planner: estimate}
