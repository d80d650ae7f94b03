/* ARKStep's two stage solvers compute the same stages (integrators/nls_linear.h,
 * DESIGN.md §3): the linear stage solver (the root from ARKStep's stage data, one
 * modal pass, no residual) against ARKODE's Newton iteration with the modal
 * SUNLinearSolver (stage_solver: newton), on a sheared scene through a remap with
 * FENE dimers spread into the fluid, with fixed steps and with adaptive ones. Both
 * solve the linear stage equation exactly, by the same divisions per mode, so the end
 * states must agree to rounding: within 1e-13 of the largest value (the differences
 * are printed; on this machine they are 0: the linear solver forms the Newton update's
 * numbers in the same order; a form that rounds differently, (I - gamma J)^{-1}
 * (s + z_pred) - z_pred, differed by 1e-14 with fixed steps and, through the step
 * controller, by 7e-10 with adaptive ones), and ARKODE must report one nonlinear
 * iteration per implicit stage of every step attempt for both. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "testing.h"

typedef struct {
  double complex *w;
  double *X;
  long steps, attempts, nonlin_iters, lin_solves;
} end_state;

/* The scene: shear as given, the initial modes' amplitudes times a. */
typedef struct {
  const char *shear, *steps;
  double a;
} stage_case;

static int run(const stage_case *k, const char *solver, end_state *e) {
  char text[2048];
  snprintf(text, sizeof text,
           "grid: {N: 12, dx: 1.0}\n"
           "fluid: {viscosity: 0.2, density: 1.0}\n"
           "shear: %s\n"
           "integrator: {method: imex, table: ARK436L2SA, %s, stage_solver: %s}\n"
           "run: {duration: 2.5}\n"
           "initial:\n  type: modes\n  modes:\n"
           "    - {m: [1, 0, 1], amplitude: [%g, 0.0, %g]}\n"
           "    - {m: [2, 1, -3], amplitude: [%g, %g, %g], phase: 0.4}\n"
           "structures: [{type: dimers, count: 6, seed: 4, "
           "bond: {type: fene, K: 2.0, r0: 3.0}}]\n"
           "fft: {planner: estimate}\n",
           k->shear, k->steps, solver, k->a, -k->a, 0.3 * k->a, 0.5 * k->a, 0.2 * k->a);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse("stage_solver", text, strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  int rc = 0;
  while (!rc && sim.t < sc.duration) rc = selm_sim_step(&sim, sc.duration);
  REQUIRE_OK(rc);
  const size_t nw = 3 * sim.fluid.lat.nspec, nx = 3 * sim.structures.np;
  e->w = malloc(sizeof *e->w * nw);
  e->X = malloc(sizeof *e->X * nx);
  memcpy(e->w, selm_sim_fluid_state(&sim), sizeof *e->w * nw);
  memcpy(e->X, selm_sim_positions(&sim), sizeof *e->X * nx);
  selm_stepper_stats st;
  REQUIRE_OK(selm_stepper_stats_get(sim.stepper, &st));
  e->steps = st.steps;
  e->attempts = st.attempts;
  e->nonlin_iters = st.nonlin_iters;
  e->lin_solves = sim.sys.n_solves; /* the modal solves done, as counted by selm */
  printf("  %-24s a = %-5g %-7s %3ld steps (%3ld attempts), %4ld nonlinear iterations, "
         "%4ld linear solves\n",
         k->steps, k->a, solver, st.steps, st.attempts, st.nonlin_iters,
         sim.sys.n_solves);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

/* max |a - b| / max |a| over n complex or real values */
static double rel_diff(const double *a, const double *b, size_t n) {
  double d = 0, m = 0;
  for (size_t i = 0; i < n; i++) {
    d = fmax(d, fabs(a[i] - b[i]));
    m = fmax(m, fabs(a[i]));
  }
  return d / m;
}

int main(void) {
  /* Sheared through a remap, fixed and adaptive steps; and unsheared with velocities
   * of 1e-3, where ARKODE, which takes the modal solver for an iterative one, skipped
   * the solves whose residual fell below its tolerance in the unit weights of fixed
   * steps (an error of 7e-3 instead of 7e-7 at ARK324L2SA, h = 0.05) */
  const char *sheared = "{protocol: steady, rate: 0.3, start: rest}";
  const stage_case cases[3] = {{sheared, "step: 0.05", 1.0},
                               {sheared, "rtol: 1e-7, atol: 1e-10", 1.0},
                               {"{protocol: none}", "step: 0.05", 1e-3}};
  const int implicit_stages = 5; /* ARK436L2SA's DIRK: 6 stages, the first explicit */
  for (int k = 0; k < 3; k++) {
    const stage_case *c = &cases[k];
    end_state lin, newton;
    if (run(c, "linear", &lin) || run(c, "newton", &newton)) return 1;
    const size_t nw = 2 * 3 * 12 * 12 * 7, nx = 3 * 12;
    const double dw = rel_diff((const double *)newton.w, (const double *)lin.w, nw);
    const double dx = rel_diff(newton.X, lin.X, nx);
    printf("  %s, a = %g: fluid differs by %.1e, positions by %.1e (relative to the "
           "largest)\n",
           c->steps, c->a, dw, dx);
    CHECK(dw <= 1e-13 && dx <= 1e-13,
          "%s, a = %g: the stage solvers differ by %.3e, %.3e", c->steps, c->a, dw, dx);
    CHECK(lin.steps == newton.steps, "%s: %ld steps against %ld", c->steps, lin.steps,
          newton.steps);
    CHECK(lin.nonlin_iters == implicit_stages * lin.attempts &&
              newton.nonlin_iters == implicit_stages * newton.attempts,
          "%s: %ld and %ld nonlinear iterations for %ld step attempts", c->steps,
          lin.nonlin_iters, newton.nonlin_iters, lin.attempts);
    CHECK(newton.lin_solves == newton.nonlin_iters,
          "%s, a = %g: %ld linear solves for %ld Newton iterations (solves skipped)",
          c->steps, c->a, newton.lin_solves, newton.nonlin_iters);
    free(lin.w), free(lin.X), free(newton.w), free(newton.X);
  }
  TEST_END();
}
