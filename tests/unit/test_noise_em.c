/* Euler-Maruyama's known failure, demonstrated (DESIGN.md §5): injecting 2 a h C0
 * after a step that damps a mode by R gives the stationary variance
 * C0 2 a h / (1 - R(-a h)^2) per unit of tr P, right only for a h << 1. The test
 * predicts the per-node variance from that formula with the stability function of
 * the table in use (ARK324L2SA's DIRK part), checks the measurement against the
 * prediction within 4 standard errors, and checks that at a_max h = 100 it is far
 * from the equilibrium value (the bias is shown, not hidden). */
#include <math.h>

#include "butcher.h"
#include "noise_common.h"
#include "testing.h"

/* C0 (1/3N) sum_k tr P_k 2 a_k h / (1 - R_k^2), at zero strain. */
static double predicted(selm_sim *sim) {
  const selm_fluid *f = &sim->fluid;
  const ARKodeButcherTable B = sim->stepper->table;
  const double h = sim->scene->integrator.step, nu = f->mu / f->rho;
  double sum = 0;
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, &f->sym, 0.0); selm_mode_iter_next(&it, &md);) {
    if (md.zero) continue;
    const double ah = -nu * md.lap * h;
    double z[32];
    for (int i = 0; i < B->stages; i++) z[i] = -ah;
    const double R = selm_butcher_stability(B, z);
    sum += selm_mode_weight(&f->lat, md.m[1]) * (md.dd > 0 ? 2.0 : 3.0) * 2 * ah /
           (1 - R * R);
  }
  return sim->noise.th.C0 * sum / (3.0 * (double)f->lat.nreal);
}

int main(void) {
  const double ahs[2] = {1.0, 100.0};
  printf("em, N = 8, C0 = 1, no shear\n%8s %10s %10s %10s %7s %7s\n", "a_max h",
         "measured", "predicted", "equilibr.", "SE", "z");
  for (int c = 0; c < 2; c++) {
    const long burn = 500, steps = 6000;
    selm_scene sc;
    selm_sim sim;
    REQUIRE_OK(
        noise_scene(&sc, 8, ahs[c], "{protocol: none}", "em", burn + steps, 5u + c));
    REQUIRE_OK(selm_sim_create(&sc, 0.0, &sim));
    double *v = malloc(sizeof *v * steps);
    for (long i = 0; i < burn + steps; i++) {
      REQUIRE_OK(selm_sim_step(&sim, INFINITY));
      if (i >= burn) v[i - burn] = node_variance(&sim);
    }
    selm_stats_summary st;
    REQUIRE_OK(selm_stats_summarize(v, steps, &st));
    const double pred = predicted(&sim);
    const double eq = selm_thermal_node_variance(&sim.noise.th, &sim.fluid, 0.0);
    const double z = (st.mean - pred) / st.se;
    printf("%8g %10.5f %10.5f %10.5f %7.4f %7.2f\n", ahs[c], st.mean, pred, eq, st.se, z);
    CHECK(fabs(z) <= 4, "em at a_max h = %g: %.5f vs predicted %.5f (%.1f SE)", ahs[c],
          st.mean, pred, z);
    if (ahs[c] >= 100)
      CHECK(st.mean > 10 * eq, "em at a_max h = %g is not visibly biased (%.4f vs %.4f)",
            ahs[c], st.mean, eq);
    free(v);
    selm_sim_free(&sim);
    selm_scene_free(&sc);
  }
  TEST_END();
}
