/* Equilibrium covariance of the fluctuating fluid (DESIGN.md §5, issue "noise"):
 * the per-node variance equals C0 (1/3N) sum_k tr P_k (not 2/3), which is
 * equipartition (k_B T / 2 per degree of freedom, counted here independently), at
 * unit constants and at dx, rho, k_B T != 1 (so a wrong power of one cannot pass), for
 * no, steady and
 * oscillatory shear, across remaps (also a remap every two steps), at
 * a_max h = 0.01, 1, 100, 1e4, for the scheme given on the command line (fdt or exp).
 *
 * Each run starts from an equilibrium sample and records the per-node variance every
 * step. Its standard error accounts for the correlation in time: the largest of
 * sd sqrt(2 tau/n), with tau the integrated autocorrelation time (Geyer's initial
 * positive sequence, analysis/stats.c), the batch-means estimate with 10 batches, and
 * the model value for independent modes decaying by R_k = exp(-a_k h) per step,
 * SE^2 = (1/n) sum_k var_k (1 + R_k^2)/(1 - R_k^2) (Geyer's sum alone truncates the
 * slow modes' long tails at a_max h = 0.01). A case passes if |mean - expected| <= 4 SE.
 * Oscillatory shear also drives a deterministic flow (the time-dependent background); a
 * zero-temperature twin run is subtracted, so the thermal part alone is measured. */
#include <math.h>
#include <stdbool.h>

#include "noise_common.h"
#include "testing.h"

typedef struct {
  double ah;
  const char *shear, *label;
  long steps;
  int n;
  bool units; /* dx, rho, k_B T other than 1 (C0 = k_B T / (rho dx^3) = 2.4) */
} noise_case;

static const noise_units one = {1.0, 1.0, 1.0}, other = {0.7, 2.3, 1.9};

/* Equipartition, independently of the code's C0 and mode sums: each real degree of
 * freedom of the discrete field holds k_B T / 2, so 2 E / (3 N^3) = k_B T f / (3 N^3)
 * with f = 3 N^3 - (N^3 - z) - 3 — one constraint per mode with d != 0, k = 0 held —
 * where z counts the modes with d = 0 (every m_j in {0, N/2}: 8 for even N, 1 for odd),
 * at any strain (d_1 = 0 there, so the shear does not move them). */
static double equipartition(int n, double kT) {
  const double n3 = (double)n * n * n, z = n % 2 == 0 ? 8.0 : 1.0;
  return kT * (2.0 * n3 + z - 3.0) / (3.0 * n3);
}

/* The same scene at zero temperature: the deterministic part of the flow. */
static int twin(selm_scene *sc, noise_units u, int n, double ah, const char *shear,
                long steps) {
  char text[1024];
  snprintf(text, sizeof text,
           "units: reduced\ngrid: {N: %d, dx: %.17g}\nfluid: {viscosity: %.17g, "
           "density: %.17g}\nshear: %s\nintegrator: {method: imex, table: ARK324L2SA, "
           "step: 1.0}\nrun: {steps: %ld}\nfft: {planner: estimate}\n",
           n, u.dx, u.rho * ah * u.dx * u.dx / 12.0, u.rho, shear, steps);
  return selm_scene_parse("twin", text, strlen(text), sc);
}

/* The standard error of the mean per-node variance over n steps for independent modes
 * (no shear): a complex mode component of variance C0 contributes var(|z|^2) = C0^2,
 * a real one 2 C0^2, with autocorrelation R^(2 lag). */
static double model_se(const selm_sim *sim, double h, long n) {
  const selm_fluid *f = &sim->fluid;
  const double C0 = sim->noise.th.C0, nodes = 3.0 * (double)f->lat.nreal;
  double sum = 0;
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, &f->sym, 0.0); selm_mode_iter_next(&it, &md);) {
    if (md.zero) continue;
    const double R2 = exp(-2.0 * f->mu / f->rho * -md.lap * h), g = (1 + R2) / (1 - R2);
    /* each stored mode holds w |z|^2 of the per-node sum, w = 2 / (3N) off the
     * self-conjugate planes; partners on those planes are counted once each */
    const double wt = selm_mode_weight(&f->lat, md.m[1]) / nodes;
    if (md.dd > 0) {
      const double pair = md.m[1] == 0 || 2 * md.m[1] == f->lat.n[1] ? 2.0 : 1.0;
      sum += pair * 2.0 * (wt * C0) * (wt * C0) * g; /* two in-plane components */
    } else {
      sum += 3.0 * 2.0 * (wt * C0) * (wt * C0) * g;
    }
  }
  return sqrt(sum / (double)n);
}

