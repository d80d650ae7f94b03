# expect: 4 -
# expect-text: must be a mapping of keys, not a list
# root is a list, not a mapping
- grid:  # <--
    N: 8
    dx: 11.25
- fluid:
    viscosity: 1
