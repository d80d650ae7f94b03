#!/usr/bin/env bash
# An earlier output is continued in place (--resume without -o elsewhere) only by its
# own run (docs/output-format.md, "Resumed runs"): refused with exit code 2 before
# anything is changed, naming the files, are
#  - an output of another run (another seed: the two would be joined, the output's
#    scene and checkpoint replaced),
#  - an output and its .part both present (a --force re-run killed: which one?),
#  - an output of the same run that stops short of the checkpoint (a continuation
#    written elsewhere, then resumed over the first file: a gap),
#  - a checkpoint resumed under another unit system or FFT planner (fingerprint);
# and a run continuing an output in place marks it "running (resumed at step N)"
# while it runs, fluid-only scenes too.
#   continuation_guard.sh SELM
set -euo pipefail
selm=$1
source "$(dirname "$0")/common.sh"
py=/usr/bin/python3

cat > a.yaml <<'EOF'
units: reduced
grid: {N: 8, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 1
noise: {seed: 3}
integrator: {method: imex, step: 0.1}
run: {steps: 40}
output: {every: 0.5}
checkpoint: {every: 1}
fft: {planner: estimate}
EOF
sed 's/seed: 3/seed: 4/' a.yaml > b.yaml
sed 's/steps: 40/steps: 20/' a.yaml > a20.yaml

# refused SUBSTRING ARGS...: exit 2, SUBSTRING on stderr, out.h5 and the checkpoints
# untouched
refused() {
  local want=$1 code=0 sums
  shift
  sums=$(md5sum ./*.h5* 2> /dev/null)
  "$selm" "$@" 2> err.txt > /dev/null || code=$?
  [ $code -eq 2 ] || fail "selm $* exited $code, expected 2: $(cat err.txt)"
  grep -qF -- "$want" err.txt || fail "selm $*: stderr lacks '$want': $(cat err.txt)"
  [ "$(md5sum ./*.h5* 2> /dev/null)" = "$sums" ] || fail "selm $* changed a file"
  echo "refused: selm $*: $(cat err.txt)"
}

"$selm" run b.yaml -o other.h5 -q          # another run's finished output
"$selm" run a20.yaml -o a.h5 -q            # this run, 20 steps (checkpoint at step 20)
refused "was not written by the run of the checkpoint a.h5.ckpt" \
  run a.yaml -o other.h5 -q --resume a.h5.ckpt

cp a.h5 both.h5 && cp a.h5 both.h5.part
refused "both both.h5 and both.h5.part exist" run a.yaml -o both.h5 -q --resume a.h5.ckpt
rm both.h5 both.h5.part

# the continuation written elsewhere (steps 20-40), then over a.h5, which ends at 20
"$selm" run a.yaml -o c.h5 -q --resume a.h5.ckpt
refused "ends at step 20, but the checkpoint c.h5.ckpt was written when its run's output had rows up to step 35" \
  run a.yaml -o a.h5 -q --resume c.h5.ckpt
# continuing a.h5 from its own checkpoint is fine, and reads as one run; also after a
# continuation that dropped the row at the checkpoint's step (it writes it again) and
# then failed, as here by hand
"$py" - <<'PY'
import h5py
with h5py.File("a.h5", "r+") as f:
    assert f["timeseries/step"][-1] == 20
    for d in f["timeseries"].values():
        d.resize(d.shape[0] - 1, axis=0)
PY
"$selm" run a.yaml -o a.h5 -q --resume a.h5.ckpt
"$selm" run a.yaml -o ref.h5 -q
"$py" "$(dirname "$0")/same_output.py" ref.h5 a.h5 || fail "the continuation in place differs"
"$py" - <<'PY' || fail "the continuation is not logged in /continuations"
import h5py
f = h5py.File("a.h5", "r")
c = f["continuations/0"]
assert c.attrs["first_step"] == 20 and "steps: 40" in c["scene"][()].decode(), dict(c.attrs)
assert "steps: 20" in f["scene"][()].decode() and len(f["continuations"]) == 1
PY

sed 's/^units: reduced/units: paper/' a.yaml > paper.yaml
refused "units: is 8314" run paper.yaml -o p.h5 -q --resume a.h5.ckpt
sed 's/planner: estimate/planner: measure/' a.yaml > measure.yaml
refused "fft.planner: is" run measure.yaml -o p.h5 -q --resume a.h5.ckpt

# in place, while running: the status says so (a fluid-only scene)
sed 's/steps: 40/steps: 400000/' a.yaml > long.yaml
"$selm" run long.yaml -o a.h5 -q --resume a.h5.ckpt &
pid=$!
# HDF5 locks a file being written: peek without the lock (docs/output-format.md,
# "Status and file life cycle"); with it, only the moment before the writer opens
# the file could be read, which a loaded machine missed for the whole run
for _ in $(seq 300); do
  [ -e a.h5.part ] && HDF5_USE_FILE_LOCKING=FALSE "$py" -c "import h5py,sys; sys.exit('resumed' not in h5py.File('a.h5.part','r').attrs['status'].decode())" 2> /dev/null && break
  sleep 0.1
done
kill -KILL $pid; set +e; wait $pid; set -e
status=$("$py" -c "import h5py; print(h5py.File('a.h5.part','r').attrs['status'].decode())")
[ "$status" = "running (resumed at step 40)" ] || fail "a continued output in place reads '$status'"
echo "a continued output reads: $status"
