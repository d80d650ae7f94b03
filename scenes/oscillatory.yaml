# Oscillatory Lees-Edwards flow: strain 0.5 sin(w t) with w = 0.5 / ns (the
# paper's strain amplitude 1/2, so the lattice never remaps). The viscous
# penetration depth sqrt(2 nu / w) = 63 nm is below the box (360 nm): the imposed
# shear does not reach the middle of the box, which the time-dependent background
# term -rho rate'(t) z e_x captures (DESIGN.md §2).
name: oscillatory
units: paper
grid:
  N: [32, 4, 32]
  dx: 11.25
fluid:
  viscosity: 6.0221e5
  density: 6.0221e2
shear:
  protocol: oscillatory
  amplitude: 0.5
  omega: 0.5
  start: sheared
integrator:
  method: imex
  table: ARK436L2SA
  rtol: 1.0e-6
  atol: 1.0e-6            # nm/ns; the wall speed is 0.5 w L = 90 nm/ns
run:
  duration: 50
output:
  file: oscillatory.h5
  every: 0.1
  snapshot_every: 1.0
fft:
  planner: estimate
