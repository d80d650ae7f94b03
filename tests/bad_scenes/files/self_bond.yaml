# a harmonic bond of particle 0 to itself (self_bond.yaml)
particles: [[0, 0, 0], [1, 0, 0]]
interactions:
  - {type: harmonic, K: 1, rest: 1, members: [[0, 1], [0, 0]]}
