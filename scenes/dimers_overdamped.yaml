# The dimers scene in the overdamped regime (DESIGN.md §6, paper §4.2): the fluid
# relaxes instantly, so there is no fluid state and the step is limited only by the
# bonds' own relaxation time, zeta/(2K) = 6 pi mu a/(2K) = 8.9 us with the kernel's
# radius a = 1.2522 dx: the step is a fiftieth of it, and the run 11 relaxation
# times (dimers.yaml, which resolves the fluid's inertia, covers 20 ns).
name: dimers_overdamped
units: paper
regime: overdamped
grid: {N: 16, dx: 11.25}
fluid: {viscosity: 6.0221e5}
temperature: 300
shear: {protocol: steady, rate: 0.05}
integrator: {method: trapezoidal, step: 200}
noise: {seed: 1}
run: {duration: 100000}
output: {file: dimers_overdamped.h5, every: 1000}
checkpoint: {every: 50000}
structures:
  - type: dimers
    count: 20
    seed: 2
    bond: {type: fene, K: 8.9796e3, r0: 200}
fft: {planner: estimate}
