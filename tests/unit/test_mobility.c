/* Tracer self-mobility from a constant-force run in the fluctuating regime at T = 0
 * (DESIGN.md §4): a single particle pushed by F in a periodic box moves at mu(L) F,
 * and the finite-size (Hasimoto) law
 *   mu(L) = (6 pi mu a)^-1 [1 - 2.837297 a/L + (4 pi/3)(a/L)^3]
 * defines the kernel's effective hydrodynamic radius a. The fluid is taken to its
 * steady state with large L-stable steps (a_min h > 100). The test fits a at each L
 * and requires one radius to describe all L (spread below 0.5%), in the range the
 * 4-point kernel with second-order symbols is known for (DESIGN: about 1.25 dx);
 * the value is printed, and SELM_KERNEL_RADIUS (the stiffness warning's and the docs'
 * figure) must be it. The mobility is averaged over four positions relative to the
 * lattice (the kernel's variation with position is printed too).
 *
 * Units: the fit runs in the unit fluid (viscosity, density, dx 1), where a wrong power
 * of the viscosity or of dx cannot show. So the mobility is measured again at
 * viscosity 0.6, density 1.7, dx 0.7 (N = 32) and must be the law's in those units,
 * (6 pi mu a dx)^-1 [...] with a/L the same: the discrete problem scales exactly (the
 * steady Stokes velocity is F/(mu dx) times a function of the lattice positions), so
 * it must equal the unit fluid's value over mu dx to 1e-7 (the displacement, 5e-6 dx,
 * is read from positions near 10 dx: rounding of about 1e-9 relative), and the law
 * with a = SELM_KERNEL_RADIUS to
 * 1e-3 (the unit fit's radius at N = 32 is within 2e-4 of the constant, and the
 * mobility moves by about 1.2 times a relative change of a). The density must not
 * change the steady mobility.
 *
 * The measurement itself is checked against the lattice Green's function, written
 * here from the formulas alone (none of selm's operators): for a particle at X with
 * weights w_m = prod_j phi((q_mj - X_j)/dx)/dx (Peskin's 4-point phi, (B.1)) the
 * steady velocity it takes under a force F along x is
 *   V_x / F = (dx^3 / N^3) sum_{k != 0} |w^(k)|^2 (1 - d_x^2/|d|^2) / (mu lambda(k)),
 * with w^ the DFT of the weights, lambda = sum_j (2 - 2 cos k_j dx)/dx^2 the 7-point
 * Laplacian and d_j = sin(k_j dx)/dx the central divergence (0 at N/2; P = I where
 * d = 0): the measured mobility must equal it to 1e-6 at every offset, N = 16 and 32
 * (measured 7e-8: the particle moves 5e-6 dx during the measurement, across a mobility
 * that varies by 1.5% over half a cell). So the fitted radius is that of the kernel on
 * this lattice, not of selm's code. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "mobility_measure.h"
#include "sim.h"
#include "testing.h"

/* Hasimoto's law in the unit fluid (viscosity 1). */
static double hasimoto(double a, double L) {
  const double x = a / L;
  return (1 - 2.837297 * x + 4 * M_PI / 3 * x * x * x) / (6 * M_PI * a);
}

/* Peskin's 4-point function (B.1), written again here. */
static double phi(double r) {
  const double x = fabs(r);
  if (x >= 2) return 0;
  return x >= 1 ? (5 - 2 * x - sqrt(fmax(0, -7 + 12 * x - 4 * x * x))) / 8
                : (3 - 2 * x + sqrt(fmax(0, 1 + 4 * x - 4 * x * x))) / 8;
}

/* V_x / F of a particle at X (lab units) in an N^3 box of fluid p at zero strain, from
 * the lattice Green's function (the header's formula). */
static double green_mobility(ref_fluid p, int n, const double X[3]) {
  double complex *wh[3];
  for (int j = 0; j < 3; j++) {
    wh[j] = calloc((size_t)n, sizeof **wh);
    for (int m = 0; m < n; m++)
      for (int i = 0; i < n; i++) { /* every node: the weights vanish beyond 2 dx */
        double r = i - X[j] / p.dx;
        r -= n * round(r / n); /* the nearest periodic image */
        wh[j][m] += phi(r) / p.dx * cexp(-2 * M_PI * I * (double)m * i / n);
      }
  }
  double sum = 0;
  for (int m0 = 0; m0 < n; m0++)
    for (int m1 = 0; m1 < n; m1++)
      for (int m2 = 0; m2 < n; m2++) {
        if (!m0 && !m1 && !m2) continue;
        const int m[3] = {m0, m1, m2};
        double lambda = 0, d[3], dd = 0;
        for (int j = 0; j < 3; j++) {
          const double th = 2 * M_PI * m[j] / n;
          lambda += (2 - 2 * cos(th)) / (p.dx * p.dx);
          d[j] = 2 * m[j] == n ? 0 : sin(th) / p.dx;
          dd += d[j] * d[j];
        }
        const double pxx = dd > 0 ? 1 - d[0] * d[0] / dd : 1;
        const double w2 = pow(cabs(wh[0][m0] * wh[1][m1] * wh[2][m2]), 2);
        sum += w2 * pxx / (p.mu * lambda);
      }
  for (int j = 0; j < 3; j++) free(wh[j]);
  return pow(p.dx, 3) / pow(n, 3) * sum;
}

