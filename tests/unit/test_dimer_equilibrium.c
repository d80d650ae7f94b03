/* Boltzmann statistics of structures in the fluctuating fluid (DESIGN.md §11): at zero
 * shear the bond lengths of dimers follow p(r) ~ r^2 exp(-phi(r)/kT), for a Hookean
 * and a FENE bond, with the exp scheme at a_max h = 12 (particles move by Gamma W, the
 * exact integral of the thermal velocity over the step). fdt is shown to fail there:
 * its particles see the velocity only at the stages, where the implicit solve has
 * damped the unresolved modes, so they diffuse too little and the bonds shrink (the
 * test checks that the failure is visible). Bond lengths are sampled every `thin` steps,
 * well beyond twice their integrated autocorrelation time (measured per dimer,
 * averaged over the dimers and printed), so
 * that the samples are nearly independent; the chi-square statistic over bins of
 * equal expected count is compared with the chi-square distribution: the test fails
 * if p < 1e-3 (the stated threshold).
 *
 * `test_dimer_equilibrium overdamped` runs the same check in the overdamped regime
 * (DESIGN.md §6), with trapezoidal and em: there the relative mobility of the two beads
 * vanishes as they overlap (their kernels coincide), so the noise is multiplicative
 * and the distribution is right only with the kT div H drift. These samples do not
 * resolve the drift, though: without the random finite difference the trapezoidal
 * case read <r^2> K = 2.930 against 2.950 with it (3 exact; SE about 0.026) and passed;
 * at K = 4 kT the same gap is 2.84-2.93 against 2.97, still within a few SE. The drift
 * itself is checked in test_overdamped (each scheme's mean step against h kT div H,
 * resolved to more than 10 SE). */
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "noise_common.h"
#include "testing.h"

enum { BINS = 24, GRID = 20000 };

/* Bin edges of equal probability under p(r) ~ r^2 exp(-phi(r)) (kT = 1). */
static void edges(int fene, double K, double r0, double *e) {
  const double rmax = fene ? r0 : 10.0 / sqrt(K);
  double *cdf = malloc(sizeof *cdf * (GRID + 1)), prev = 0;
  cdf[0] = 0;
  for (int i = 1; i <= GRID; i++) {
    const double r = rmax * i / GRID;
    const double phi =
        fene ? (r < r0 ? -0.5 * K * r0 * r0 * log(1 - r * r / (r0 * r0)) : INFINITY)
             : 0.5 * K * r * r;
    const double p = isfinite(phi) ? r * r * exp(-phi) : 0;
    cdf[i] = cdf[i - 1] + 0.5 * (prev + p);
    prev = p;
  }
  e[0] = 0;
  int j = 1;
  for (int i = 1; i <= GRID && j < BINS; i++)
    while (j < BINS && cdf[i] >= cdf[GRID] * j / BINS) e[j++] = rmax * (i - 0.5) / GRID;
  e[BINS] = INFINITY;
  free(cdf);
}

/* The constants of a case (reduced units, k_B = 1). */
typedef struct {
  double dx, mu, kT;
} constants;

static const constants unit = {1.0, 1.0, 1.0};

/* scheme: a noise scheme of the fluctuating regime (step 1), or "overdamped em" /
 * "overdamped trapezoidal" with the step h. The bond's K is in units of k_B T (the
 * scene gets K kT), so the distribution, and its bins, do not depend on kT. */
