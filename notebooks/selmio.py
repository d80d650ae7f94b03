"""selmio: read the HDF5 output of selm (numpy + h5py only).

The file layout is documented in docs/output-format.md. In short:

* the root attributes hold the version and the run's ``status``
  ("completed", or "failed: <reason>");
* ``/scene`` is the text of the scene the run was made from;
* ``/units``, ``/grid``, ``/fluid``, ``/shear``, ``/integrator`` hold parameters;
* ``/timeseries/<column>`` are 1-D series at the output cadence;
* ``/fields/{step,t,strain,strain_lattice}`` describe the snapshots and
  ``/fields/velocity`` holds them, shape (snapshot, component, i, j, k);
* ``/run_statistics`` is written when the run ends.

The stored velocity is **w**, the periodic part of the velocity on the sheared
lattice. The lab velocity is u = w + U with the background shear
U = shear_rate(t) (z - zbar) e_x, with zbar from /grid (0: U = shear_rate(t) z,
zero on the plane where the lattice is at rest; files of earlier versions have
(N3 - 1) dx / 2). Node (i, j, k) sits at q = (i, j, k) dx in the
sheared frame, i.e. at the lab point x = q1 + s q3, y = q2, z = q3, where s is the
*lattice* strain of the snapshot (the unwrapped strain minus the number of remaps,
in [-1/2, 1/2]).

All numbers are in the unit system of the file (``SelmOutput.units``); the unit
strings of the series and fields are read from the file.

Example::

    import selmio
    with selmio.open("demo.h5") as out:
        print(out.status, out.grid["N"])
        ts = out.timeseries()                 # dict of numpy arrays
        z, ux = out.profile_ux()              # u_x(z) at every snapshot

A sweep directory (``selm sweep``) is read with ``sweep_summary``::

    s = selmio.sweep_summary("hookean_sweep")  # dict: columns and attributes
    w, G1, G1_se = s["value"], s["G1"], s["G1_se"]
    with selmio.open(s["files"][0]) as point:  # one point's output
        ts = point.timeseries()
"""

import csv
import io
import os

import h5py
import numpy as np

__all__ = [
    "SelmOutput",
    "node_coordinates",
    "background_velocity",
    "relaxation_modulus",
    "relaxation_estimates",
    "relaxation_moduli",
    "shear_rate",
    "strain",
    "sweep_summary",
]


# --- small helpers ------------------------------------------------------------------


def _value(v):
    """An attribute value as a plain Python object (str, int, float or ndarray)."""
    if isinstance(v, bytes):
        return v.decode("utf-8")
    if isinstance(v, np.ndarray):
        if v.dtype.kind == "S":
            return np.char.decode(v, "utf-8")
        return v.copy()
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, np.floating):
        return float(v)
    return v


def _attrs(obj):
    """All attributes of an HDF5 object as a dict of plain values."""
    return {k: _value(v) for k, v in obj.attrs.items()}


def shear_rate(shear, t):
    """Shear rate at time(s) t for a shear-protocol dict (``SelmOutput.shear``).

    none: 0; steady: ``rate``; oscillatory: ``amplitude * omega * cos(omega t)``
    (strain S = amplitude sin(omega t)). Units: 1/time of the file.
    """
    t = np.asarray(t, dtype=float)
    kind = shear["protocol"]
    if kind == "none":
        return np.zeros_like(t)
    if kind == "steady":
        return np.full_like(t, shear["rate"])
    if kind == "oscillatory":
        return shear["amplitude"] * shear["omega"] * np.cos(shear["omega"] * t)
    raise ValueError(f"unknown shear protocol {kind!r}")


def strain(shear, t):
    """Unwrapped strain S(t) = int_0^t shear_rate for a shear-protocol dict."""
    t = np.asarray(t, dtype=float)
    kind = shear["protocol"]
    if kind == "none":
        return np.zeros_like(t)
    if kind == "steady":
        return shear["rate"] * t
    if kind == "oscillatory":
        return shear["amplitude"] * np.sin(shear["omega"] * t)
    raise ValueError(f"unknown shear protocol {kind!r}")


