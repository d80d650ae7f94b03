#!/usr/bin/env bash
# No file is lost to a run's outputs (docs/output-format.md, "Status and file life
# cycle"): the output or checkpoint may not be the scene, a directory or a special
# file (whatever --force says); a killed run's .part and an earlier run's checkpoint
# are not replaced without --force; each refusal exits 2 before any work, naming the
# file, and leaves everything as it was.
#   files_guard.sh SELM
set -euo pipefail
selm=$1
source "$(dirname "$0")/common.sh"

cat > s.yaml <<'EOF'
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
shear: {protocol: steady, rate: 0.1}
integrator: {method: imex, step: 0.1}
run: {duration: 1}
output: {every: 0.5}
checkpoint: {every: 0.5}
fft: {planner: estimate}
EOF
scene_sum=$(md5sum < s.yaml)

# refused SUBSTRING ARGS...: selm exits 2 with SUBSTRING on stderr
refused() {
  local want=$1 code=0
  shift
  "$selm" "$@" 2> err.txt > /dev/null || code=$?
  [ $code -eq 2 ] || fail "selm $* exited $code, expected 2: $(cat err.txt)"
  grep -qF -- "$want" err.txt || fail "selm $*: stderr lacks '$want': $(cat err.txt)"
  [ "$(md5sum < s.yaml)" = "$scene_sum" ] || fail "selm $* changed the scene"
  echo "refused: selm $*: $(cat err.txt)"
}

refused "would overwrite the scene file" run s.yaml -o s.yaml --force
mkdir d
refused "cannot be a directory" run s.yaml -o d --force
[ -z "$(ls d)" ] && [ ! -e d.part ] || fail "a refused run wrote next to the directory"
mkdir q.h5.part
refused "temporary file cannot be a directory" run s.yaml -o q.h5 --force
rmdir q.h5.part
mkfifo pipe
refused "cannot be a device or special file" run s.yaml -o pipe --force
[ -p pipe ] || fail "the pipe was replaced"
# a symbolic link would be replaced by the rename of its .part: refused, link kept
ln -s target.h5 link.h5
refused "cannot be a symbolic link (to target.h5)" run s.yaml -o link.h5 --force
[ -L link.h5 ] && [ ! -e target.h5 ] && [ ! -e link.h5.part ] || fail "the link was touched"
# a device is never read to its end (/dev/zero would exhaust the memory)
refused "cannot read the scene file: it is a device" check /dev/zero
printf 'structures: [{type: file, path: /dev/zero}]\n' | cat s.yaml - > z.yaml
refused "it is a device" check z.yaml
sed 's/^checkpoint: {every: 0.5}/checkpoint: {every: 0.5, file: c.yaml}/' s.yaml > c.yaml
cp c.yaml c_orig.yaml
refused "would overwrite the scene file" run c.yaml -o out.h5
cmp c.yaml c_orig.yaml || fail "checkpoint.file: c.yaml changed its scene"
refused "would overwrite the scene file" check c.yaml
[ ! -e out.h5 ] && [ ! -e out.h5.part ] || fail "a refused run left an output"

# A killed run's .part, then an earlier run's checkpoint: kept without --force.
echo "left by a kill" > out.h5.part
refused "left by a run that was killed" run s.yaml -o out.h5
[ "$(cat out.h5.part)" = "left by a kill" ] || fail "the .part was touched"
rm out.h5.part
"$selm" run s.yaml -o first.h5 -q
[ -f first.h5.ckpt ] || fail "the run left no final checkpoint"
rm first.h5
ckpt_sum=$(md5sum < first.h5.ckpt)
refused "continue that run with --resume first.h5.ckpt" run s.yaml -o first.h5
[ "$(md5sum < first.h5.ckpt)" = "$ckpt_sum" ] || fail "the checkpoint was touched"
"$selm" run s.yaml -o first.h5 -q --resume first.h5.ckpt ||
  fail "resuming from the run's own checkpoint was refused"
"$selm" run s.yaml -o first.h5 -q --force || fail "--force did not start again"
# a completed output with its checkpoint: the refusal says how to extend it; an
# interrupted one's offers --resume (--force would start it again)
refused "of a completed run exists, with its checkpoint first.h5.ckpt; choose another name, or pass --force to overwrite both (or extend the run: a longer run.duration with --resume first.h5.ckpt)" \
  run s.yaml -o first.h5
sed 's/^run: {duration: 1}/run: {duration: 100000}/' s.yaml > long.yaml
code=0
timeout --preserve-status -s INT 1 "$selm" run long.yaml -o cut.h5 -q 2> /dev/null || code=$?
[ $code -eq 130 ] && [ -f cut.h5 ] && [ -f cut.h5.ckpt ] ||
  fail "the interrupted run: exit $code, $(ls cut.h5*)"
refused "cut.h5: the output file exists, with its checkpoint cut.h5.ckpt; continue that run with --resume cut.h5.ckpt" \
  run long.yaml -o cut.h5
# selm check is content with an earlier run's files, and says run would refuse them
"$selm" run s.yaml -q
"$selm" check s.yaml 2> err.txt > /dev/null || fail "check refused an earlier run's output"
grep -qF "note: \`selm run\` would refuse this scene as it stands: " err.txt &&
  grep -qF "s.h5: the output file of a completed run exists, with its checkpoint s.h5.ckpt" err.txt ||
  fail "check did not say the output exists: $(cat err.txt)"
echo "check: $(cat err.txt)"
# an earlier output that is not HDF5 cannot be continued: it stays under its own name
cp first.h5.ckpt keep.ckpt
echo "not an output" > first.h5
code=0
"$selm" run s.yaml -o first.h5 -q --resume keep.ckpt 2> err.txt || code=$?
[ $code -eq 1 ] && grep -qF "cannot be opened to continue it" err.txt ||
  fail "continuing a damaged output: exit $code, $(cat err.txt)"
[ "$(cat first.h5)" = "not an output" ] && [ ! -e first.h5.part ] ||
  fail "a failed --resume moved the earlier output to first.h5.part"
echo "kept: $(cat err.txt)"
refused "writes nothing" check s.yaml -o x.h5
# a scene read from a pipe (not a regular file) is fine
"$selm" check <(cat s.yaml) > /dev/null || fail "a scene from a pipe was refused"
echo "every refusal left the files as they were"
