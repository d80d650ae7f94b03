# Polymeric fluid of FENE dimers under steady shear (paper §6.1, Table 6.2), scaled
# down to run in seconds: the paper's 36^3 box (405 nm: r0 = 200 nm must stay below
# half the box) with 20 dimers in water at 300 K. The
# bond lengths start from their equilibrium distribution and the fluid from an
# equilibrium sample; the exp scheme moves the particles by the exact integral of
# the thermal velocity, so the step can be large. Stress and orientation follow in
# the time series (stress_xz / shear rate = polymer viscosity). `selm rheology` needs
# a long run: at this Weissenberg number (rate x zeta/4K = 220) the stress
# decorrelates over ~200 ns (tau = 414 rows of 0.5 ns, measured in a 3000 ns run,
# 25 min on one core, whose transient ended near 580 ns), and the fit wants 5 blocks
# of 10 tau after the transient: raise run.duration to about 12000 (some 1.5-2 h on
# one core). The 3000 ns run read eta_p = <stress_xz>/rate ~ 660 amu/(nm ns) (716 and
# 633 over its two halves), shear-thinned from the dumbbell's n kT lambda = 3345.
name: dimers
units: paper
grid: {N: 36, dx: 11.25}
fluid: {viscosity: 6.0221e5, density: 6.0221e2}
temperature: 300
shear: {protocol: steady, rate: 0.05, start: sheared}
integrator: {method: imex, table: ARK324L2SA, step: 0.1}
noise: {scheme: exp, seed: 1}
run: {duration: 20}
output: {file: dimers.h5, every: 0.5}
checkpoint: {every: 10}
structures:
  - type: dimers
    count: 20
    seed: 2
    bond: {type: fene, K: 8.9796e3, r0: 200}
initial: {type: zero, thermal: true}
fft: {planner: estimate}
