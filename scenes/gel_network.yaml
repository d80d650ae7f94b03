# A gel closed into a network that winds around the box (docs/structures.md#gel):
# the paper's chains and links (scenes/gel.yaml) grown as a tree of 200 chains in a
# 180 nm box, then closed: each binding site with a free link (links_per_site: 2)
# links to free sites within one sigma of the link's rest length, 168 closure links
# here, so the network has 168 loops and winds along x, y and z (`selm check` prints
# this; the output records it in /particles/networks/0). Overdamped, at 300 K, under
# a small oscillatory strain: 0.05 at omega = 4e-4 / ns, two periods of 15.7 us (the
# stiffest mode relaxes in 27 ns, hence the step of 10 ns; about 10 s).
#
# The wells are 3 kT deep, so links unbind thermally. With break: 11 (sigma) a link
# is removed only where its well exerts no force at all, so an unbound link can bind
# again (at the paper's 3, a link past 3 sigma is gone for good; 11 is the most a
# closure allows in this box: rest + break sigma must stay below half the box).
# This is a demonstration at a frequency far above the network's relaxation (chain
# rotation takes about 1 ms). The zero-frequency modulus such a network may have is
# entropic (at T = 0 it is floppy) and has not been measured; a sweep down in omega,
# with many periods each, would measure it.
name: gel_network
units: paper
regime: overdamped
grid: {N: 16, dx: 11.25}
fluid: {viscosity: 6.0221e5}
temperature: 300
shear: {protocol: oscillatory, amplitude: 0.05, omega: 4.0e-4}
integrator: {method: trapezoidal, step: 10}
noise: {seed: 1}
run: {duration: 31420}
output: {file: gel_network.h5, every: 20}
structures:
  - type: gel
    chains: 200
    seed: 5
    links_per_site: 2
    closure: {tolerance: 1}
    chain: {K: 2.9932e5, rest: 30, bend: 2.9932e8}
    link: {K: 2.9932e5, rest: 30, sigma: 5, break: 11}
    angle: {K: 2.9932e8, theta0: 70}
fft: {planner: estimate}