static const double offsets[4][3] = {
    {0, 0, 0}, {0.5, 0, 0}, {0.5, 0.5, 0.5}, {0.25, 0.3, 0.1}};

/* Velocity per unit force of a particle in fluid p, box N^3, averaged over the four
 * offsets (in dx) from a node; lo and hi (may be NULL) receive the extremes. */
static double mobility(ref_fluid p, int n, double *lo, double *hi) {
  double mu = 0;
  for (int k = 0; k < 4; k++) {
    const double X[3] = {p.dx * (n / 2 + offsets[k][0]), p.dx * (n / 2 + offsets[k][1]),
                         p.dx * (n / 2 + offsets[k][2])};
    const double m = ref_fluctuating_mobility(p, n, X);
    if (!(isfinite(m) && m > 0)) return NAN;
    mu += m / 4;
    if (lo) *lo = k ? fmin(*lo, m) : m;
    if (hi) *hi = k ? fmax(*hi, m) : m;
  }
  return mu;
}

/* a such that hasimoto(a, L) = mu, by bisection on (0, L/4). */
static double radius(double mu, double L) {
  double lo = 1e-3, hi = L / 4;
  for (int k = 0; k < 100; k++) {
    const double mid = 0.5 * (lo + hi);
    if (hasimoto(mid, L) > mu)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

/* The mobility in physical units against the unit fluid's (mu1 at N = 32) and the law. */
static int physical_units(double mu1) {
  const ref_fluid p = {0.6, 1.7, 0.7};
  const int n = 32;
  const double mu = mobility(p, n, NULL, NULL);
  CHECK(isfinite(mu), "mobility at viscosity %g, dx %g: %g", p.mu, p.dx, mu);
  const double scaled = mu * p.mu * p.dx / mu1 - 1;
  const double law = hasimoto(SELM_KERNEL_RADIUS * p.dx, n * p.dx) / p.mu;
  printf("viscosity %g, density %g, dx %g, N = %d: mobility %.8e; times mu dx over the "
         "unit fluid's: 1 %+.1e; over Hasimoto's with a = %.4f dx: %.6f\n",
         p.mu, p.rho, p.dx, n, mu, scaled, SELM_KERNEL_RADIUS, mu / law);
  CHECK(fabs(scaled) < 1e-7,
        "the mobility does not scale as 1/(viscosity dx): off by %.3g", scaled);
  CHECK(fabs(mu / law - 1) < 1e-3,
        "the mobility is %.4f times Hasimoto's in physical units", mu / law);
  return 0;
}

/* The measured mobility against the lattice Green's function at every offset. */
static int against_green(ref_fluid p, int n) {
  double worst = 0;
  for (int k = 0; k < 4; k++) {
    const double X[3] = {p.dx * (n / 2 + offsets[k][0]), p.dx * (n / 2 + offsets[k][1]),
                         p.dx * (n / 2 + offsets[k][2])};
    const double m = ref_fluctuating_mobility(p, n, X), g = green_mobility(p, n, X);
    const double d = fabs(m / g - 1);
    if (!(d <= worst)) worst = d; /* a NaN too */
  }
  printf("N = %d, viscosity %g, dx %g: measured mobility against the lattice Green's "
         "function, largest relative difference over the offsets %.1e\n",
         n, p.mu, p.dx, worst);
  CHECK(worst < 1e-6,
        "N = %d: the mobility differs from the lattice Green's function "
        "by %.3g",
        n, worst);
  return 0;
}

int main(void) {
  const int sizes[4] = {16, 24, 32, 48};
  double a[4], amin = INFINITY, amax = 0, mu32 = NAN;
  printf("%4s %12s %12s %10s\n", "N", "mu (mean)", "variation", "a / dx");
  for (int k = 0; k < 4; k++) {
    double lo, hi;
    const double mu = mobility(REF_UNIT_FLUID, sizes[k], &lo, &hi);
    CHECK(isfinite(mu), "mobility at N = %d: %g", sizes[k], mu);
    if (sizes[k] == 32) mu32 = mu;
    a[k] = radius(mu, sizes[k]);
    amin = fmin(amin, a[k]);
    amax = fmax(amax, a[k]);
    printf("%4d %12.6e %11.2e%% %10.4f\n", sizes[k], mu, 100 * (hi - lo) / mu, a[k]);
  }
  const double spread = (amax - amin) / (0.5 * (amax + amin));
  printf("effective radius a = %.4f dx (spread over L: %.2f%%)\n", 0.5 * (amax + amin),
         100 * spread);
  CHECK(spread < 5e-3, "no single radius fits the finite-size law (spread %.3f%%)",
        100 * spread);
  const double a_mean = 0.5 * (amax + amin);
  CHECK(fabs(a_mean / SELM_KERNEL_RADIUS - 1) < 2e-4,
        "effective radius %.5f dx, but SELM_KERNEL_RADIUS (used by the stiffness "
        "warning and the docs) is %.4f",
        a_mean, SELM_KERNEL_RADIUS);
  if (physical_units(mu32) || against_green(REF_UNIT_FLUID, 16) ||
      against_green((ref_fluid){0.6, 1.7, 0.7}, 32))
    return 1;
  TEST_END();
}
