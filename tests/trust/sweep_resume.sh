#!/usr/bin/env bash
# A sweep killed midway and re-run completes only the missing points: SIGTERM while
# point 1 runs (a clean stop: point 1 checkpointed, exit 130), then SIGKILL while
# point 2 runs (after its first periodic checkpoint). Each re-run must keep the
# points done before it untouched (same bytes, same modification time), continue the
# interrupted point from its checkpoint, and end with every point's output and the
# summary equal, bit for bit, to an uninterrupted sweep's. A third re-run does nothing,
# a point whose output was deleted runs again, a changed scene is refused in a
# directory of another scene's points (quoting the first line that differs), and an
# edit of the sweep section alone keeps them.
#   sweep_resume.sh SELM SCENE
set -euo pipefail
selm=$1
scene=$2
py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
source "$(dirname "$0")/common.sh"

"$selm" sweep "$scene" -o ref -q

# wait_for FILE: until FILE exists (at most 60 s)
wait_for() {
  for _ in $(seq 600); do [ -e "$1" ] && return 0; sleep 0.1; done
  fail "timed out waiting for $1"
}
stamp() { stat -c '%Y.%y %s' "$1"; md5sum < "$1"; }

# 1. SIGTERM while point 1 runs
"$selm" sweep "$scene" -o run 2> term.txt & # not -q: the closing line is checked
pid=$!
wait_for run/point_001.h5.part
sleep 0.3
kill -TERM $pid
set +e; wait $pid; code=$?; set -e
[ $code -eq 130 ] || fail "SIGTERM: exit code $code, expected 130"
grep -q "interrupted in point 2/3 (run/point_001.h5, checkpointed); run selm sweep .* -o run again" term.txt ||
  fail "the stopped sweep does not say how to continue: $(cat term.txt)"
grep -qF "3 points (0 kept, 0 resumed, 1 run, 0 failed, 1 interrupted, 1 not reached)" \
  term.txt || fail "the closing counts do not add up to the points: $(cat term.txt)"
[ -f run/point_000.h5 ] || fail "point 0 is not complete after the stop"
[ -f run/point_001.h5 ] && [ -f run/point_001.h5.ckpt ] ||
  fail "point 1 was not stopped with an output and a checkpoint"
[ ! -e run/point_002.h5 ] || fail "point 2 was started"
grep -q '"completed",point_000.h5' run/summary.csv || fail "the summary after a stop misses point 0"
before=$(stamp run/point_000.h5)
sleep 1.1 # a rewrite would change the modification time

# 2. re-run, SIGKILL while point 2 runs
"$selm" sweep "$scene" -o run 2> rerun1.txt &
pid=$!
wait_for run/point_002.h5.ckpt
kill -KILL $pid
set +e; wait $pid; set -e
grep -q "point 1/3.*kept" rerun1.txt || fail "re-run 1 did not keep point 0: $(cat rerun1.txt)"
grep -q "point 2/3.*resumed" rerun1.txt || fail "re-run 1 did not resume point 1: $(cat rerun1.txt)"
[ "$(stamp run/point_000.h5)" = "$before" ] || fail "re-run 1 rewrote point 0"
[ -f run/point_002.h5.part ] || fail "SIGKILL left no partial output of point 2"
before1=$(stamp run/point_001.h5)

# 2b. the killed point (its .part and checkpoint) is not continued by another scene:
# every point is classified before any runs, so nothing is written
mkdir killed && cp run/point_002.h5.part run/point_002.h5.ckpt killed/
sed 's/seed: 5}/seed: 6}/' "$scene" > other_killed.yaml
set +e; "$selm" sweep other_killed.yaml -o killed -q 2> killed.txt; code=$?; set -e
[ $code -eq 2 ] && grep -q 'killed/point_002.h5.part was written by a different scene' killed.txt ||
  fail "a killed point's .part was continued by another scene (exit $code): $(cat killed.txt)"
[ "$(ls killed)" = "$(printf 'point_002.h5.ckpt\npoint_002.h5.part')" ] ||
  fail "the refused sweep wrote into its directory: $(ls killed)"
rm -r killed
echo "a killed point is not continued by another scene: $(cat killed.txt)"

# 3. re-run to the end
"$selm" sweep "$scene" -o run 2> rerun2.txt
grep -q "point 1/3.*kept" rerun2.txt && grep -q "point 2/3.*kept" rerun2.txt ||
  fail "re-run 2 did not keep points 0 and 1: $(cat rerun2.txt)"
grep -q "point 3/3.*resumed" rerun2.txt || fail "re-run 2 did not resume point 2: $(cat rerun2.txt)"
[ "$(stamp run/point_000.h5)" = "$before" ] && [ "$(stamp run/point_001.h5)" = "$before1" ] ||
  fail "re-run 2 rewrote a finished point"
for i in 000 001 002; do
  "$py" "$here/same_output.py" ref/point_$i.h5 run/point_$i.h5 ||
    fail "point $i differs from the uninterrupted sweep's"
done
cmp ref/summary.csv run/summary.csv || fail "the summaries differ"
! "$selm" rheology run/summary.h5 > /dev/null 2> rheo.txt &&
  grep -q "run/summary.h5: a sweep summary" rheo.txt ||
  fail "selm rheology on a sweep summary: $(cat rheo.txt)"
echo "killed twice (SIGTERM in point 1, SIGKILL in point 2): outputs and summary identical"

