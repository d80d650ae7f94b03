# kill_adaptive.yaml's check with ERKStep (Dormand-Prince, first same as last):
# oscillatory shear through remaps, FENE dimers, rows closer than the natural step
# (every 0.1), checkpoints every 2, killed (SIGTERM, SIGKILL) and resumed by
# tests/trust/kill_resume.sh: the continuation is the uninterrupted run bit for bit.
units: reduced
grid: {N: 12, dx: 1.0}
fluid: {viscosity: 0.5, density: 1.0}
shear: {protocol: oscillatory, amplitude: 2.3, omega: 0.7}
integrator: {method: erk, table: DORMAND_PRINCE_7_4_5, rtol: 1.0e-7, atol: 1.0e-10}
run: {duration: 200}
output: {every: 0.1}
checkpoint: {every: 2}
structures:
  - {type: dimers, count: 8, bond: {type: fene, K: 1.0, r0: 4.0}}
initial: {type: zero}
fft: {planner: estimate}
