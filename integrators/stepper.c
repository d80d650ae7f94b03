#include "stepper.h"

int selm_stepper_create(const selm_scene *sc, selm_system *sys, SUNContext ctx, double t0,
                        N_Vector y0, selm_stepper *out) {
  switch (sc->integrator.method) {
  case SELM_METHOD_IMEX:
    return selm_stepper_create_ark(sc, sys, ctx, t0, y0, out);
  case SELM_METHOD_CVODE:
    return selm_stepper_create_cvode(sc, sys, ctx, t0, y0, out);
  case SELM_METHOD_ERK:
    return selm_stepper_create_erk(sc, sys, ctx, t0, y0, out);
  case SELM_METHOD_EM:
  case SELM_METHOD_TRAPEZOIDAL:
    break; /* the overdamped regime needs no SUNDIALS integrator */
  }
  return selm_scene_error(sc, "integrator.method", "unknown method");
}

/* a += sign * b over the counters (not last_step) */
static void add_counts(selm_stepper_stats *a, const selm_stepper_stats *b, long sign) {
  a->steps += sign * b->steps;
  a->attempts += sign * b->attempts;
  a->error_fails += sign * b->error_fails;
  a->nonlin_iters += sign * b->nonlin_iters;
  a->nonlin_fails += sign * b->nonlin_fails;
}

int selm_stepper_stats_get(selm_stepper st, selm_stepper_stats *out) {
  const int rc = st->ops->stats(st, out);
  if (st->reinit_pending) { /* what it counts was banked; some still show it */
    const double h = out->last_step;
    *out = st->before;
    out->last_step = h;
  } else {
    add_counts(out, &st->before, 1);
  }
  return rc;
}

int selm_stepper_bank_stats(selm_stepper st) {
  selm_stepper_stats raw;
  if (st->ops->stats(st, &raw)) return SELM_ESOLVER;
  if (!st->reinit_pending) add_counts(&st->before, &raw, 1);
  st->reinit_pending = true;
  return SELM_OK;
}
