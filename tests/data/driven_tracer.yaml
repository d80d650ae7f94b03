# One particle under an external force so large (1e15, mu = dx = 1) that it is driven
# out of the range where its place in the box is kept, 1e9 box lengths, in a step of
# 1 (test_structures_dynamics, check_blowup, overdamped).
particles:
  - [8.0, 8.0, 8.0]
forces:
  - [1.0e15, 0.0, 0.0]
