/* The overdamped regime's operators (DESIGN.md §6), at viscosity 0.6, dx 0.7 and
 * kT 1.9 (reduced units), so that a wrong power of any of them cannot pass:
 *  - H = Gamma (-P L)^-1 Lambda, assembled column by column for four particles at
 *    several strains, is symmetric to roundoff and positive definite (its eigenvalue
 *    range is printed); it is exactly the same for any periodic or Lees-Edwards image
 *    of the particles and for lattice translations, and it changes under arbitrary
 *    translations by less than the kernel's variation with position (docs/structures.md:
 *    about 1.5% of the self-mobility; the bound checked is 2%);
 *  - the self-mobility equals the fluctuating regime's steady constant-force value in
 *    the same box to 1e-6 (measured 7e-10 and 6e-8; the issue asked for 1%: the
 *    fluctuating measurement moves the particle by 5e-6 dx, about 1e-7 of bias);
 *  - the Brownian displacement has covariance 2 kT h H: every entry of the sample
 *    covariance of 40000 draws within 4 standard errors, SE_ij^2 = (C_ii C_jj +
 *    C_ij^2)/M for Gaussian samples;
 *  - the random finite difference has mean h kT div H, div H from central differences
 *    of the assembled H: each component within 4 standard errors of the sample mean;
 *  - so has each scheme's mean step from a point (no forces, no shear), within 4 SE,
 *    with div H resolved (its largest component above 10 SE, else the check could not
 *    see a missing or mis-weighted drift): the trapezoidal step's variance is about 5x
 *    em's, so it takes 4.5x the samples. */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "mobility_measure.h"
#include "sim.h"
#include "testing.h"

enum { NP = 4, DIM = 3 * NP };
static long SAMPLES = 40000; /* test_overdamped [SAMPLES [SEED]] for longer studies */
static int SEED = 7;
static const ref_fluid FLUID = {0.6, 1.7, 0.7}; /* the density: the fluctuating check's */
static const double KT = 1.9;

/* Lab positions X = dx q of n coordinates q given in lattice units. */
static void lab(const double *q, int n, double *X) {
  for (int i = 0; i < n; i++) X[i] = FLUID.dx * q[i];
}

/* An overdamped simulation of free particles at X (lab units) in FLUID at KT. */
static int make(int n, int np, const double *X, double h, selm_scene *sc, selm_sim *sim) {
  char text[2048], pos[1024] = "";
  for (int j = 0; j < np; j++) {
    char p[96];
    snprintf(p, sizeof p, "%s[%.17g, %.17g, %.17g]", j ? ", " : "", X[3 * j],
             X[3 * j + 1], X[3 * j + 2]);
    strcat(pos, p);
  }
  snprintf(text, sizeof text,
           "units: reduced\nregime: overdamped\ngrid: {N: %d, dx: %.17g}\n"
           "fluid: {viscosity: %.17g}\ntemperature: %.17g\nnoise: {seed: %d}\n"
           "integrator: {method: em, step: %g}\nrun: {steps: 1}\n"
           "structures: [{type: particles, positions: [%s]}]\n"
           "fft: {planner: estimate}\n",
           n, FLUID.dx, FLUID.mu, KT, SEED, h, pos);
  if (selm_scene_parse("overdamped", text, strlen(text), sc)) return 1;
  return selm_sim_create(sc, 0, sim);
}

/* H (dim x dim, row major) at strain s and positions X. */
static void assemble(selm_sim *sim, double s, const double *X, int dim, double *H) {
  double *e = calloc(dim, sizeof *e), *v = malloc(sizeof *v * dim);
  for (int k = 0; k < dim; k++) {
    e[k] = 1;
    selm_overdamped_mobility(&sim->od, s, X, e, v);
    for (int i = 0; i < dim; i++) H[i * dim + k] = v[i];
    e[k] = 0;
  }
  free(e);
  free(v);
}

static double max_abs(const double *a, int n) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

static double max_diff(const double *a, const double *b, int n) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
  return m;
}

