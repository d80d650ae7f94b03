/* Start-up Couette flow under Lees-Edwards shear (DESIGN.md §11): the fluid at rest
 * at t = 0 with the top image moving at V = rate L past the bottom one. "At rest" is in
 * the frame of the fluid's mean velocity, rate (N - 1) dx / 2, U = rate z's lattice
 * mean (w's k = 0 mode is held at zero), in which the series below is written. The
 * integrated lattice solution matches the semi-discrete exact solution (each sawtooth
 * mode decays at its own rate -nu l) to the integrator's accuracy, and the continuous
 * series
 *   u_x / V = (z'/L - 1/2) + sum_k exp(-nu (2 pi k / L)^2 t) sin(2 pi k z'/L) / (pi k)
 * to O(dx^2). On the lattice the Lees-Edwards plane lies halfway between the top and
 * bottom node planes, so the series is evaluated at z' = z + dx/2. The O(dx^2) is
 * checked twice: the ratio of successive errors is 4 (to 0.4), and the error itself is
 * below (L/dx)^-2 (measured 0.84, 0.82, 0.82 times it at N = 16, 32, 64), so an error
 * that converges at the right order to the wrong amplitude fails too. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "reference.h"
#include "sim.h"
#include "testing.h"

static double series(double zp, double L, double nu, double t) {
  double u = zp / L - 0.5;
  for (int k = 1; k <= 20000; k++) {
    const double q = 2 * M_PI * k / L, e = exp(-nu * q * q * t);
    if (e < 1e-18) break;
    u += e * sin(q * zp) / (M_PI * k);
  }
  return u;
}

/* Max |u_x - series| / V over the nodes at time t_end, for an N-point lattice of
 * length 1 sheared at rate; *semi gets the deviation from the semi-discrete exact
 * solution. */
static double couette_error(int n, double rate, double t_end, double *semi,
                            long *remaps) {
  const double L = 1.0, nu = 1.0, dx = L / n, V = rate * L;
  char text[1024];
  snprintf(text, sizeof text,
           "grid: {N: [%d, 4, %d], dx: %.17g}\n"
           "fluid: {viscosity: %g, density: 1.0}\n"
           "shear: {protocol: steady, rate: %g, start: rest}\n"
           "integrator: {method: imex, table: ARK548L2SA, rtol: 1.0e-11, atol: 1.0e-13}\n"
           "run: {duration: %.17g}\n"
           "fft: {planner: estimate}\n",
           n, n, dx, nu, rate, t_end);
  selm_scene sc;
  selm_sim sim;
  if (selm_scene_parse("couette", text, strlen(text), &sc) ||
      selm_sim_create(&sc, 0, &sim))
    return NAN;
  const size_t len = 3 * sim.fluid.lat.nspec;
  double complex *ref = malloc(sizeof *ref * len);
  memcpy(ref, selm_sim_fluid_state(&sim), sizeof *ref * len);
  int rc = 0;
  while (!rc && sim.t < t_end) rc = selm_sim_step(&sim, t_end);
  /* The sawtooth modes (0, 0, m3) are untouched by remaps and do not rotate. */
  ref_propagate_steady(&sim.fluid, ref, 0.0, sim.t);
  *semi = rc ? NAN : ref_rel_diff(&sim.fluid, selm_sim_fluid_state(&sim), ref);
  *remaps = sim.remaps;
  selm_fft_backward(&sim.fft, selm_sim_fluid_state(&sim), 1);
  double err = 0;
  for (int k = 0; k < n; k++) {
    const double z = k * dx;
    const double mean = rate * 0.5 * (n - 1) * dx;
    const double ux =
        sim.fft.real[selm_lattice_real_index(&sim.fluid.lat, 0, 0, k)] + rate * z - mean;
    err = fmax(err, fabs(ux / V - series(z + 0.5 * dx, L, nu, t_end)));
  }
  free(ref);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return rc ? NAN : err;
}

int main(void) {
  /* t = 0.02 L^2/nu: the first mode has decayed by exp(-0.8); strain 0.06 */
  const double t_end = 0.02;
  double prev = NAN;
  for (int n = 16; n <= 64; n *= 2) {
    double semi;
    long remaps;
    const double err = couette_error(n, 3.0, t_end, &semi, &remaps);
    printf("N = %2d: |u - series|/V = %.3e", n, err);
    if (n > 16) printf(" (ratio %.2f; O(dx^2) predicts 4)", prev / err);
    printf(", |u - semi-discrete exact| = %.2e\n", semi);
    CHECK(semi < 1e-8,
          "N = %d: lattice solution deviates from the exact semi-discrete one by "
          "%.3e",
          n, semi);
    CHECK(err * n * n < 1.0, "N = %d: |u - series|/V = %.3e, above (L/dx)^-2 = %.3e", n,
          err, 1.0 / (n * n));
    if (n == 64)
      CHECK(fabs(prev / err - 4) < 0.4,
            "convergence to the series is not O(dx^2): ratio %.2f", prev / err);
    prev = err;
  }
  /* Fast enough to cross two remaps: the sawtooth modes are not affected by them. */
  double semi;
  long remaps;
  couette_error(16, 30.0, 0.06, &semi, &remaps);
  printf("through %ld remaps (strain 1.8): |u - semi-discrete exact| = %.2e\n", remaps,
         semi);
  CHECK(remaps == 2, "expected 2 remaps, got %ld", remaps);
  CHECK(semi < 1e-8, "start-up Couette through remaps deviates by %.3e", semi);
  TEST_END();
}
