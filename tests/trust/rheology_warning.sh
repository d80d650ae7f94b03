#!/usr/bin/env bash
# selm rheology warns when oscillatory shear in the fluctuating regime has a viscous
# penetration depth sqrt(2 mu / (rho omega)) below the box height (the fitted moduli
# are then the response to the imposed strain, not material moduli), and only then.
#   rheology_warning.sh SELM
set -euo pipefail
selm=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

# scene OMEGA STEP: an 8^3 box of height 8 (mu = rho = 1), two periods
scene() {
  local duration
  duration=$(awk -v w="$1" 'BEGIN { printf "%.10g", 4 * atan2(0, -1) / w }')
  cat <<EOT
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
shear: {protocol: oscillatory, amplitude: 0.5, omega: $1}
integrator: {method: imex, step: $2}
run: {duration: $duration}
output: {every: $2}
fft: {planner: estimate}
EOT
}
scene 2 0.0314159265358979 > fast.yaml # depth 1 < 8
scene 0.01 6.28318530717959 > slow.yaml # depth 14 > 8
for s in fast slow; do
  "$selm" run $s.yaml -o $s.h5 -q
  "$selm" rheology $s.h5 > $s.txt || fail "no fit of $s.h5: $(cat $s.txt)"
done
grep -q "warning: the viscous penetration depth .* = 1 is below the box height 8" fast.txt ||
  fail "no warning at depth 1 in a box of 8: $(cat fast.txt)"
! grep -q "warning" slow.txt || fail "a warning at depth 14 in a box of 8: $(cat slow.txt)"
echo "warned at depth 1 (box 8), not at depth 14"
