# two particles in a gaussian_well whose break length r0 + break sigma = 1 + 7 x 0.5 is past
# half a box of 8 (well_break_half_box.yaml)
particles: [[0, 0, 0], [1, 0, 0]]
interactions:
  - {type: gaussian_well, K: 1, r0: 1, sigma: 0.5, break: 7, members: [[0, 1]]}
