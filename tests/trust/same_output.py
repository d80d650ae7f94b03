"""Exit 0 if two selm outputs hold the same rows, snapshots, particles and events,
bit for bit, and the same run statistics of the whole run that a resumed run must
carry over (step count, remaps, bond breaks, FENE retries, bond reach, variates)
(usage: same_output.py REFERENCE CANDIDATE)."""
import sys

import h5py
import numpy as np


def main(ref, cand):
    a, b = h5py.File(ref, "r"), h5py.File(cand, "r")
    bad = []
    for group in ("timeseries", "fields", "particles", "events/bond_breaks"):
        if group not in a:
            continue
        for name, ds in a[group].items():
            if not isinstance(ds, h5py.Dataset):
                continue
            other = b[group].get(name)
            if other is None or other.shape != ds.shape or not np.array_equal(ds[()], other[()]):
                bad.append(f"{group}/{name}")
    whole_run = ("steps", "remaps", "bond_breaks", "fene_retries", "bond_reach_max",
                 "bond_reach_near_fraction", "normal_variates")
    for key in whole_run:
        x, y = a["run_statistics"].attrs.get(key), b["run_statistics"].attrs.get(key)
        if x is None or y is None or x != y:
            bad.append(f"run_statistics {key} ({x} vs {y})")
    status = b.attrs["status"].decode() if isinstance(b.attrs["status"], bytes) else b.attrs["status"]
    if status != "completed":
        bad.append(f"status {status!r}")
    if bad:
        print("differs:", ", ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
