# expect: 10 integrator.table
# expect-text: has no embedded method, so it cannot take adaptive steps
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator:
  method: erk
  # an explicit table without an embedding: fixed steps only
  table: KNOTH_WOLKE_3_3
  rtol: 1.0e-6
  atol: 1.0e-8
run: {duration: 1}
fft: {planner: estimate}
