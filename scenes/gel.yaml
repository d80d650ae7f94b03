# A gel network aging under steady shear (paper §6.3, Table 6.6), scaled down: 20
# chains of 5 points bound into one connected network at rest (built from the seed),
# in a 36^3 box (405 nm) at the paper's step 1.4222 ns and shear rate 1.2e-3 / ns.
# Links break irreversibly past 3 sigma (sigma = 5 nm); breaks are recorded in
# /events/bond_breaks. The run is short; the paper's aging takes ~1e4 ns.
name: gel
units: paper
grid: {N: 36, dx: 11.25}
fluid: {viscosity: 6.0221e5, density: 6.0221e2}
temperature: 300
shear: {protocol: steady, rate: 1.2e-3, start: sheared}
integrator: {method: imex, table: ARK324L2SA, step: 1.4222}
noise: {scheme: exp, seed: 1}
run: {steps: 200}
output: {file: gel.h5, every: 14.222}
structures:
  - type: gel
    chains: 20
    seed: 5
    chain: {K: 2.9932e5, rest: 30, bend: 2.9932e8}
    link: {K: 2.9932e5, rest: 30, sigma: 5, break: 3}
    angle: {K: 2.9932e8, theta0: 70}
initial: {type: zero, thermal: true}
fft: {planner: estimate}
