"""Unit test of selmio on a selm output file (the demo run by ctest), and of
selmio.sweep_summary on a sweep directory (the notebook's small sweep); with the
first, the Green-Kubo helpers on a synthetic stress whose G(t) is known.

    /usr/bin/python3 test_selmio.py OUT.h5
    /usr/bin/python3 test_selmio.py --sweep SWEEP_DIR

Checks the metadata and units, the shapes, that the helpers agree with the raw file
(u = w + U, node coordinates, profiles), and, for the start-up problem, that the
fluid is at rest at t = 0 in the frame of its mean velocity rate (N3 - 1) dx / 2,
U = rate z's node mean (which fixes the sign and origin of U).
Exits non-zero on the first failure.
"""

import csv
import io
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import selmio  # noqa: E402

SERIES = {"step", "t", "strain", "strain_lattice", "shear_rate", "kinetic_energy",
          "max_divergence", "solvent_stress_xz"}
STATS = {"steps", "step_attempts", "error_test_failures", "nonlinear_iterations",
         "nonlinear_convergence_failures",
         "rhs_explicit", "rhs_implicit", "linear_solves", "remaps",
         "remap_removed_energy_max", "ffts_step", "ffts_output", "wall_seconds",
         "last_step_size"}


def check(cond, what):
    if not cond:
        raise AssertionError(what)
    print(f"ok  {what}")


