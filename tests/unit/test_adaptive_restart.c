/* An adaptive ARKStep or ERKStep run re-initialized at a settled step boundary
 * (stepper.h; integrators/controller.h) goes on as if it had not been: the
 * continuation of a checkpoint taken there (at a signal, which waits for one) is the
 * uninterrupted run bit for bit.
 * - The controller's formula is ARKODE's default for the stepper: on y' = Ay + f
 *   without stops, the same steps and bits as ARKODE's own controller.
 * - A scene sheared from rest through a remap, with FENE dimers spread into the
 *   fluid, stopping every 1 (as rows and checkpoints make it), is run twice:
 *   straight, and restarted from its controller state at every settled boundary
 *   (selm_sim_reset; at least half the boundaries). The end states must be
 *   identical, and so must the counted steps, attempts and nonlinear iterations
 *   (across re-initializations, which zero SUNDIALS' counters at different moments).
 *   Restarting also at the boundaries now called unsettled, ARK436L2SA, ERK
 *   Dormand-Prince, ERK ARK324 and Bogacki-Shampine differed by 2e-16 to 5e-14 at
 *   the end (ARK324L2SA did not); without the controller's error history, all
 *   differed.
 * - Stopping every 0.02, closer than the natural step, costs at most one step per
 *   stop, and leaves no boundary settled but those where the run settles by itself
 *   (every SELM_SETTLE_AFTER steps): restarting at them changes nothing either. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>

#include "controller.h"
#include "error.h"
#include "sim.h"
#include "testing.h"

typedef struct {
  double complex *w;
  double *X;
  size_t nw, nx;
  selm_stepper_stats stats;
} end_state;

/* y' = A y + f(t) on three components with rates 0.1 to 30: steps that vary. */
static int decay_rhs(double t, N_Vector y, N_Vector ydot, void *data) {
  const double *v = N_VGetArrayPointer(y);
  double *d = N_VGetArrayPointer(ydot);
  d[0] = -0.1 * v[0] + sin(t);
  d[1] = -3.0 * v[1] + v[0] * v[2];
  d[2] = -30.0 * (v[2] - cos(3 * t));
  return 0;
}

/* The ARKStep or ERKStep calls the formula check makes besides the controller's. */
typedef struct {
  const char *name;
  int (*tolerances)(void *mem, double rtol, double atol);
  int (*max_steps)(void *mem, long n);
  int (*evolve)(void *mem, double tout, N_Vector y, double *t, int task);
  int (*error_fails)(void *mem, long *n);
  void (*free)(void **mem);
  const selm_pid_api *api;
  const selm_pid_gains *gains;
} stepper_calls;

/* The controller's formula is ARKODE's default one for the stepper: on a problem
 * integrated without stops or restarts, the same steps and the same bits as
 * ARKODE's own controller (ARKStep's PID; ERKStep's PI). */
static void formula_check(bool erk) {
  const stepper_calls k = erk ? (stepper_calls){"ERKStep",
                                                ERKStepSStolerances,
                                                ERKStepSetMaxNumSteps,
                                                ERKStepEvolve,
                                                ERKStepGetNumErrTestFails,
                                                ERKStepFree,
                                                &SELM_PID_ERKSTEP_API,
                                                &SELM_PID_ERKSTEP}
                              : (stepper_calls){"ARKStep",
                                                ARKStepSStolerances,
                                                ARKStepSetMaxNumSteps,
                                                ARKStepEvolve,
                                                ARKStepGetNumErrTestFails,
                                                ARKStepFree,
                                                &SELM_PID_ARKSTEP_API,
                                                &SELM_PID_ARKSTEP};
  SUNContext ctx;
  SUNContext_Create(NULL, &ctx);
  double y_end[2][3];
  long steps[2], fails[2];
  for (int own = 0; own < 2; own++) {
    N_Vector y = N_VNew_Serial(3, ctx);
    double *v = N_VGetArrayPointer(y);
    v[0] = 1, v[1] = 0.5, v[2] = -0.2;
    void *mem = erk ? ERKStepCreate(decay_rhs, 0.0, y, ctx)
                    : ARKStepCreate(decay_rhs, NULL, 0.0, y, ctx);
    k.tolerances(mem, 1e-8, 1e-10);
    k.max_steps(mem, -1);
    selm_pid pid;
    if (own) CHECK(!selm_pid_attach(&pid, mem, *k.api, *k.gains), "%s: attach", k.name);
    double t;
    const int rc = k.evolve(mem, 20.0, y, &t, ARK_NORMAL);
    CHECK(rc >= 0, "%s: the integration failed (%d)", k.name, rc);
    k.api->steps(mem, &steps[own]);
    k.error_fails(mem, &fails[own]);
    k.free(&mem);
    memcpy(y_end[own], v, sizeof y_end[own]);
    N_VDestroy(y);
  }
  printf("  %s on y' = Ay + f: ARKODE's controller %ld steps (%ld error test failures), "
         "selm's %ld (%ld)\n",
         k.name, steps[0], fails[0], steps[1], fails[1]);
  CHECK(steps[0] == steps[1] && fails[0] == fails[1] &&
            !memcmp(y_end[0], y_end[1], sizeof y_end[0]),
        "%s: selm's controller is not ARKODE's default one", k.name);
  SUNContext_Free(&ctx);
}

