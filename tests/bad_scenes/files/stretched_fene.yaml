# two particles at r = 1 with a FENE bond of r0 = 0.5 (fene_initial_stretched.yaml)
particles: [[0, 0, 0], [1, 0, 0]]
interactions:
  - {type: fene, K: 1, r0: 0.5, members: [[0, 1]]}
