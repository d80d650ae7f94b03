#include "controller.h"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <float.h>
#include <math.h>

/* arkode_impl.h: the floor under the error estimates */
static const double TINY = 1.0e-10;

const selm_pid_api SELM_PID_ARKSTEP_API = {
    ARKStepGetNumSteps,      ARKStepGetLastStep,     ARKStepGetCurrentStep,
    ARKStepSetAdaptivityFn,  ARKStepSetSafetyFactor, ARKStepSetMaxGrowth,
    ARKStepSetMaxFirstGrowth};
const selm_pid_api SELM_PID_ERKSTEP_API = {
    ERKStepGetNumSteps,      ERKStepGetLastStep,     ERKStepGetCurrentStep,
    ERKStepSetAdaptivityFn,  ERKStepSetSafetyFactor, ERKStepSetMaxGrowth,
    ERKStepSetMaxFirstGrowth};

int selm_pid_attach(selm_pid *pid, void *mem, selm_pid_api api, selm_pid_gains gains) {
  *pid = (selm_pid){mem, api, gains, {1.0, 1.0}, {1.0, 1.0}, 0.0, 0.0, false};
  int flag = api.set_adaptivity_fn(mem, selm_pid_adapt, pid);
  if (!flag) flag = api.set_safety(mem, gains.safety);
  if (!flag) flag = api.set_max_growth(mem, gains.growth);
  return flag;
}

int selm_pid_restart(selm_pid *pid, const selm_step_control *ctl) {
  pid->saved[0] = pid->last[0] = ctl->errors[0];
  pid->saved[1] = pid->last[1] = ctl->errors[1];
  pid->h_start = ctl->h;
  pid->stopped = false;
  /* 0: ARKODE's default first-step bound */
  return pid->api.set_max_first_growth(pid->mem, ctl->h > 0 ? pid->gains.growth : 0.0);
}

int selm_pid_control(const selm_pid *pid, selm_step_control *out) {
  long n;
  double h = pid->h_start;
  if (pid->api.steps(pid->mem, &n)) return -1;
  if (n > 0 && pid->stopped) {
    if (pid->api.last_step(pid->mem, &h)) return -1;
    h = fmin(pid->gains.safety * pid->h_proposed, pid->gains.growth * h);
  } else if (n > 0 && pid->api.next_step(pid->mem, &h)) {
    return -1;
  }
  *out = (selm_step_control){h, {pid->last[0], pid->last[1]}};
  return 0;
}

int selm_pid_after_step(selm_pid *pid, double t, double tstop, bool *settled) {
  double next;
  pid->stopped = t == tstop;
  if (pid->api.next_step(pid->mem, &next)) return -1;
  /* ARKODE's shortening of the next step to end at tstop (arkEvolve: hprime =
   * (tstop - tcur)(1 - 4 uround), eta = hprime / h, and the step then takes h eta) */
  *settled = !pid->stopped && next != (tstop - t) * (1.0 - 4.0 * DBL_EPSILON);
  return 0;
}

int selm_pid_adapt(N_Vector y, double t, double h1, double h2, double h3, double e1,
                   double e2, double e3, int q, int p, double *hnew, void *data) {
  selm_pid *pid = data;
  long n;
  if (pid->api.steps(pid->mem, &n)) return -1;
  /* ARKODE's history holds only the steps since its (re-)initialization */
  if (n == 0) {
    e2 = pid->saved[0];
    e3 = pid->saved[1];
  } else if (n == 1) {
    e3 = pid->saved[0];
  }
  pid->last[0] = e1;
  pid->last[1] = e2;
  const double k = p; /* the embedding's order, as ARKODE's default (pq = 0) */
  const selm_pid_gains *g = &pid->gains;
  *hnew = h1 * pow(fmax(e1, TINY), -g->k1 / k) * pow(fmax(e2, TINY), g->k2 / k) *
          pow(fmax(e3, TINY), -g->k3 / k);
  pid->h_proposed = *hnew;
  return 0;
}
