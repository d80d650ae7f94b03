/* When the lattice remaps (core/shear.c, integrators/sim.c; DESIGN.md §3). The next
 * remap time against a brute-force scan of S(t) for steady shear of either sign and
 * oscillatory shear of amplitudes 0.7 and 2.3, from random times over several
 * periods (the oscillatory root was once taken a period back once w t passed a
 * period beyond it). Then runs: at fixed steps, at T = 0 and T > 0, the lattice strain
 * stays in [-1/2, 1/2] at every step end, also at 1.5 strain per step (at T = 0 a
 * remap at each crossing inside the step; at T > 0 one at the step's end, by two
 * branches where it crossed twice), and an oscillatory run remaps exactly as often as
 * S crosses a half-integer (4 times a period at amplitude 1). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "shear.h"
#include "sim.h"
#include "testing.h"

/* The first time after t at which |S - n| exceeds 1/2, by scanning in steps dt and
 * bisecting to 1e-14 of the period; INFINITY if none before t_max. */
static double brute_next(const selm_shear *sh, double t, int n, double dt, double t_max,
                         int *next) {
  double a = t;
  for (double b = t + dt; b < t_max; a = b, b += dt) {
    if (fabs(selm_shear_strain(sh, b) - n) <= 0.5) continue;
    for (int it = 0; it < 200 && b - a > 1e-15 * t_max; it++) {
      const double m = 0.5 * (a + b);
      *(fabs(selm_shear_strain(sh, m) - n) > 0.5 ? &b : &a) = m;
    }
    *next = selm_shear_strain(sh, b) > n ? n + 1 : n - 1;
    return b;
  }
  return INFINITY;
}

static void check_times(const selm_shear *sh, double period, const char *what) {
  double worst = 0;
  int wrong_branch = 0, missed = 0;
  for (int i = 0; i < 400; i++) {
    const double t = 5 * period * rand() / (double)RAND_MAX;
    const int n = (int)lround(selm_shear_strain(sh, t));
    int next, next_b = n;
    const double tc = selm_shear_next_remap(sh, t, n, &next);
    const double tb = brute_next(sh, t, n, period * 1e-4, t + 3 * period, &next_b);
    if (isinf(tb) != isinf(tc)) {
      missed++;
      continue;
    }
    if (isinf(tb)) continue;
    worst = fmax(worst, fabs(tc - tb) / period);
    wrong_branch += next != next_b || !(tc > t);
  }
  printf("%s: next remap within %.1e periods of a scan (400 times), %d wrong branches, "
         "%d missed\n",
         what, worst, wrong_branch, missed);
  CHECK(worst < 1e-9 && wrong_branch == 0 && missed == 0,
        "%s: next remap off by %.3e periods, %d wrong branches, %d missed", what, worst,
        wrong_branch, missed);
}

/* Run `shear` at fixed step h for `steps` steps (T as given), checking the lattice
 * strain at every step end; returns the number of remaps, -1 on failure. */
static long run(const char *shear, double h, int steps, double T) {
  char text[1024];
  snprintf(text, sizeof text,
           "grid: {N: [8, 4, 8], dx: 1.0}\nfluid: {viscosity: 1.0, density: 1.0}\n"
           "temperature: %g\nshear: %s\n"
           "integrator: {method: imex, table: ARK324L2SA, step: %.17g}\n"
           "run: {steps: %d}\n%s"
           "initial:\n  type: modes\n  modes:\n"
           "    - {m: [1, 0, 1], amplitude: [1.0, 0.0, -1.0]}\n"
           "fft: {planner: estimate}\n",
           T, shear, h, steps, T > 0 ? "noise: {scheme: exp, seed: 2}\n" : "");
  selm_scene sc;
  selm_sim sim;
  if (selm_scene_parse("remaps", text, strlen(text), &sc)) return -1;
  if (selm_sim_create(&sc, 0.0, &sim)) return -1;
  double worst = 0;
  int rc = 0;
  while (!rc && sim.step < steps) {
    rc = selm_sim_step(&sim, INFINITY);
    worst = fmax(worst, fabs(selm_fluid_strain(&sim.fluid, sim.t)));
  }
  const long remaps = rc ? -1 : sim.remaps;
  printf("  %s, h = %g, T = %g: %ld remaps, largest |s| at a step end %.6f\n", shear, h,
         T, remaps, worst);
  CHECK(!rc, "%s: the run failed: %s", shear, selm_last_error());
  CHECK(worst <= 0.5 + 1e-9, "%s, T = %g: |s| = %.6f at a step end", shear, T, worst);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return remaps;
}

int main(void) {
  srand(5);
  const selm_shear up = {SELM_SHEAR_STEADY, 0.3, 0, 0},
                   down = {SELM_SHEAR_STEADY, -0.7, 0, 0};
  check_times(&up, 1 / 0.3, "steady, rate 0.3");
  check_times(&down, 1 / 0.7, "steady, rate -0.7");
  const double amp[2] = {0.7, 2.3}, omega[2] = {0.5, 3.0};
  for (int a = 0; a < 2; a++)
    for (int w = 0; w < 2; w++) {
      const selm_shear osc = {SELM_SHEAR_OSCILLATORY, 0, amp[a], omega[w]};
      char what[96];
      snprintf(what, sizeof what, "oscillatory, amplitude %g, omega %g", amp[a],
               omega[w]);
      check_times(&osc, 2 * M_PI / omega[w], what);
    }
  /* three periods of amplitude 1 at omega 0.5: 12 crossings of +-1/2 */
  for (int k = 0; k < 2; k++) {
    const double T = k ? 1e-3 : 0;
    const long n = run("{protocol: oscillatory, amplitude: 1.0, omega: 0.5}", 0.05,
                       (int)lround(3 * 4 * M_PI / 0.05), T);
    CHECK(n == 12,
          "oscillatory amplitude 1 over three periods, T = %g: %ld remaps, not 12", T, n);
    /* 1.5 strain per step: one or two remaps in every step, each where the lattice
     * strain reaches +-1/2, at T > 0 as at 0 (the step is split at them; at T > 0 it
     * used to take the nearest branch at its end, 8 remaps, two at once where it had
     * crossed twice) */
    const long m = run("{protocol: steady, rate: 6.0}", 0.25, 8, T);
    CHECK(m == 12, "rate 6 over strain 12, T = %g: %ld remaps, not 12", T, m);
  }
  TEST_END();
}
