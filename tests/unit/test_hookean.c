/* Hookean dumbbells in the overdamped regime against the dumbbell model's rheology
 * (DESIGN.md §8; Bird et al., Dynamics of Polymeric Liquids vol. 2, ch. 13):
 *   eta_p = n kT lambda,  Psi_1 = 2 n kT lambda^2,  M_xz = (kT/K) lambda rate,
 *   G' = n kT (w lambda)^2 / (1 + (w lambda)^2),  G'' = n kT w lambda / (1 + (w
 * lambda)^2), with lambda = zeta / 4K the stress relaxation time, half the relaxation
 * time tau_R of the extension R: <R(t).R(0)> = <R^2> exp(-t / tau_R).
 *
 * lambda is measured independently of any sheared run, from an equilibrium run's
 * extension autocorrelation (a log-linear fit while it is above 0.2; its standard error
 * from 8 groups of dumbbells). Hydrodynamic interactions make the one-time model
 * approximate: the beads (radius a = 1.25 dx) are not small beside the dumbbell (rms
 * R = 3.5 dx; h* = a sqrt(K / pi kT) = 0.35), and at n = 1/16 the dumbbells overlap
 * (n kT lambda is 3.4 times the solvent's viscosity). The HI deviation was measured
 * model-free: the Green-Kubo linear response (selmio.relaxation_modulus, the whole
 * stress of a 128000-long equilibrium run, 16 blocks; the long study
 * tests/studies/green_kubo.py checks the sheared runs against it) gives eta_0 = 3.44 +-
 * 0.18 (the steady eta_p below: 3.42 +- 0.08), G' = 0.0111, 0.0292, 0.0440 (+-
 * 0.0008-0.0013) and G'' = 0.0226, 0.0263, 0.0240 (+- 0.0006-0.0011) at the three
 * frequencies below: 13 +- 3% below the model for eta_0 and G', 2-15% for G''. (lambda
 * itself is raised by the other dumbbells: 46-48 at n = 1/64, where the preaveraged-HI
 * dumbbell's lambda_H / (1 - sqrt(2) h*) is 47.0; 63 here.) The tolerance is 25% of the
 * model value plus 3 standard errors (statistical, from block averages).
 *
 * The strain amplitude is 0.5, where G' is about 6% below the linear response: G' of
 * Hookean dumbbells with HI is not linear in the strain (the relative mobility depends
 * on the extension). In 32000-long runs (seed 23) G' came out 0.0242, 0.0274, 0.0305
 * at w lambda ~ 1 and 0.0354, 0.0414, 0.0421 at w lambda ~ 2 (+- 0.0004-0.0012) for
 * amplitudes 1, 0.5, 0.25, against 0.0292 and 0.0440 from Green-Kubo. So the model's
 * error here is about 19% (13% HI, 6% amplitude) within the 25%. At amplitude 1 G' at
 * w lambda ~ 1 and 2 was 28-30% below the model even in long runs, beyond the
 * allowance (a defect of earlier versions of this test, which passed only through its
 * 3 SE term, and would have failed with more data). The runs here are 8000 long and
 * their statistical error is large: G' reads -30%, -26%, -19% (+- 9%, 8%, 2%; the
 * first two 1.7 and 1.3 SE below the long-run values), inside 25% + 3 SE. The fits
 * average from t = 500 (~8 lambda), as scenes/hookean_sweep.yaml's summary does: on
 * 10-42 periods MSER-5 is erratic (it kept 11 of 21 periods at w lambda ~ 1). The signs
 * (eta_p, Psi_1, G', G'' > 0, Psi_1 by more than 3 SE) are checked outright. So are the
 * solvent's G'' = mu w and G'_s = 0 (to 1e-9), which check the fit's phase convention
 * and the recorded rate, not a fluid stress: the overdamped regime has no fluid
 * velocity, and its solvent column is mu times the imposed rate (docs/output-format.md).
 * This test is the fast check of the model; the long study tests/studies/green_kubo.py
 * holds the sheared runs to the Green-Kubo response within their standard errors.
 *
 * Steady shear runs at Weissenberg number lambda * rate ~ 0.2 (at higher Wi eta_p
 * thins, which the model does not describe and this does not check; a review read
 * eta_p / (n kT lambda) = 0.78 at Wi = 1.5 in a 32^3 box at n = 1/64; the "half at
 * Wi ~ 1.8" in this box that earlier notes reported was mostly dumbbells stretched
 * past half the box and re-joined to another image, which bonds no longer are);
 * oscillatory shear is a sweep (selm sweep) over three frequencies w lambda ~ 0.5, 1,
 * 2 with strain amplitude 0.5. Reduced units mu = kT = dx = 1, K = 0.25, a 16^3 box
 * (L/2 = 4 sigma of R_x at rest: a dumbbell seldom meets its own images at Wi ~ 0.2),
 * 256 dumbbells (n = 1/16),
 * trapezoidal steps h = 1 (lambda / h ~ 60), runs of 8000 (~130 lambda), the steady
 * one 32000. Psi_1 is the noisiest estimate: in 8000 its SE is about a third of its
 * value (287 +- 98 and 362 +- 110 on two noise paths, the first failing "more than
 * 3 SE"); in 32000 it came out 431 +- 47 (-14%, as eta_p), 9 SE from 0. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "h5io.h"
#include "output_fit.h"
#include "run.h"
#include "sweep.h"
#include "testing.h"

enum { NDIMERS = 256, NPART = 2 * NDIMERS, GROUPS = 8 };
static const double L = 16, NKT = NDIMERS / (16.0 * 16 * 16), MU = 1;

static const char scene_head[] =
    "units: reduced\nregime: overdamped\ngrid: {N: 16, dx: 1}\nfluid: {viscosity: 1}\n"
    "temperature: 1\nintegrator: {method: trapezoidal, step: 1}\n"
    "structures: [{type: dimers, count: 256, seed: 3, bond: {type: harmonic, K: 0.25, "
    "rest: 0}}]\nfft: {planner: estimate}\n";

static int run_text(const char *label, const char *extra, const char *out) {
  char text[4096];
  snprintf(text, sizeof text, "%s%s", scene_head, extra);
  selm_scene sc;
  SELM_TRY(selm_scene_parse(label, text, strlen(text), &sc));
  const selm_run_options opt = {.output = out, .force = true};
  const int rc = selm_run(&sc, &opt, NULL);
  selm_scene_free(&sc);
  return rc;
}

/* tau_R of the dimers in groups [g0, g1) of the equilibrium run: log-linear fit of the
 * normalized extension autocorrelation while it is above 0.2. */
