# expect: 21 structures[0].closure.tolerance
# expect-text: must be below link.break
# a closure tolerance at the link's break distance: such a link would break at once
name: bad
units: paper
grid: {N: 16, dx: 11.25}
fluid: {viscosity: 6.0221e5, density: 6.0221e2}
temperature: 0
shear: {protocol: steady, rate: 1.2e-3}
integrator: {method: imex, step: 1.4222}
run: {steps: 2}
fft: {planner: estimate}
structures:
  - type: gel
    chains: 20
    links_per_site: 2
    chain: {K: 2.9932e5, rest: 30, bend: 2.9932e8}
    link: {K: 2.9932e5, rest: 30, sigma: 5, break: 3}
    angle: {K: 2.9932e8, theta0: 70}
    closure:
      tolerance: 3
