# A polymerized vesicle under oscillatory shear (paper §6.2, Table 6.4): an icosphere
# of level 2 (162 vertices) of diameter 50 nm in a 27^3 box (dx = 7.5 nm), strain
# amplitude 1/2 at omega = 1 / ns, water at 300 K. The bending energy of the paper
# (6.5) has no reference angle, so the sphere starts with bending forces and every
# bond at its rest length; the mesh relaxes to a shape where the stretching bonds
# balance the bending (docs/structures.md, "Prestress"). The run is one period; for
# `selm rheology` raise run.duration to 25.2 (four periods, ~20 s). At omega = 1 the
# viscous penetration depth sqrt(2 nu / omega) = 45 nm is below the box (202 nm): the
# shear at the vesicle lags the imposed one, and the fitted G', G'' (G'' < 0 here)
# are responses to the imposed strain, not moduli of the material (rheology warns).
name: vesicle
units: paper
grid: {N: 27, dx: 7.5}
fluid: {viscosity: 6.0221e5, density: 6.0221e2}
temperature: 300
shear: {protocol: oscillatory, amplitude: 0.5, omega: 1.0, start: sheared}
integrator: {method: imex, table: ARK324L2SA, step: 0.02}
noise: {scheme: exp, seed: 1}
run: {duration: 6.28}
output: {file: vesicle.h5, every: 0.04, snapshot_every: 1.56}
structures:
  - type: vesicle
    diameter: 50
    level: 2
    K_stretch: 2.2449e7
    K_bend: 8.9796e7
initial: {type: zero, thermal: true}
fft: {planner: estimate}
