# Every structure kind in one short fluctuating, sheared run (the valgrind check in
# .ci/run): tracers with a force, FENE and Hookean dimers, a vesicle, a gel (closed,
# with links that wrap around the box) and a structure file; a remap, checkpoints
# and snapshots.
units: paper
grid: {N: 12, dx: 11.25}
fluid: {viscosity: 6.0221e5, density: 6.0221e2}
temperature: 300
shear: {protocol: steady, rate: 0.5}
integrator: {method: imex, step: 0.2}
noise: {scheme: exp, seed: 3}
run: {steps: 8}
output: {every: 0.4, snapshot_every: 0.8}
checkpoint: {every: 0.8}
structures:
  - {type: particles, positions: [[10, 20, 30], [60, 60, 130]], force: [1.0e3, 0, 0]}
  - {type: dimers, count: 3, bond: {type: fene, K: 8.9796e3, r0: 60}}
  - {type: dimers, count: 2, bond: {type: harmonic, K: 8.9796e3, rest: 10}}
  - {type: vesicle, diameter: 40, level: 1, K_stretch: 2.2449e5, K_bend: 8.9796e5}
  - type: gel
    chains: 10
    links_per_site: 2
    closure: {tolerance: 1.5}
    chain: {K: 2.9932e3, rest: 30, bend: 2.9932e5}
    link: {K: 2.9932e3, rest: 30, sigma: 5}
    angle: {K: 2.9932e5, theta0: 70}
  - {type: file, path: ../data/triangle.yaml}
initial: {type: zero, thermal: true}
fft: {planner: estimate}
