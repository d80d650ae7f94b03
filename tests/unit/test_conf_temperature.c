/* Structures in the overdamped regime sample their Boltzmann distribution: the
 * configurational temperature (Rugh 1997; Butler, Ayton, Jepps & Evans 1998)
 *   k_B T_conf = <|grad U|^2> / <lap U> = <|F|^2> / <-div F>
 * equals k_B T for any potential, anharmonic and prestressed, and whatever the
 * mobility, so it checks the balance of the mobility H, the Brownian noise 2 kT H and
 * the thermal drift kT div H on a many-body structure with hydrodynamic interactions
 * (the equipartition-consistent check of DESIGN §6). div F is taken by central
 * differences of the forces (step 1e-4 dx, error O(1e-8)). What it resolves: the noise
 * against the mobility, for forces that are a gradient, not the drift (a review's
 * em without kT div H read T_conf = 1.014 for the vesicle, inside the tolerance: the
 * drift is checked in test_overdamped), and at kT = 1 not the powers of kT
 * (test_overdamped and test_dimer_equilibrium run at kT = 1.9).
 *
 * The structure is the command line's:
 * - vesicle: a level-1 icosphere (42 vertices), diameter 8 dx, K_stretch = 20,
 *   K_bend = 10: the bending energy of paper (6.5) has no reference angle, so it is
 *   prestressed;
 * - gel: 8 chains of 5 points (rest 1.5 dx, K = 20, bend 40) bound into a tree by
 *   gaussian wells 10 kT deep (K = 40, sigma = 0.5 dx) with their angle terms (K = 40,
 *   theta0 = 70 degrees): 40 particles, 32 harmonic bonds, 24 bending triples, 7 links,
 *   14 angle terms, so every interaction kind of a gel enters (a closure link is a
 *   gaussian well without angle terms). Links break past 6 sigma (none did; the count
 *   is printed). Not a closed network: with links_per_site 2 and closure the loops
 *   hold a prestress that relaxes slowly (|F|^2 wandered by 30% over 30 time units), so
 *   the same runs gave SE 0.015-0.036 (and its estimate was erratic); the tree's is
 *   0.013. The angle term is kept far from its kinks at theta = 0 and pi (26 and 54 kT
 *   away), where lap U has a 1/distance singularity whose variance diverges.
 *
 * T_conf weighs the stiffest modes most, where the schemes' weak error is largest; for
 * the vesicle at h = 0.01 it was measured below 1% (trapezoidal 1.007 +- 0.012 at
 * h = 0.02, 1.012 +- 0.011 at 0.01; em 1.021, 1.018 +- 0.011). The tolerance is 2% for
 * that error plus 4 standard errors; the standard error is that of the ratio's
 * linearization a/<a> - b/<b>, with its integrated autocorrelation time (Geyer).
 * Both schemes, reduced units mu = kT = dx = 1 in a 16^3 box, runs of 400 (40000
 * steps) sampled every 0.1 after 40. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "stats.h"
#include "testing.h"

enum { MAXDIM = 3 * 64 }; /* coordinates: 126 for the vesicle, 120 for the gel */

/* The structures of the two cases (scene YAML, flow style). */
static const char *structure_yaml(const char *kind) {
  if (strcmp(kind, "vesicle") == 0)
    return "[{type: vesicle, level: 1, diameter: 8, K_stretch: 20, K_bend: 10}]";
  if (strcmp(kind, "gel") == 0)
    return "[{type: gel, chains: 8, seed: 3, chain: {K: 20, rest: 1.5, bend: 40}, "
           "link: {K: 40, rest: 1.5, sigma: 0.5, break: 6}, angle: {K: 40, theta0: 70}}]";
  return NULL;
}

static int forces(selm_sim *sim, const double *X, double *F) {
  double energy[SELM_IX_KINDS] = {0}, W[9];
  selm_ix_violation viol;
  return selm_structures_forces(&sim->structures, &sim->fluid.lat, 0.0, X, F, energy, W,
                                &viol);
}

