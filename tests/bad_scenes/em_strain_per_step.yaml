# expect: 10 integrator.step
# expect-text: the strain per step, max |rate| * step = 1.01, exceeds 1 (past it noise.scheme em does not keep the equilibrium covariance under shear; noise.scheme exp allows 4); use step <= 0.990099
# inconsistent: em at T > 0 just past its bound of 1 strain a step
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
noise: {scheme: em}
shear: {protocol: steady, rate: 1.01}
integrator: {method: imex, step: 1}
run: {steps: 4}
fft: {planner: estimate}

