/* The fluctuation spectrum (DESIGN.md §5): under steady shear with remaps the
 * variance per mode, |w_k|^2 / tr P_k, is flat across k at C0 (each |k| shell within
 * 4 SE; the standard error from the shell's time series, tau-corrected); and the time
 * autocorrelation of a resolved mode (a h = 0.02) decays as exp(-a t) (4 SE, with
 * Bartlett's variance for an AR(1) series). Both for fdt and exp. */
#include <math.h>

#include "noise_common.h"
#include "testing.h"

enum { SHELLS = 7 }; /* |m| shells 1..6 hold every nonzero mode of N = 8 */

static int check_flat(const char *scheme) {
  const long steps = 6000;
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(
      noise_scene(&sc, 8, 1.0, "{protocol: steady, rate: 0.05}", scheme, steps, 3));
  REQUIRE_OK(selm_sim_create(&sc, 0.0, &sim));
  const selm_lattice *lat = &sim.fluid.lat;
  double *series = calloc((size_t)SHELLS * steps, sizeof *series);
  for (long i = 0; i < steps; i++) {
    REQUIRE_OK(selm_sim_step(&sim, INFINITY));
    const double complex *w = selm_sim_fluid_field(&sim);
    double sum[SHELLS] = {0}, cnt[SHELLS] = {0};
    selm_mode_iter it;
    selm_mode md;
    for (selm_mode_iter_init(&it, &sim.fluid.sym, selm_fluid_strain(&sim.fluid, sim.t));
         selm_mode_iter_next(&it, &md);) {
      if (md.zero) continue;
      double r2 = 0, e = 0;
      for (int j = 0; j < 3; j++) {
        const int m = selm_lattice_signed(md.m[j], lat->n[j]);
        r2 += (double)m * m;
        e += creal(w[j * lat->nspec + md.idx] * conj(w[j * lat->nspec + md.idx]));
      }
      const int shell = (int)fmin(SHELLS - 1, floor(sqrt(r2)));
      const double wt = selm_mode_weight(lat, md.m[1]);
      sum[shell] += wt * e / (md.dd > 0 ? 2.0 : 3.0);
      cnt[shell] += wt;
    }
    for (int s = 1; s < SHELLS; s++)
      series[s * steps + i] = cnt[s] > 0 ? sum[s] / cnt[s] : 0;
  }
  printf(
      "%s, steady shear (%ld remaps), a_max h = 1: variance per mode / C0 by |m| shell\n",
      scheme, sim.remaps);
  for (int s = 1; s < SHELLS; s++) {
    selm_stats_summary st;
    REQUIRE_OK(selm_stats_summarize(series + s * steps, steps, &st));
    const double z = (st.mean - sim.noise.th.C0) / st.se;
    printf("  |m| in [%d, %d): %.4f +- %.4f (z = %+.2f)\n", s, s + 1, st.mean, st.se, z);
    CHECK(fabs(z) <= 4, "%s: shell %d variance %.4f is %.1f SE from C0", scheme, s,
          st.mean, z);
  }
  free(series);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

static int check_autocorrelation(const char *scheme) {
  const long steps = 20000;
  const int lags[4] = {10, 25, 50, 100};
  selm_scene sc;
  selm_sim sim;
  /* a_max h = 0.41 puts the mode (1, 0, 0) at a h = 12^-1 0.41 c1 = 0.020 */
  REQUIRE_OK(noise_scene(&sc, 8, 0.41, "{protocol: none}", scheme, steps, 9));
  REQUIRE_OK(selm_sim_create(&sc, 0.0, &sim));
  const selm_lattice *lat = &sim.fluid.lat;
  const size_t idx = selm_lattice_spec_index(lat, 1, 0, 0);
  double *x = malloc(sizeof *x * 4 * steps);
  for (long i = 0; i < steps; i++) {
    REQUIRE_OK(selm_sim_step(&sim, INFINITY));
    const double complex *w = selm_sim_fluid_field(&sim);
    /* the mode's plane is spanned by y and z: four independent real series */
    x[0 * steps + i] = creal(w[lat->nspec + idx]);
    x[1 * steps + i] = cimag(w[lat->nspec + idx]);
    x[2 * steps + i] = creal(w[2 * lat->nspec + idx]);
    x[3 * steps + i] = cimag(w[2 * lat->nspec + idx]);
  }
  const double a = sim.fluid.mu / sim.fluid.rho * sim.fluid.sym.c[0][1];
  const double h = sc.integrator.step, phi = exp(-a * h);
  printf("%s: autocorrelation of mode (1,0,0), a h = %.4f\n", scheme, a * h);
  double rho[4][101];
  for (int s = 0; s < 4; s++)
    REQUIRE_OK(selm_stats_autocorrelation(x + s * steps, steps, 100, rho[s]));
  for (int l = 0; l < 4; l++) {
    const int k = lags[l];
    const double mean = (rho[0][k] + rho[1][k] + rho[2][k] + rho[3][k]) / 4;
    const double expect = exp(-a * h * k), p2 = pow(phi, 2.0 * k);
    const double var =
        ((1 + phi * phi) * (1 - p2) / (1 - phi * phi) - 2 * k * p2) / steps;
    const double se = sqrt(var / 4);
    printf("  lag %3d: %.4f, exp(-a t) = %.4f, SE %.4f (z = %+.2f)\n", k, mean, expect,
           se, (mean - expect) / se);
    CHECK(fabs(mean - expect) <= 4 * se, "%s: lag %d autocorrelation %.4f vs %.4f",
          scheme, k, mean, expect);
  }
  free(x);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(void) {
  const char *schemes[2] = {"fdt", "exp"};
  for (int i = 0; i < 2; i++)
    if (check_flat(schemes[i]) || check_autocorrelation(schemes[i])) return 1;
  TEST_END();
}
