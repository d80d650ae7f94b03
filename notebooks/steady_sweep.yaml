# A small, fast steady-shear rate sweep for notebooks/steady_shear.ipynb (ctest runs
# it as a fixture, in a few seconds): 16 Hookean dumbbells (K = 3, rest 0) in the
# overdamped regime, reduced units (mu = kT = dx = 1), a 10^3 box, three shear rates.
# Too few dumbbells for precise viscosities; it exercises the sweep and the plots.
# Measured: eta_p = 0.177 +- 0.022, 0.179 +- 0.008, 0.153 +- 0.006 at rates 0.02,
# 0.05, 0.1 (lambda = eta_p / (n kT) ~ 10, Weissenberg numbers 0.2 to 1).
name: steady_sweep
units: reduced
regime: overdamped
grid: {N: 10, dx: 1}
fluid: {viscosity: 1}
temperature: 1
shear: {protocol: steady, rate: 0.05}
integrator: {method: trapezoidal, step: 0.5}
noise: {seed: 5}
run: {duration: 3000}
output: {every: 2}
structures:
  - {type: dimers, count: 16, seed: 3, bond: {type: harmonic, K: 3, rest: 0}}
fft: {planner: estimate}
sweep:
  parameter: shear.rate
  values: [0.02, 0.05, 0.1]
  directory: steady_sweep
