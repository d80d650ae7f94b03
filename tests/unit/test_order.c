/* Observed temporal order of the ARKStep IMEX tables on Kelvin shearing modes
 * (DESIGN.md §11): within 0.2 of 3, 4, 5 for ARK324L2SA, ARK436L2SA, ARK548L2SA on a
 * non-stiff problem; stable in a stiff one (a_max h >= 100), oscillatory Lees-Edwards
 * flow, whose observed order is reduced towards the tables' stage order 2 but must be
 * at least 1.8, and which a finer step follows to 1e-5. The reference is the
 * semi-discrete exact solution (tests/reference.c); through a Lees-Edwards remap, an
 * adaptive run at a tight tolerance, and the orders must stay within 0.3 of 3 and 4. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "reference.h"
#include "sim.h"
#include "testing.h"

/* The least observed order in the stiff regime (stage order 2, less a margin). */
#define STIFF_ORDER_MIN 1.8

typedef struct {
  int n[3];
  double viscosity, duration;
  const char *shear; /* the scene's shear mapping */
  const char *initial;
  bool oscillatory; /* which reference solution applies */
} problem;

/* Kelvin modes under steady shear over strain 0..0.45: no remap, smooth in time. */
static const problem nonstiff = {
    {8, 8, 8},
    0.5,
    1.0,
    "{protocol: steady, rate: 0.45}",
    "  type: modes\n  modes:\n"
    "    - {m: [1, 0, 1], amplitude: [1.0, 0.0, -1.0]}\n"
    "    - {m: [2, 1, 1], amplitude: [0.3, 0.5, 0.2], phase: 0.4}\n"
    "    - {m: [-1, 2, 3], amplitude: [0.0, 0.4, 0.4]}\n",
    false};
/* Oscillatory Lees-Edwards flow over one period from a linear shear profile: the
 * sawtooth term forces every mode (0, 0, m3), up to a = 4 nu / dx^2 = 600, so the
 * finest forced modes have a h >= 100 while their forced response is smooth in time
 * (the Prothero-Robinson situation where order reduction shows). */
static const problem stiff = {
    {64, 4, 64},       150.0,
    6.283185307179586, "{protocol: oscillatory, amplitude: 0.4, omega: 1.0}",
    "  type: zero\n",  true};

/* The scene of problem p integrated with `integrator` (a YAML mapping) for `steps`
 * output steps of its duration. */
static int create(const problem *p, const char *integrator, int steps, selm_scene *sc,
                  selm_sim *sim) {
  char text[2048];
  snprintf(text, sizeof text,
           "grid: {N: [%d, %d, %d], dx: 1.0}\n"
           "fluid: {viscosity: %.17g, density: 1.0}\n"
           "shear: %s\n"
           "integrator: %s\n"
           "run: {duration: %.17g}\n"
           "output: {every: %.17g}\n"
           "initial:\n%s"
           "fft: {planner: estimate}\n",
           p->n[0], p->n[1], p->n[2], p->viscosity, p->shear, integrator, p->duration,
           p->duration / steps, p->initial);
  if (selm_scene_parse("order", text, strlen(text), sc)) return 1;
  if (selm_sim_create(sc, 0.0, sim)) {
    selm_scene_free(sc);
    return 1;
  }
  return 0;
}

static int advance(selm_sim *sim, double t_end) {
  int rc = 0;
  while (!rc && sim->t < t_end * (1 - 1e-12)) rc = selm_sim_step(sim, t_end);
  return rc;
}

/* Relative error at the end of a fixed-step run with `steps` steps of `table`, against
 * ref (NULL: the semi-discrete exact solution); amax_h gets the lattice's largest decay
 * rate times the step. */
static double run_error(const problem *p, const char *table, int steps,
                        const double complex *ref_end, double *amax_h) {
  char integrator[256];
  const double h = p->duration / steps;
  snprintf(integrator, sizeof integrator, "{method: imex, table: %s, step: %.17g}", table,
           h);
  selm_scene sc;
  selm_sim sim;
  if (create(p, integrator, steps, &sc, &sim)) return NAN;
  const size_t len = 3 * sim.fluid.lat.nspec;
  double complex *ref = malloc(sizeof *ref * len);
  memcpy(ref, selm_sim_fluid_state(&sim), sizeof *ref * len);
  const int rc = advance(&sim, p->duration);
  if (ref_end) {
    memcpy(ref, ref_end, sizeof *ref * len);
    *amax_h = selm_fluid_max_rate(&sim.fluid, 0.5) * h;
  } else if (p->oscillatory) {
    ref_propagate_sawtooth(&sim.fluid, ref, 0.0, sim.t);
    /* the largest rate among the forced modes (0, 0, m3) */
    *amax_h = 4.0 * p->viscosity * h;
  } else {
    ref_propagate_steady(&sim.fluid, ref, 0.0, sim.t);
    *amax_h = selm_fluid_max_rate(&sim.fluid, 0.5) * h;
  }
  const double err = rc ? NAN : ref_rel_diff(&sim.fluid, selm_sim_fluid_state(&sim), ref);
  free(ref);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return err;
}

/* Errors of `table` at the step counts steps[0..n) of problem p (against ref, or NULL:
 * the semi-discrete exact solution), printed on one line after `label`; returns the
 * observed order of the last pair, and err[] the errors. */
