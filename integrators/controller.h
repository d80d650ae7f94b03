/* The step-size controller of the adaptive ARKODE steppers (ARKStep, ERKStep), kept
 * here so that an integrator re-initialized between two steps goes on as if it had
 * not been: a checkpoint's continuation is then the uninterrupted run, bit for bit
 * (docs/output-format.md, "Resumed runs").
 *
 * It is the stepper's default ARKODE controller (arkode_adapt.c: ARKStep's PID,
 * ERKStep's PI, with their default gains); ARKODE still applies its error bias,
 * safety factor and growth bounds around it. ARKODE keeps the error history too,
 * but a re-initialization resets it to 1: for the first two steps after one, the
 * history comes from here. */
#ifndef SELM_CONTROLLER_H
#define SELM_CONTROLLER_H

#include <stdbool.h>
#include <sundials/sundials_nvector.h>

/* The controller's state at a step boundary (what a checkpoint keeps). */
typedef struct {
  double h;         /* the step the integrator tries next (0: let it estimate one) */
  double h_free;    /* the controller's step after the last step that did not stop
                       at a requested time (0: none yet) */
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

/* ARKStep's or ERKStep's getters (ARKStepGetNumSteps, ...GetLastStep,
 * ...GetCurrentStep); the steps are those since the (re-)initialization. */
typedef struct {
  int (*steps)(void *mem, long *n);
  int (*last_step)(void *mem, double *h);
  int (*next_step)(void *mem, double *h);
} selm_pid_getters;

typedef struct {
  void *mem; /* the ARKODE memory */
  selm_pid_getters get;
  selm_pid_gains gains;
  double saved[2];   /* the history at the last (re-)initialization */
  double last[2];    /* the history after the last attempt, were it accepted */
  double h_start;    /* the first step tried after it (0: estimated) */
  double h_free;     /* as in selm_step_control */
  double h_proposed; /* the formula's step after the last attempt (before bounds) */
} selm_pid;

/* A fresh controller (history 1, 1; the first step estimated) for the integrator mem. */
void selm_pid_init(selm_pid *pid, void *mem, selm_pid_getters get, selm_pid_gains gains);

/* The integrator was just re-initialized to go on from ctl. */
void selm_pid_restart(selm_pid *pid, const selm_step_control *ctl);

/* The state at a step boundary. */
int selm_pid_control(const selm_pid *pid, selm_step_control *out);

/* A step ended at t; the caller had asked it to stop at tstop. Returns 1, with *sync
 * the state to re-initialize the integrator from at (t, y), where ARKODE would not go
 * on as a re-initialized integrator does; 0 where it would (nothing to do); -1 if a
 * getter failed. Two cases need it, and a third may be asked for (always):
 * - it stopped at tstop: ARKODE returns its interpolant there, not the state it goes
 *   on from. The re-initialization goes on from what it returned, with the step the
 *   controller proposed after the last step that did not stop (h_free, within the
 *   safety factor and growth bound, as ARKODE's own), not after the one shortened to
 *   stop: a short remainder before a stop does not shrink the next step, and stops
 *   closer together than the natural step do not hold it back;
 * - its next step will be shortened to end at tstop: ARKODE takes it as h eta, with
 *   eta = (the shortened step) / h, which rounds otherwise than the shortened step a
 *   re-initialized integrator takes;
 * - always: ERKStep takes the first stage of a step from the last one of the step
 *   before (first same as last), not from the state, where the table allows. */
int selm_pid_after_step(selm_pid *pid, double t, double tstop, bool always,
                        selm_step_control *sync);

/* An ARKAdaptFn; data is the selm_pid. */
int selm_pid_adapt(N_Vector y, double t, double h1, double h2, double h3, double e1,
                   double e2, double e3, int q, int p, double *hnew, void *data);

#endif
