# Two particles joined by a FENE bond (r0 = 4) and pulled apart by opposite forces
# strong enough (200 = 50 K r0) to hold the bond at r = 3.96, just short of r0.
particles:
  - [6.0, 8.0, 8.0]
  - [8.0, 8.0, 8.0]
forces:
  - [-200.0, 0.0, 0.0]
  - [200.0, 0.0, 0.0]
interactions:
  - {type: fene, K: 1.0, r0: 4.0, members: [[0, 1]]}