def node_coordinates(grid, s, wrap=False):
    """Lab-frame coordinates (x, y, z) of the lattice nodes at lattice strain s.

    grid is a dict with ``N`` and ``dx`` (``SelmOutput.grid``). Node (i, j, k) has
    sheared-frame coordinates q = (i, j, k) dx and lab coordinates
    x = q1 + s q3, y = q2, z = q3. Returns three arrays of shape (N1, N2, N3), in
    the file's length unit. With wrap=True, x is reduced modulo L1 (the periodic
    image in [0, L1)); by default the nodes fill the sheared parallelogram.
    """
    n1, n2, n3 = (int(n) for n in grid["N"])
    dx = float(grid["dx"])
    q1, q2, q3 = np.meshgrid(
        np.arange(n1) * dx, np.arange(n2) * dx, np.arange(n3) * dx, indexing="ij"
    )
    x = q1 + s * q3
    if wrap:
        x = np.mod(x, n1 * dx)
    return x, q2, q3


def background_velocity(grid, rate):
    """Background shear U = rate (z - zbar) e_x on the nodes, shape (3, N1, N2, N3).

    rate is the shear rate at the time of interest; zbar is read from the grid dict
    (0, or (N3 - 1) dx / 2 in files of earlier versions).
    """
    n1, n2, n3 = (int(n) for n in grid["N"])
    z = np.arange(n3) * float(grid["dx"]) - float(grid["zbar"])
    u = np.zeros((3, n1, n2, n3))
    u[0] = rate * z[None, None, :]
    return u


# --- the output file ----------------------------------------------------------------