def main(path):
    with selmio.open(path) as out, h5py.File(path, "r") as raw:
        # --- metadata
        check(out.status == "completed" and out.completed, f"status {out.status!r}")
        check(out.sweep_point is None, "a plain run is no sweep point")
        check(bool(out.version) and bool(out.git) and bool(out.created), "version")
        check(len(out.scene_text) > 0 and isinstance(out.scene_text, str), "scene text")
        u = out.units
        check({"system", "length", "time", "mass", "temperature", "k_B"} <= set(u),
              "units keys")
        check(all(isinstance(u[k], str) for k in ("length", "time", "mass")),
              "unit strings decoded")
        g = out.grid
        n1, n2, n3 = g["N"]
        dx = g["dx"]
        check(np.allclose(g["L"], np.array(g["N"]) * dx), "L = N dx")
        check(g["zbar"] == 0, "zbar = 0 (U = rate z)")
        check({"viscosity", "density", "temperature"} <= set(out.fluid), "fluid keys")
        check({"protocol", "rate", "amplitude", "omega", "start"} <= set(out.shear),
              "shear keys")
        check(STATS <= set(out.run_statistics), "run statistics keys")
        check((out.fluid["temperature"] > 0) == bool(out.noise),
              "noise attributes exactly at temperature > 0")
        if "noise" in raw:
            check(out.noise["scheme"] in ("fdt", "em", "exp", "brownian"), "noise scheme")
        meta = out.metadata()
        check(meta["grid"]["N"] == g["N"] and meta["status"] == out.status, "metadata")

        # --- units from the file
        tu = out.timeseries_units()
        L_, T_, M_ = u["length"], u["time"], u["mass"]
        check(tu["t"] == T_ and tu["shear_rate"] == f"{T_}^-1"
              and tu["kinetic_energy"] == f"{M_} {L_}^2 {T_}^-2"
              and tu["max_divergence"] == f"{T_}^-1" and tu["strain"] == "1",
              f"time-series units {tu}")
        check(out.velocity_units == f"{L_} {T_}^-1", "velocity units")

        # --- time series
        ts = out.timeseries()
        nrow = len(ts["t"])
        check(set(ts) == SERIES and all(len(v) == nrow for v in ts.values()),
              "time-series columns")
        check(ts["step"].dtype.kind == "i" and np.all(np.diff(ts["t"]) > 0),
              "steps are ints, t increases")
        check(np.allclose(ts["strain"], selmio.strain(out.shear, ts["t"]),
                          rtol=1e-12, atol=1e-12), "strain = S(t)")
        check(np.allclose(ts["shear_rate"], out.shear_rate(ts["t"]), rtol=1e-12,
                          atol=0), "shear_rate from the protocol")
        branch = ts["strain"] - ts["strain_lattice"]
        check(np.allclose(branch, np.rint(branch), atol=1e-9)
              and np.all(np.abs(ts["strain_lattice"]) <= 0.5 + 1e-9),
              "lattice strain = S - integer, in [-1/2, 1/2]")
        if out.shear["protocol"] == "steady":
            check(out.run_statistics["remaps"] == abs(round(branch[-1] - branch[0])),
                  "remaps counted")
        check(out.run_statistics["steps"] == ts["step"][-1], "steps = last row's step")

        # --- snapshots
        n = out.n_snapshots
        shape = (3, n1, n2, n3)
        info = out.snapshot_info()
        check(set(info) == {"step", "t", "strain", "strain_lattice"}
              and all(len(v) == n for v in info.values()), "snapshot metadata")
        check(n >= 1 and out.w().shape == (n,) + shape and out.w(-1).shape == shape,
              f"w shapes ({n} snapshots of {shape})")
        check(np.array_equal(out.w(-1), raw["fields/velocity"][n - 1]), "w(-1) is raw")
        check(np.isclose(out.snapshot_times[-1], ts["t"][-1]), "last snapshot at t_end")

        # --- u = w + U, coordinates, profiles
        zc = np.arange(n3) * dx - g["zbar"]
        allu = out.velocity()
        for i in range(n):
            t = out.snapshot_times[i]
            rate = float(out.shear_rate(t))
            wraw = raw["fields/velocity"][i]
            ui = out.velocity(i)
            expect = wraw.copy()
            expect[0] += rate * zc[None, None, :]
            if not (np.allclose(ui, expect, rtol=0, atol=1e-12 * (1 + abs(rate) * g["L"][2]))
                    and np.array_equal(ui[1:], wraw[1:])
                    and np.allclose(allu[i], ui, rtol=0, atol=0)):
                check(False, f"u = w + U at snapshot {i}")
            U = out.background(i)
            if not np.allclose(ui - wraw, U, rtol=0, atol=1e-12):
                check(False, f"background at snapshot {i}")
            z, ux = out.profile_ux(i)
            if not np.allclose(ux, ui[0].mean(axis=(0, 1)), rtol=0, atol=1e-12):
                check(False, f"profile at snapshot {i}")
        check(True, "u = w + U, background and profiles at every snapshot")
        z, uxall = out.profile_ux()
        check(uxall.shape == (n, n3) and np.allclose(z, np.arange(n3) * dx),
              "profile_ux() shapes")
        k = n // 2
        x, y, zz = out.node_coordinates(k)
        s = out.snapshot_lattice_strains[k]
        ii, jj, kk = np.meshgrid(np.arange(n1), np.arange(n2), np.arange(n3),
                                 indexing="ij")
        check(x.shape == (n1, n2, n3)
              and np.allclose(x, ii * dx + s * kk * dx) and np.allclose(y, jj * dx)
              and np.allclose(zz, kk * dx), f"node coordinates at s = {s:.3g}")
        xw = out.node_coordinates(k, wrap=True)[0]
        check(np.all((xw >= 0) & (xw < g["L"][0])), "wrapped x in [0, L1)")

        # --- the start-up problem: at rest at t = 0, moving at U's node mean
        if out.shear["start"] == "rest" and out.snapshot_times[0] == 0:
            V = abs(out.shear_rate(0.0)) * g["L"][2]
            u0 = out.velocity(0)
            mean = out.shear_rate(0.0) * (n3 - 1) * dx / 2
            check(np.max(np.abs(u0[0] - mean)) < 1e-12 * V
                  and np.max(np.abs(u0[2])) < 1e-12 * V,
                  "fluid at rest at t = 0 (u_x = rate (N3 - 1) dx / 2, u_z = 0)")
            if out.name == "demo":  # the scene's shearing wave: u_y = cos(2 pi (i + 2k)/N)
                wave = np.cos(2 * np.pi * (ii / n1 + 2 * kk / n3))
                check(np.allclose(u0[1], wave, atol=1e-12), "demo's initial Kelvin wave")
        with selmio.open(path) as again:
            again_ts = again.timeseries()
        check(np.array_equal(again_ts["t"], ts["t"]), "reopen")
        try:
            out.relaxation_modulus(max_lag=1.0)
            check(False, "Green-Kubo refuses the demo (sheared, no stress columns)")
        except ValueError as e:
            check(out.path in str(e), "Green-Kubo refuses the demo (sheared, no stress "
                  "columns), naming the file")
    print("selmio_unit: all checks passed")


OSC_COLUMNS = ["value", "completed", "G1", "G1_se", "G2", "G2_se", "G1_solvent",
               "G1_solvent_se", "G2_solvent", "G2_solvent_se", "t_transient",
               "periods", "blocks"]


def period_fits(t, y, w, g0, t_start, periods):
    """G', G'' as the mean of per-period least-squares fits (rheology.c's rule:
    period k holds the rows from t_start + k P - dt/2 on, P = 2 pi / w)."""
    P, dt = 2 * np.pi / w, (t[-1] - t[0]) / (len(t) - 1)
    fits = []
    for k in range(periods):
        m = (t >= t_start + k * P - dt / 2) & (t < t_start + (k + 1) * P - dt / 2)
        A = np.c_[g0 * np.sin(w * t[m]), g0 * np.cos(w * t[m]), np.ones(m.sum())]
        fits.append(np.linalg.lstsq(A, y[m], rcond=None)[0])
    return np.array(fits)[:, :2].mean(axis=0)


