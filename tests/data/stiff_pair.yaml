# Two particles joined by a stiff Hookean spring (K = 1000, rest 0), 2.5 apart at the
# start: explicit forces at a step beyond their stability limit blow up
# (test_structures_dynamics, check_blowup).
particles:
  - [7.0, 8.0, 8.0]
  - [9.5, 8.0, 8.0]
interactions:
  - {type: harmonic, K: 1000.0, rest: 0.0, members: [[0, 1]]}
