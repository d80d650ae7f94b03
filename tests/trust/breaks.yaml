# Bonds that break one after another (gaussian_well, break from 0.1 to 4.0)
# between particle pairs one above the other, pulled apart by the shear: the
# structure of breaks_scene.yaml.
particles:
  - [0.50, 0.50, 2.00]
  - [0.50, 0.50, 3.00]
  - [4.40, 0.50, 2.37]
  - [4.40, 0.50, 3.37]
  - [8.30, 0.50, 2.74]
  - [8.30, 0.50, 3.74]
  - [12.20, 0.50, 3.11]
  - [12.20, 0.50, 4.11]
  - [0.50, 3.60, 3.48]
  - [0.50, 3.60, 4.48]
  - [4.40, 3.60, 3.85]
  - [4.40, 3.60, 4.85]
  - [8.30, 3.60, 4.22]
  - [8.30, 3.60, 5.22]
  - [12.20, 3.60, 2.00]
  - [12.20, 3.60, 3.00]
  - [0.50, 6.70, 2.37]
  - [0.50, 6.70, 3.37]
  - [4.40, 6.70, 2.74]
  - [4.40, 6.70, 3.74]
  - [8.30, 6.70, 3.11]
  - [8.30, 6.70, 4.11]
  - [12.20, 6.70, 3.48]
  - [12.20, 6.70, 4.48]
  - [0.50, 9.80, 3.85]
  - [0.50, 9.80, 4.85]
  - [4.40, 9.80, 4.22]
  - [4.40, 9.80, 5.22]
  - [8.30, 9.80, 2.00]
  - [8.30, 9.80, 3.00]
  - [12.20, 9.80, 2.37]
  - [12.20, 9.80, 3.37]
  - [0.50, 12.90, 2.74]
  - [0.50, 12.90, 3.74]
  - [4.40, 12.90, 3.11]
  - [4.40, 12.90, 4.11]
  - [8.30, 12.90, 3.48]
  - [8.30, 12.90, 4.48]
  - [12.20, 12.90, 3.85]
  - [12.20, 12.90, 4.85]
  - [0.50, 0.50, 10.22]
  - [0.50, 0.50, 11.22]
  - [4.40, 0.50, 8.00]
  - [4.40, 0.50, 9.00]
  - [8.30, 0.50, 8.37]
  - [8.30, 0.50, 9.37]
  - [12.20, 0.50, 8.74]
  - [12.20, 0.50, 9.74]
  - [0.50, 3.60, 9.11]
  - [0.50, 3.60, 10.11]
  - [4.40, 3.60, 9.48]
  - [4.40, 3.60, 10.48]
  - [8.30, 3.60, 9.85]
  - [8.30, 3.60, 10.85]
  - [12.20, 3.60, 10.22]
  - [12.20, 3.60, 11.22]
  - [0.50, 6.70, 8.00]
  - [0.50, 6.70, 9.00]
  - [4.40, 6.70, 8.37]
  - [4.40, 6.70, 9.37]
  - [8.30, 6.70, 8.74]
  - [8.30, 6.70, 9.74]
  - [12.20, 6.70, 9.11]
  - [12.20, 6.70, 10.11]
  - [0.50, 9.80, 9.48]
  - [0.50, 9.80, 10.48]
  - [4.40, 9.80, 9.85]
  - [4.40, 9.80, 10.85]
  - [8.30, 9.80, 10.22]
  - [8.30, 9.80, 11.22]
  - [12.20, 9.80, 8.00]
  - [12.20, 9.80, 9.00]
  - [0.50, 12.90, 8.37]
  - [0.50, 12.90, 9.37]
  - [4.40, 12.90, 8.74]
  - [4.40, 12.90, 9.74]
  - [8.30, 12.90, 9.11]
  - [8.30, 12.90, 10.11]
  - [12.20, 12.90, 9.48]
  - [12.20, 12.90, 10.48]
interactions:
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.1
    members: [[0, 1]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.2
    members: [[2, 3]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.3
    members: [[4, 5]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.4
    members: [[6, 7]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.5
    members: [[8, 9]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.6
    members: [[10, 11]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.7
    members: [[12, 13]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.8
    members: [[14, 15]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 0.9
    members: [[16, 17]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.0
    members: [[18, 19]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.1
    members: [[20, 21]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.2
    members: [[22, 23]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.3
    members: [[24, 25]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.4
    members: [[26, 27]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.5
    members: [[28, 29]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.6
    members: [[30, 31]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.7
    members: [[32, 33]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.8
    members: [[34, 35]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 1.9
    members: [[36, 37]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.0
    members: [[38, 39]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.1
    members: [[40, 41]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.2
    members: [[42, 43]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.3
    members: [[44, 45]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.4
    members: [[46, 47]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.5
    members: [[48, 49]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.6
    members: [[50, 51]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.7
    members: [[52, 53]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.8
    members: [[54, 55]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 2.9
    members: [[56, 57]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.0
    members: [[58, 59]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.1
    members: [[60, 61]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.2
    members: [[62, 63]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.3
    members: [[64, 65]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.4
    members: [[66, 67]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.5
    members: [[68, 69]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.6
    members: [[70, 71]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.7
    members: [[72, 73]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.8
    members: [[74, 75]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 3.9
    members: [[76, 77]]
  - type: gaussian_well
    K: 0.05
    r0: 1.0
    sigma: 0.5
    break: 4.0
    members: [[78, 79]]
