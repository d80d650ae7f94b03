/* ARKODE ERKStep: explicit Runge-Kutta on the full right-hand side, for comparison.
 * A fixed step beyond the table's real-axis stability limit is refused before any
 * work unless the scene sets stability_check: false (to study the instability). */
#include <arkode/arkode_erkstep.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "butcher.h"
#include "controller.h"
#include "stepper.h"
#include "suncheck.h"

typedef struct {
  void *mem;
  bool fixed;
  selm_pid pid; /* adaptive steps */
} erk_content;

#define ERK(call) SELM_SUN(call, ERKStepGetReturnFlagName)

/* One step. After an adaptive one, st->settled says whether ARKODE goes on from here
 * as a re-initialization with the controller's state does (selm_pid_after_step):
 * only from such a boundary is a continuation the run that went on, bit for bit. */
static int erk_step(selm_stepper st, double tstop, N_Vector y, double *t) {
  erk_content *c = st->content;
  if (!c->fixed) ERK(ERKStepSetStopTime(c->mem, tstop));
  ERK(ERKStepEvolve(c->mem, tstop, y, t, ARK_ONE_STEP));
  if (!c->fixed && selm_pid_after_step(&c->pid, *t, tstop, &st->settled))
    return selm_fail(SELM_ESOLVER, "cannot query ERKStep's step sizes");
  return SELM_OK;
}

static int erk_reset(selm_stepper st, double t, N_Vector y) {
  erk_content *c = st->content;
  ERK(ERKStepReset(c->mem, t, y));
  return SELM_OK;
}

static int erk_stats(selm_stepper st, selm_stepper_stats *s) {
  erk_content *c = st->content;
  memset(s, 0, sizeof *s);
  ERK(ERKStepGetNumSteps(c->mem, &s->steps));
  ERK(ERKStepGetNumStepAttempts(c->mem, &s->attempts));
  ERK(ERKStepGetNumErrTestFails(c->mem, &s->error_fails));
  ERK(ERKStepGetLastStep(c->mem, &s->last_step));
  return SELM_OK;
}

static int erk_restart(selm_stepper st, double t, N_Vector y,
                       const selm_step_control *ctl) {
  erk_content *c = st->content;
  SELM_TRY(selm_stepper_bank_stats(st));
  ERK(ERKStepReInit(c->mem, selm_system_rhs_full, t, y));
  ERK(ERKStepSetInterpolantType(c->mem, ARK_INTERP_LAGRANGE));
  ERK(ERKStepSetInitStep(c->mem, ctl->h));
  ERK(selm_pid_restart(&c->pid, ctl));
  st->settled = true;
  return SELM_OK;
}

static int erk_control(selm_stepper st, selm_step_control *out) {
  erk_content *c = st->content;
  return selm_pid_control(&c->pid, out)
             ? selm_fail(SELM_ESOLVER, "cannot query ERKStep's step sizes")
             : SELM_OK;
}

static int erk_set_fixed_step(selm_stepper st, double h) {
  erk_content *c = st->content;
  ERK(ERKStepSetFixedStep(c->mem, h));
  return SELM_OK;
}

static void erk_destroy(selm_stepper st) {
  erk_content *c = st->content;
  if (st->table) ARKodeButcherTable_Free(st->table);
  st->table = NULL;
  if (c) {
    ERKStepFree(&c->mem);
    free(c);
  }
  free(st);
}

static const selm_stepper_ops erk_ops = {.name = "erkstep",
                                         .step = erk_step,
                                         .reset = erk_reset,
                                         .stats = erk_stats,
                                         .restart = erk_restart,
                                         .control = erk_control,
                                         .set_fixed_step = erk_set_fixed_step,
                                         .destroy = erk_destroy};

/* Refuse a fixed step whose largest viscous rate lies outside the stability region:
 * over the lattice strains |s| <= 1/2, which every stage keeps, the steps being split
 * at the remaps inside them (sim.c fixed_step; a part is shorter than the step). */
static int check_stability(const selm_scene *sc, const selm_system *sys,
                           const ARKodeButcherTable B, const char *name) {
  const double h = sc->integrator.step;
  const double smax = sc->shear.kind == SELM_SHEAR_NONE ? 0.0 : 0.5;
  const double ah = selm_fluid_max_rate(sys->fluid, smax) * h;
  const double limit = selm_butcher_real_limit(B);
  if (ah <= limit) return SELM_OK;
  return selm_scene_error(
      sc, "integrator.step",
      "explicit %s is unstable at this step: a_max*h = %.4g exceeds "
      "the table's stability limit %.4g on the negative real axis; "
      "use step <= %.4g, adaptive tolerances, or method: imex (or set "
      "stability_check: false to run it anyway)",
      name, ah, limit, h * limit / ah);
}

