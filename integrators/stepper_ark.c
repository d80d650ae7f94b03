/* ARKStep IMEX additive Runge-Kutta: the viscous term implicit through the linear
 * stage solver (nls_linear.h: the exact modal inverse; or, with stage_solver: newton,
 * ARKODE's Newton iteration with the modal SUNLinearSolver), the constraint motion and
 * forcing explicit (DESIGN.md §3, §10). */
#include <arkode/arkode_arkstep.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "controller.h"
#include "linsol_modal.h"
#include "nls_linear.h"
#include "stepper.h"
#include "suncheck.h"

typedef struct {
  void *mem;
  SUNNonlinearSolver nls; /* stage_solver: linear */
  SUNLinearSolver ls;     /* stage_solver: newton (ARKODE's own Newton solver) */
  bool fixed;
  selm_pid pid; /* adaptive steps */
} ark_content;

#define ARK(call) SELM_SUN(call, ARKStepGetReturnFlagName)

/* The IMEX pairs of ARKODE: the scene names the pair by its prefix. */
static const char *const pairs[][3] = {
    {"ARK324L2SA", "ARKODE_ARK324L2SA_DIRK_4_2_3", "ARKODE_ARK324L2SA_ERK_4_2_3"},
    {"ARK436L2SA", "ARKODE_ARK436L2SA_DIRK_6_3_4", "ARKODE_ARK436L2SA_ERK_6_3_4"},
    {"ARK437L2SA", "ARKODE_ARK437L2SA_DIRK_7_3_4", "ARKODE_ARK437L2SA_ERK_7_3_4"},
    {"ARK548L2SA", "ARKODE_ARK548L2SA_DIRK_8_4_5", "ARKODE_ARK548L2SA_ERK_8_4_5"},
    {"ARK548L2SAb", "ARKODE_ARK548L2SAb_DIRK_8_4_5", "ARKODE_ARK548L2SAb_ERK_8_4_5"},
};

static int query(void *mem, double *t, double *gamma) {
  return ARKStepGetCurrentTime(mem, t) || ARKStepGetCurrentGamma(mem, gamma);
}

/* Error weights for fixed steps: ARKODE then runs no error test, and neither stage
 * solver takes a norm with them (the Newton one skips no solve: ARKStepSetEpsLin in
 * configure); one write instead of the four passes of the default weights. */
static int unit_weights(N_Vector y, N_Vector ewt, void *sys) {
  N_VConst(1.0, ewt);
  return 0;
}

/* One step. After an adaptive one, st->settled says whether ARKODE goes on from here
 * as a re-initialization with the controller's state does (selm_pid_after_step):
 * only from such a boundary is a continuation the run that went on, bit for bit. */
static int ark_step(selm_stepper st, double tstop, N_Vector y, double *t) {
  ark_content *c = st->content;
  if (!c->fixed) ARK(ARKStepSetStopTime(c->mem, tstop));
  ARK(ARKStepEvolve(c->mem, tstop, y, t, ARK_ONE_STEP));
  if (!c->fixed && selm_pid_after_step(&c->pid, *t, tstop, &st->settled))
    return selm_fail(SELM_ESOLVER, "cannot query ARKStep's step sizes");
  return SELM_OK;
}

static int ark_reset(selm_stepper st, double t, N_Vector y) {
  ark_content *c = st->content;
  ARK(ARKStepReset(c->mem, t, y));
  return SELM_OK;
}

static int ark_stats(selm_stepper st, selm_stepper_stats *s) {
  ark_content *c = st->content;
  memset(s, 0, sizeof *s);
  ARK(ARKStepGetNumSteps(c->mem, &s->steps));
  ARK(ARKStepGetNumStepAttempts(c->mem, &s->attempts));
  ARK(ARKStepGetNumErrTestFails(c->mem, &s->error_fails));
  ARK(ARKStepGetNumNonlinSolvIters(c->mem, &s->nonlin_iters));
  ARK(ARKStepGetNumNonlinSolvConvFails(c->mem, &s->nonlin_fails));
  ARK(ARKStepGetLastStep(c->mem, &s->last_step));
  return SELM_OK;
}

static int ark_restart(selm_stepper st, double t, N_Vector y,
                       const selm_step_control *ctl) {
  ark_content *c = st->content;
  SELM_TRY(selm_stepper_bank_stats(st));
  ARK(ARKStepReInit(c->mem, selm_system_rhs_explicit, selm_system_rhs_implicit, t, y));
  ARK(ARKStepSetInterpolantType(c->mem, ARK_INTERP_LAGRANGE));
  ARK(ARKStepSetInitStep(c->mem, ctl->h));
  ARK(selm_pid_restart(&c->pid, ctl));
  st->settled = true;
  return SELM_OK;
}

static int ark_control(selm_stepper st, selm_step_control *out) {
  ark_content *c = st->content;
  return selm_pid_control(&c->pid, out)
             ? selm_fail(SELM_ESOLVER, "cannot query ARKStep's step sizes")
             : SELM_OK;
}

static int ark_set_fixed_step(selm_stepper st, double h) {
  ark_content *c = st->content;
  ARK(ARKStepSetFixedStep(c->mem, h));
  return SELM_OK;
}