/* The scene with the integrator, stopping every `every` (as rows make it), restarted
 * from its controller state at every settled boundary or not. */
static int run(const char *integrator, double every, bool restart_settled, end_state *e) {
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
  long remaps = 0, restarts = 0;
  int in_a_row = 0, longest = 0; /* unsettled boundaries */
  while (!rc && sim.t < sc.duration) {
    const double tstop = fmin(sc.duration, every * (floor(sim.t / every + 1e-9) + 1));
    rc = selm_sim_step(&sim, tstop);
    if (!rc && selm_sim_settled(&sim)) {
      in_a_row = 0;
      if (restart_settled) {
        rc = selm_sim_reset(&sim);
        restarts++;
      }
    } else if (++in_a_row > longest) {
      longest = in_a_row;
    }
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
  printf("  %-58s every %-4g %4ld steps (%4ld attempts, %2ld error test failures), "
         "%5ld nonlinear iterations, %ld remaps, restarted at %ld settled boundaries, "
         "at most %d unsettled in a row\n",
         integrator, every, e->stats.steps, e->stats.attempts, e->stats.error_fails,
         e->stats.nonlin_iters, remaps, restarts, longest);
  /* with stops far apart most boundaries are settled (all but those at and just
   * before a stop); with stops as close as the steps the run settles by itself, so
   * that a signal finds a settled boundary within SELM_SETTLE_AFTER steps */
  CHECK(!restart_settled || every < 0.5 || restarts >= e->stats.steps / 2,
        "%s: restarted at %ld of %ld step boundaries only", integrator, restarts,
        e->stats.steps);
  CHECK(longest < SELM_SETTLE_AFTER,
        "%s, stops every %g: %d unsettled boundaries in a row", integrator, every,
        longest);
  CHECK(remaps >= 1, "%s: no remap on the way", integrator);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(void) {
  formula_check(false);
  formula_check(true);
  const char *integrators[] = {
      "{method: imex, table: ARK324L2SA, rtol: 1e-6, atol: 1e-9}",
      "{method: imex, table: ARK436L2SA, rtol: 1e-8, atol: 1e-11, stage_solver: newton}",
      "{method: imex, table: ARK548L2SA, rtol: 1e-9, atol: 1e-12}",
      "{method: erk, table: DORMAND_PRINCE_7_4_5, rtol: 1e-6, atol: 1e-9}",
      "{method: erk, table: ARK324L2SA_ERK_4_2_3, rtol: 1e-6, atol: 1e-9}"};
  for (size_t k = 0; k < sizeof integrators / sizeof integrators[0]; k++) {
    end_state a, b, c, d;
    if (run(integrators[k], 1.0, false, &a) || run(integrators[k], 1.0, true, &b) ||
        run(integrators[k], 0.02, false, &c) || run(integrators[k], 0.02, true, &d))
      return 1;
    CHECK(!memcmp(c.w, d.w, sizeof *c.w * c.nw) && !memcmp(c.X, d.X, sizeof *c.X * c.nx),
          "%s, stops every 0.02: restarting at the settled boundaries changed the end "
          "state",
          integrators[k]);
    double dw = 0, dx = 0;
    for (size_t i = 0; i < a.nw; i++) dw = fmax(dw, cabs(a.w[i] - b.w[i]));
    for (size_t i = 0; i < a.nx; i++) dx = fmax(dx, fabs(a.X[i] - b.X[i]));
    printf("  differences: fluid %.3e, positions %.3e\n", dw, dx);
    CHECK(!memcmp(a.w, b.w, sizeof *a.w * a.nw) && !memcmp(a.X, b.X, sizeof *a.X * a.nx),
          "%s: restarting at the settled boundaries changed the end state",
          integrators[k]);
    CHECK(a.stats.steps == b.stats.steps && a.stats.attempts == b.stats.attempts &&
              a.stats.error_fails == b.stats.error_fails &&
              a.stats.nonlin_iters == b.stats.nonlin_iters,
          "%s: the counters differ with restarts", integrators[k]);
    /* stops closer than the natural step: one step to each at most, not two (a
     * restart from the last step not shortened held it back: 2 steps per stop) */
    const long stops = lround(4 / 0.02);
    CHECK(c.stats.steps <= a.stats.steps + stops,
          "%s: %ld steps with a stop every 0.02, against %ld with one every 1 and %ld "
          "stops",
          integrators[k], c.stats.steps, a.stats.steps, stops);
    free(a.w), free(a.X), free(b.w), free(b.X), free(c.w), free(c.X), free(d.w),
        free(d.X);
  }
  TEST_END();
}
