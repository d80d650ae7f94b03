/* Equilibrium covariance of the fluctuating fluid (DESIGN.md §5, issue "noise"):
 * the per-node variance equals C0 (1/3N) sum_k tr P_k (not 2/3) for no, steady and
 * oscillatory shear, across remaps (also a remap every two steps), at
 * a_max h = 0.01, 1, 100, 1e4, for the scheme given on the command line (fdt or exp).
 *
 * Each run starts from an equilibrium sample and records the per-node variance every
 * step. Its standard error accounts for the correlation in time: the larger of
 * sd sqrt(2 tau/n), with tau the integrated autocorrelation time (Geyer's initial
 * positive sequence, analysis/stats.c), and the batch-means estimate with 20 batches
 * (each much longer than tau). A case passes if |mean - expected| <= 4 SE. */
#include <math.h>

#include "noise_common.h"
#include "testing.h"

typedef struct {
  double ah;
  const char *shear, *label;
  long steps;
} noise_case;

int main(int argc, char **argv) {
  const char *scheme = argc > 1 ? argv[1] : "fdt";
  const char *none = "{protocol: none}", *steady = "{protocol: steady, rate: 0.01}",
             *osc = "{protocol: oscillatory, amplitude: 1.0, omega: 0.01}",
             *fast = "{protocol: steady, rate: 0.5}";
  /* Slowly decorrelating cases (a_max h = 0.01: tau ~ 100 steps) get more steps. */
  const noise_case cases[] = {
      {0.01, none, "none", 30000},
      {1, none, "none", 6000},
      {100, none, "none", 4000},
      {1e4, none, "none", 4000},
      {0.01, steady, "steady", 30000},
      {1, steady, "steady", 6000},
      {100, steady, "steady", 4000},
      {1e4, steady, "steady", 4000},
      {0.01, osc, "oscillatory", 30000},
      {1, osc, "oscillatory", 6000},
      {100, osc, "oscillatory", 4000},
      {1e4, osc, "oscillatory", 4000},
      {0.01, fast, "steady, remap/2 steps", 30000},
      {1, fast, "steady, remap/2 steps", 6000},
      {1e4, fast, "steady, remap/2 steps", 4000},
  };
  printf("scheme %s, N = 8, C0 = 1; variance per node and component (4 SE criterion)\n",
         scheme);
  printf("%-22s %8s %10s %10s %9s %7s %7s %7s %8s\n", "shear", "a_max h", "measured",
         "expected", "ratio", "SE/exp", "tau", "z", "remaps");
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    const noise_case *k = &cases[c];
    selm_scene sc;
    selm_sim sim;
    REQUIRE_OK(noise_scene(&sc, 8, k->ah, k->shear, scheme, k->steps, 11 + (unsigned)c));
    REQUIRE_OK(selm_sim_create(&sc, 0.0, &sim));
    double *v = malloc(sizeof *v * (size_t)k->steps);
    for (long i = 0; i < k->steps; i++) {
      REQUIRE_OK(selm_sim_step(&sim, INFINITY));
      v[i] = node_variance(&sim);
    }
    selm_stats_summary st;
    REQUIRE_OK(selm_stats_summarize(v, (size_t)k->steps, &st));
    double bmean, bse;
    REQUIRE_OK(selm_stats_batch_means(v, (size_t)k->steps, 20, &bmean, &bse));
    const double se = fmax(st.se, bse);
    const double expect = selm_thermal_node_variance(&sim.noise.th, &sim.fluid, 0.0);
    const double z = (st.mean - expect) / se;
    printf("%-22s %8g %10.5f %10.5f %9.5f %7.4f %7.1f %7.2f %8ld\n", k->label, k->ah,
           st.mean, expect, st.mean / expect, se / expect, st.tau, z, sim.remaps);
    CHECK(fabs(z) <= 4, "%s, %s, a_max h = %g: variance %.5f vs %.5f is %.1f SE off",
          scheme, k->label, k->ah, st.mean, expect, z);
    /* the exact sum, not 2/3: on N = 8 the checkerboard modes make it 0.6699 */
    CHECK(fabs(expect - 2.0 / 3.0) > 1e-3, "expected value equals 2/3");
    free(v);
    selm_sim_free(&sim);
    selm_scene_free(&sc);
  }
  TEST_END();
}
