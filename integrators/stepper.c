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

/* a += b over the counters (not last_step) */
static void add_counts(selm_stepper_stats *a, const selm_stepper_stats *b) {
  a->steps += b->steps;
  a->attempts += b->attempts;
  a->error_fails += b->error_fails;
  a->nonlin_iters += b->nonlin_iters;
  a->nonlin_fails += b->nonlin_fails;
}

int selm_stepper_stats_get(selm_stepper st, selm_stepper_stats *out) {
  const int rc = st->ops->stats(st, out);
  const double h = out->last_step;
  if (st->reinit_pending) /* what it counts was banked; some still show it */
    *out = st->before;
  else
    add_counts(out, &st->before);
  /* a re-initialized integrator has taken no step yet: the last was before it */
  out->last_step = h > 0 ? h : st->before.last_step;
  return rc;
}

int selm_stepper_bank_stats(selm_stepper st) {
  selm_stepper_stats raw;
  if (st->ops->stats(st, &raw)) return SELM_ESOLVER;
  if (!st->reinit_pending) add_counts(&st->before, &raw);
  if (raw.last_step > 0) st->before.last_step = raw.last_step;
  st->reinit_pending = true;
  return SELM_OK;
}