/* Symmetry, definiteness and translation invariance at strain s. */
static int structure_of_H(selm_sim *sim, double s, const double *X0, double L) {
  double H[DIM * DIM], Hs[DIM * DIM], X[DIM];
  assemble(sim, s, X0, DIM, H);
  double asym = 0;
  for (int i = 0; i < DIM; i++)
    for (int k = 0; k < DIM; k++)
      asym = fmax(asym, fabs(H[i * DIM + k] - H[k * DIM + i]));
  const double scale = max_abs(H, DIM * DIM), self = H[0];
  CHECK(asym <= 1e-12 * scale, "s = %g: H is not symmetric (%.3g of its largest entry)",
        s, asym / scale);
  gsl_matrix_view m = gsl_matrix_view_array(memcpy(Hs, H, sizeof H), DIM, DIM);
  gsl_vector *ev = gsl_vector_alloc(DIM);
  gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc(DIM);
  gsl_eigen_symm(&m.matrix, ev, w);
  const double lo = gsl_vector_min(ev), hi = gsl_vector_max(ev);
  gsl_eigen_symm_free(w);
  gsl_vector_free(ev);
  printf("s = %+.3f: |H - H^T| / max|H| = %.1e, eigenvalues in [%.5e, %.5e] "
         "(condition %.1f)\n",
         s, asym / scale, lo, hi, hi / lo);
  CHECK(lo > 0, "s = %g: H is not positive definite (smallest eigenvalue %g)", s, lo);

  /* images: one particle moved by a Lees-Edwards image (s L, 0, L), one by a periodic
   * (0, L, 0), one by a lattice vector (dx, 0, 0) (a node shift in sheared
   * coordinates) */
  memcpy(X, X0, sizeof X);
  X[0] += s * L;
  X[2] += L;
  X[4] += L;
  X[9] -= 2 * s * L;
  X[11] -= 2 * L;
  for (int j = 0; j < NP; j++) X[3 * j] += FLUID.dx;
  assemble(sim, s, X, DIM, Hs);
  const double img = max_diff(H, Hs, DIM * DIM);
  CHECK(img <= 1e-12 * scale, "s = %g: H changes under images and lattice shifts (%.3g)",
        s, img / scale);
  /* arbitrary translations of the whole configuration */
  double worst = 0;
  for (int r = 0; r < 12; r++) {
    const double c[3] = {0.37 * r * FLUID.dx, (0.61 * r + 0.2) * FLUID.dx,
                         0.173 * r * FLUID.dx};
    for (int j = 0; j < NP; j++)
      for (int k = 0; k < 3; k++) X[3 * j + k] = X0[3 * j + k] + c[k];
    assemble(sim, s, X, DIM, Hs);
    worst = fmax(worst, max_diff(H, Hs, DIM * DIM) / self);
  }
  printf("          images: %.1e; arbitrary translations change H by <= %.2f%% of the "
         "self-mobility\n",
         img / scale, 100 * worst);
  CHECK(worst < 0.02, "s = %g: H varies by %.2f%% under translation (bound 2%%)", s,
        100 * worst);
  return 0;
}

static int self_mobility(void) {
  const double spots[2][3] = {{8.0, 8.0, 8.0}, {8.3, 7.55, 8.71}}; /* in dx */
  for (int p = 0; p < 2; p++) {
    selm_scene sc;
    selm_sim sim;
    double X[3];
    lab(spots[p], 3, X);
    REQUIRE_OK(make(16, 1, X, 1.0, &sc, &sim));
    double H[9];
    assemble(&sim, 0, X, 3, H);
    const double mf = ref_fluctuating_mobility(FLUID, 16, X), rel = fabs(H[0] - mf) / mf;
    printf("self-mobility at (%.2f, %.2f, %.2f) dx, N = 16: overdamped %.8e, "
           "fluctuating %.8e (relative difference %.1e)\n",
           spots[p][0], spots[p][1], spots[p][2], H[0], mf, rel);
    CHECK(rel < 1e-6, "self-mobility differs from the fluctuating regime by %.3g%%",
          100 * rel);
    selm_sim_free(&sim);
    selm_scene_free(&sc);
  }
  return 0;
}

/* div H at strain s by central differences, eps = 1e-4 dx (error O(eps^2), far
 * below the statistical errors it is compared with). */
static void divergence(selm_sim *sim, double s, const double *X0, double *div) {
  enum { D = 6 };
  const double eps = 1e-4 * FLUID.dx;
  double Hp[D * D], Hm[D * D], X[D];
  for (int i = 0; i < D; i++) div[i] = 0;
  for (int k = 0; k < D; k++) {
    memcpy(X, X0, sizeof X);
    X[k] += eps;
    assemble(sim, s, X, D, Hp);
    X[k] -= 2 * eps;
    assemble(sim, s, X, D, Hm);
    for (int i = 0; i < D; i++) div[i] += (Hp[i * D + k] - Hm[i * D + k]) / (2 * eps);
  }
}

/* Covariance of the Brownian displacements and mean of the random finite difference
 * for two particles 1.7 dx apart (their kernels overlap: H varies with X). */