def main_sweep(directory):
    s = selmio.sweep_summary(directory)
    n = len(s["value"])
    check(s["protocol"] == "oscillatory" and s["parameter"] == "shear.omega",
          f"protocol {s['protocol']!r}, parameter {s['parameter']!r}")
    check(s["columns"] == OSC_COLUMNS, "oscillatory columns in the file's order")
    check(all(len(s[c]) == n for c in OSC_COLUMNS) and n >= 2, f"{n} points")
    with h5py.File(os.path.join(directory, "summary.h5"), "r") as f:
        check([x.decode() for x in f["status"][()]] == ["completed"] * n
              and len(f["note"]) == n and f.attrs["transient"] == -1
              and len(f.attrs["selm_git"]) > 0, "summary.h5 status, note, attributes")
    check(s["completed"].dtype == bool and s["completed"].all()
          and list(s["status"]) == ["completed"] * n and not any(s["note"]),
          "every point completed and fitted")
    check(bool(s["selm_version"]) and "sweep:" in s["scene"]
          and s["scene_file"].endswith(".yaml"), "attributes and scene text")
    check([os.path.basename(f) for f in s["files"]]
          == [f"point_{i:03d}.h5" for i in range(n)]
          and all(os.path.exists(f) for f in s["files"]), "point files")
    check(np.all(np.isfinite(s["G1"])) and np.all(s["G2"] > 0)
          and np.all(s["G1_se"] > 0) and np.all(s["G2_se"] > 0), "moduli and errors")
    # the CSV and the HDF5 summary agree (the CSV has 10 significant digits)
    with io.open(os.path.join(directory, "summary.csv"), newline="") as fc:
        rows = list(csv.reader(fc))
    check(rows[0][:2] == ["point", "shear.omega"]
          and rows[0][2:-3] == OSC_COLUMNS[1:]
          and rows[0][-3:] == ["status", "file", "note"] and len(rows) == n + 1,
          "CSV header")
    csv_num = np.array([[float(x) for x in r[1:-3]] for r in rows[1:]])
    h5_num = np.array([s[c] for c in OSC_COLUMNS]).T
    check(np.allclose(csv_num, h5_num, rtol=1e-9, atol=0), "CSV = summary.h5")
    for i, path in enumerate(s["files"]):
        with selmio.open(path) as out:
            w, g0 = out.shear["omega"], out.shear["amplitude"]
            mu = out.fluid["viscosity"]
            ts = out.timeseries()
            if w != s["value"][i] or out.status != "completed":
                check(False, f"point {i}: omega {w}, status {out.status!r}")
            if out.sweep_point != ("shear.omega", i, s["value"][i]):
                check(False, f"point {i}: sweep_point {out.sweep_point}")
            G1, G2 = period_fits(ts["t"], ts["stress_xz"], w, g0, s["t_transient"][i],
                                 int(s["periods"][i]))
        if not (np.isclose(G1, s["G1"][i], rtol=1e-8, atol=1e-12)
                and np.isclose(G2, s["G2"][i], rtol=1e-8, atol=1e-12)):
            check(False, f"point {i}: numpy fit G' {G1}, G'' {G2} vs the summary's "
                  f"{s['G1'][i]}, {s['G2'][i]}")
        if not (abs(s["G1_solvent"][i]) < 1e-9 * mu * w
                and abs(s["G2_solvent"][i] - mu * w) < 1e-9 * mu * w):
            check(False, f"point {i}: solvent G' {s['G1_solvent'][i]}, "
                  f"G'' {s['G2_solvent'][i]} vs mu w = {mu * w}")
    check(True, "each point: omega, status, sweep_point, G' and G'' refitted with numpy, "
          "solvent G'' = mu w")
    # the wrong kind of file or directory is named as such, not a KeyError
    wrong = [(selmio.open, os.path.join(directory, "summary.h5"), "a sweep summary"),
             (selmio.open, directory, "a directory"),
             (selmio.sweep_summary, s["files"][0], "not a sweep directory")]
    for fn, arg, says in wrong:
        try:
            fn(arg)
            check(False, f"{fn.__name__}({arg}) did not refuse")
        except ValueError as e:
            check(says in str(e), f"{fn.__name__}({arg}): {e}")
    check(True, "selmio.open on a summary or a directory and sweep_summary on a point "
          "say what they were given")
    print("selmio_sweep: all checks passed")


