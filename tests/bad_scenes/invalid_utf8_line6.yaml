# expect: 6 -
# expect-text: YAML syntax error: invalid leading UTF-8 octet
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
# a comment with a byte that is not UTF-8: ÿ
run: {duration: 1}
