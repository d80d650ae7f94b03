/* The step-size controller of the adaptive ARKODE steppers (ARKStep, ERKStep), kept
 * here so that an integrator re-initialized between two steps goes on as if it had
 * not been: a checkpoint's continuation is then the uninterrupted run, bit for bit
 * (docs/output-format.md, "Resumed runs").
 *
 * It is the stepper's default ARKODE controller (arkode_adapt.c: ARKStep's PID,
 * ERKStep's PI, with their default gains); ARKODE still applies its error bias,
 * safety factor and growth bounds around it. ARKODE keeps the error history too,
 * but a re-initialization resets it to 1: for the first two steps after one, the
 * history comes from here.
 *
 * Where ARKODE's own continuation from a step boundary is not what a
 * re-initialization there gives (selm_pid_after_step: "settled"), a checkpoint
 * re-initializes the run first, and a signal lets it take the few steps to a settled
 * boundary (integrators/run.c). */
#ifndef SELM_CONTROLLER_H
#define SELM_CONTROLLER_H

#include <stdbool.h>
#include <arkode/arkode.h>
#include <sundials/sundials_nvector.h>

/* The controller's state at a step boundary (what a checkpoint keeps). */
typedef struct {
  double h;         /* the step the integrator tries next (0: let it estimate one) */
  double errors[2]; /* the biased error estimates of the last two accepted steps,
                       newest first; 1 before any (ARKODE's start) */
} selm_step_control;

/* A stepper's default controller in ARKODE 6.4 (arkode_arkstep_io.c and
 * arkode_erkstep_io.c, SetDefaults): gains (k3 = 0: PI), safety factor, growth
 * bound. The steppers set the safety and growth into ARKODE too. */
typedef struct {
  double k1, k2, k3, safety, growth;
} selm_pid_gains;
static const selm_pid_gains SELM_PID_ARKSTEP = {0.58, 0.21, 0.1, 0.96, 20.0};
static const selm_pid_gains SELM_PID_ERKSTEP = {0.8, 0.31, 0.0, 0.99, 25.0};

/* The ARKODE calls the controller needs, ARKStep's or ERKStep's (same signatures);
 * the steps are those since the (re-)initialization. */
typedef struct {
  int (*steps)(void *mem, long *n);
  int (*last_step)(void *mem, double *h);
  int (*next_step)(void *mem, double *h);
  int (*set_adaptivity_fn)(void *mem, ARKAdaptFn fn, void *data);
  int (*set_safety)(void *mem, double safety);
  int (*set_max_growth)(void *mem, double growth);
  int (*set_max_first_growth)(void *mem, double growth);
} selm_pid_api;
extern const selm_pid_api SELM_PID_ARKSTEP_API, SELM_PID_ERKSTEP_API;

typedef struct {
  void *mem; /* the ARKODE memory */
  selm_pid_api api;
  selm_pid_gains gains;
  double saved[2];   /* the history at the last (re-)initialization */
  double last[2];    /* the history after the last attempt, were it accepted */
  double h_start;    /* the first step tried after it (0: estimated) */
  double h_proposed; /* the formula's step after the last attempt (before bounds) */
  bool stopped;      /* the last step stopped at the time the caller asked for */
} selm_pid;

/* A fresh controller (history 1, 1; the first step estimated), set as the
 * integrator mem's, with its safety factor and growth bound. Returns ARKODE's flag. */
int selm_pid_attach(selm_pid *pid, void *mem, selm_pid_api api, selm_pid_gains gains);

/* The integrator was just re-initialized to go on from ctl: a planned step is no
 * fresh start, so its first step may grow by the usual bound only (with none
 * planned, it starts as a fresh run does). Returns ARKODE's flag. */
int selm_pid_restart(selm_pid *pid, const selm_step_control *ctl);

/* The state at a step boundary: the step ARKODE plans next; after a stop at a
 * requested time, where ARKODE's plan is internal, the formula's step after the
 * shortened one within the safety factor and growth bound. */
int selm_pid_control(const selm_pid *pid, selm_step_control *out);

/* A step ended at t; the caller had asked it to stop at tstop. *settled: whether
 * ARKODE goes on from here as a re-initialization with selm_pid_control's state
 * does. It does not after a stop at tstop (it returns its interpolant there, not the
 * state it goes on from, and plans the next step from internal values), nor where
 * its next step will be shortened to end at tstop (it takes that step as h eta,
 * eta = (the shortened step) / h, which rounds otherwise than the shortened step a
 * re-initialized integrator takes). Returns -1 if a getter failed. */
int selm_pid_after_step(selm_pid *pid, double t, double tstop, bool *settled);

/* An ARKAdaptFn; data is the selm_pid. */
int selm_pid_adapt(N_Vector y, double t, double h1, double h2, double h3, double e1,
                   double e2, double e3, int q, int p, double *hnew, void *data);

#endif
