# Equilibrium thermal fluctuations of water at 300 K under steady shear.
# The fluid starts from an equilibrium sample (initial.thermal) on top of the
# linear shear profile (start: sheared), so w' fluctuates about zero; the mean
# of timeseries/kinetic_energy stays at (k_B T / 2) sum_k tr P_k, about k_B T
# per node (1.02e10 amu nm^2 ns^-2 here). The strain passes 1/2 and 3/2, so the
# lattice is remapped twice; the noise layer restores the variance each
# re-projection removes. With the fdt scheme the equilibrium covariance is exact
# at any step: here a_max h is about 1 (the slowest mode: a h = 0.012).
#
# Checkpoints go to thermal.h5.ckpt every nanosecond and at the end. Continue an
# interrupted run (or, after raising run.duration, extend a finished one) with
#   selm run scenes/thermal.yaml -o thermal-continued.h5 --resume thermal.h5.ckpt
name: thermal
units: paper                # amu, nm, ns, K
grid:
  N: 16
  dx: 11.25                 # nm; the box is 180 nm
fluid:
  viscosity: 6.0221e5       # amu / (nm ns) = 1 mPa s
  density: 6.0221e2         # amu / nm^3 = 1000 kg/m^3
temperature: 300            # K; C0 = k_B T / (rho dx^3) = 2.91 nm^2/ns^2
shear:
  protocol: steady
  rate: 0.5                 # 1/ns
  start: sheared
integrator:
  method: imex
  table: ARK324L2SA
  step: 0.01                # ns, fixed (thermal noise needs a fixed step)
noise:
  scheme: fdt
  seed: 2024
run:
  duration: 4               # ns: 400 steps, about five relaxation times of the slowest mode
output:
  file: thermal.h5
  every: 0.01               # a row every step
  snapshot_every: 1.0
initial:
  type: zero
  thermal: true             # start from an equilibrium sample
checkpoint:
  every: 1.0                # ns; file: thermal.h5.ckpt (the default <output>.ckpt)
fft:
  planner: estimate