static int check(const char *scheme, double h, constants u, int fene, double K, double r0,
                 long steps, double *mean_r2) {
  const int ndimers = 128;
  char text[2048], regime[512], bond[256];
  if (fene)
    snprintf(bond, sizeof bond, "{type: fene, K: %.17g, r0: %.17g}", K * u.kT, r0);
  else
    snprintf(bond, sizeof bond, "{type: harmonic, K: %.17g, rest: 0}", K * u.kT);
  if (!strncmp(scheme, "overdamped ", 11))
    snprintf(regime, sizeof regime,
             "regime: overdamped\nfluid: {viscosity: %.17g}\n"
             "integrator: {method: %s, step: %.17g}\nnoise: {seed: 21}\n",
             u.mu, scheme + 11, h);
  else
    snprintf(regime, sizeof regime,
             "fluid: {viscosity: 1.0, density: 1.0}\n"
             "integrator: {method: imex, table: ARK324L2SA, step: %g}\n"
             "noise: {scheme: %s, seed: 21}\ninitial: {type: zero, thermal: true}\n",
             h, scheme);
  snprintf(text, sizeof text,
           "units: reduced\ngrid: {N: 16, dx: %.17g}\ntemperature: %.17g\n%s"
           "run: {steps: %ld}\n"
           "structures: [{type: dimers, count: %d, seed: 4, bond: %s}]\n"
           "fft: {planner: estimate}\n",
           u.dx, u.kT, regime, steps, ndimers, bond);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse("dimers", text, strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  double *series = malloc(sizeof *series * steps); /* one dimer's lengths, for tau */
  double *r = malloc(sizeof *r * (size_t)steps * ndimers);
  for (long n = 0; n < steps; n++) {
    REQUIRE_OK(selm_sim_step(&sim, INFINITY));
    const double *X = selm_sim_positions(&sim);
    for (int d = 0; d < ndimers; d++) {
      double q = 0;
      for (int c = 0; c < 3; c++) q += pow(X[6 * d + 3 + c] - X[6 * d + c], 2);
      r[n * ndimers + d] = sqrt(q);
    }
  }
  /* tau: the mean over the dimers of each one's integrated autocorrelation time (one
   * dimer's estimate alone scattered from 19 to 34 steps between runs differing only
   * in rounding, and thinning at a low one left correlated samples that inflate chi2) */
  double tau = 0;
  for (int d = 0; d < ndimers; d++) {
    for (long n = 0; n < steps; n++) series[n] = r[n * ndimers + d];
    selm_stats_summary st;
    REQUIRE_OK(selm_stats_summarize(series, steps, &st));
    tau += st.tau / ndimers;
  }
  const long thin = (long)ceil(4 * tau); /* > 2 tau */
  double e[BINS + 1];
  edges(fene, K, r0, e);
  long count[BINS] = {0}, total = 0;
  for (long n = thin; n < steps; n += thin)
    for (int d = 0; d < ndimers; d++) {
      int b = 0;
      while (b < BINS - 1 && r[n * ndimers + d] >= e[b + 1]) b++;
      count[b]++;
      total++;
    }
  double chi2 = 0;
  for (int b = 0; b < BINS; b++) {
    const double expect = (double)total / BINS;
    chi2 += (count[b] - expect) * (count[b] - expect) / expect;
  }
  const double p = gsl_cdf_chisq_Q(chi2, BINS - 1);
  double m2 = 0;
  for (long i = 0; i < steps * ndimers; i++) m2 += r[i] * r[i];
  *mean_r2 = m2 / (steps * ndimers);
  printf("%s (h = %g, dx = %g, mu = %g, kT = %g), %s: tau = %.1f steps, thinned every "
         "%ld, %ld samples in %d equal-probability bins: chi2 = %.1f (dof %d), p = %.3g; "
         "<r^2> K = %.3f (K in units of kT)\n",
         scheme, h, u.dx, u.mu, u.kT, bond, tau, thin, total, BINS, chi2, BINS - 1, p,
         *mean_r2);
  if (strcmp(scheme, "fdt"))
    CHECK(p > 1e-3, "%s: bond lengths do not follow r^2 exp(-phi/kT) (p = %.3g)", bond,
          p);
  free(series);
  free(r);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(int argc, char **argv) {
  double r2_hooke, r2_fene, r2_fdt;
  if (argc > 1 && !strcmp(argv[1], "overdamped")) {
    /* With hydrodynamic interactions the weak error is set by the mobility's
     * variation over one step's displacement sqrt(2 kT mu h) (0.29 dx at h = 1, where
     * em's <r^2> is 13% high and trapezoidal's 3% low); at h = 0.25 (0.14 dx) both
     * are within about 1.5%, below what these samples resolve. The trapezoidal case
     * runs at dx, mu, kT != 1 (a wrong power of one in the Brownian amplitude or the
     * mobility breaks the balance), with the step of the same displacement per dx,
     * h kT / (mu dx^3) = 0.25; its bonds then relax in twice as many steps. */
    const constants other = {0.7, 0.6, 1.9};
    const double h_other = 0.25 * other.mu * pow(other.dx, 3) / other.kT;
    if (check("overdamped trapezoidal", h_other, other, 0, 1.0, 0, 24000, &r2_hooke) ||
        check("overdamped em", 0.25, unit, 1, 1.0, 4.0, 16000, &r2_fene))
      return 1;
    TEST_END();
  }
  if (check("exp", 1.0, unit, 0, 1.0, 0, 12000, &r2_hooke) ||
      check("exp", 1.0, unit, 1, 1.0, 4.0, 8000, &r2_fene) ||
      check("fdt", 1.0, unit, 0, 1.0, 0, 1500, &r2_fdt))
    return 1;
  /* Hookean at kT/K = 1: <r^2> = 3; fdt's particles diffuse too little at this step */
  CHECK(r2_fdt < 0.5 * 3.0,
        "fdt at a_max h = 12 was expected to shrink the dimers "
        "(<r^2> = %.3f)",
        r2_fdt);
  TEST_END();
}