/* |F|^2 and -div F at X (dim coordinates). */
static int sample(selm_sim *sim, int dim, const double *X, double *f2, double *lap) {
  double F[MAXDIM], Fp[MAXDIM], Fm[MAXDIM], Y[MAXDIM];
  const double d = 1e-4;
  SELM_TRY(forces(sim, X, F));
  *f2 = 0;
  for (int i = 0; i < dim; i++) *f2 += F[i] * F[i];
  *lap = 0;
  memcpy(Y, X, sizeof *Y * (size_t)dim);
  for (int i = 0; i < dim; i++) {
    Y[i] = X[i] + d;
    SELM_TRY(forces(sim, Y, Fp));
    Y[i] = X[i] - d;
    SELM_TRY(forces(sim, Y, Fm));
    Y[i] = X[i];
    *lap -= (Fp[i] - Fm[i]) / (2 * d);
  }
  return SELM_OK;
}

/* T_conf and its standard error from a run of the structures with scheme and step h. */
static int conf_temperature(const char *structures, const char *scheme, double h,
                            double duration, double *T, double *se) {
  char text[1024];
  snprintf(text, sizeof text,
           "units: reduced\nregime: overdamped\ngrid: {N: 16, dx: 1}\n"
           "fluid: {viscosity: 1}\ntemperature: 1\nnoise: {seed: 31}\n"
           "integrator: {method: %s, step: %g}\nrun: {duration: %g}\n"
           "structures: %s\nfft: {planner: estimate}\n",
           scheme, h, duration, structures);
  selm_scene sc;
  selm_sim sim;
  SELM_TRY(selm_scene_parse("conf-temperature", text, strlen(text), &sc));
  SELM_TRY(selm_sim_create(&sc, 0, &sim));
  const int dim = 3 * (int)sim.structures.np;
  if (dim > MAXDIM) {
    selm_sim_free(&sim);
    selm_scene_free(&sc);
    return selm_fail(SELM_EINVAL, "%d coordinates, more than the test's %d", dim, MAXDIM);
  }
  const long steps = sc.steps, burn = steps / 10, every = lround(0.1 / h);
  const size_t n = (size_t)((steps - burn) / every);
  double *a = malloc(sizeof *a * n), *b = malloc(sizeof *b * n);
  size_t m = 0;
  int rc = a && b ? SELM_OK : SELM_ENOMEM;
  for (long k = 1; k <= steps && !rc; k++) {
    rc = selm_sim_step(&sim, INFINITY);
    if (!rc && k > burn && (k - burn) % every == 0 && m < n) {
      rc = sample(&sim, dim, selm_sim_positions(&sim), &a[m], &b[m]);
      m++;
    }
  }
  if (!rc) {
    selm_stats_summary sa, sb;
    rc = selm_stats_summarize(a, m, &sa);
    if (!rc) rc = selm_stats_summarize(b, m, &sb);
    if (!rc) {
      /* the ratio's linearization: dT/T = da/a - db/b, with their covariance */
      double *r = malloc(sizeof *r * m);
      for (size_t i = 0; i < m; i++) r[i] = a[i] / sa.mean - b[i] / sb.mean;
      selm_stats_summary sr;
      rc = selm_stats_summarize(r, m, &sr);
      free(r);
      *T = sa.mean / sb.mean;
      *se = *T * sr.se;
      printf("%-12s h = %-6g T_conf = %.4f +- %.4f  (<|F|^2> = %.1f, <-div F> = %.1f, "
             "%zu samples, tau %.0f, %.0f, of the ratio %.0f; %ld bonds broke)\n",
             scheme, h, *T, *se, sa.mean, sb.mean, m, sa.tau, sb.tau, sr.tau,
             sim.breaks_total);
    }
  }
  free(a);
  free(b);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return rc;
}

int main(int argc, char **argv) {
  const char *kind = argc > 1 ? argv[1] : "vesicle", *structures = structure_yaml(kind);
  if (!structures) {
    fprintf(stderr, "usage: test_conf_temperature [vesicle|gel]\n");
    return 2;
  }
  static const char *const schemes[2] = {"trapezoidal", "em"};
  printf("%s: %s\n", kind, structures);
  for (int q = 0; q < 2; q++) {
    double T, se;
    REQUIRE_OK(conf_temperature(structures, schemes[q], 0.01, 400, &T, &se));
    CHECK(fabs(T - 1) <= 0.02 + 4 * se, "%s, %s: T_conf = %g +- %g", kind, schemes[q], T,
          se);
  }
  TEST_END();
}
