# A generic structure: a triangle of particles with three harmonic bonds and one
# angle term, given across the periodic boundary (x = 0.05 and 809.9 in the box of
# the builders test, 810 nm):
# the builder reassembles it with minimum images.
particles:
  - [0.05, 5.0, 5.0]
  - [809.90, 5.0, 5.0]
  - [0.05, 5.9, 5.0]
interactions:
  - type: harmonic
    K: 10.0
    rest: 0.15
    members: [[0, 1]]
  - type: harmonic
    K: 10.0
    rest: 0.9
    members: [[0, 2]]
  - type: fene
    K: 1.0
    r0: 3.0
    members: [[1, 2]]
  - type: angle
    K: 2.0
    theta0: 90
    members: [[1, 0, 2]]
