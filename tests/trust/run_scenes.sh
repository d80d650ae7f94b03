#!/usr/bin/env bash
# Every shipped scene but the sweep runs to completion as shipped (exit 0, status
# "completed"), and for those with structures under shear `selm rheology` fits or
# says why it cannot (exit 1, "no fit: ...": dimers.yaml needs a longer run). `selm check` (good_scenes_check) cannot see a scene whose
# step fails in its thousandth step: scenes/dimers_overdamped.yaml's FENE bonds once
# passed r0 in step 1052 of 20000.
#   run_scenes.sh SELM SCENE_DIR
set -euo pipefail
selm=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
dir=$(cd "$2" && pwd)
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3

for scene in "$dir"/*.yaml; do
  name=$(basename "$scene" .yaml)
  if grep -q '^sweep:' "$scene"; then
    echo "skip $name (a sweep: about a minute, see its comment)"
    continue
  fi
  start=$(date +%s%N)
  "$selm" run "$scene" -o "$name.h5" -q || fail "$name: exit $?"
  status=$("$py" -c "import h5py, sys; print(h5py.File(sys.argv[1], 'r').attrs['status'].decode())" "$name.h5")
  [ "$status" = completed ] || fail "$name: status $status"
  fit=""
  if "$py" -c "import h5py, sys; f = h5py.File(sys.argv[1], 'r'); sys.exit(0 if 'particles' in f and f['shear'].attrs['protocol'].decode() != 'none' else 1)" "$name.h5"; then
    code=0
    "$selm" rheology "$name.h5" > "$name.fit" 2> "$name.fit.err" || code=$?
    # 1: nothing to fit yet (a shipped run shorter than a fit needs says so)
    [ $code -eq 0 ] || { [ $code -eq 1 ] && grep -q "no fit: " "$name.fit"; } ||
      fail "$name: selm rheology exit $code: $(cat "$name.fit" "$name.fit.err")"
    fit=$([ $code -eq 0 ] && echo ", fitted" || echo ", $(grep -o 'no fit: .*' "$name.fit" | cut -c1-60)...")
  fi
  echo "ok   $name: $((($(date +%s%N) - start) / 1000000)) ms$fit"
done
