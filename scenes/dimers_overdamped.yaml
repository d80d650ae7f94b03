# FENE dimers in the overdamped regime (DESIGN.md §6, paper §4.2): the fluid relaxes
# instantly, so there is no fluid state and the step is limited only by the bonds'
# own relaxation, lambda ~ zeta/(4K) = 6 pi mu a/(4K) = 4.5 us with the kernel's radius
# a = 1.2522 dx: the step is 1/90 of it, the run about 200 lambda, long enough for
# `selm rheology` to fit eta_p and Psi_1 (about 10 s). At h = 200 (1/20) a Brownian
# step took a FENE bond past r0 within 1100 steps (a fixed-step run then stops); at
# h = 100 five seeds ran through, but tr M read 876 +- 13 nm^2 against h = 50's
# 916 +- 13 (eta_p 46600 +- 1700 and 48500 +- 1900 amu/(nm ns)). Not the paper's r0 = 200 nm:
# a FENE r0 must be below half the box (90 nm here; the paper's needs N = 36), and at
# 300 K that bond (K r0^2 / kT = 144) is nearly Hookean, its rms extension 29 nm far
# below r0. r0 = 60 nm (K r0^2 / kT = 13) is a standard FENE dumbbell whose finite
# extension shows. The shear rate puts it at Weissenberg number ~ 1 (dimers.yaml
# runs the paper's dimers, with the fluid's inertia, at Wi ~ 450).
name: dimers_overdamped
units: paper
regime: overdamped
grid: {N: 16, dx: 11.25}
fluid: {viscosity: 6.0221e5}
temperature: 300
shear: {protocol: steady, rate: 2e-4}
integrator: {method: trapezoidal, step: 50}
noise: {seed: 1}
run: {duration: 1000000}
output: {file: dimers_overdamped.h5, every: 1000}
checkpoint: {every: 500000}
structures:
  - type: dimers
    count: 20
    seed: 2
    bond: {type: fene, K: 8.9796e3, r0: 60}
fft: {planner: estimate}
