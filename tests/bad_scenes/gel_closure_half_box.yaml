# expect: 14 structures[0]
# expect-text: is not below half the box
# a closure radius (link.rest + tolerance sigma = 35) past half a 60-wide box
name: bad
units: paper
grid: {N: 8, dx: 7.5}
fluid: {viscosity: 6.0221e5, density: 6.0221e2}
temperature: 0
shear: {protocol: steady, rate: 1.2e-3}
integrator: {method: imex, step: 1.4222}
run: {steps: 2}
fft: {planner: estimate}
structures:
  - type: gel
    chains: 5
    links_per_site: 2
    chain: {K: 2.9932e5, rest: 30, bend: 2.9932e8}
    link: {K: 2.9932e5, rest: 30, sigma: 5}
    angle: {K: 2.9932e8, theta0: 70}
    closure: {tolerance: 1}