def main_green_kubo():
    """relaxation_modulus, relaxation_moduli and relaxation_estimates on a synthetic
    equilibrium stress:
    s = (A + A^T)/2 with the nine entries of A independent Ornstein-Uhlenbeck
    processes (variance sd^2, time tau; sampled exactly). Then sum_ab <P_ab(t)
    P_ab(0)> = 5 sd^2 exp(-t/tau) for the traceless part P, so G(t) = V sd^2 /
    (2 kT) exp(-t/tau): a Maxwell model with G0 = V sd^2 / (2 kT), whose G', G'' and
    eta_0 = G0 tau are known. Each estimate must lie within 4 standard errors (from
    the spread of 16 blocks) of the exact value, and each standard error below 3%
    of it (of G0 for G(t)), so that a normalization wrong by 10% fails."""
    rng = np.random.default_rng(7)
    V, kT, sd, tau, dt, rows, blocks = 1000.0, 2.0, 0.1, 10.0, 0.5, 640000, 16
    c = np.exp(-dt / tau)
    xi = rng.standard_normal((rows, 3, 3)) * sd * np.sqrt(1 - c * c)
    A = np.empty_like(xi)
    A[0] = rng.standard_normal((3, 3)) * sd
    for n in range(1, rows):
        A[n] = c * A[n - 1] + xi[n]
    S = (A + A.transpose(0, 2, 1)) / 2
    idx = {"xx": (0, 0), "xy": (0, 1), "xz": (0, 2), "yy": (1, 1), "yz": (1, 2),
           "zz": (2, 2)}
    stress = {f"stress_{k}": S[:, i, j] for k, (i, j) in idx.items()}
    t = np.arange(rows) * dt
    r = selmio.relaxation_modulus(t, stress, V, kT, max_lag=10 * tau, blocks=blocks)
    G0 = V * sd * sd / (2 * kT)
    lag, G = r["lag"], r["G"]

    def within(what, value, se, exact, scale=None):
        ok = abs(value - exact) <= 4 * se and se < 0.03 * abs(scale or exact)
        check(ok, f"{what} = {value:.5g} +- {se:.2g}, exact {exact:.5g}")

    for k in (0, int(tau / dt), int(2 * tau / dt)):
        within(f"G({lag[k]:g})", G[k], r["G_se"][k], G0 * np.exp(-lag[k] / tau),
               G0)
    w = np.array([0.5, 1, 2]) / tau
    e = selmio.relaxation_estimates(r, w)
    within("eta_0", e["eta0"], e["eta0_se"], G0 * tau * (1 - np.exp(-lag[-1] / tau)))
    G1, se1, G2, se2 = e["G1"], e["G1_se"], e["G2"], e["G2_se"]
    wt = w * tau
    for i in range(len(w)):
        d = 1 + wt[i] ** 2
        within(f"G'(w tau = {wt[i]:g})", G1[i], se1[i], G0 * wt[i] ** 2 / d)
        within(f"G''(w tau = {wt[i]:g})", G2[i], se2[i], G0 * wt[i] / d)
    check(np.allclose(selmio.relaxation_moduli(lag, G, w[1]), (G1[1], G2[1])),
          "a scalar omega gives the same moduli")
    # the cut where G falls below its SE: past a few tau here, and the cut eta_0 still
    # within 4 SE of the exact integral to the cut
    rc, decayed = selmio.relaxation_cut(r)
    k = len(rc["lag"]) - 1
    check(decayed and 2 * tau < rc["lag"][-1] < 10 * tau
          and rc["G"][k] < rc["G_se"][k] and np.all(rc["G"][:k] >= rc["G_se"][:k]),
          f"relaxation_cut at t = {rc['lag'][-1]:g} (tau = {tau:g})")
    ec = selmio.relaxation_estimates(rc, w)
    within("eta_0 (cut)", ec["eta0"], ec["eta0_se"],
           G0 * tau * (1 - np.exp(-rc["lag"][-1] / tau)))
    short = {key: v[..., :int(tau / dt)] for key, v in r.items()}
    check(not selmio.relaxation_cut(short)[1], "a G cut short of its decay says so")
    try:
        selmio.relaxation_modulus(t[:1000], stress, V, kT, max_lag=10 * tau,
                                  blocks=blocks)
        check(False, "blocks shorter than 4 max_lag are refused")
    except ValueError:
        check(True, "blocks shorter than 4 max_lag are refused")
    print("selmio green-kubo: all checks passed")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--sweep":
        main_sweep(sys.argv[2])
    elif len(sys.argv) == 2:
        main(sys.argv[1])
        main_green_kubo()
    else:
        sys.exit("usage: test_selmio.py OUT.h5 | test_selmio.py --sweep SWEEP_DIR")
