#!/usr/bin/env bash
# A checkpoint is continued only by the scene that wrote it: stop a run (SIGTERM),
# then try to resume it with other structures of the same particle count (a bond
# constant changed in the structure file), with another temperature, and from a
# checkpoint of another random generator (its noise.generator attribute set to 1, the
# Box-Muller revision), a sheared T > 0 checkpoint without noise.split_steps (from
# before T > 0 steps were split at the remaps) and a sheared exp one with particles
# without noise.exp_advects (from before their thermal displacement was advected);
# each must be refused with exit code 2 naming the key (the last two: the file), and
# the earlier output kept.
#   resume_mismatch.sh SELM SCENE (a scene with a `type: file` structure)
set -euo pipefail
selm=$1
scene=$2
dir=$(cd "$(dirname "$scene")" && pwd)
source "$(dirname "$0")/common.sh"
cp "$dir"/*.yaml .
name=$(basename "$scene")
set +e; timeout -s TERM 1 "$selm" run "$name" -o out.h5 -q 2> /dev/null; set -e
[ -f out.h5.ckpt ] || fail "the stopped run left no checkpoint"
before=$(md5sum < out.h5)
structure=$(sed -n 's/.*type: file, path: \([^}]*\)}.*/\1/p' "$name")
sed -i '0,/K: /s/K: \([0-9.]*\)/K: 1\1/' "$structure"
set +e; "$selm" run "$name" -o out.h5 -q --resume out.h5.ckpt 2> err1.txt; code=$?; set -e
[ $code -eq 2 ] && grep -q "structures: differ" err1.txt ||
  fail "other structures were accepted (exit $code): $(cat err1.txt)"
cp "$dir/$structure" .
sed -i 's/^temperature: 1$/temperature: 2/' "$name"
set +e; "$selm" run "$name" -o out.h5 -q --resume out.h5.ckpt 2> err2.txt; code=$?; set -e
[ $code -eq 2 ] && grep -q ": temperature: is 2 here but 1" err2.txt ||
  fail "another temperature was accepted (exit $code): $(cat err2.txt)"
cp "$dir/$name" .
cp out.h5.ckpt old.ckpt
/usr/bin/python3 -c 'import h5py, sys
with h5py.File(sys.argv[1], "r+") as f: f["/checkpoint/fingerprint"].attrs["noise.generator"] = 1.0' old.ckpt
set +e; "$selm" run "$name" -o out.h5 -q --resume old.ckpt 2> err3.txt; code=$?; set -e
[ $code -eq 2 ] && grep -q "noise.generator: is 2 here but 1" err3.txt ||
  fail "another generator's checkpoint was accepted (exit $code): $(cat err3.txt)"
[ "$(md5sum < out.h5)" = "$before" ] || fail "a refused resume changed the output"
echo "refused: $(cat err1.txt)"
echo "refused: $(cat err2.txt)"
echo "refused: $(cat err3.txt)"

# The integrator's settings: an adaptive run's checkpoint is not continued at other
# tolerances (nor max_order, stage_solver: compared the same way); one written before
# they were stored is continued.
cat > tol.yaml <<'EOF2'
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
shear: {protocol: steady, rate: 0.3}
integrator: {method: imex, rtol: 1.0e-6, atol: 1.0e-9}
initial: {type: modes, modes: [{m: [1, 0, 1], amplitude: [0.1, 0, -0.1]}]}
run: {duration: 1}
checkpoint: {every: 0.5}
fft: {planner: estimate}
EOF2
"$selm" run tol.yaml -o tol.h5 -q
sed 's/rtol: 1.0e-6/rtol: 1.0e-5/; s/duration: 1}/duration: 2}/' tol.yaml > tol2.yaml
set +e; "$selm" run tol2.yaml -o tol.h5 -q --resume tol.h5.ckpt 2> err4.txt; code=$?; set -e
[ $code -eq 2 ] && grep -q "integrator.rtol: is 1e-05 here but 1e-06 " err4.txt ||
  fail "other tolerances were accepted (exit $code): $(cat err4.txt)"
echo "refused: $(cat err4.txt)"
cp tol.h5.ckpt older.ckpt
/usr/bin/python3 -c 'import h5py, sys
with h5py.File(sys.argv[1], "r+") as f:
    a = f["/checkpoint/fingerprint"].attrs
    for k in ("integrator.rtol", "integrator.atol", "integrator.max_order",
              "integrator.stage_solver", "noise.split_steps"):
        del a[k]' older.ckpt
sed 's/duration: 1}/duration: 2}/' tol.yaml > tol3.yaml
"$selm" run tol3.yaml -o older.h5 -q --resume older.ckpt ||
  fail "a checkpoint without the integrator's settings was refused"
echo "continued: a checkpoint without the integrator's settings"

# A checkpoint from before a change of the dynamics, its fingerprint without the
# entry KEY that is 1 here, is refused naming the change (MESSAGE): its continuation
# would be another path.
#   refused_without KEY MESSAGE EXTRA_SCENE_LINES
refused_without() {
  cat > later.yaml <<EOF2
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
shear: {protocol: steady, rate: 0.3}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
checkpoint: {every: 0.5}
fft: {planner: estimate}
$3
EOF2
  "$selm" run later.yaml -o later.h5 -q --force
  /usr/bin/python3 -c 'import h5py, sys
with h5py.File(sys.argv[1], "r+") as f: del f["/checkpoint/fingerprint"].attrs[sys.argv[2]]' \
    later.h5.ckpt "$1"
  sed 's/duration: 1}/duration: 2}/' later.yaml > later2.yaml
  set +e; "$selm" run later2.yaml -o later.h5 -q --resume later.h5.ckpt 2> err_later.txt
  code=$?; set -e
  [ $code -eq 2 ] && grep -q "$2" err_later.txt ||
    fail "a checkpoint without $1 was continued (exit $code): $(cat err_later.txt)"
  echo "refused: $(cat err_later.txt)"
}

# T > 0 sheared steps split at the remaps (the unsheared T = 0 checkpoint above,
# without noise.split_steps too, was continued); a sheared exp run's particles moved
# by their thermal displacement advected within the step (noise.exp_advects; the
# fluid-only run, whose value is 0, needs none)
refused_without noise.split_steps "took a fluctuating sheared run's steps whole" ""
refused_without noise.exp_advects "advects that displacement within the step" \
  "noise: {scheme: exp}
structures: [{type: particles, positions: [[1, 2, 3], [4.5, 5, 6]]}]"
