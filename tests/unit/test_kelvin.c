/* The exact decay of a sheared mode (DESIGN.md §11, the Kelvin-mode integral), checked
 * directly rather than through the integrators that converge to it (test_order):
 *  1. the strain moments int s dt and int s^2 dt of the branch strain s = S - n
 *     (selm_shear_branch_moments, closed forms) against 20-point Gauss-Legendre
 *     quadrature of the protocol's own S(t), for steady and oscillatory shear, on
 *     branches 0, 1 and -2 and over intervals up to several periods: relative 1e-12;
 *  2. the discrete decay exponent selm_fluid_decay_exponent against quadrature of
 *     -nu l(k, s(t)) dt with the per-mode symbol (test_symbols checks it against the
 *     stencils), for every mode of an 8 x 6 x 10 lattice: relative 1e-12;
 *  3. its continuum limit: for the mode m = (1, 1, 2) of a box L, the exponent tends to
 *     the continuous Kelvin integral of steady shear,
 *       nu [(k1^2 + k2^2) t + k3^2 t - rate k1 k3 t^2 + rate^2 k1^2 t^3 / 3],
 *     with observed order 2 in dx (N = 16, 32, 64, 128: each ratio of errors 4 to 0.1).
 * The quadrature splits each interval into 64 panels (the integrands are polynomials
 * in t for steady shear, and smooth for oscillatory), so its error is at roundoff. */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdio.h>

#include "error.h"
#include "fluid.h"
#include "testing.h"

typedef struct {
  const selm_shear *sh;
  const selm_symbols *sym;
  const int *m; /* a mode's storage indices, or NULL for the strain moments */
  int branch, power;
  double nu;
} integrand;

static double eval(double t, void *p) {
  const integrand *g = p;
  const double s = selm_shear_strain(g->sh, t) - g->branch;
  if (!g->m) return g->power == 1 ? s : s * s;
  return -g->nu * selm_symbol_laplacian(g->sym, g->m, s);
}

static double quad(integrand *g, double t0, double t1) {
  enum { PANELS = 64 };
  gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(20);
  gsl_function fn = {eval, g};
  double sum = 0;
  for (int k = 0; k < PANELS; k++)
    sum += gsl_integration_glfixed(&fn, t0 + (t1 - t0) * k / PANELS,
                                   t0 + (t1 - t0) * (k + 1) / PANELS, tab);
  gsl_integration_glfixed_table_free(tab);
  return sum;
}

static const selm_shear protocols[2] = {
    {.kind = SELM_SHEAR_STEADY, .rate = 0.37},
    {.kind = SELM_SHEAR_OSCILLATORY, .amplitude = 2.3, .omega = 1.7}};
static const double intervals[3][2] = {{0.0, 0.8}, {1.3, 2.05}, {-0.4, 11.0}};
static const int branches[3] = {0, 1, -2};

static int strain_moments(void) {
  double worst = 0;
  for (int p = 0; p < 2; p++)
    for (int i = 0; i < 3; i++)
      for (int b = 0; b < 3; b++) {
        const double t0 = intervals[i][0], t1 = intervals[i][1];
        double m[2];
        selm_shear_branch_moments(&protocols[p], t0, t1, branches[b], &m[0], &m[1]);
        for (int k = 0; k < 2; k++) {
          integrand g = {&protocols[p], NULL, NULL, branches[b], k + 1, 0};
          const double q = quad(&g, t0, t1), err = fabs(m[k] - q) / fmax(fabs(q), 1e-300);
          worst = fmax(worst, err);
          CHECK(err < 1e-12,
                "%s shear, branch %d, [%g, %g]: int s^%d dt = %.17g, "
                "quadrature %.17g",
                selm_shear_kind_name(protocols[p].kind), branches[b], t0, t1, k + 1, m[k],
                q);
        }
      }
  printf("strain moments against quadrature: largest relative difference %.1e\n", worst);
  return 0;
}

static int discrete_exponent(void) {
  const int n[3] = {8, 6, 10};
  const double mu = 0.8, rho = 1.3;
  double worst = 0;
  for (int p = 0; p < 2; p++) {
    selm_fluid f;
    REQUIRE_OK(selm_fluid_init(&f, n, 0.45, mu, rho, &protocols[p]));
    for (int i = 0; i < 3; i++)
      for (int b = 0; b < 3; b++) {
        const double t0 = intervals[i][0], t1 = intervals[i][1];
        double m1, m2;
        selm_shear_branch_moments(&protocols[p], t0, t1, branches[b], &m1, &m2);
        selm_mode_iter it;
        selm_mode md;
        for (selm_mode_iter_init(&it, &f.sym, 0); selm_mode_iter_next(&it, &md);) {
          if (md.zero) continue;
          integrand g = {&protocols[p], &f.sym, md.m, branches[b], 0, mu / rho};
          const double q = quad(&g, t0, t1);
          const double e = selm_fluid_decay_exponent(&f, md.m, t1 - t0, m1, m2);
          const double d = fabs(e - q) / q;
          if (!(d <= worst)) worst = d; /* a NaN too */
        }
      }
    selm_fluid_free(&f);
  }
  printf("decay exponents of every mode against quadrature of -nu l(k, s(t)): largest "
         "relative difference %.1e\n",
         worst);
  CHECK(worst < 1e-12, "the decay exponent differs from the integral of -nu l by %.3g",
        worst);
  return 0;
}

static int continuum_limit(void) {
  const double L = 2.0, mu = 0.8, rho = 1.3, nu = mu / rho, t = 0.9;
  const selm_shear *sh = &protocols[0];
  const double rate = sh->rate;
  const int m[3] = {1, 1, 2};
  const double k1 = 2 * M_PI * m[0] / L, k2 = 2 * M_PI * m[1] / L,
               k3 = 2 * M_PI * m[2] / L;
  const double exact =
      nu * ((k1 * k1 + k2 * k2) * t + k3 * k3 * t - rate * k1 * k3 * t * t +
            rate * rate * k1 * k1 * t * t * t / 3);
  double prev = NAN;
  for (int N = 16; N <= 128; N *= 2) {
    const int n[3] = {N, N, N};
    selm_fluid f;
    REQUIRE_OK(selm_fluid_init(&f, n, L / N, mu, rho, sh));
    double m1, m2;
    selm_shear_branch_moments(sh, 0, t, 0, &m1, &m2);
    const double err = fabs(selm_fluid_decay_exponent(&f, m, t, m1, m2) / exact - 1);
    printf("N = %3d: |exponent / Kelvin integral - 1| = %.3e", N, err);
    if (N > 16) {
      printf(" (ratio %.3f)", prev / err);
      CHECK(fabs(prev / err - 4) < 0.1,
            "N = %d: the exponent converges to the Kelvin "
            "integral at ratio %.3f, not 4 (order 2)",
            N, prev / err);
    }
    printf("\n");
    prev = err;
    selm_fluid_free(&f);
  }
  return 0;
}

int main(void) {
  if (strain_moments() || discrete_exponent() || continuum_limit()) return 1;
  TEST_END();
}
