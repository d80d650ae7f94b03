#include "run.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sundials/sundials_context.h>

#include "error.h"
#include "fft.h"
#include "fluid.h"
#include "initial.h"
#include "progress.h"
#include "record.h"
#include "system.h"

/* Everything one run owns; built before the output file is created. */
typedef struct {
  SUNContext ctx;
  selm_fluid fluid;
  selm_fft fft;
  selm_system sys;
  N_Vector y, good; /* the state and the last state that passed the checks */
  selm_stepper stepper;
  bool have_fluid, have_fft;
} run_objects;

static void destroy(run_objects *o) {
  selm_stepper_destroy(o->stepper);
  if (o->y) N_VDestroy(o->y);
  if (o->good) N_VDestroy(o->good);
  if (o->have_fft) selm_fft_free(&o->fft);
  if (o->have_fluid) selm_fluid_free(&o->fluid);
  if (o->ctx) SUNContext_Free(&o->ctx);
}

static int build(const selm_scene *sc, double t0, run_objects *o) {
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

/* Whole steps in an interval of a fixed-step run (0 for none). */
static long steps_in(double interval, double h) {
  return interval > 0 ? lround(interval / h) : 0;
}

static void collect(const run_objects *o, const selm_record *rec, long step,
                    selm_run_stats *st) {
  selm_stepper_stats_get(o->stepper, &st->integrator);
  st->steps = step;
  st->rhs_explicit = o->sys.n_explicit;
  st->rhs_implicit = o->sys.n_implicit;
  st->linear_solves = o->sys.n_solves;
  st->ffts_output = rec->ffts;
  st->ffts_step = o->fft.count - rec->ffts;
  snprintf(st->method, sizeof st->method, "%s", o->stepper->method);
}

int selm_run(const selm_scene *sc, const selm_run_options *opt, selm_run_stats *out) {
  const char *path = opt->output ? opt->output : sc->output.file;
  int rc = selm_h5_check_writable(path, opt->force);
  if (rc) return rc;
  const double t0 = 0.0, t_end = sc->duration, h = sc->integrator.step;
  const bool fixed = h > 0;
  run_objects o = {0};
  selm_run_stats st = {0};
  if ((rc = build(sc, t0, &o))) {
    destroy(&o);
    return rc;
  }

  selm_record rec;
  if ((rc = selm_record_open(&rec, path, opt->force, sc, &o.fluid, o.stepper->method))) {
    destroy(&o);
    return rc;
  }
  const double wall0 = selm_wall_seconds();
  selm_progress prog;
  selm_progress_start(&prog, opt->progress, t0, t_end, 0, sc->units.time);

  double complex *w = selm_state_fluid(o.y);
  const long row_steps = fixed ? steps_in(sc->output.every, h) : 0;
  const long snap_steps = fixed ? steps_in(sc->output.snapshot_every, h) : 0;
  double next_row = t0 + sc->output.every;
  double next_snap =
      sc->output.snapshot_every > 0 ? t0 + sc->output.snapshot_every : INFINITY;
  long step = 0, snap_step = -1;
  double t = t0, t_good = t0;
  char failure[1024] = "";

  rc = selm_record_row(&rec, &o.fluid, &o.fft, step, t, w);
  if (!rc && sc->output.snapshot_every > 0) {
    rc = selm_record_snapshot(&rec, &o.fluid, &o.fft, step, t, w);
    snap_step = step;
  }
  while (!rc) {
    const bool done = fixed ? step >= sc->steps : t >= t_end * (1 - 1e-14);
    if (done) break;
    N_VScale(1.0, o.y, o.good);
    t_good = t;
    const double tstop = fixed ? t_end : fmin(t_end, fmin(next_row, next_snap));
    if ((rc = selm_stepper_step(o.stepper, tstop, o.y, &t))) {
      snprintf(failure, sizeof failure,
               "the integrator failed in step %ld after t = %.9g: %s", step + 1, t_good,
               selm_last_error());
      break;
    }
    step++;
    if (fixed) t = t0 + step * h; /* the step count is exact; ARKODE's sum drifts */
    const double norm2 = N_VDotProd(o.y, o.y);
    if (!isfinite(norm2)) {
      snprintf(
          failure, sizeof failure,
          "numerical failure in step %ld at t = %.9g: the fluid velocity is not "
          "finite (NaN or Inf); the last good state (t = %.9g) is the final snapshot",
          step, t, t_good);
      rc = SELM_ENUMERIC;
      break;
    }
    const int branch = selm_shear_branch(&sc->shear, t);
    if (branch != o.fluid.branch) {
      double removed;
      selm_fluid_remap(&o.fluid, t, branch, w, &removed);
      st.remaps++;
      st.removed_energy_max = fmax(st.removed_energy_max, removed);
      if ((rc = selm_stepper_reset(o.stepper, t, o.y))) break;
    }
    const bool row = fixed ? step % row_steps == 0 : t >= next_row * (1 - 1e-12);
    const bool snap =
        fixed ? snap_steps && step % snap_steps == 0 : t >= next_snap * (1 - 1e-12);
    if (row) {
      next_row += sc->output.every;
      rc = selm_record_row(&rec, &o.fluid, &o.fft, step, t, w);
    }
    if (snap && !rc) {
      next_snap += sc->output.snapshot_every;
      rc = selm_record_snapshot(&rec, &o.fluid, &o.fft, step, t, w);
      snap_step = step;
    }
    selm_progress_update(&prog, step, t);
  }
  selm_progress_finish(&prog);

  const bool numerical = failure[0] != '\0';
  if (numerical) {
    /* Keep the last good state; the failure message is the run's status. */
    rc = selm_record_snapshot(&rec, &o.fluid, &o.fft, step - (step > 0), t_good,
                              selm_state_fluid(o.good));
    step -= step > 0;
    t = t_good;
  } else if (!rc && snap_step != step) {
    rc = selm_record_snapshot(&rec, &o.fluid, &o.fft, step, t, w);
  }
  st.wall_seconds = selm_wall_seconds() - wall0;
  st.t_final = t;
  collect(&o, &rec, step, &st);
  char status[1100];
  snprintf(status, sizeof status, "%s%s", numerical ? "failed: " : "completed", failure);
  const int rc_close = selm_record_close(&rec, &st, status, numerical || !rc);
  destroy(&o);
  if (out) *out = st;
  if (numerical) return selm_fail(SELM_ENUMERIC, "%s", failure);
  return rc ? rc : rc_close;
}
