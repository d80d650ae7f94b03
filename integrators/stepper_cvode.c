/* CVODE BDF with the same modal solve, for comparison with ARKStep (DESIGN.md §10).
 * CVODE's Newton iteration uses J_I only (the constraint motion is left out of the
 * Jacobian); it converges in a few iterations because that term is O(shear rate). */
#include <cvode/cvode.h>
#include <cvode/cvode_proj.h>
#include <stdlib.h>
#include <string.h>

#include "linsol_modal.h"
#include "stepper.h"
#include "suncheck.h"

typedef struct {
  void *mem;
  SUNLinearSolver ls;
  selm_system *sys;
  double h_start; /* the first step after the last re-initialization (0: estimated) */
} cv_content;

#define CV(call) SELM_SUN(call, CVodeGetReturnFlagName)

static int query(void *mem, double *t, double *gamma) {
  return CVodeGetCurrentTime(mem, t) || CVodeGetCurrentGamma(mem, gamma);
}

/* corr = P y - y, err <- P err (CVODE's projection interface). */
static int project(double t, N_Vector y, N_Vector corr, double eps, N_Vector err,
                   void *user) {
  selm_system *sys = user;
  N_VScale(1.0, y, corr);
  selm_system_project(sys, t, corr);
  N_VLinearSum(1.0, corr, -1.0, y, corr);
  if (err) selm_system_project(sys, t, err);
  return 0;
}

static int cv_step(selm_stepper st, double tstop, N_Vector y, double *t) {
  cv_content *c = st->content;
  CV(CVodeSetStopTime(c->mem, tstop));
  CV(CVode(c->mem, tstop, y, t, CV_ONE_STEP));
  return SELM_OK;
}

static int cv_reset(selm_stepper st, double t, N_Vector y) {
  cv_content *c = st->content;
  /* BDF history does not survive a discontinuity: restart at order 1 (CVodeReInit
   * zeroes the counters, so keep them). */
  SELM_TRY(selm_stepper_bank_stats(st));
  CV(CVodeReInit(c->mem, t, y));
  c->h_start = 0.0;
  return SELM_OK;
}

static int cv_stats(selm_stepper st, selm_stepper_stats *s) {
  cv_content *c = st->content;
  memset(s, 0, sizeof *s);
  CV(CVodeGetNumSteps(c->mem, &s->steps));
  CV(CVodeGetNumErrTestFails(c->mem, &s->error_fails));
  CV(CVodeGetNumNonlinSolvIters(c->mem, &s->nonlin_iters));
  CV(CVodeGetNumNonlinSolvConvFails(c->mem, &s->nonlin_fails));
  CV(CVodeGetLastStep(c->mem, &s->last_step));
  s->attempts = s->steps + s->error_fails + s->nonlin_fails;
  return SELM_OK;
}

static int cv_restart(selm_stepper st, double t, N_Vector y,
                      const selm_step_control *ctl) {
  cv_content *c = st->content;
  SELM_TRY(selm_stepper_bank_stats(st));
  CV(CVodeReInit(c->mem, t, y));
  CV(CVodeSetInitStep(c->mem, ctl->h));
  c->h_start = ctl->h;
  return SELM_OK;
}

/* The step size only: the BDF history (order, Nordsieck array) is not kept. */
static int cv_control(selm_stepper st, selm_step_control *out) {
  cv_content *c = st->content;
  long n;
  *out = (selm_step_control){c->h_start, {1.0, 1.0}};
  CV(CVodeGetNumSteps(c->mem, &n));
  if (n > 0) CV(CVodeGetCurrentStep(c->mem, &out->h));
  return SELM_OK;
}

static void cv_destroy(selm_stepper st) {
  cv_content *c = st->content;
  if (c) {
    CVodeFree(&c->mem);
    SUNLinSolFree(c->ls);
    free(c);
  }
  free(st);
}

static const selm_stepper_ops cv_ops = {.name = "cvode",
                                        .step = cv_step,
                                        .reset = cv_reset,
                                        .stats = cv_stats,
                                        .restart = cv_restart,
                                        .control = cv_control,
                                        .destroy = cv_destroy};

static int configure(const selm_scene *sc, selm_system *sys, SUNContext ctx,
                     cv_content *c, double t0, N_Vector y0) {
  void *mem = c->mem;
  CV(CVodeInit(mem, selm_system_rhs_full, t0, y0));
  CV(CVodeSetUserData(mem, sys));
  CV(CVodeSetErrHandlerFn(mem, selm_sun_error_handler, NULL));
  CV(CVodeSStolerances(mem, sc->integrator.rtol, sc->integrator.atol));
  CV(CVodeSetMaxOrd(mem, sc->integrator.max_order));
  CV(CVodeSetMaxNumSteps(mem, -1));
  c->ls = selm_linsol_modal(ctx, sys);
  if (!c->ls) return selm_fail(SELM_ENOMEM, "cannot create the modal linear solver");
  selm_linsol_modal_attach(c->ls, query, mem);
  CV(CVodeSetLinearSolver(mem, c->ls, NULL));
  CV(CVodeSetProjFn(mem, project));
  return SELM_OK;
}

int selm_stepper_create_cvode(const selm_scene *sc, selm_system *sys, SUNContext ctx,
                              double t0, N_Vector y0, selm_stepper *out) {
  selm_stepper st = calloc(1, sizeof *st);
  cv_content *c = calloc(1, sizeof *c);
  if (!st || !c) {
    free(st);
    free(c);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  st->ops = &cv_ops;
  st->content = c;
  st->settled = true;
  c->sys = sys;
  snprintf(st->method, sizeof st->method, "CVODE BDF (max order %d)",
           sc->integrator.max_order);
  c->mem = CVodeCreate(CV_BDF, ctx);
  int rc = c->mem ? configure(sc, sys, ctx, c, t0, y0)
                  : selm_fail(SELM_ESOLVER, "CVodeCreate failed");
  if (rc) {
    cv_destroy(st);
    return rc;
  }
  *out = st;
  return SELM_OK;
}