class SelmOutput:
    """One selm output file, opened read-only.

    Use as a context manager or call close(). Metadata are read once on opening;
    fields are read on demand, one snapshot at a time if asked so.
    """

    def __init__(self, path):
        self.path = str(path)
        if os.path.isdir(self.path):
            raise ValueError(f"{self.path}: a directory; a sweep directory is read with "
                             "selmio.sweep_summary(DIR)")
        self._f = h5py.File(self.path, "r")
        f = self._f
        if "units" not in f or "grid" not in f:
            if "checkpoint" in f:
                what = ("a selm checkpoint, not a run's output: open the output it "
                        "belongs to (selm run SCENE --resume this file continues it)")
            elif "summary" in f:
                what = ("a sweep summary: read its directory with "
                        "selmio.sweep_summary(DIR), a point with selmio.open(point_<i>.h5)")
            else:
                what = "not a selm run output (no /units and /grid)"
            f.close()
            raise ValueError(f"{self.path}: {what}")
        root = _attrs(f)
        #: selm version that wrote the file, e.g. "0.1.0".
        self.version = root.get("selm_version", "")
        #: ``git describe`` of the build that wrote the file.
        self.git = root.get("selm_git", "")
        #: UTC creation time, ISO 8601.
        self.created = root.get("created", "")
        #: Scene name and the scene file it came from.
        self.name = root.get("name", "")
        self.scene_file = root.get("scene_file", "")
        #: "completed"; "failed: <reason>" (the time series ends with the last good
        #: state, as does the last snapshot); "interrupted at step N, ...; continue
        #: with --resume CKPT" after SIGINT/SIGTERM; "running" only in a file whose
        #: run did not end.
        self.status = root.get("status", "")
        #: A point of ``selm sweep``: (parameter, index, value); None otherwise.
        self.sweep_point = ((root["sweep_parameter"], int(root["sweep_index"]),
                             float(root["sweep_value"]))
                            if "sweep_parameter" in root else None)
        #: Full text of the scene (YAML).
        self.scene_text = _value(f["scene"][()]) if "scene" in f else ""
        #: Unit system: system, length, time, mass, temperature (strings), k_B.
        self.units = _attrs(f["units"])
        #: Lattice: N (3 ints), dx, L (3 floats), zbar, nodes (a description).
        self.grid = _attrs(f["grid"])
        self.grid["N"] = tuple(int(n) for n in np.atleast_1d(self.grid["N"]))
        self.grid["L"] = np.atleast_1d(np.asarray(self.grid["L"], dtype=float))
        #: Fluid: viscosity, density, temperature.
        self.fluid = _attrs(f["fluid"])
        #: Shear protocol: protocol, rate, amplitude, omega, start, background.
        self.shear = _attrs(f["shear"])
        #: Noise: scheme ("fdt", "em", "exp"; "brownian" overdamped), seed,
        #: base_step, C0; empty at temperature 0.
        self.noise = _attrs(f["noise"]) if "noise" in f else {}
        #: Integrator: method, step (0 = adaptive), rtol, atol.
        self.integrator = _attrs(f["integrator"]) if "integrator" in f else {}
        #: Run statistics (empty if the run did not end).
        self.run_statistics = (
            _attrs(f["run_statistics"]) if "run_statistics" in f else {}
        )
        #: Bond graph of each gel and structure file as built, by its index in the
        #: scene's structures: particles, bonds, pieces, loops, winding_rank,
        #: winds_along ("" or some of "xyz"). Empty without such structures.
        nets = f["particles/networks"] if "particles/networks" in f else {}
        self.networks = {int(k): _attrs(g) for k, g in nets.items()}

    # context manager
    def close(self):
        """Close the file."""
        self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        n = "x".join(str(k) for k in self.grid["N"])
        return (
            f"<SelmOutput {self.path!r}: {self.name} {n}, status {self.status!r}, "
            f"{self.n_snapshots} snapshots>"
        )

    @property
    def completed(self):
        """True if the run finished normally."""
        return self.status == "completed"

    @property
    def h5(self):
        """The underlying h5py.File (read-only), for anything not wrapped here."""
        return self._f

    # --- units ---

    def parameter_units(self):
        """Units of the scalar parameters, composed from ``/units`` (the file stores
        unit strings only on datasets)."""
        u = self.units
        m, l, t, temp = u["mass"], u["length"], u["time"], u["temperature"]
        return {
            "dx": l,
            "L": l,
            "zbar": l,
            "viscosity": f"{m} {l}^-1 {t}^-1",
            "density": f"{m} {l}^-3",
            "temperature": temp,
            "k_B": f"{m} {l}^2 {t}^-2 {temp}^-1",
            "rate": f"{t}^-1",
            "omega": f"{t}^-1",
            "amplitude": "1",
            "step": t,
            "atol": f"{l} {t}^-1",
            "rtol": "1",
            "wall_seconds": "s",
            "last_step_size": t,
        }

    def metadata(self):
        """Everything but the data, as one nested dict."""
        return {
            "path": self.path,
            "version": self.version,
            "git": self.git,
            "created": self.created,
            "name": self.name,
            "scene_file": self.scene_file,
            "status": self.status,
            "units": dict(self.units),
            "grid": dict(self.grid),
            "fluid": dict(self.fluid),
            "shear": dict(self.shear),
            "integrator": dict(self.integrator),
            "run_statistics": dict(self.run_statistics),
            "networks": {k: dict(v) for k, v in self.networks.items()},
        }

    # --- time series ---

    def _columns(self, group):
        g = self._f[group]
        out, units = {}, {}
        for name, d in g.items():
            if not isinstance(d, h5py.Dataset) or d.ndim != 1:
                continue
            a = d[()]
            if name == "step":
                a = np.rint(a).astype(np.int64)  # stored as float64
            out[name] = a
            units[name] = _value(d.attrs.get("units", ""))
        return out, units

    def timeseries(self):
        """The time series as a dict column -> 1-D array (one entry per row).

        Columns: step (int), t, strain (unwrapped S), strain_lattice (s), shear_rate,
        kinetic_energy (of w, (rho/2) sum |w|^2 dx^3), max_divergence. Units in
        ``timeseries_units()``.
        """
        return self._columns("timeseries")[0]

    def relaxation_modulus(self, max_lag, blocks=8):
        """Green-Kubo G(t) of this run's particle stress (``relaxation_modulus``),
        with V the box volume and kT = k_B T of the file. The run must be an
        unsheared run at T > 0, in equilibrium from its first row (or pass the
        rows you keep to the module function)."""
        if self.shear.get("protocol") != "none":
            raise ValueError(f"{self.path}: Green-Kubo needs an unsheared run "
                             f"(shear protocol is {self.shear.get('protocol')!r})")
        kT = float(self.units["k_B"]) * float(self.fluid["temperature"])
        ts = self.timeseries()
        missing = [c for c in STRESS_COLUMNS if c not in ts]
        if kT <= 0 or missing:
            raise ValueError(f"{self.path}: Green-Kubo needs T > 0 and the stress "
                             f"columns (missing: {', '.join(missing) or 'none'})")
        volume = float(np.prod(self.grid["L"]))
        return relaxation_modulus(ts["t"], ts, volume, kT, max_lag, blocks)

    def timeseries_units(self):
        """Unit string of each time-series column, as stored in the file."""
        return self._columns("timeseries")[1]

    # --- snapshots ---

    @property
    def n_snapshots(self):
        """Number of stored field snapshots."""
        return int(self._f["fields/velocity"].shape[0]) if "fields/velocity" in self._f else 0

    def snapshot_info(self):
        """Per-snapshot metadata: dict with step (int), t, strain, strain_lattice."""
        return self._columns("fields")[0]

    @property
    def snapshot_times(self):
        """Times of the snapshots."""
        return self._f["fields/t"][()]

    @property
    def snapshot_strains(self):
        """Unwrapped strains S(t) of the snapshots."""
        return self._f["fields/strain"][()]

    @property
    def snapshot_lattice_strains(self):
        """Lattice strains s of the snapshots (S minus the remaps, in [-1/2, 1/2]);
        these define where the nodes are in the lab."""
        return self._f["fields/strain_lattice"][()]

    @property
    def velocity_units(self):
        """Unit string of the stored velocity."""
        return _value(self._f["fields/velocity"].attrs["units"])

    def w(self, index=None):
        """Stored velocity w = u - U on the sheared lattice.

        index None: all snapshots, shape (n, 3, N1, N2, N3); an int (negative
        counts from the end): one snapshot, shape (3, N1, N2, N3). Axis 1 / 0 is
        the component (x, y, z); the last three axes are the node indices i, j, k.
        """
        d = self._f["fields/velocity"]
        return d[()] if index is None else d[self._index(index)]

    def _index(self, index):
        n = self.n_snapshots
        i = int(index)
        if not -n <= i < n:
            raise IndexError(f"snapshot {index} out of range ({n} snapshots)")
        return i % n

    def shear_rate(self, t):
        """Shear rate at time(s) t from the file's shear protocol."""
        return shear_rate(self.shear, t)

    def node_coordinates(self, index, wrap=False):
        """Lab coordinates (x, y, z) of the nodes for snapshot index, each
        (N1, N2, N3); see the module function node_coordinates."""
        s = self.snapshot_lattice_strains[self._index(index)]
        return node_coordinates(self.grid, s, wrap=wrap)

    def background(self, index):
        """Background shear U = shear_rate(t) (z - zbar) e_x at snapshot index,
        shape (3, N1, N2, N3)."""
        t = self.snapshot_times[self._index(index)]
        return background_velocity(self.grid, float(self.shear_rate(t)))

    def velocity(self, index=None):
        """Lab velocity u = w + U at the nodes.

        Same shapes as w(index). The nodes are where node_coordinates(index) says.
        """
        if index is None:
            w = self.w()
            for i in range(w.shape[0]):
                w[i] += self.background(i)
            return w
        return self.w(self._index(index)) + self.background(index)

    def profile_ux(self, index=None):
        """Plane-averaged u_x(z): the mean of u_x over each lattice plane k.

        A lattice plane of fixed k is the lab plane z = k dx (the shear moves
        nodes only along x), so this is the lab-frame profile. Returns (z, ux):
        z of shape (N3,), and ux of shape (N3,) for one snapshot or (n, N3) for
        all (index None).
        """
        n3, dx = self.grid["N"][2], float(self.grid["dx"])
        z = np.arange(n3) * dx
        zc = z - float(self.grid["zbar"])
        d = self._f["fields/velocity"]
        if index is None:
            wx = np.stack([d[i, 0].mean(axis=(0, 1)) for i in range(d.shape[0])])
            rate = self.shear_rate(self.snapshot_times)
            return z, wx + rate[:, None] * zc[None, :]
        i = self._index(index)
        wx = d[i, 0].mean(axis=(0, 1))
        return z, wx + float(self.shear_rate(self.snapshot_times[i])) * zc