# 4. nothing left to do
"$selm" sweep "$scene" -o run 2> rerun3.txt
[ "$(grep -c "kept (done earlier)" rerun3.txt)" -eq 3 ] || fail "re-run 3 ran something: $(cat rerun3.txt)"

# 5. a point whose output was deleted (its checkpoint left) is run again
rm run/point_001.h5
"$selm" sweep "$scene" -o run 2> rerun4.txt
grep -q "point 2/3.*restarted" rerun4.txt || fail "re-run 4 did not run point 1 again: $(cat rerun4.txt)"
"$py" "$here/same_output.py" ref/point_001.h5 run/point_001.h5 ||
  fail "point 1 run again differs from the uninterrupted sweep's"

# 6. another scene's points are not mistaken for this one's
sed 's/seed: 5}/seed: 6}/' "$scene" > other.yaml
set +e; "$selm" sweep other.yaml -o run -q 2> other.txt; code=$?; set -e
[ $code -eq 2 ] && grep -q -- "--force" other.txt ||
  fail "a different scene reused the points (exit $code): $(cat other.txt)"
grep -q 'its /scene has "noise: {seed: 5}" where other.yaml:10 has "noise: {seed: 6}"' other.txt ||
  fail "the refusal does not quote the line that differs: $(cat other.txt)"
echo "a different scene is refused: $(cat other.txt)"

# 6b. editing only the sweep section (here in block style, over more lines, with a
# transient) keeps the points
sed 's/^sweep: .*/sweep:\n  parameter: shear.omega\n  values: [0.05, 0.1, 0.2]\n  transient: 100/' \
  "$scene" > edited.yaml
"$selm" sweep edited.yaml -o run 2> edited.txt
[ "$(grep -c "kept (done earlier)" edited.txt)" -eq 3 ] ||
  fail "an edit of the sweep section alone ran points again: $(cat edited.txt)"
grep -q '^0,0.05,1,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,100,' run/summary.csv ||
  fail "the edited sweep's summary does not start at t = 100: $(head -2 run/summary.csv)"
echo "an edit of the sweep section keeps the points"

# 7. a value the scene cannot take is rejected before any work, naming the point
sed 's/values: \[0.05, 0.1, 0.2\]/values: [0.05, -0.1]/' "$scene" > negative.yaml
set +e; "$selm" sweep negative.yaml -o neg -q 2> neg.txt; code=$?; set -e
[ $code -eq 2 ] && grep -q "shear.omega: must be positive.*sweep point 1" neg.txt ||
  fail "a negative omega was not rejected as point 1 (exit $code): $(cat neg.txt)"
[ ! -e neg ] || fail "a rejected sweep created its directory"
echo "an invalid value is rejected: $(cat neg.txt)"

# 8. a point written by an earlier version (U zero mid-box: /grid/zbar != 0) is not
# kept beside new ones
cp -r ref old
"$py" -c "import h5py; h5py.File('old/point_000.h5', 'r+')['grid'].attrs['zbar'] = 1.5"
set +e; "$selm" sweep "$scene" -o old -q 2> old.txt; code=$?; set -e
[ $code -ne 0 ] && grep -q "old/point_000.h5 was written by an earlier selm" old.txt ||
  fail "an earlier version's point was kept (exit $code): $(cat old.txt)"
echo "an earlier version's point is refused: $(cat old.txt)"

# A point that fails numerically: the sweep goes on, says so even with -q, writes
# the summary, and exits 3; a re-run keeps the failed point and exits 3 again.
cat > fails.yaml <<EOS
units: reduced
grid: {N: 16, dx: 1}
fluid: {viscosity: 1, density: 1}
temperature: 0
integrator: {method: imex, step: 0.05}
run: {duration: 1}
structures: [{type: file, path: $here/../data/fene_pulled.yaml}]
fft: {planner: estimate}
sweep: {parameter: run.duration, values: [0.5, 1]}
EOS
for pass in 1 2; do
  set +e; "$selm" sweep fails.yaml -o fails -q 2> fails.txt; code=$?; set -e
  [ $code -eq 3 ] || fail "a sweep with a failed point exited $code (pass $pass): $(cat fails.txt)"
  grep -q "1 of 2 sweep points failed" fails.txt ||
    fail "the failed point is not reported with -q (pass $pass): $(cat fails.txt)"
done
grep -q '^0,0.5,1,"completed"' fails/summary.csv && grep -q '^1,1,0,"failed: FENE' fails/summary.csv ||
  fail "the summary of a sweep with a failed point: $(cat fails/summary.csv)"
echo "a failed point: exit 3, reported with -q, summary written: $(head -1 fails.txt)"

# A sweep directory the scene names that is a file: selm check and selm sweep refuse it
# at sweep.directory, with the scene's line (selm run, which ignores the sweep, runs)
echo "not a directory" > plain.txt
sed 's/^sweep: {parameter: run.duration, values: \[0.5, 1\]}$/sweep: {parameter: run.duration, values: [0.5, 1], directory: plain.txt}/' \
  fails.yaml > dirfile.yaml
for cmd in check sweep; do
  set +e; "$selm" $cmd dirfile.yaml -q 2> dirfile.txt; code=$?; set -e
  [ $code -eq 2 ] && grep -q "dirfile.yaml:9: sweep.directory: plain.txt exists and is not a directory" dirfile.txt ||
    fail "selm $cmd took a file for the sweep directory (exit $code): $(cat dirfile.txt)"
done
[ "$(cat plain.txt)" = "not a directory" ] || fail "the file named as the directory changed"
echo "refused: $(cat dirfile.txt)"