/* ARKODE 6.4's ERK tables (arkode_butcher_erk.h). Checked here first because
 * ARKodeButcherTable_LoadERKByName prints its own error for an unknown name. */
static const char *const erk_tables[] = {
    "HEUN_EULER_2_1_2",     "BOGACKI_SHAMPINE_4_2_3", "ARK324L2SA_ERK_4_2_3",
    "ZONNEVELD_5_3_4",      "ARK436L2SA_ERK_6_3_4",   "SAYFY_ABURUB_6_3_4",
    "CASH_KARP_6_4_5",      "FEHLBERG_6_4_5",         "DORMAND_PRINCE_7_4_5",
    "ARK548L2SA_ERK_8_4_5", "VERNER_8_5_6",           "FEHLBERG_13_7_8",
    "KNOTH_WOLKE_3_3",      "ARK437L2SA_ERK_7_3_4",   "ARK548L2SAb_ERK_8_4_5"};

static int configure(const selm_scene *sc, selm_system *sys, erk_content *c,
                     selm_stepper st) {
  char name[96];
  const char *t = sc->integrator.table;
  if (!strncmp(t, "ARKODE_", 7)) t += 7;
  bool known = false;
  for (size_t i = 0; i < sizeof erk_tables / sizeof erk_tables[0]; i++)
    known |= !strcmp(erk_tables[i], t);
  snprintf(name, sizeof name, "ARKODE_%s", t);
  ARKodeButcherTable B = known ? ARKodeButcherTable_LoadERKByName(name) : NULL;
  if (!B)
    return selm_scene_error(
        sc, "integrator.table",
        "\"%s\" is not an ARKODE ERK table (e.g. ARK324L2SA_ERK_4_2_3, "
        "DORMAND_PRINCE_7_4_5)",
        t);
  /* adaptive steps need the embedding's error estimate (ARKODE would refuse only at
   * the first step, after the output was created) */
  int rc = !c->fixed && !B->d
               ? selm_scene_error(sc, "integrator.table",
                                  "%s has no embedded method, so it cannot take adaptive "
                                  "steps (rtol, atol): give integrator.step, or a table "
                                  "with an embedding (e.g. DORMAND_PRINCE_7_4_5)",
                                  t)
           : c->fixed && sc->integrator.stability_check
               ? check_stability(sc, sys, B, name)
               : SELM_OK;
  if (rc) {
    ARKodeButcherTable_Free(B);
    return rc;
  }
  st->table = B;
  snprintf(st->method, sizeof st->method, "ERKStep %s", name);
  void *mem = c->mem;
  ERK(ERKStepSetUserData(mem, sys));
  ERK(ERKStepSetErrHandlerFn(mem, selm_sun_error_handler, NULL));
  ERK(ERKStepSetTableName(mem, name));
  ERK(ERKStepSetInterpolantType(mem, ARK_INTERP_LAGRANGE));
  ERK(ERKStepSetPostprocessStepFn(mem, selm_system_after_step));
  if (c->fixed) {
    ERK(ERKStepSetFixedStep(mem, sc->integrator.step));
  } else {
    ERK(ERKStepSStolerances(mem, sc->integrator.rtol, sc->integrator.atol));
    ERK(selm_pid_attach(&c->pid, mem, SELM_PID_ERKSTEP_API, SELM_PID_ERKSTEP));
  }
  ERK(ERKStepSetMaxNumSteps(mem, -1));
  return SELM_OK;
}

int selm_stepper_create_erk(const selm_scene *sc, selm_system *sys, SUNContext ctx,
                            double t0, N_Vector y0, selm_stepper *out) {
  selm_stepper st = calloc(1, sizeof *st);
  erk_content *c = calloc(1, sizeof *c);
  if (!st || !c) {
    free(st);
    free(c);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  st->ops = &erk_ops;
  st->content = c;
  st->settled = true;
  c->fixed = sc->integrator.step > 0;
  st->exact_restart = !c->fixed;
  c->mem = ERKStepCreate(selm_system_rhs_full, t0, y0, ctx);
  int rc = c->mem ? configure(sc, sys, c, st)
                  : selm_fail(SELM_ESOLVER, "ERKStepCreate failed");
  if (rc) {
    erk_destroy(st);
    return rc;
  }
  *out = st;
  return SELM_OK;
}