def open(path):  # noqa: A001 - selmio.open(path), like h5py.File; not in __all__
    """Open a selm output file; returns a SelmOutput (use it with ``with``)."""
    return SelmOutput(path)



# --- Green-Kubo linear viscoelasticity -----------------------------------------------

#: The stress columns of the time series (the particle stress, docs/output-format.md).
STRESS_COLUMNS = ("stress_xx", "stress_xy", "stress_xz", "stress_yy", "stress_yz",
                  "stress_zz")


def _autocorrelation(x, lags):
    """sum over the columns of x (rows = time) of (1/(n-k)) sum_t x[t+k] x[t], k < lags.

    No mean is subtracted (the caller's series has mean zero exactly)."""
    n = x.shape[0]
    f = np.fft.rfft(x, 2 * n, axis=0)
    c = np.fft.irfft(f * np.conj(f), 2 * n, axis=0)[:lags].sum(axis=1)
    return c / (n - np.arange(lags))


def relaxation_modulus(t, stress, volume, kT, max_lag, blocks=8):
    """Green-Kubo shear relaxation modulus G(t) of an equilibrium stress series.

    G(t) = V / (10 kT) sum_ab <P_ab(t) P_ab(0)>, P the traceless symmetric part of
    the stress: the isotropic average over its five independent shear components
    (Daivis and Evans, J. Chem. Phys. 100, 541 (1994)); for a single component it
    is V/kT <s_xz(t) s_xz(0)>. Linear response then gives the moduli of any
    small-amplitude shear (``relaxation_moduli``) and eta_0 = int G dt. This is
    exact in the overdamped regime, where the particle stress is all the stress that
    fluctuates (tests/studies/green_kubo.py checks it against sheared runs). In the
    fluctuating-fluid regime the fluid's own stress fluctuations, which the output
    does not hold, also couple to the shear, and G is the particles' part only.

    t: equally spaced times (rows); stress: a dict with the six columns of
    ``STRESS_COLUMNS`` (an unsheared run's ``timeseries()``); volume V, kT = k_B T.
    At equilibrium the mean of P is zero exactly, so no sample mean is subtracted
    (subtracting one would bias G by about -2 G(0) tau / T for a run of length T).
    The correlations are over all pairs of rows max_lag or less apart (by FFT).

    Returns a dict: ``lag`` (0, dt, ... up to max_lag), ``G``, ``G_blocks`` (G of
    each of ``blocks`` contiguous blocks of the run, shape (blocks, lags)) and
    ``G_se``, the standard error of G from the spread of the blocks. Pass
    ``G_blocks`` through ``relaxation_moduli`` for the standard error of a modulus.
    """
    t = np.asarray(t, dtype=float)
    dt = t[1] - t[0]
    if not np.allclose(np.diff(t), dt, rtol=1e-9, atol=0):
        raise ValueError("relaxation_modulus: the rows are not equally spaced in time")
    lags = int(np.floor(max_lag / dt + 1e-9)) + 1
    rows = len(t) // blocks
    if rows < 4 * lags:
        raise ValueError(f"relaxation_modulus: {blocks} blocks of {rows} rows are "
                         f"too short for {lags} lags (need 4 times as many rows)")
    s = {c: np.asarray(stress[c], dtype=float) for c in STRESS_COLUMNS}
    p = (s["stress_xx"] + s["stress_yy"] + s["stress_zz"]) / 3
    # the nine components of P: three traceless diagonal, the off-diagonal twice
    comps = np.stack([s["stress_xx"] - p, s["stress_yy"] - p, s["stress_zz"] - p,
                      s["stress_xy"], s["stress_xz"], s["stress_yz"]], axis=1)
    weight = np.array([1, 1, 1, 2, 2, 2], dtype=float)
    scale = volume / (10 * kT)

    def modulus(x):
        return scale * _autocorrelation(x * np.sqrt(weight), lags)

    g_blocks = np.array([modulus(comps[b * rows:(b + 1) * rows])
                         for b in range(blocks)])
    return {
        "lag": np.arange(lags) * dt,
        "G": modulus(comps),
        "G_blocks": g_blocks,
        "G_se": g_blocks.std(axis=0, ddof=1) / np.sqrt(blocks),
    }


