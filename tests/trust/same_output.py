"""Exit 0 if two selm outputs hold the same rows, snapshots, particles and events,
bit for bit (usage: same_output.py REFERENCE CANDIDATE)."""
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
    status = b.attrs["status"].decode() if isinstance(b.attrs["status"], bytes) else b.attrs["status"]
    if status != "completed":
        bad.append(f"status {status!r}")
    if bad:
        print("differs:", ", ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
