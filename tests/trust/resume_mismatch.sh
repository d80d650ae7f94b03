#!/usr/bin/env bash
# A checkpoint is continued only by the scene that wrote it: stop a run (SIGTERM),
# then try to resume it with other structures of the same particle count (a bond
# constant changed in the structure file), with another temperature, and from a
# checkpoint of another random generator (its noise.generator attribute set to 1, the
# Box-Muller revision); each must be refused with exit code 2 naming the key, and the
# earlier output kept.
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
