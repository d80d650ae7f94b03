#!/usr/bin/env bash
# The warnings about numbers that cannot be trusted, given when they apply and only
# then: selm rheology's, when oscillatory shear in the fluctuating regime has a
# viscous penetration depth sqrt(2 mu / (rho omega)) below the box height (the fitted
# moduli are then the response to the imposed strain, not material moduli); selm
# run's, when bonds come within 10% of half the box (the structure meets its own
# periodic images); selm check's and run's, when a fixed step is too long for the
# structures' stiffest mode; selm check's, when a structure does not fit the box at
# the start. And an unstable fdt run (stability_check: false) shows its instability,
# and a run that fails with its bonds grown without bound says so, without the box
# warning's advice.
#   warnings.sh SELM
set -euo pipefail
selm=$1
source "$(dirname "$0")/common.sh"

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
# in paper units the lengths carry their unit
sed 's/^units: reduced/units: paper/' fast.yaml > fast_nm.yaml
"$selm" run fast_nm.yaml -o fast_nm.h5 -q
"$selm" rheology fast_nm.h5 > fast_nm.txt || fail "no fit of fast_nm.h5: $(cat fast_nm.txt)"
grep -q "warning: the viscous penetration depth .* = 1 nm is below the box height 8 nm" \
  fast_nm.txt || fail "the warning's lengths in paper units: $(cat fast_nm.txt)"

# bonds K: overdamped Hookean dumbbells in a box of half-width 4, sigma = sqrt(kT/K)
bonds() {
  cat <<EOT
units: reduced
regime: overdamped
grid: {N: 8, dx: 1}
fluid: {viscosity: 1}
temperature: 1
integrator: {method: trapezoidal, step: 0.5}
noise: {seed: 2}
run: {steps: 200}
output: {every: 5}
structures: [{type: dimers, count: 8, seed: 1, bond: {type: harmonic, K: $1, rest: 0}}]
fft: {planner: estimate}
EOT
}
bonds 0.05 > soft.yaml # sigma 4.5: past half the box
bonds 5 > stiff.yaml   # sigma 0.45
"$selm" run soft.yaml -o soft.h5 -q 2> soft.txt
"$selm" run stiff.yaml -o stiff.h5 -q 2> stiff.txt
grep -q "warning: .* of the bond samples .* came within 10% of half the box" soft.txt ||
  fail "no warning for bonds of sigma 4.5 in a box of half-width 4: $(cat soft.txt)"
! grep -q "warning" stiff.txt || fail "a warning for bonds of sigma 0.45: $(cat stiff.txt)"
/usr/bin/python3 - <<'EOT' || fail "bond_reach_* in /run_statistics"
import h5py, sys
soft = h5py.File("soft.h5")["run_statistics"].attrs
stiff = h5py.File("stiff.h5")["run_statistics"].attrs
# past half the box a bond keeps its own length (reach above 1), not another image's
ok = soft["bond_reach_near_fraction"] > 0.01 and soft["bond_reach_max"] > 1
ok = ok and stiff["bond_reach_near_fraction"] == 0 and stiff["bond_reach_max"] < 0.9
print("soft:", soft["bond_reach_max"], soft["bond_reach_near_fraction"],
      "stiff:", stiff["bond_reach_max"], stiff["bond_reach_near_fraction"])
sys.exit(0 if ok else 1)
EOT
echo "warned for bonds past half the box, not for short ones"

# the same warning from selm rheology on such an output, and from selm sweep, per point
# on stderr and in the summary's note (sweeping K: soft past half the box, stiff not)
sed 's/^run: {steps: 200}/shear: {protocol: steady, rate: 0.01}\nrun: {steps: 200}/' \
  soft.yaml > sheared.yaml
printf 'sweep: {parameter: "structures[0].bond.K", values: [0.05, 5], directory: sw}\n' \
  >> sheared.yaml
"$selm" run sheared.yaml -o sheared.h5 -q 2> /dev/null
"$selm" rheology sheared.h5 > /dev/null 2> rheology.txt || true
grep -q "warning: sheared.h5: .* came within 10% of half the box" rheology.txt ||
  fail "selm rheology did not warn: $(cat rheology.txt)"
"$selm" sweep sheared.yaml -q 2> sweep.txt
grep -q "point 1/2 (sw/point_000.h5): warning: .* came within 10% of half the box" sweep.txt &&
  ! grep -q "point 2/2 (sw/point_001.h5): warning" sweep.txt || fail "sweep warnings: $(cat sweep.txt)"
/usr/bin/python3 - <<'EOT' || fail "the sweep summary's notes: $(cat sw/summary.csv)"
import csv, sys
rows = list(csv.DictReader(open("sw/summary.csv")))
ok = "came within 10% of half the box" in rows[0]["note"] and "warning" not in rows[1]["note"]
sys.exit(0 if ok else 1)
EOT
echo "selm rheology and selm sweep (stderr and summary note) warn too"