static double relaxation_time(const double *X, size_t rows, double dt, int g0, int g1) {
  const int d0 = g0 * NDIMERS / GROUPS, d1 = g1 * NDIMERS / GROUPS;
  const size_t maxlag = rows / 4;
  double c0 = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (size_t k = 0; k < maxlag; k++) {
    double c = 0;
    for (size_t t = 0; t + k < rows; t++)
      for (int d = d0; d < d1; d++) {
        const double *a = X + (t * NPART + 2 * d) * 3,
                     *b = X + ((t + k) * NPART + 2 * d) * 3;
        for (int j = 0; j < 3; j++) {
          double ra = a[3 + j] - a[j], rb = b[3 + j] - b[j];
          ra -= L * round(ra / L);
          rb -= L * round(rb / L);
          c += ra * rb;
        }
      }
    c /= (double)(rows - k);
    if (k == 0) c0 = c;
    if (c / c0 < 0.2) break;
    const double x = k * dt, y = log(c / c0);
    sx += x, sy += y, sxx += x * x, sxy += x * y, m++;
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  return -1 / slope;
}

static int equilibrium_lambda(const char *out, double *lambda, double *se) {
  hid_t f;
  SELM_TRY(selm_h5_open_read(out, &f));
  double *t;
  size_t rows;
  SELM_TRY(selm_h5_read_column(f, "/timeseries/t", &t, &rows));
  double *X = malloc(sizeof *X * rows * NPART * 3);
  int rc = X ? selm_h5_read_doubles(f, "/particles/positions", X, rows * NPART * 3)
             : SELM_ENOMEM;
  H5Fclose(f);
  if (!rc) {
    const double dt = t[1] - t[0];
    *lambda = relaxation_time(X, rows, dt, 0, GROUPS) / 2;
    double s = 0, s2 = 0;
    for (int g = 0; g < GROUPS; g++) {
      const double l = relaxation_time(X, rows, dt, g, g + 1) / 2;
      s += l, s2 += l * l;
    }
    *se = sqrt((s2 - s * s / GROUPS) / (GROUPS - 1) / GROUPS);
  }
  free(X);
  free(t);
  return rc;
}

/* |value - model| <= 25% model + 3 SE (the HI tolerance of the header). */
static void near_model(const char *what, selm_estimate e, double model) {
  const double tol = 0.25 * fabs(model) + 3 * e.se;
  printf("  %-28s %.5g +- %.2g   model %.5g   (%+.1f%%, tolerance %.3g)\n", what, e.value,
         e.se, model, 100 * (e.value / model - 1), tol);
  CHECK(e.value > 0, "%s = %g is not positive", what, e.value);
  CHECK(fabs(e.value - model) <= tol, "%s = %g +- %g, model %g", what, e.value, e.se,
        model);
}

int main(void) {
  /* 1. lambda from the equilibrium extension autocorrelation */
  REQUIRE_OK(run_text("hookean equilibrium",
                      "noise: {seed: 21}\nrun: {duration: 8000}\noutput: {every: 2}\n",
                      "hookean_equilibrium.h5"));
  double lambda, lambda_se;
  REQUIRE_OK(equilibrium_lambda("hookean_equilibrium.h5", &lambda, &lambda_se));
  printf("lambda = tau_R / 2 = %.3f +- %.2f (equilibrium extension autocorrelation; "
         "zeta/4K without HI and images: %.2f)\n",
         lambda, lambda_se, 6 * M_PI * 1.2522 / (4 * 0.25));
  CHECK(lambda > 0 && lambda_se < 0.1 * lambda, "lambda = %g +- %g", lambda, lambda_se);

  /* 2. steady shear at Weissenberg number ~ 0.2 */
  const double rate = 0.003;
  REQUIRE_OK(run_text("hookean steady",
                      "shear: {protocol: steady, rate: 0.003}\nnoise: {seed: 22}\n"
                      "run: {duration: 32000}\noutput: {every: 2}\n",
                      "hookean_steady.h5"));
  selm_rheo_output st;
  REQUIRE_OK(selm_rheo_output_fit("hookean_steady.h5", -1, &st));
  REQUIRE_OK(st.fit_rc);
  printf("steady shear, rate %g (Wi = %.2f): transient %g, %d blocks\n", rate,
         rate * lambda, st.steady.t_transient, st.steady.blocks);
  near_model("eta_p vs n kT lambda", st.steady.eta_p, NKT * lambda);
  near_model("Psi_1 vs 2 n kT lambda^2", st.steady.psi1, 2 * NKT * lambda * lambda);
  near_model("M_xz vs (kT/K) lambda rate", st.steady.M[4], 4 * lambda * rate);
  CHECK(st.steady.psi1.value > 3 * st.steady.psi1.se, "Psi_1 = %g +- %g not > 0",
        st.steady.psi1.value, st.steady.psi1.se);

  /* 3. oscillatory shear: a sweep over three frequencies */
  static const char sweep_scene[] =
      "shear: {protocol: oscillatory, amplitude: 0.5, omega: 0.017}\nnoise: {seed: 23}\n"
      "run: {duration: 8000}\noutput: {every: 2}\n"
      "sweep: {parameter: shear.omega, values: [0.008, 0.017, 0.033], "
      "directory: hookean_sweep, transient: 500}\n";
  char text[4096];
  snprintf(text, sizeof text, "%s%s", scene_head, sweep_scene);
  selm_scene sc;
  REQUIRE_OK(selm_scene_parse("hookean oscillatory", text, strlen(text), &sc));
  const selm_sweep_options so = {.force = true, .quiet = true};
  REQUIRE_OK(selm_sweep_run(&sc, &so, NULL));
  for (int i = 0; i < sc.sweep.nvalues; i++) {
    char out[64];
    snprintf(out, sizeof out, "hookean_sweep/point_%03d.h5", i);
    selm_rheo_output r;
    REQUIRE_OK(selm_rheo_output_fit(out, sc.sweep.transient, &r)); /* as the summary */
    REQUIRE_OK(r.fit_rc);
    const double w = sc.sweep.values[i], wl = w * lambda, d = 1 + wl * wl;
    printf("oscillatory, omega %g (omega lambda = %.2f): %d periods, %d blocks\n", w, wl,
           r.polymer.periods, r.polymer.blocks);
    near_model("G' vs Maxwell", r.polymer.G1, NKT * wl * wl / d);
    near_model("G'' vs Maxwell", r.polymer.G2, NKT * wl / d);
    printf("  solvent G' %.2g, G'' %.9g (mu omega %.9g)\n", r.solvent.G1.value,
           r.solvent.G2.value, MU * w);
    CHECK(fabs(r.solvent.G1.value) < 1e-9 * MU * w, "solvent G' = %g",
          r.solvent.G1.value);
    CHECK(fabs(r.solvent.G2.value - MU * w) < 1e-9 * MU * w, "solvent G'' = %g",
          r.solvent.G2.value);
  }
  selm_scene_free(&sc);
  TEST_END();
}
