# Kelvin shearing waves through Lees-Edwards remaps.
# Steady shear at 0.5 / ns turns the lab wavevector of each Fourier mode,
# (k1, k2, k3 - s k1), so its decay rate changes in time; the strain passes
# 1/2, 3/2, ... and the lattice is remapped five times. The fluid starts in
# linear shear (start: sheared), so only the waves evolve.
name: kelvin
units: paper
grid:
  N: 32
  dx: 11.25
fluid:
  viscosity: 6.0221e5
  density: 6.0221e2
shear:
  protocol: steady
  rate: 0.5
  start: sheared
integrator:
  method: imex
  table: ARK548L2SA
  rtol: 1.0e-8
  atol: 1.0e-12
run:
  duration: 10
output:
  file: kelvin.h5
  every: 0.05
  snapshot_every: 1.0
initial:
  type: modes
  modes:
    - m: [1, 0, 1]
      amplitude: [0.1, 0.0, -0.1]     # nm/ns, divergence-free at s = 0
    - m: [2, 1, -1]
      amplitude: [0.0, 0.05, 0.05]
      phase: 0.5
fft:
  planner: estimate
