# accepted: explicit erk under shear at a step stable over the lattice strains |s| <= 1/2 (a_max h = 3.64, limit 3.66), which its stages keep, the steps being split at the remaps; the range 1/2 + max|rate| h (before d590d91) refused it (a_max h = 4.62). 4000 steps of it at T = 1 stay bounded.
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
shear: {protocol: steady, rate: 2}
integrator: {method: erk, step: 0.28}
run: {steps: 4}
fft: {planner: estimate}