static void ark_destroy(selm_stepper st) {
  ark_content *c = st->content;
  if (st->table) ARKodeButcherTable_Free(st->table);
  st->table = NULL;
  if (c) {
    ARKStepFree(&c->mem);
    SUNNonlinSolFree(c->nls);
    SUNLinSolFree(c->ls);
    free(c);
  }
  free(st);
}

static const selm_stepper_ops ark_ops = {.name = "arkstep",
                                         .step = ark_step,
                                         .reset = ark_reset,
                                         .stats = ark_stats,
                                         .restart = ark_restart,
                                         .control = ark_control,
                                         .set_fixed_step = ark_set_fixed_step,
                                         .destroy = ark_destroy};

static int configure(const selm_scene *sc, selm_system *sys, SUNContext ctx,
                     ark_content *c, selm_stepper st) {
  int pair = -1;
  for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++)
    if (!strcmp(pairs[i][0], sc->integrator.table)) pair = (int)i;
  if (pair < 0)
    return selm_scene_error(sc, "integrator.table",
                            "\"%s\" is not an ARKODE IMEX pair; use one of ARK324L2SA, "
                            "ARK436L2SA, ARK437L2SA, ARK548L2SA, ARK548L2SAb",
                            sc->integrator.table);
  snprintf(st->method, sizeof st->method, "ARKStep IMEX %s", pairs[pair][0]);
  if (!(st->table = ARKodeButcherTable_LoadDIRKByName(pairs[pair][1])))
    return selm_fail(SELM_ESOLVER, "cannot load the ARKODE table %s", pairs[pair][1]);
  void *mem = c->mem;
  ARK(ARKStepSetUserData(mem, sys));
  ARK(ARKStepSetErrHandlerFn(mem, selm_sun_error_handler, NULL));
  ARK(ARKStepSetTableName(mem, pairs[pair][1], pairs[pair][2]));
  /* The Lagrange interpolant needs no RHS at the post-processed state (Hermite would
   * cost one f_E and one f_I per step). It must be chosen before the first step. */
  ARK(ARKStepSetInterpolantType(mem, ARK_INTERP_LAGRANGE));
  ARK(ARKStepSetPostprocessStepFn(mem, selm_system_after_step));
  if (c->fixed) {
    ARK(ARKStepSetFixedStep(mem, sc->integrator.step));
    ARK(ARKStepWFtolerances(mem, unit_weights));
  } else {
    ARK(ARKStepSStolerances(mem, sc->integrator.rtol, sc->integrator.atol));
    ARK(selm_pid_attach(&c->pid, mem, SELM_PID_ARKSTEP_API, SELM_PID_ARKSTEP));
  }
  ARK(ARKStepSetMaxNumSteps(mem, -1));
  /* f_I is linear in y with a time-dependent Jacobian: one update with the exact
   * modal inverse solves a stage, and f_I at the stage follows from the solve. */
  if (sc->integrator.stage_solver == SELM_STAGE_LINEAR) {
    c->nls = selm_nls_linear(ctx, sys, mem);
    if (!c->nls) return selm_fail(SELM_ENOMEM, "cannot create the linear stage solver");
    ARK(ARKStepSetNonlinearSolver(mem, c->nls));
  } else { /* Newton, one iteration (ARKStepSetLinear) with the exact modal solve */
    c->ls = selm_linsol_modal(ctx, sys);
    if (!c->ls) return selm_fail(SELM_ENOMEM, "cannot create the modal linear solver");
    selm_linsol_modal_attach(c->ls, query, mem);
    ARK(ARKStepSetLinearSolver(mem, c->ls, NULL));
    ARK(ARKStepSetLinear(mem, 1));
    /* ARKODE takes a matrix-embedded solver for an iterative one and skips the solve
     * when the residual's weighted norm is below eplifac times the Newton tolerance:
     * with the unit weights of fixed steps that test is absolute, and at velocities
     * of 1e-3 it skipped solves (an error of 7e-3 for 7e-7, test_stage_solver). The
     * solve is exact and costs one pass, so it is never skipped. */
    ARK(ARKStepSetEpsLin(mem, DBL_MIN));
    strncat(st->method, " (Newton stages)", sizeof st->method - strlen(st->method) - 1);
  }
  ARK(ARKStepSetDeduceImplicitRhs(mem, SUNTRUE));
  return SELM_OK;
}

int selm_stepper_create_ark(const selm_scene *sc, selm_system *sys, SUNContext ctx,
                            double t0, N_Vector y0, selm_stepper *out) {
  selm_stepper st = calloc(1, sizeof *st);
  ark_content *c = calloc(1, sizeof *c);
  if (!st || !c) {
    free(st);
    free(c);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  st->ops = &ark_ops;
  st->content = c;
  st->settled = true;
  c->fixed = sc->integrator.step > 0;
  st->exact_restart = !c->fixed;
  c->mem = ARKStepCreate(selm_system_rhs_explicit, selm_system_rhs_implicit, t0, y0, ctx);
  int rc = c->mem ? configure(sc, sys, ctx, c, st)
                  : selm_fail(SELM_ESOLVER, "ARKStepCreate failed");
  if (rc) {
    ark_destroy(st);
    return rc;
  }
  *out = st;
  return SELM_OK;
}
