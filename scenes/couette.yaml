# Lees-Edwards start-up Couette flow: water at rest at t = 0 (in the frame of its
# mean velocity) while the periodic images move at V = rate L; the profile
# relaxes to linear shear with the series of DESIGN.md §11 (the tests check it
# to O(dx^2)). y carries no structure, so N2 = 4 suffices.
name: couette
units: paper
grid:
  N: [32, 4, 32]
  dx: 11.25
fluid:
  viscosity: 6.0221e5
  density: 6.0221e2
shear:
  protocol: steady
  rate: 0.1
  start: rest
integrator:
  method: imex
  table: ARK436L2SA
  rtol: 1.0e-8
  atol: 1.0e-10
run:
  duration: 20
output:
  file: couette.h5
  every: 0.1
  snapshot_every: 2.0
fft:
  planner: estimate
