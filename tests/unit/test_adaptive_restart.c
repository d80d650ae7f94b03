/* An adaptive ARKStep or ERKStep run re-initialized between any two steps goes on as
 * if it had not been (integrators/controller.h): the continuation of a checkpoint
 * taken there, at a signal or on the cadence, is the uninterrupted run bit for bit.
 * The scene is sheared from rest through remaps, with FENE dimers spread into the
 * fluid, and stops at requested times every 0.3 (as rows and checkpoints make it). The
 * same run is taken twice: straight, and restarted from its controller state after
 * every step (selm_sim_reset). The end states must be identical, and so must the
 * counted steps, attempts and nonlinear iterations (across re-initializations, which
 * zero SUNDIALS' counters at different moments). Before the controller kept the
 * error history and the step shortened to a requested time (controller.h), and
 * ERKStep restarted after every step, all but ARK324L2SA differed, by 2e-16 to 5e-14
 * at the end. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "testing.h"

typedef struct {
  double complex *w;
  double *X;
  size_t nw, nx;
  selm_stepper_stats stats;
} end_state;

static int run(const char *integrator, bool restart_every_step, end_state *e) {
  char text[2048];
  snprintf(text, sizeof text,
           "grid: {N: 12, dx: 1.0}\n"
           "fluid: {viscosity: 0.2, density: 1.0}\n"
           "shear: {protocol: steady, rate: 0.3, start: rest}\n"
           "integrator: %s\n"
           "run: {duration: 4}\n"
           "initial:\n  type: modes\n  modes:\n"
           "    - {m: [1, 0, 1], amplitude: [1.0, 0.0, -1.0]}\n"
           "    - {m: [2, 1, -3], amplitude: [0.3, 0.5, 0.2], phase: 0.4}\n"
           "structures: [{type: dimers, count: 6, seed: 4, "
           "bond: {type: fene, K: 2.0, r0: 3.0}}]\n"
           "fft: {planner: estimate}\n",
           integrator);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse("adaptive_restart", text, strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  int rc = 0;
  long remaps = 0;
  while (!rc && sim.t < sc.duration) {
    const double tstop = fmin(sc.duration, 0.3 * (floor(sim.t / 0.3 + 1e-9) + 1));
    rc = selm_sim_step(&sim, tstop);
    if (!rc && restart_every_step) rc = selm_sim_reset(&sim);
  }
  REQUIRE_OK(rc);
  remaps = sim.remaps;
  e->nw = 3 * sim.fluid.lat.nspec;
  e->nx = 3 * sim.structures.np;
  e->w = malloc(sizeof *e->w * e->nw);
  e->X = malloc(sizeof *e->X * e->nx);
  memcpy(e->w, selm_sim_fluid_state(&sim), sizeof *e->w * e->nw);
  memcpy(e->X, selm_sim_positions(&sim), sizeof *e->X * e->nx);
  REQUIRE_OK(selm_stepper_stats_get(sim.stepper, &e->stats));
  printf("  %-58s %-9s %4ld steps (%4ld attempts, %2ld error test failures), %5ld "
         "nonlinear iterations, %ld remaps\n",
         integrator, restart_every_step ? "restarts" : "straight", e->stats.steps,
         e->stats.attempts, e->stats.error_fails, e->stats.nonlin_iters, remaps);
  CHECK(remaps >= 1, "%s: no remap on the way", integrator);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(void) {
  const char *integrators[] = {
      "{method: imex, table: ARK324L2SA, rtol: 1e-6, atol: 1e-9}",
      "{method: imex, table: ARK436L2SA, rtol: 1e-8, atol: 1e-11, stage_solver: newton}",
      "{method: imex, table: ARK548L2SA, rtol: 1e-9, atol: 1e-12}",
      "{method: erk, table: DORMAND_PRINCE_7_4_5, rtol: 1e-6, atol: 1e-9}",
      "{method: erk, table: ARK324L2SA_ERK_4_2_3, rtol: 1e-6, atol: 1e-9}"};
  for (size_t k = 0; k < sizeof integrators / sizeof integrators[0]; k++) {
    end_state a, b;
    if (run(integrators[k], false, &a) || run(integrators[k], true, &b)) return 1;
    double dw = 0, dx = 0;
    for (size_t i = 0; i < a.nw; i++) dw = fmax(dw, cabs(a.w[i] - b.w[i]));
    for (size_t i = 0; i < a.nx; i++) dx = fmax(dx, fabs(a.X[i] - b.X[i]));
    printf("  differences: fluid %.3e, positions %.3e\n", dw, dx);
    CHECK(!memcmp(a.w, b.w, sizeof *a.w * a.nw) && !memcmp(a.X, b.X, sizeof *a.X * a.nx),
          "%s: restarting after every step changed the end state", integrators[k]);
    CHECK(a.stats.steps == b.stats.steps && a.stats.attempts == b.stats.attempts &&
              a.stats.error_fails == b.stats.error_fails &&
              a.stats.nonlin_iters == b.stats.nonlin_iters,
          "%s: the counters differ with restarts", integrators[k]);
    free(a.w), free(a.X), free(b.w), free(b.X);
  }
  TEST_END();
}
