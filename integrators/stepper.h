/* A time stepper: one SUNDIALS integrator behind a small ops table, so the driver
 * loop serves ARKStep IMEX, CVODE BDF and ERKStep alike (DESIGN.md §10).
 *
 * Every stepper projects the state onto the constraint space after each step
 * (ARKODE's post-process step function, CVODE's projection function), uses the
 * Lagrange interpolant where that avoids extra RHS evaluations, and advances one
 * internal step per call. */
#ifndef SELM_STEPPER_H
#define SELM_STEPPER_H

#include <stdbool.h>
#include <stdio.h> /* arkode_butcher.h uses FILE without including it */
#include <arkode/arkode_butcher.h>
#include <sundials/sundials_nvector.h>

#include "controller.h"
#include "error.h"
#include "scene.h"
#include "system.h"

typedef struct {
  long steps, attempts, error_fails, nonlin_iters, nonlin_fails;
  double
      last_step; /* (selm counts the right-hand sides and solves itself: selm_system) */
} selm_stepper_stats;

typedef struct selm_stepper_s *selm_stepper;

typedef struct {
  const char *name;
  /* One step from the current time, never past tstop (used by adaptive steppers;
   * fixed-step steppers take exactly their step). y receives the new state. */
  int (*step)(selm_stepper st, double tstop, N_Vector y, double *t);
  /* Restart from (t, y) after the state changed discontinuously (a remap, a bond
   * break), at fixed steps and with CVODE; adaptive ARKStep and ERKStep restart with
   * their control instead (exact_restart). */
  int (*reset)(selm_stepper st, double t, N_Vector y);
  int (*stats)(selm_stepper st, selm_stepper_stats *out);
  /* Re-initialize at (t, y) and go on from the controller state ctl: after a rejected
   * step (with a smaller ctl->h), a discontinuity, or from a checkpoint (adaptive
   * integrators). */
  int (*restart)(selm_stepper st, double t, N_Vector y, const selm_step_control *ctl);
  /* The controller state between two steps (adaptive integrators). ARKStep's and
   * ERKStep's restart from it continues bit for bit as if there had been none
   * (controller.h); CVODE's keeps only the step size: its BDF history restarts. */
  int (*control)(selm_stepper st, selm_step_control *out);
  /* The size of the next fixed steps (fixed-step steppers; NULL for the others, for
   * which selm_stepper_set_fixed_step returns -1). */
  int (*set_fixed_step)(selm_stepper st, double h);
  void (*destroy)(selm_stepper st);
} selm_stepper_ops;

struct selm_stepper_s {
  const selm_stepper_ops *ops;
  void *content;
  char method[96]; /* e.g. "ARKStep IMEX ARK324L2SA" */
  /* The table whose stability function maps a viscous mode over one fixed step (the
   * DIRK part of an IMEX pair, the ERK table of ERKStep; NULL for CVODE): the noise
   * layer needs it (DESIGN.md §5). Owned by the stepper. */
  ARKodeButcherTable table;
  /* Counters from before re-initializations (which zero SUNDIALS' own). */
  selm_stepper_stats before;
  bool reinit_pending; /* re-initialized, no step since */
  /* Its restart with its control, at a settled step boundary, continues bit for bit
   * as if there had been none (ARKStep and ERKStep at adaptive steps, controller.h):
   * a remap, a bond break and a checkpoint's continuation restart it so, and a
   * checkpoint at a boundary that is not settled restarts the run itself first. The
   * others (fixed steps: their reset, from every boundary; CVODE: its BDF history,
   * to the tolerances) leave settled true. */
  bool exact_restart;
  bool settled;
};

/* Build the stepper the scene asks for, at (t0, y0). Scene problems (unknown table,
 * an explicit step beyond the stability limit) are reported against the scene. */
int selm_stepper_create(const selm_scene *scene, selm_system *sys, SUNContext ctx,
                        double t0, N_Vector y0, selm_stepper *out);

static inline int selm_stepper_step(selm_stepper st, double tstop, N_Vector y,
                                    double *t) {
  st->reinit_pending = false;
  return st->ops->step(st, tstop, y, t);
}
static inline int selm_stepper_reset(selm_stepper st, double t, N_Vector y) {
  return st->ops->reset(st, t, y);
}
static inline int selm_stepper_restart(selm_stepper st, double t, N_Vector y,
                                       const selm_step_control *ctl) {
  return st->ops->restart(st, t, y, ctl);
}
static inline int selm_stepper_control(selm_stepper st, selm_step_control *out) {
  return st->ops->control(st, out);
}
static inline int selm_stepper_set_fixed_step(selm_stepper st, double h) {
  return st->ops->set_fixed_step
             ? st->ops->set_fixed_step(st, h)
             : selm_fail(SELM_ESOLVER, "this integrator takes no fixed step to split");
}
/* The integrator's counters over the whole run. */
int selm_stepper_stats_get(selm_stepper st, selm_stepper_stats *out);

/* Keep the counters before a re-initialization zeroes the integrator's own. SUNDIALS
 * zeroes some at once (the steps) and others at the next step (ARKStep's nonlinear
 * iterations): until that step they are not counted twice. */
int selm_stepper_bank_stats(selm_stepper st);
static inline void selm_stepper_destroy(selm_stepper st) {
  if (st) st->ops->destroy(st);
}

/* Per-integrator constructors, dispatched by selm_stepper_create. */
int selm_stepper_create_ark(const selm_scene *scene, selm_system *sys, SUNContext ctx,
                            double t0, N_Vector y0, selm_stepper *out);
int selm_stepper_create_cvode(const selm_scene *scene, selm_system *sys, SUNContext ctx,
                              double t0, N_Vector y0, selm_stepper *out);
int selm_stepper_create_erk(const selm_scene *scene, selm_system *sys, SUNContext ctx,
                            double t0, N_Vector y0, selm_stepper *out);

#endif
