# The demo scene: start-up of Lees-Edwards shear in water with a shearing wave.
# A 32^3 box (360 nm) of water, at rest at t = 0 (in the frame of its mean
# velocity), is sheared at 0.1 / ns; the fluid picks up the Couette profile over
# a few viscous times (L^2 / (4 pi^2 nu) = 3.3 ns) while a superposed Fourier
# mode is sheared into a Kelvin wave and decays. The strain passes 1/2 at
# t = 5 ns: one remap.
name: demo
units: paper              # amu, nm, ns, K
grid:
  N: 32
  dx: 11.25               # nm
fluid:
  viscosity: 6.0221e5     # amu / (nm ns): water
  density: 6.0221e2       # amu / nm^3
temperature: 0
shear:
  protocol: steady
  rate: 0.1               # 1/ns
  start: rest             # w' = -U at t = 0
integrator:
  method: imex
  table: ARK436L2SA
  rtol: 1.0e-6
  atol: 1.0e-8            # nm/ns
run:
  duration: 10            # ns
output:
  file: demo.h5
  every: 0.1
  snapshot_every: 1.0
initial:
  type: modes
  modes:
    - m: [1, 0, 2]
      amplitude: [0.0, 1.0, 0.0]    # nm/ns, along y: divergence-free
      phase: 0.0
fft:
  planner: estimate