def relaxation_moduli(lag, G, omega):
    """Storage and loss moduli from a relaxation modulus (linear response):
    G'(w) = w int_0^T G(t) sin(w t) dt, G''(w) = w int_0^T G(t) cos(w t) dt, with T
    the last lag (trapezoidal rule on the lags; choose T where G has decayed).

    G may be 1-D or have the lags on its last axis (e.g. ``G_blocks``); omega a
    scalar or 1-D. Returns (G1, G2) with shape G.shape[:-1] + omega's shape.
    (In the limit w -> 0, G''/w is eta_0 = ``np.trapz(G, lag)``.)
    """
    lag = np.asarray(lag, dtype=float)
    G = np.asarray(G, dtype=float)
    w = np.asarray(omega, dtype=float)
    if w.ndim > 1:
        raise ValueError("relaxation_moduli: omega must be a scalar or 1-D")
    wt = np.multiply.outer(w, lag)  # (omega, lags) or (lags,)
    g = G[..., None, :] if w.ndim else G
    G1 = w * np.trapz(g * np.sin(wt), lag, axis=-1)
    G2 = w * np.trapz(g * np.cos(wt), lag, axis=-1)
    return G1, G2



def relaxation_cut(gk):
    """A ``relaxation_modulus`` result cut at the first lag where G falls below its
    own standard error (past it G is noise, and integrating it only adds noise; a
    fixed cut before G has decayed truncates eta_0 and the low-frequency moduli).
    Returns (the cut result, decayed): decayed is False when G never falls that far,
    and the result is then the whole one (the run is too short for the integrals)."""
    below = np.flatnonzero(gk["G"] < gk["G_se"])
    cut = below[0] + 1 if below.size else len(gk["lag"])
    return {k: v[..., :cut] for k, v in gk.items()}, bool(below.size)