# selm check and selm run warn when a fixed step is too long for the structures'
# stiffest mode (h lambda M > 2; here 2K M h = 8 for one harmonic dimer), and not for
# a tenth of that stiffness
stiff_scene() {
  cat <<EOT
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: imex, step: 1}
run: {steps: 2}
structures: [{type: dimers, count: 1, length: 1, bond: {type: harmonic, K: $1, rest: 0}}]
fft: {planner: estimate}
EOT
}
K=$(awk 'BEGIN { printf "%.10g", 4 * 6 * atan2(0, -1) * 1.2522 }') # 2K M h = 8
stiff_scene "$K" > stiffbond.yaml
stiff_scene "$(awk -v k="$K" 'BEGIN { printf "%.10g", k / 10 }')" > softbond.yaml
"$selm" check stiffbond.yaml > /dev/null 2> check.txt
grep -q "warning: the structures' stiffest mode .* (h lambda M = 8,.* halved step or adaptive steps" check.txt ||
  fail "selm check did not warn of the stiff bond: $(cat check.txt)"
# overdamped, the advice is a halved step alone (it has no adaptive steps)
sed 's/^integrator: .*/regime: overdamped\nintegrator: {method: em, step: 1}/' stiffbond.yaml > stiffod.yaml
"$selm" check stiffod.yaml > /dev/null 2> check_od.txt
grep -q "(h lambda M = 8,.* against a halved step (docs" check_od.txt ||
  fail "the overdamped warning's advice: $(cat check_od.txt)"
"$selm" run stiffbond.yaml -o stiffbond.h5 -q 2> run.txt || true
grep -q "warning: the structures' stiffest mode" run.txt ||
  fail "selm run did not warn of the stiff bond: $(cat run.txt)"
"$selm" check softbond.yaml > /dev/null 2> check_soft.txt
! grep -q "warning" check_soft.txt || fail "a tenth of the stiffness warned: $(cat check_soft.txt)"
echo "warned for a step too long for the bonds' stiffness, not for a tenth of it"

# selm check warns of a structure that does not fit the box before any run (a vesicle
# of diameter 100 in a box of 8), and not of one that does
cat > bigves.yaml <<'EOT'
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: imex, step: 0.1}
run: {duration: 1}
structures: [{type: vesicle, diameter: 100, level: 1, K_stretch: 1, K_bend: 1}]
fft: {planner: estimate}
EOT
sed 's/diameter: 100/diameter: 3/' bigves.yaml > smallves.yaml
"$selm" check bigves.yaml > /dev/null 2> big.txt
grep -q "warning: at the start, 100% of the bonds reach within 10% of half the box" big.txt ||
  fail "selm check did not warn of a vesicle larger than the box: $(cat big.txt)"
"$selm" check smallves.yaml > /dev/null 2> small.txt
! grep -q "warning" small.txt || fail "selm check warned of a small vesicle: $(cat small.txt)"
echo "selm check warned of a vesicle larger than the box, not of a small one"

# fdt past an explicit table's stability limit (stability_check: false): the unstable
# modes grow from the noise until the run stops at the overflow, with its diagnostic
# (they were given no noise, and the run from rest completed quietly)
cat > fdt_unstable.yaml <<'EOT'
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
noise: {scheme: fdt, seed: 3}
integrator: {method: erk, step: 1, stability_check: false}
run: {duration: 400}
output: {every: 20}
fft: {planner: estimate}
EOT
set +e; "$selm" run fdt_unstable.yaml -o fdt_unstable.h5 -q 2> fdt.txt; code=$?; set -e
[ $code -eq 3 ] && grep -q "is not finite" fdt.txt ||
  fail "an unstable fdt run did not stop at the overflow (exit $code): $(cat fdt.txt)"
echo "an unstable fdt run stopped: $(cat fdt.txt)"

# Overdamped dimers sheared 10 strain a step (bench_regimes' old scene) stretch
# without bound: a particle passes 1e9 box lengths at step 332, a numerical failure;
# the bond tally of the rows before it is then a note, not the box warning.
cat > blowup.yaml <<'EOT'
units: paper
regime: overdamped
grid: {N: 27, dx: 11.25}
fluid: {viscosity: 6.0221e5}
temperature: 300
shear: {protocol: steady, rate: 0.05}
integrator: {method: trapezoidal, step: 200}
noise: {seed: 1}
run: {steps: 400}
structures: [{type: dimers, count: 500, seed: 2, bond: {type: harmonic, K: 8.9796e3}}]
fft: {planner: estimate}
EOT
set +e; "$selm" run blowup.yaml -o blowup.h5 -q 2> blowup.txt; code=$?; set -e
[ $code -eq 3 ] && grep -q "box lengths from the origin" blowup.txt &&
  grep -q "note: up to the failure the bonds reached" blowup.txt &&
  ! grep -q "enlarge the box" blowup.txt ||
  fail "a blown-up run's bond tally (exit $code): $(cat blowup.txt)"
echo "a blown-up run: $(tail -1 blowup.txt)"
