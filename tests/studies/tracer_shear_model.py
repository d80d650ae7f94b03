#!/usr/bin/python3
"""Mode-sum model of the exp scheme's tracer y-displacement variance per step under
steady shear (selm, N = 16, dx = mu = rho = kT = 1, h = 1000), from the code's formulas:
  models/fluid.c selm_fluid_decay_exponent (A), core/shear.c branch moments (steady),
  integrators/splitting.c selm_splitting_exp_pair (W amplitudes out[2], out[3]) and
  exp_step's W mean (1-e^-A) h/A * (w + R w)/2 (selm_fluid_rotate), noise in P(s_W),
  s_W the mean strain of the step or part (since stop 24; the end strain s_b before:
  the "split, end P" column) (models/thermal.c row_unit_noise: E|W_c|^2 =
  amp^2 P_cc), interpolation Gamma at s_b (kernel.c width-1 Peskin weights at
  Q = (X1 - s_b X3, X2, X3)),
  integrators/sim.c: a T>0 step whole, then a remap to the nearest branch (ties up),
  as before d590d91; or ("split") in parts at the remaps inside it, as since.
Reference <M_yy>: selm_overdamped_mobility = Gamma (-mu P L)^-1 Lambda, averaged over the
test's 8 positions and 16 midpoint strains in [-1/2, 1/2) (self_mobility, y only).
Cross-step covariances are neglected (the particle moves ~8 dx a step: decorrelated).

It backs the bound of 1/2 strain a step for structures at T > 0 (core/scene.c
parse_noise_step_bounds; docs/design-errata.md item 6): it reproduces the measured
D_y / (kT <M_yy>) - 1 of the tracers (test_tracer_diffusion's sheared exp case, and the
same run at other rates) within about 1 SE, with the steps whole (the code before
d590d91: the "model" column) and split (since: "split model"; it predicted the split
before it was written). A model, not a test: it checks nothing and runs outside ctest.
  /usr/bin/python3 tests/studies/tracer_shear_model.py     (about 4 s)"""
import numpy as np
from fractions import Fraction as Fr
import sys
np.seterr(invalid='ignore', divide='ignore')

