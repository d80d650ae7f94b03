/* Tracer self-mobility from a constant-force run in the fluctuating regime at T = 0
 * (DESIGN.md §4): a single particle pushed by F in a periodic box moves at mu(L) F,
 * and the finite-size (Hasimoto) law
 *   mu(L) = (6 pi mu a)^-1 [1 - 2.837297 a/L + (4 pi/3)(a/L)^3]
 * defines the kernel's effective hydrodynamic radius a. The fluid is taken to its
 * steady state with large L-stable steps (a_min h > 100). The test fits a at each L
 * and requires one radius to describe all L (spread below 0.5%), in the range the
 * 4-point kernel with second-order symbols is known for (DESIGN: about 1.25 dx);
 * the value is printed. The mobility is averaged over four positions relative to the
 * lattice (the kernel's variation with position is printed too). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "mobility_measure.h"
#include "sim.h"
#include "testing.h"

static double hasimoto(double a, double L) {
  const double x = a / L;
  return (1 - 2.837297 * x + 4 * M_PI / 3 * x * x * x) / (6 * M_PI * a);
}

/* Velocity per unit force of a particle at offset (in dx) from a node, box N^3. */
static double mobility(int n, const double off[3]) {
  const double X[3] = {n / 2 + off[0], n / 2 + off[1], n / 2 + off[2]};
  return ref_fluctuating_mobility(n, X);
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

int main(void) {
  const int sizes[4] = {16, 24, 32, 48};
  const double offsets[4][3] = {
      {0, 0, 0}, {0.5, 0, 0}, {0.5, 0.5, 0.5}, {0.25, 0.3, 0.1}};
  double a[4], amin = INFINITY, amax = 0;
  printf("%4s %12s %12s %10s\n", "N", "mu (mean)", "variation", "a / dx");
  for (int k = 0; k < 4; k++) {
    double mu = 0, lo = INFINITY, hi = 0;
    for (int p = 0; p < 4; p++) {
      const double m = mobility(sizes[k], offsets[p]);
      CHECK(isfinite(m) && m > 0, "mobility at N = %d: %g", sizes[k], m);
      mu += m / 4;
      lo = fmin(lo, m);
      hi = fmax(hi, m);
    }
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
  TEST_END();
}