int main(int argc, char **argv) {
  const char *scheme = argc > 1 ? argv[1] : "fdt";
  const char *none = "{protocol: none}", *steady = "{protocol: steady, rate: 0.01}",
             *osc = "{protocol: oscillatory, amplitude: 1.0, omega: 0.01}",
             *fast = "{protocol: steady, rate: 0.5}";
  /* Slowly decorrelating cases (a_max h = 0.01: tau ~ 100 steps) get more steps. */
  const noise_case cases[] = {
      {0.01, none, "none", 30000, 8, false},
      {1, none, "none", 6000, 8, false},
      {100, none, "none", 4000, 8, false},
      {1e4, none, "none", 4000, 8, false},
      {0.01, steady, "steady", 30000, 8, false},
      {1, steady, "steady", 6000, 8, false},
      {100, steady, "steady", 4000, 8, false},
      {1e4, steady, "steady", 4000, 8, false},
      {0.01, osc, "oscillatory", 30000, 8, false},
      {1, osc, "oscillatory", 6000, 8, false},
      {100, osc, "oscillatory", 4000, 8, false},
      {1e4, osc, "oscillatory", 4000, 8, false},
      {0.01, fast, "remap/2 steps", 30000, 8, false},
      {1, fast, "remap/2 steps", 6000, 8, false},
      {100, fast, "remap/2 steps", 4000, 8, false},
      {1e4, fast, "remap/2 steps", 4000, 8, false},
      {1, none, "none, N = 9", 6000, 9, false},
      {1, fast, "remap/2 steps, N = 9", 6000, 9, false},
      {1, none, "none, units", 6000, 8, true},
      {100, steady, "steady, units", 4000, 8, true},
      {1, osc, "oscillatory, units", 6000, 8, true},
      {1, fast, "remap/2 steps, N = 9, units", 6000, 9, true},
  };
  printf("scheme %s; 2E / 3N^3 = k_B T f / 3N^3 (C0 = 1, or dx = 0.7, rho = 2.3, "
         "k_B T = 1.9: 'units'); 4 SE criterion\n",
         scheme);
  printf("%-22s %8s %10s %10s %9s %7s %7s %7s %8s\n", "shear", "a_max h", "measured",
         "expected", "ratio", "SE/exp", "tau", "z", "remaps");
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    const noise_case *k = &cases[c];
    selm_scene sc;
    selm_sim sim;
    const noise_units u = k->units ? other : one;
    REQUIRE_OK(noise_scene_units(&sc, u, k->n, k->ah, k->shear, scheme, k->steps,
                                 11 + (unsigned)c));
    REQUIRE_OK(selm_sim_create(&sc, 0.0, &sim));
    const bool forced = k->shear == osc;
    selm_scene tsc;
    selm_sim tsim;
    if (forced) {
      REQUIRE_OK(twin(&tsc, u, k->n, k->ah, k->shear, k->steps));
      REQUIRE_OK(selm_sim_create(&tsc, 0.0, &tsim));
    }
    const size_t len = 3 * sim.fluid.lat.nspec;
    double complex *thermal = malloc(sizeof *thermal * len);
    double *v = malloc(sizeof *v * (size_t)k->steps);
    for (long i = 0; i < k->steps; i++) {
      REQUIRE_OK(selm_sim_step(&sim, INFINITY));
      const double complex *w = selm_sim_fluid_field(&sim);
      if (forced) {
        REQUIRE_OK(selm_sim_step(&tsim, INFINITY));
        const double complex *d = selm_sim_fluid_field(&tsim);
        for (size_t q = 0; q < len; q++) thermal[q] = w[q] - d[q];
        w = thermal;
      }
      v[i] = 2.0 * selm_fluid_kinetic_energy(&sim.fluid, w) / (3.0 * sim.fluid.lat.nreal);
    }
    free(thermal);
    if (forced) {
      selm_sim_free(&tsim);
      selm_scene_free(&tsc);
    }
    selm_stats_summary st;
    REQUIRE_OK(selm_stats_summarize(v, (size_t)k->steps, &st));
    double bmean, bse;
    REQUIRE_OK(selm_stats_batch_means(v, (size_t)k->steps, 10, &bmean, &bse));
    const double dx3 = u.dx * u.dx * u.dx;
    const double se = fmax(fmax(st.se, bse),
                           u.rho * dx3 * model_se(&sim, sc.integrator.step, k->steps));
    const double expect = equipartition(k->n, u.kT);
    /* the code's own sum C0 (1/3N) sum_k tr P_k, times rho dx^3, is the same number */
    const double code =
        u.rho * dx3 * selm_thermal_node_variance(&sim.noise.th, &sim.fluid, 0.0);
    CHECK(fabs(code - expect) <= 1e-12 * expect,
          "%s: C0 (1/3N) sum tr P = %.15g, equipartition %.15g", k->label, code, expect);
    const double z = (st.mean - expect) / se;
    printf("%-22s %8g %10.5f %10.5f %9.5f %7.4f %7.1f %7.2f %8ld\n", k->label, k->ah,
           st.mean, expect, st.mean / expect, se / expect, st.tau, z, sim.remaps);
    CHECK(fabs(z) <= 4, "%s, %s, a_max h = %g: variance %.5f vs %.5f is %.1f SE off",
          scheme, k->label, k->ah, st.mean, expect, z);
    /* the exact sum, not 2/3: on N = 8 the checkerboard modes make it 0.6699 */
    if (k->n == 8) CHECK(fabs(expect - 2.0 / 3.0) > 1e-3, "expected value equals 2/3");
    free(v);
    selm_sim_free(&sim);
    selm_scene_free(&sc);
  }
  TEST_END();
}