Nn = 16; NR = Nn ** 3; h = 1000.0; mu = rho = kT = 1.0; C0 = kT / rho
m = np.arange(Nn); sgn = np.where(m < Nn // 2, m, m - Nn)
th = 2 * np.pi * sgn / Nn
c = 2 - 2 * np.cos(th); s = np.where(2 * m == Nn, 0.0, np.sin(th))
C1, C2, C3 = np.meshgrid(c, c, c, indexing='ij')
S1, S2, S3 = np.meshgrid(s, s, s, indexing='ij')
K0 = np.zeros((Nn,) * 3, bool); K0[0, 0, 0] = True   # k = 0: held at zero

def lap(st):
    return -C1 * (1 + st * st) - C2 - C3 + 2 * st * S1 * S3

def dvec(st):
    return S1, S2, S3 - st * S1

def Pmat(st):
    d = dvec(st); dd = d[0] ** 2 + d[1] ** 2 + d[2] ** 2
    inv = np.where(dd > 0, 1 / np.where(dd > 0, dd, 1), 0.0)
    P = np.empty((3, 3) + dd.shape)
    for i in range(3):
        for j in range(3):
            P[i, j] = (1.0 if i == j else 0.0) - d[i] * d[j] * inv
    return P

def kernel_w(f):
    q = np.sqrt(1 + 4 * f * (1 - f))
    return np.array([3 - 2 * f - q, 3 - 2 * f + q, 1 + 2 * f + q, 1 + 2 * f - q]) * 0.125

def g1(f):  # |sum_i w_i e^{-i k i}|^2 per m (1D), kernel fraction f
    w = kernel_w(f); ph = np.exp(-1j * np.outer(th, np.arange(4)))
    return np.abs(ph @ w) ** 2

# uniform-position average of |psi_hat|^2 factorises: product of 1D averages
ff = (np.arange(4000) + 0.5) / 4000
gbar = np.mean([g1(f) for f in ff], axis=0)
G_unif = gbar[:, None, None] * gbar[None, :, None] * gbar[None, None, :]

def Gpos(Q):
    fr = Q - np.floor(Q)
    a, b, cc = g1(fr[0]), g1(fr[1]), g1(fr[2])
    return a[:, None, None] * b[None, :, None] * cc[None, None, :]

def mobility(G, st):
    l = lap(st); P = Pmat(st)
    val = np.where(K0, 0.0, G * P[1, 1] / (mu * np.where(K0, 1, -l)))
    return val.sum() / NR

X8 = np.array([[2.1, 3.3, 4.0], [10.2, 2.7, 5.1], [6.5, 9.8, 1.2], [13.4, 12.1, 3.3],
               [1.7, 11.2, 10.6], [9.3, 6.6, 12.8], [5.2, 1.4, 14.9], [14.6, 8.1, 9.7]])

def qcoords(X, st):
    return np.array([(X[0] - st * X[2]) % Nn, X[1] % Nn, X[2] % Nn])

def M_ref():  # the test's self_mobility(y_only, sheared)
    vals = [mobility(Gpos(qcoords(X, (q + 0.5) / 16 - 0.5)), (q + 0.5) / 16 - 0.5)
            for q in range(16) for X in X8]
    return np.mean(vals), vals

def decay_A(sa, sb, dt):
    m1 = 0.5 * dt * (sa + sb); m2 = dt * (sa * sa + sa * sb + sb * sb) / 3.0
    return mu / rho * ((C1 + C2 + C3) * dt + C1 * m2 - 2 * S1 * S3 * m1)

def exp_pair(A, dt):
    e = np.exp(-A); r2 = e - 1 + A; b = A - 2 + (A + 2) * e
    small = A < 2   # exp_remainders' series below A = 2
    if small.any():
        As = A[small]; t = -As.copy(); s2 = np.zeros_like(As); s3 = np.zeros_like(As)
        for n in range(2, 31):
            t = t * (-As / n); s2 += t; s3 -= (n - 2) * t
        r2 = r2.copy(); b = b.copy(); r2[small] = s2; b[small] = s3
    u = -np.expm1(-A); a = A / dt; sig = np.sqrt(2 * a * C0)
    c1 = u / A; c2 = np.sqrt(np.maximum(0, dt * u * b / (2 * A * A)))
    return sig * c1 * np.sqrt(dt), sig * c2, sig / a * np.sqrt(dt) * (r2 / A), -sig / a * c2

def rotation(sa, sb):  # selm_fluid_rotate as a matrix v = R w
    cc = S1 ** 2 + S2 ** 2
    d3a = S3 - sa * S1; d3b = S3 - sb * S1
    na = np.sqrt(cc + d3a ** 2); nb = np.sqrt(cc + d3b ** 2)
    ok = cc > 0
    g = np.where(ok, (d3b / nb - d3a / na) * na / np.where(ok, cc, 1), 0.0)
    R = np.zeros((3, 3) + cc.shape)
    R[0, 0] = R[1, 1] = 1
    R[0, 2] = -S1 * g; R[1, 2] = -S2 * g
    R[2, 2] = np.where(ok, na / np.where(ok, nb, 1), 1.0)
    return R

def step_var(sa, sb, dt, G=G_unif, parts=False, end_P=False):
    """Var of the y displacement of one (piece of a) step, start/end lattice strain sa, sb;
    W's noise in P of the mean strain (steady: the midpoint), or of sb with end_P."""
    A = decay_A(sa, sb, dt); A = np.where(K0, 1.0, A)
    o0, o1, o2, o3 = exp_pair(A, dt)
    Pb = Pmat(sb if end_P else 0.5 * (sa + sb))
    noise = (o2 ** 2 + o3 ** 2) * Pb[1, 1]
    lead = 2 * C0 * dt * dt / A * Pb[1, 1]
    # mean term: (1-e^-A) dt/A * (I+R)/2 w_start,  Cov w_start = C0 P(sa)
    R = rotation(sa, sb); Pa = Pmat(sa)
    Bm = 0.5 * (np.eye(3)[:, :, None, None, None] + R)
    By = Bm[1]                                   # row y of (I+R)/2, shape (3, ...)
    cov = np.einsum('i...,ij...,j...->...', By, Pa, By) * C0
    mean = (-np.expm1(-A) * dt / A) ** 2 * cov
    z = lambda x: np.where(K0, 0.0, G * x).sum() / NR
    if parts:
        return z(lead), z(noise), z(mean)
    return z(noise) + z(mean)

def start_strains(delta, nsteps=400, skip=0):
    """(sa, sb) lattice strains of each whole step of a steady run, Delta a Fraction."""
    b = 0; out = []
    for n in range(nsteps):
        Sa, Sb = n * delta, (n + 1) * delta
        out.append((Sa - b, Sb - b))
        if abs(Sb - b) >= Fr(1, 2):   # tie at +1/2 remaps (t_tol); else nearest branch
            b = int(np.floor(Sb + Fr(1, 2)))
    return out[skip:]

def split_pieces(sa, sb):
    """Pieces of [sa, sb] cut at s = 1/2 + k; each piece's lattice strains in [-1/2,1/2]."""
    pcs = []; a = sa
    while True:
        cut = Fr(1, 2) if a < Fr(1, 2) else None
        if sb <= Fr(1, 2) or cut is None:
            pcs.append((a, sb)); break
        pcs.append((a, cut)); a = Fr(-1, 2); sb = sb - 1
        if a == sb: break
    return [p for p in pcs if p[1] > p[0]]

if __name__ == '__main__':
    Mref, vals = M_ref()
    Munif = [mobility(G_unif, st) for st in (-0.5, 0.0, 0.5)]
    Munif16 = np.mean([mobility(G_unif, (q + 0.5) / 16 - 0.5) for q in range(16)])
    print(f"<M_yy> code ref (8 pos x 16 strains) = {Mref:.6e}; uniform-pos 16-strain mean"
          f" = {Munif16:.6e} ({Munif16/Mref-1:+.3%})")
    print(f"uniform-pos M_yy(s): -1/2 {Munif[0]:.5e}  0 {Munif[1]:.5e}  "
          f"(-1/2 vs 0: {Munif[0]/Munif[1]-1:+.2%}); M(0)/Mref-1 = {Munif[1]/Mref-1:+.3%}")
    for st in (0.75, 1.0, 1.5, 2.0, 4.0):
        print(f"   M_yy(s={st}) / M(0) - 1 = {mobility(G_unif, st)/Munif[1]-1:+.2%}")
    # zero shear check: h = 1000, s = 0
    l, n_, mn = step_var(0.0, 0.0, h, parts=True)
    print(f"zero shear: D/(kT M_unif(0)) - 1: leading {l/(2*h)/Munif[1]-1:+.3%}, "
          f"with exp_pair + mean terms {(n_+mn)/(2*h)/Munif[1]-1:+.3%}; "
          f"vs code ref {(n_+mn)/(2*h)/Mref-1:+.3%}")
    print()
    # measured with the steps whole and W's noise in P(s_b) (before d590d91)
    meas = {'0.23': '-0.32 +- 0.54', '0.25': '-0.42 +- 0.55', '0.47': '-0.83 +- 0.55', '0.5': '-0.50 +- 0.37',
            '0.97': '-4.51 +- 0.5', '1': '-3.83 +- 0.5', '4': '-36.7'}
    print(f"{'Delta':>6} {'#sa':>4} {'lead':>8} {'model':>8} {'measured %':>14} "
          f"{'split model':>11} {'split lead':>10} {'split, end P':>12}")
    for key in ('0.23', '0.25', '0.47', '0.5', '0.97', '1', '4'):
        dl = Fr(key)
        pairs = start_strains(dl, 400)
        uniq = sorted(set(pairs))
        # the run visits the pairs periodically: weight by frequency
        from collections import Counter
        cnt = Counter(pairs)
        Vl = Vm = Vs = Vsl = Ve = 0.0; tot = 0
        for (sa, sb), k in cnt.items():
            dt = h
            lead, noise, mean = step_var(float(sa), float(sb), dt, parts=True, end_P=True)
            Vl += k * lead; Vm += k * (noise + mean)
            # split at the remaps: pieces, each on a branch with |s| <= 1/2
            for (pa, pb) in split_pieces(sa, sb):
                hd = float(pb - pa) / float(dl) * h
                if hd < 1e-9 * h: continue
                l2, n2, m2 = step_var(float(pa), float(pb), hd, parts=True)
                Vs += k * (n2 + m2); Vsl += k * l2
                l3, n3, m3 = step_var(float(pa), float(pb), hd, parts=True, end_P=True)
                Ve += k * (n3 + m3)
            tot += k
        r = lambda V: V / tot / (2 * h) / Mref - 1
        print(f"{key:>6} {len(uniq):>4} {r(Vl):+8.2%} {r(Vm):+8.2%} {meas[key]:>14} "
              f"{r(Vs):+11.2%} {r(Vsl):+10.2%} {r(Ve):+12.2%}", flush=True)
