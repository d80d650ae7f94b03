# The unsheared twin of rheology_sweep.yaml for notebooks/rheology.ipynb's Green-Kubo
# section (ctest runs it as a fixture, in a few seconds): the same 16 Hookean
# dumbbells at equilibrium, whose stress fluctuations give the linear response
# G(t) and from it G', G'' at every frequency (selmio.relaxation_modulus).
name: rheology_equilibrium
units: reduced
regime: overdamped
grid: {N: 10, dx: 1}
fluid: {viscosity: 1}
temperature: 1
integrator: {method: trapezoidal, step: 0.5}
noise: {seed: 6}
run: {duration: 20000}
output: {every: 1}
structures:
  - {type: dimers, count: 16, seed: 3, bond: {type: harmonic, K: 3, rest: 0}}
fft: {planner: estimate}
