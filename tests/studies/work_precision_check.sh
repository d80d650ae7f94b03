#!/usr/bin/env bash
# The work-precision harness (analysis/work_precision.py) on a small deterministic
# scene: Kelvin modes on an 8^3 lattice (reduced units) under steady shear that
# crosses one Lees-Edwards remap (strain 0.6 at t = 2; fixed steps split there),
# with two harmonic dimers. Checks, from the harness's CSV:
#   * the observed orders of the fluid error of ARK324L2SA (steps 0.05, 0.025,
#     0.0125) are within 0.3 of 3 and those of ARK436L2SA (0.1, 0.05, 0.025)
#     within 0.3 of 4 (measured: 2.91, 2.97 and 3.97, 3.92), their errors
#     between 1e-10 and 1e-2 (the default reference, ARK548L2SA at rtol 1e-12,
#     is about 1e-12 off a tighter one here);
#   * a cvode run at one tolerance completes and is compared;
#   * an erk fixed step beyond the stability limit (1.0; the limit is 0.503) is
#     reported as "unstable (refused)", and the harness still exits 0;
#   * a scene with temperature > 0 is refused (exit 2), not silently made
#     deterministic.
# About 1 s of CPU.
#   work_precision_check.sh SELM SOURCE_DIR
set -euo pipefail
selm=$1
src=$2
py=/usr/bin/python3
harness=$src/analysis/work_precision.py
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OMP_NUM_THREADS=1

cat > "$work/kelvin.yaml" <<'EOF'
name: work-precision check
units: reduced
grid: {N: 8, dx: 1.0}
fluid: {viscosity: 0.5, density: 1.0}
temperature: 0
shear: {protocol: steady, rate: 0.3, start: sheared}
integrator:
  method: imex
  table: ARK548L2SA
  rtol: 1.0e-8
  atol: 1.0e-10
run: {duration: 2}
output: {every: 1.0, snapshot_every: 1.0}
initial:
  type: modes
  modes:
    - {m: [1, 0, 1], amplitude: [0.1, 0.0, -0.1]}
    - {m: [2, 1, -1], amplitude: [0.0, 0.05, 0.05], phase: 0.5}
structures:
  - {type: dimers, count: 2, seed: 3, length: 1.5, bond: {type: harmonic, K: 1.0, rest: 1.0}}
fft: {planner: estimate}
EOF

set +e
"$py" "$harness" "$selm" "$work/kelvin.yaml" --out "$work/runs" --csv "$work/wp.csv" \
  --config "imex ARK324L2SA step=0.05,0.025,0.0125" \
  --config "imex ARK436L2SA step=0.1,0.05,0.025" \
  --config "cvode rtol=1e-6 atol=1e-8" \
  --config "erk ARK324L2SA_ERK_4_2_3 step=1.0" > "$work/out.txt" 2>&1
code=$?
set -e
cat "$work/out.txt"
[ $code -eq 0 ] || fail "the harness exited with $code"
[ -s "$work/wp.csv" ] || fail "no CSV written"

"$py" - "$work/wp.csv" <<'EOF' || fail "the CSV does not show the expected orders and refusal"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
bad = []
def num(r, k):
    return float(r[k]) if r[k] != "" else None
if [r["role"] for r in rows].count("reference") != 1:
    bad.append("not exactly one reference row")
for table, p in (("ARK324L2SA", 3.0), ("ARK436L2SA", 4.0)):
    seq = [r for r in rows if r["method"] == "imex" and r["table"] == table and r["step"]]
    if len(seq) != 3 or any(r["status"] != "ok" for r in seq):
        bad.append(f"{table}: expected 3 completed fixed-step runs, got "
                   f"{[(r['step'], r['status']) for r in seq]}")
        continue
    for r in seq:
        e = num(r, "fluid_error")
        if e is None or not 1e-10 < e < 1e-2:
            bad.append(f"{table} step {r['step']}: fluid error {e} outside (1e-10, 1e-2)")
        if num(r, "particle_error") is None:
            bad.append(f"{table} step {r['step']}: no particle error")
    orders = [num(r, "order_fluid") for r in seq[1:]]
    if seq[0]["order_fluid"] != "":
        bad.append(f"{table}: an order on the first step of the sequence")
    for r, q in zip(seq[1:], orders):
        if q is None or abs(q - p) > 0.3:
            bad.append(f"{table} step {r['step']}: observed order {q}, expected {p} +- 0.3")
    print(f"{table}: observed orders {orders} (nominal {p:g})")
cv = [r for r in rows if r["method"] == "cvode"]
if len(cv) != 1 or cv[0]["status"] != "ok" or num(cv[0], "fluid_error") is None \
        or not math.isfinite(num(cv[0], "fluid_error")) or int(cv[0]["steps"]) <= 0:
    bad.append(f"cvode: not one completed, compared run: {cv}")
erk = [r for r in rows if r["method"] == "erk"]
if len(erk) != 1 or erk[0]["status"] != "unstable (refused)" or erk[0]["fluid_error"]:
    bad.append(f"erk step 1.0: not reported as unstable (refused): {erk}")
elif "largest stable step" not in erk[0]["note"]:
    bad.append(f"erk step 1.0: the note does not give the largest stable step: {erk[0]['note']}")
for b in bad:
    print("  " + b)
sys.exit(1 if bad else 0)
EOF

# A scene at temperature > 0 is refused before any run, with a message.
sed 's/^temperature: 0$/temperature: 0.5/' "$work/kelvin.yaml" > "$work/thermal.yaml"
set +e
"$py" "$harness" "$selm" "$work/thermal.yaml" --out "$work/thermal" \
  --config "imex ARK324L2SA step=0.05" > "$work/thermal.txt" 2>&1
code=$?
set -e
[ $code -eq 2 ] || fail "a scene with temperature > 0: exit $code, expected 2: $(cat "$work/thermal.txt")"
grep -q "temperature is 0.5" "$work/thermal.txt" ||
  fail "a scene with temperature > 0: no clear message: $(cat "$work/thermal.txt")"
ls "$work/thermal"/*.h5 > /dev/null 2>&1 && fail "a scene with temperature > 0 was run"
echo "work_precision_check: ok"