static int noise_statistics(void) {
  enum { D = 6 };
  const double q0[D] = {5.1, 6.0, 6.2, 6.3, 6.4, 7.1}, h = 0.5, kT = KT, s = 0.23;
  double X0[D];
  lab(q0, D, X0);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(make(12, 2, X0, h, &sc, &sim));
  double H[D * D];
  assemble(&sim, s, X0, D, H);
  double C[D * D] = {0}, dX[D], mean[D] = {0}, sq[D] = {0};
  for (long n = 0; n < SAMPLES; n++) {
    selm_overdamped_brownian(&sim.od, s, (uint64_t)n, X0, dX);
    for (int i = 0; i < D; i++)
      for (int k = 0; k < D; k++) C[i * D + k] += dX[i] * dX[k] / SAMPLES;
    selm_overdamped_thermal_drift(&sim.od, s, (uint64_t)n, X0, dX);
    for (int i = 0; i < D; i++) {
      mean[i] += dX[i] / SAMPLES;
      sq[i] += dX[i] * dX[i] / SAMPLES;
    }
  }
  double worst = 0;
  for (int i = 0; i < D; i++)
    for (int k = 0; k < D; k++) {
      const double want = 2 * kT * h * H[i * D + k];
      const double se = sqrt(
          (4 * kT * kT * h * h * H[i * D + i] * H[k * D + k] + want * want) / SAMPLES);
      worst = fmax(worst, fabs(C[i * D + k] - want) / se);
    }
  printf("Brownian covariance against 2 kT h H (%ld draws): largest deviation %.2f SE\n",
         SAMPLES, worst);
  CHECK(worst < 4, "the Brownian covariance is off 2 kT h H by %.2f standard errors",
        worst);

  double div[D], div0[D];
  divergence(&sim, s, X0, div);
  divergence(&sim, 0, X0, div0); /* the scheme checks below step at strain 0 */
  worst = 0;
  double signal = 0;
  printf("%3s %14s %14s %12s\n", "i", "h kT div H", "RFD mean", "SE");
  for (int i = 0; i < D; i++) {
    const double want = h * kT * div[i];
    const double se = sqrt((sq[i] - mean[i] * mean[i]) / (SAMPLES - 1));
    printf("%3d %14.6e %14.6e %12.3e\n", i, want, mean[i], se);
    worst = fmax(worst, fabs(mean[i] - want) / se);
    signal = fmax(signal, fabs(want) / se);
  }
  printf("random finite difference: largest deviation %.2f SE; largest |div H| %.1f SE\n",
         worst, signal);
  CHECK(worst < 4, "the random finite difference misses kT div H by %.2f SE", worst);
  /* the check must be able to fail: the divergence is resolved by the samples */
  CHECK(signal > 10, "div H is not resolved (%.1f SE): the test cannot see it", signal);

  /* each scheme's mean step from X0 (no forces, no shear: strain 0) is h kT div H;
   * the step's Brownian displacement Gamma(X0) xi_n, of mean zero, is subtracted from
   * each step to reduce the variance */
  const selm_method schemes[2] = {SELM_METHOD_EM, SELM_METHOD_TRAPEZOIDAL};
  const long draws[2] = {SAMPLES, SAMPLES * 9 / 2};
  for (int q = 0; q < 2; q++) {
    sim.od.scheme = schemes[q];
    const long M = draws[q];
    double m1[D] = {0}, m2[D] = {0};
    for (long n = 0; n < M; n++) {
      memcpy(sim.od.X, X0, sizeof X0);
      REQUIRE_OK(selm_overdamped_step(&sim.od, 0, (uint64_t)n));
      selm_overdamped_brownian(&sim.od, 0, (uint64_t)n, X0, dX);
      for (int i = 0; i < D; i++) {
        const double y = sim.od.X[i] - X0[i] - dX[i];
        m1[i] += y / M;
        m2[i] += y * y / M;
      }
    }
    const char *name = q ? "trapezoidal" : "em";
    double dev = 0, resolved = 0;
    for (int i = 0; i < D; i++) {
      const double se = sqrt((m2[i] - m1[i] * m1[i]) / (M - 1));
      printf("    %s: component %d mean step %.6e (SE %.2e) against %.6e\n", name, i,
             m1[i], se, h * kT * div0[i]);
      dev = fmax(dev, fabs(m1[i] - h * kT * div0[i]) / se);
      resolved = fmax(resolved, fabs(h * kT * div0[i]) / se);
    }
    printf("%s (%ld steps): mean step against h kT div H: largest deviation %.2f SE; "
           "largest |h kT div H| %.1f SE\n",
           name, M, dev, resolved);
    CHECK(dev < 4, "%s: the mean step misses h kT div H by %.2f SE", name, dev);
    CHECK(resolved > 10, "%s: div H is not resolved (%.1f SE): the test cannot see it",
          name, resolved);
  }
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(int argc, char **argv) {
  if (argc > 1) SAMPLES = atol(argv[1]);
  if (argc > 2) SEED = atoi(argv[2]);
  const double L = 12 * FLUID.dx;
  const double q0[DIM] = {0.3, 5.2, 11.8, 2.1, 2.0, 1.4, 6.7, 8.9, 5.5, 7.9, 9.6, 6.1};
  double X0[DIM];
  lab(q0, DIM, X0);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(make(12, NP, X0, 1.0, &sc, &sim));
  const double strains[3] = {0.0, 0.37, -0.21};
  for (int k = 0; k < 3; k++)
    if (structure_of_H(&sim, strains[k], X0, L)) return 1;
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  if (self_mobility() || noise_statistics()) return 1;
  TEST_END();
}
