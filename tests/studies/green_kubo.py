"""Long study (ctest -L long): the shear response of Hookean dumbbells against the
Green-Kubo prediction from equilibrium fluctuations, model-free.

    /usr/bin/python3 green_kubo.py SELM WORKDIR

Linear response theory: for overdamped particles advected affinely by the imposed
shear, whatever their mobility (hydrodynamic interactions included), the relaxation
modulus is G(t) = V/kT <s_xz(t) s_xz(0)> of the particle stress at equilibrium, and a
small-amplitude shear gives eta_0 = int G dt, G'(w) = w int G sin wt dt, G''(w) = w int
G cos wt dt. This checks the whole sheared machinery (Lees-Edwards lattice, stress,
fits) against an unsheared run, with no model of the dumbbells. The system is
tests/unit/test_hookean.c's (256 dumbbells, K = 0.25, 16^3, trapezoidal h = 1), where
HI make the one-mode model 13% wrong and the test needs an allowance for it; here
none is needed.

Runs: equilibrium 128000 (G(t) by selmio.relaxation_modulus, the whole stress, 16
blocks, lags to 400 ~ 6 lambda); steady shear at rate 0.003 (Wi ~ 0.2) for 32000 (a
one-point selm sweep, for its summary's fit);
oscillatory shear at strain amplitude 0.25 (selm sweep) at w = 0.008, 0.017, 0.033
(w lambda ~ 0.5, 1, 2) for 32000 each. Amplitude 0.25 because G' of these dumbbells
is not linear in the strain: it is 17-19% below the linear response at amplitude 1
and about 6% at 0.5 (measured; quadratic in the amplitude), so about 1.5% at 0.25,
well inside the statistical tolerance below.

Checks, each within 4 combined standard errors (block averages of both sides):
G(0) = n kT (equipartition; G(0) has no cross terms between dumbbells), steady eta_p
= eta_0, and G', G'' at the three frequencies. The tolerances are 5% of G(0), 23% of
eta_0, 13-22% of G', G'' at w = 0.017 and 0.033, and 37% (G'') and 67% (G') at w =
0.008, which is tested only weakly (the whole stress's Green-Kubo estimate does not
improve with more dumbbells); an error of that size in the stress, the shear or the
fits fails it. On success the outputs (about 1 GB) are removed.
Measured (runs of 273 and 469 s on 2 cores, the same figures): G(0) 0.06254 +-
0.0008 (n kT 0.0625); eta_p 3.417 +- 0.08 against eta_0 3.435 +- 0.18; G' 0.0108,
0.0305, 0.0421 against 0.0111, 0.0292, 0.0440 and G'' 0.0231, 0.0289, 0.0230 against
0.0226, 0.0263, 0.0240 (all within 1.8 combined SE).
"""

import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "notebooks"))
import selmio  # noqa: E402

HEAD = """units: reduced
regime: overdamped
grid: {N: 16, dx: 1}
fluid: {viscosity: 1}
temperature: 1
integrator: {method: trapezoidal, step: 1}
structures: [{type: dimers, count: 256, seed: 3, bond: {type: harmonic, K: 0.25, rest: 0}}]
fft: {planner: estimate}
"""
SCENES = {
    "equilibrium": "noise: {seed: 21}\nrun: {duration: 128000}\noutput: {every: 4}\n",
    "steady": "shear: {protocol: steady, rate: 0.003}\nnoise: {seed: 22}\n"
              "run: {duration: 32000}\noutput: {every: 4}\n"
              "sweep: {parameter: shear.rate, values: [0.003], directory: gk_steady}\n",
    "oscillatory": "shear: {protocol: oscillatory, amplitude: 0.25, omega: 0.017}\n"
                   "noise: {seed: 23}\nrun: {duration: 32000}\noutput: {every: 2}\n"
                   "sweep: {parameter: shear.omega, values: [0.008, 0.017, 0.033], "
                   "directory: gk_oscillatory}\n",
}
OMEGA = np.array([0.008, 0.017, 0.033])
NKT = 256 / 16.0 ** 3
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def within(what, a, sa, b, sb):
    tol = 4 * np.hypot(sa, sb)
    check(abs(a - b) <= tol, f"{what}: {a:.5g} +- {sa:.2g} against {b:.5g} +- {sb:.2g} "
          f"({100 * (a / b - 1):+.1f}%, tolerance {tol:.2g})")


def main(selm, work):
    os.makedirs(work, exist_ok=True)
    os.chdir(work)
    for name, extra in SCENES.items():
        with open(f"gk_{name}.yaml", "w") as f:
            f.write(HEAD + extra)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    # the equilibrium run on one core, the two sheared ones after each other on the other
    eq = subprocess.Popen([selm, "run", "gk_equilibrium.yaml", "-o", "gk_equilibrium.h5",
                           "--force", "-q"], env=env)
    sheared_ok = False
    try:
        for cmd in (["sweep", "gk_steady.yaml"], ["sweep", "gk_oscillatory.yaml"]):
            if subprocess.run([selm, *cmd, "--force", "-q"], env=env).returncode:
                sys.exit(f"selm {' '.join(cmd)} failed")
        sheared_ok = True
    finally:
        if not sheared_ok:  # do not leave the equilibrium run going for minutes
            eq.kill()
        rc = eq.wait()
    if rc:
        sys.exit("the equilibrium run failed")

    with selmio.open("gk_equilibrium.h5") as out:
        gk = out.relaxation_modulus(max_lag=400, blocks=16)
    within("G(0) against n kT", gk["G"][0], gk["G_se"][0], NKT, 0)
    e = selmio.relaxation_estimates(gk, OMEGA)

    st = selmio.sweep_summary("gk_steady")  # the fits, as selm rheology prints them
    check(bool(st["completed"].all()), "steady run completed")
    within("steady eta_p against Green-Kubo eta_0", st["eta_p"][0], st["eta_p_se"][0],
           e["eta0"], e["eta0_se"])

    s = selmio.sweep_summary("gk_oscillatory")
    check(bool(s["completed"].all()) and np.allclose(s["value"], OMEGA),
          "oscillatory sweep completed")
    for i, w in enumerate(OMEGA):
        within(f"G' at w = {w}", s["G1"][i], s["G1_se"][i], e["G1"][i], e["G1_se"][i])
        within(f"G'' at w = {w}", s["G2"][i], s["G2_se"][i], e["G2"][i], e["G2_se"][i])
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")
    # about 1 GB of outputs (mostly positions); the checks above are the result
    os.remove("gk_equilibrium.h5")
    for name in ("gk_steady", "gk_oscillatory"):
        shutil.rmtree(name)
    print("green_kubo study: all checks passed")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: green_kubo.py SELM WORKDIR")
    main(sys.argv[1], sys.argv[2])
