# A small, fast oscillatory frequency sweep for notebooks/rheology.ipynb (ctest runs
# it as a fixture, in a few seconds): 16 Hookean dumbbells (K = 3, rest 0) in the
# overdamped regime, reduced units (mu = kT = dx = 1), a 10^3 box, strain amplitude
# 1, three frequencies. The bonds (sigma = sqrt(kT/K) = 0.58 a component) stay far
# below half the box even when sheared: K = 1 in an 8^3 box let 0.2-0.7% of the bond
# samples come within 10% of it (selm's bond-reach warning). Too few dumbbells and periods for precise moduli (see
# scenes/hookean_sweep.yaml for a real one); it exercises the sweep and the plots.
name: rheology_sweep
units: reduced
regime: overdamped
grid: {N: 10, dx: 1}
fluid: {viscosity: 1}
temperature: 1
shear: {protocol: oscillatory, amplitude: 1, omega: 0.1}
integrator: {method: trapezoidal, step: 0.5}
noise: {seed: 5}
run: {duration: 1500}
output: {every: 2}
structures:
  - {type: dimers, count: 16, seed: 3, bond: {type: harmonic, K: 3, rest: 0}}
fft: {planner: estimate}
sweep:
  parameter: shear.omega
  values: [0.05, 0.1, 0.2]
  directory: rheology_sweep