static double order_of(const problem *p, const char *table, const char *label,
                       const int *steps, int n, const double complex *ref, double *err) {
  double amax_h;
  printf("%s (%s):", table, label);
  for (int i = 0; i < n; i++) {
    err[i] = run_error(p, table, steps[i], ref, &amax_h);
    printf("  h=T/%d: %.3e", steps[i], err[i]);
  }
  const double order = log2(err[n - 2] / err[n - 1]);
  printf("\n    observed order (last pair) %.3f; pairs:", order);
  for (int i = 0; i + 1 < n; i++) printf(" %.3f", log2(err[i] / err[i + 1]));
  printf("\n");
  return order;
}

/* Fixed steps through a Lees-Edwards remap keep the table's order: a step that
 * contains the remap is split there (sim.c), so the lattice remaps at s = 1/2 exactly.
 * Remapping at the end of the crossing step instead integrates part of a step with the
 * old branch's discrete operators, an O(h) error (order 1.00 measured). The reference
 * is an adaptive ARK548L2SA run at rtol 1e-12, which stops at the remap. */
static int check_remap_order(void) {
  /* strain 0..0.9: the remap at t = 5/9 falls inside a step at every step count */
  problem p = nonstiff;
  p.shear = "{protocol: steady, rate: 0.9}";
  selm_scene sc;
  selm_sim sim;
  if (create(&p, "{method: imex, table: ARK548L2SA, rtol: 1e-12, atol: 1e-14}", 1, &sc,
             &sim))
    return 1;
  REQUIRE_OK(advance(&sim, p.duration));
  CHECK(sim.remaps == 1, "the reference run remapped %ld times, not once", sim.remaps);
  const size_t len = 3 * sim.fluid.lat.nspec;
  double complex *ref = malloc(sizeof *ref * len);
  memcpy(ref, selm_sim_fluid_state(&sim), sizeof *ref * len);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  const char *tables[2] = {"ARK324L2SA", "ARK436L2SA"};
  const int expected[2] = {3, 4}, steps[3] = {8, 16, 32};
  for (int k = 0; k < 2; k++) {
    double err[3];
    const double order = order_of(&p, tables[k], "through a remap", steps, 3, ref, err);
    CHECK(err[2] > 1e-11, "%s: error %.3e too close to the reference's to measure",
          tables[k], err[2]);
    CHECK(fabs(order - expected[k]) <= 0.3, "%s through a remap: observed order %.3f",
          tables[k], order);
  }
  free(ref);
  return 0;
}

int main(void) {
  const char *tables[3] = {"ARK324L2SA", "ARK436L2SA", "ARK548L2SA"};
  const int expected[3] = {3, 4, 5};
  /* Step counts chosen so the errors of all three tables stay well above roundoff. */
  const int steps[4] = {4, 8, 16, 32};
  for (int k = 0; k < 3; k++) {
    double err[4];
    const double order = order_of(&nonstiff, tables[k], "non-stiff", steps, 4, NULL, err);
    CHECK(err[3] > 1e-13, "%s: error %.3e too close to roundoff to measure an order",
          tables[k], err[3]);
    CHECK(fabs(order - expected[k]) <= 0.2, "%s: observed order %.3f, expected %d",
          tables[k], order, expected[k]);
  }
  /* Stiff: the largest forced rate a_max times h is at least 100. */
  const int ssteps[3] = {8, 16, 32};
  for (int k = 0; k < 3; k++) {
    double err[3], amax_h[3];
    printf("%s (stiff):", tables[k]);
    for (int i = 0; i < 3; i++) {
      err[i] = run_error(&stiff, tables[k], ssteps[i], NULL, &amax_h[i]);
      printf("  a_max h = %.0f: error %.3e", amax_h[i], err[i]);
      CHECK(amax_h[i] >= 100, "the stiff case has a_max h = %.1f < 100", amax_h[i]);
      CHECK(isfinite(err[i]) && err[i] < 1.0,
            "%s unstable at a_max h = %.0f (error %.3e)", tables[k], amax_h[i], err[i]);
    }
    const double order = log2(err[1] / err[2]);
    printf("\n    observed order in the stiff regime: %.2f, %.2f (at least %.1f, at most "
           "the table's)\n",
           log2(err[0] / err[1]), order, STIFF_ORDER_MIN);
    /* Order reduction takes the tables towards their stage order 2 (2.3-2.7 here), but
     * an error that does not fall with h (a wrong forcing: order 0) fails. */
    CHECK(order >= STIFF_ORDER_MIN && order <= expected[k] + 0.2,
          "%s: observed stiff order %.2f outside [%.1f, %d]", tables[k], order,
          STIFF_ORDER_MIN, expected[k]);
  }
  /* Nearer resolution (a_max h = 15), the oscillatory Lees-Edwards flow is the
   * semi-discrete exact solution (forcing g0 omega^2 sin(omega t) times the sawtooth)
   * to 1e-5: 2e-6 at order 2.4 from the stiff errors; a wrong forcing is 0.1 off. */
  double amax_h;
  const double err = run_error(&stiff, "ARK548L2SA", 256, NULL, &amax_h);
  printf("ARK548L2SA (oscillatory, resolved): a_max h = %.1f: error %.3e\n", amax_h, err);
  CHECK(err < 1e-5, "the resolved oscillatory flow is off by %.3e", err);
  if (check_remap_order()) return 1;
  TEST_END();
}
