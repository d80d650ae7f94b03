# expect: 4 interactions[0].members[1]
# expect-text: a harmonic interaction joins distinct particles: 0 is listed twice
# expect-in: files/self_bond.yaml
# a bond of a particle to itself (its direction is undefined)
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: imex, step: 0.1}
run: {duration: 1}
fft: {planner: estimate}
structures: [{type: file, path: files/self_bond.yaml}]