def relaxation_estimates(gk, omega):
    """eta_0, G'(omega), G''(omega) with standard errors from a ``relaxation_modulus``
    result: each from the whole run's G, its error from the spread of the blocks'
    (sd / sqrt(blocks)). Returns a dict: ``eta0``, ``eta0_se``, ``G1``, ``G1_se``,
    ``G2``, ``G2_se`` (the moduli shaped like omega)."""
    lag, G, B = gk["lag"], gk["G"], gk["G_blocks"]

    def se(x):
        return np.std(x, axis=0, ddof=1) / np.sqrt(len(B))

    G1, G2 = relaxation_moduli(lag, G, omega)
    B1, B2 = relaxation_moduli(lag, B, omega)
    return {"eta0": np.trapz(G, lag), "eta0_se": se(np.trapz(B, lag, axis=-1)),
            "G1": G1, "G1_se": se(B1), "G2": G2, "G2_se": se(B2)}

# --- sweep directories ----------------------------------------------------------


def sweep_summary(directory):
    """The summary of a sweep directory (``selm sweep``; docs/output-format.md).

    Reads ``DIR/summary.h5`` and, if present, ``DIR/summary.csv``. Returns a dict:

    * every ``/summary/<column>`` as a 1-D float64 array, one entry per point
      (row i is point i): ``value`` (the swept parameter), then the fits of the
      protocol: oscillatory ``G1``, ``G1_se``, ``G2``, ``G2_se``,
      ``G1_solvent`` ... ``G2_solvent_se``, ``t_transient``, ``periods``,
      ``blocks``; steady ``eta_p``, ``psi1``, ``M13``, ``trM``, ``tau_xz``,
      ``N1`` (each with ``_se``), ``t_transient``, ``samples``, ``blocks``. NaN
      where a point has no fit. ``completed`` is a bool array;
    * ``parameter`` (e.g. ``"shear.omega"``), ``protocol`` (``"none"``,
      ``"steady"``, ``"oscillatory"``), ``scene_file``, ``selm_version`` and
      ``scene`` (the sweep scene's text), and ``attrs``, all root attributes;
    * ``columns``: the column names in the file's order (``value`` first);
    * ``files``: the path of each point's output (``DIR/point_<iii>.h5``, which
      may not exist for a point not run); ``status`` and ``note``: from
      summary.h5 (or the CSV for summaries written before it held them), each
      point's status (``"completed"``, ``"not run"``, ...) and why it has no
      fit (empty if it has one), as arrays of str (empty strings without a CSV).
    """
    directory = str(directory)
    if not os.path.isdir(directory):
        raise ValueError(f"{directory}: not a sweep directory (selm sweep writes "
                         "DIR/summary.h5); open one point's output with selmio.open")
    if not os.path.exists(os.path.join(directory, "summary.h5")):
        raise ValueError(f"{directory}: no summary.h5 here: not a sweep directory, or "
                         "its sweep has not written its summary yet")
    out = {}
    with h5py.File(os.path.join(directory, "summary.h5"), "r") as f:
        attrs = _attrs(f)
        g = f["summary"]
        names = list(g.keys())
        for name in names:
            out[name] = np.asarray(g[name][()], dtype=float)
        out["scene"] = _value(f["scene"][()]) if "scene" in f else ""
        h5_text = {k: [_value(x) for x in f[k][()]] for k in ("status", "note") if k in f}
    n = len(out["value"])
    # the CSV has the columns in their order: point, <parameter>, the rest, status,
    # file, note
    status, note, files, order = [""] * n, [""] * n, None, None
    csv_path = os.path.join(directory, "summary.csv")
    if os.path.exists(csv_path):
        with io.open(csv_path, newline="", encoding="utf-8") as fc:
            rows = list(csv.reader(fc))
        header, body = rows[0], rows[1:]
        order = ["value"] + header[2:-3]
        files = [""] * n
        for r in body:
            i = int(r[0])
            status[i], files[i], note[i] = r[-3], r[-2], r[-1]
    if order is None or set(order) != set(names):
        order = ["value", "completed"] + sorted(set(names) - {"value", "completed"})
    if not files or not all(files):
        files = [f"point_{i:03d}.h5" for i in range(n)]
    out["completed"] = out["completed"] == 1
    out["columns"] = order
    out["files"] = [os.path.join(directory, name) for name in files]
    # summary.h5 holds them too (older summaries only in the CSV)
    status, note = h5_text.get("status", status), h5_text.get("note", note)
    out["status"] = np.array(status, dtype=str)
    out["note"] = np.array(note, dtype=str)
    out["attrs"] = attrs
    for key in ("parameter", "protocol", "scene_file", "selm_version"):
        out[key] = attrs.get(key, "")
    return out
