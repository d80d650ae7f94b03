# expect: 10 output.every
# expect-text: times over the run (1), more than 1e9
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: erk, table: DORMAND_PRINCE_7_4_5, rtol: 1.0e-6, atol: 1.0e-8}
run: {duration: 1}
output:
  every: 1.0e-300
fft: {planner: estimate}
