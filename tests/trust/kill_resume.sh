#!/usr/bin/env bash
# Kill runs at several points (SIGTERM: a clean stop with a checkpoint; SIGKILL: no
# chance to clean up, the last periodic checkpoint counts) and resume them: the
# continued output must equal the uninterrupted run's, bit for bit. Also: an existing
# output is never overwritten without --force.
#   kill_resume.sh SELM SCENE
set -euo pipefail
selm=$1
scene=$2
py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
source "$(dirname "$0")/common.sh"

start=$(date +%s.%N)
"$selm" run "$scene" -o ref.h5 -q
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
echo "uninterrupted run: ${wall} s"

# never over an earlier file without --force
if "$selm" run "$scene" -o ref.h5 -q 2> err.txt; then
  echo "FAIL: an existing output was overwritten without --force"; exit 1
fi
grep -q -- "--force" err.txt || { echo "FAIL: the refusal does not mention --force"; exit 1; }

failures=0
for sig in TERM KILL; do
  for frac in 0.25 0.5 0.75; do
    rm -f out.h5 out.h5.part out.h5.ckpt
    delay=$(awk -v w="$wall" -v f="$frac" 'BEGIN { print w * f }')
    set +e
    timeout -s "$sig" "$delay" "$selm" run "$scene" -o out.h5 -q 2> /dev/null
    code=$?
    set -e
    if [ ! -f out.h5.ckpt ]; then
      echo "  $sig at ${frac}: no checkpoint yet (exit $code), skipped"; continue
    fi
    # selm rheology on the checkpoint says what it is
    if "$selm" rheology out.h5.ckpt > /dev/null 2> rheo.txt ||
      ! grep -q "out.h5.ckpt: a selm checkpoint, not a run's output" rheo.txt; then
      echo "  FAIL: selm rheology on a checkpoint: $(cat rheo.txt)"; failures=$((failures + 1))
    fi
    "$selm" run "$scene" -o out.h5 -q --resume out.h5.ckpt
    if "$py" "$here/same_output.py" ref.h5 out.h5; then
      echo "  $sig at ${frac} of the run (exit $code): resumed output identical"
    else
      echo "  FAIL: $sig at ${frac}: the resumed output differs"; failures=$((failures + 1))
    fi
  done
done
exit $failures
