#!/usr/bin/env bash
# The bond graphs `selm check` prints and the output's /particles/networks/<k> agree,
# for all_structures.yaml's closed gel (loops winding along x) and its structure file
# (a triangle: one loop inside the box); the other structures have no group; and
# selmio's SelmOutput.networks reads them; a continuation to a new file records the
# structure as built.
#
#   networks_output.sh SELM_BINARY SCENE_DIR
selm=$1
scenes=$(cd "$2" && pwd)
source "$(dirname "$0")/common.sh"

"$selm" check "$scenes/all_structures.yaml" > check.txt || fail "selm check failed"
"$selm" run "$scenes/all_structures.yaml" -o out.h5 -q || fail "selm run failed"
/usr/bin/python3 - check.txt out.h5 "$(cd "$(dirname "$0")/../../notebooks" && pwd)" <<'PY' || fail "the output's networks do not match selm check"
import re, sys, h5py
sys.path.insert(0, sys.argv[3])
import selmio
lines = [l for l in open(sys.argv[1]) if re.match(r"\s+structures\[\d+\] \(", l)]
with h5py.File(sys.argv[2], "r") as f:
    nets = f["particles/networks"]
    ok = sorted(nets.keys(), key=int) == ["4", "5"] and len(lines) == 2
    for line in lines:
        k = re.search(r"structures\[(\d+)\]", line).group(1)
        a = nets[k].attrs
        m = re.search(r"(\d+) particles, (\d+) bonds in (\d+) pieces?; (\d+) independent "
                      r"loops?(?:, winding along ([xyz, ]+))?;", line)
        axes = (m.group(5) or "").replace(", ", "")
        got = (a["particles"], a["bonds"], a["pieces"], a["loops"],
               a["winds_along"].decode() if isinstance(a["winds_along"], bytes)
               else a["winds_along"])
        want = (int(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4)), axes)
        print(f"structures[{k}]: output {got}, selm check {want}")
        ok &= tuple(got) == want
    ok &= nets["4"].attrs["loops"] > 0 and nets["4"].attrs["winds_along"] not in ("", b"")
with selmio.open(sys.argv[2]) as out:
    print(f"selmio: {out.networks}")
    ok &= sorted(out.networks) == [4, 5] and out.networks[4]["winds_along"] == "x" \
        and out.networks[5]["loops"] == 1 and out.metadata()["networks"] == out.networks
sys.exit(0 if ok else 1)
PY
# A continuation to a new file describes the structure as built, not what is left
# of it: breaks_scene.yaml's 40 dimers of wells break (38 of them in the run), and
# the output resumed from the final checkpoint records the same 40 bonds.
sed "s#path: breaks.yaml#path: $scenes/breaks.yaml#" "$scenes/breaks_scene.yaml" > breaks.yaml
"$selm" run breaks.yaml -o first.h5 -q || fail "breaks_scene.yaml failed"
"$selm" run breaks.yaml --resume first.h5.ckpt -o again.h5 -q || fail "its continuation failed"
/usr/bin/python3 - first.h5 again.h5 <<'PY' || fail "the continuation's network differs"
import sys, h5py
a, b = (dict(h5py.File(p, "r")["particles/networks/0"].attrs) for p in sys.argv[1:3])
broke = h5py.File(sys.argv[1], "r")["run_statistics"].attrs["bond_breaks"]
print(f"run: {a} ({broke} breaks); continuation: {b}")
sys.exit(0 if a == b and a["bonds"] == 40 and broke > 0 else 1)
PY
echo "networks_output: ok"
