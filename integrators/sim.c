#include "sim.h"

#include <math.h>
#include <string.h>
#include <sundials/sundials_context.h>

#include "error.h"
#include "initial.h"

void selm_sim_free(selm_sim *o) {
  selm_stepper_destroy(o->stepper);
  selm_state_destroy(o->y);
  if (o->good) N_VDestroy(o->good);
  if (o->have_fft) selm_fft_free(&o->fft);
  if (o->have_fluid) selm_fluid_free(&o->fluid);
  if (o->ctx) SUNContext_Free(&o->ctx);
  memset(o, 0, sizeof *o);
}

static int build(const selm_scene *sc, double t0, selm_sim *o) {
  int rc;
  if (SUNContext_Create(NULL, &o->ctx))
    return selm_fail(SELM_ESOLVER, "SUNContext_Create failed");
  if ((rc = selm_fluid_init(&o->fluid, sc->n, sc->dx, sc->viscosity, sc->density,
                            &sc->shear)))
    return rc;
  o->have_fluid = true;
  o->fluid.branch = selm_shear_branch(&sc->shear, t0);
  if ((rc = selm_fft_init(&o->fft, &o->fluid.lat, sc->fft_planner))) return rc;
  o->have_fft = true;
  o->sys.fluid = &o->fluid;
  if ((rc = selm_state_create(o->ctx, &o->sys, &o->y))) return rc;
  if (!(o->good = N_VClone(o->y))) return selm_fail(SELM_ENOMEM, "out of memory");
  if ((rc = selm_initial_fluid(sc, &o->fluid, &o->fft, t0, selm_state_fluid(o->y))))
    return rc;
  return selm_stepper_create(sc, &o->sys, o->ctx, t0, o->y, &o->stepper);
}

int selm_sim_create(const selm_scene *sc, double t0, selm_sim *sim) {
  memset(sim, 0, sizeof *sim);
  sim->scene = sc;
  sim->t = t0;
  const int rc = build(sc, t0, sim);
  if (rc) selm_sim_free(sim);
  return rc;
}

int selm_sim_reset(selm_sim *sim) {
  return selm_stepper_reset(sim->stepper, sim->t, sim->y);
}

/* Go back to the state before the failed step; returns code. */
static int restore(selm_sim *sim, double t_good, int code) {
  N_VScale(1.0, sim->good, sim->y);
  sim->t = t_good;
  sim->step--;
  return code;
}

int selm_sim_step(selm_sim *sim, double tstop) {
  const selm_scene *sc = sim->scene;
  N_VScale(1.0, sim->y, sim->good);
  const double t_good = sim->t;
  double t;
  /* Adaptive runs stop at the remap so they remap exactly at s = +-1/2; fixed-step
   * runs remap at the end of the step that crossed. */
  const bool fixed = sc->integrator.step > 0;
  int next_branch;
  const double t_remap =
      fixed ? INFINITY
            : selm_shear_next_remap(&sc->shear, sim->t, sim->fluid.branch, &next_branch);
  /* A remap within roundoff of the caller's stop is taken there, not a step later. */
  if (t_remap < tstop + 1e-12 * fabs(tstop)) tstop = t_remap;
  sim->step++;
  if (selm_stepper_step(sim->stepper, tstop, sim->y, &t))
    return restore(sim, t_good,
                   selm_fail_context(SELM_ESOLVER,
                                     "the integrator failed in step %ld after t = %.9g: ",
                                     sim->step, t_good));
  /* The step count is exact; ARKODE's running sum of fixed steps drifts. */
  sim->t = fixed ? sim->step * sc->integrator.step : t;
  if (!isfinite(N_VDotProd(sim->y, sim->y)))
    return restore(
        sim, t_good,
        selm_fail(SELM_ENUMERIC,
                  "numerical failure in step %ld at t = %.9g: the fluid velocity "
                  "is not finite (NaN or Inf); the last good state is at t = %.9g",
                  sim->step, sim->t, t_good));
  const int branch =
      sim->t >= t_remap ? next_branch
                        : selm_shear_branch_update(&sc->shear, sim->t, sim->fluid.branch);
  if (branch != sim->fluid.branch) {
    double removed;
    selm_fluid_remap(&sim->fluid, sim->t, branch, selm_sim_fluid_state(sim), &removed);
    sim->remaps++;
    sim->removed_energy_max = fmax(sim->removed_energy_max, removed);
    return selm_sim_reset(sim);
  }
  return SELM_OK;
}
