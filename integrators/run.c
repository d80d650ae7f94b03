#include "run.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "progress.h"
#include "record.h"
#include "sim.h"

static void collect(const selm_sim *sim, const selm_record *rec, selm_run_stats *st) {
  selm_stepper_stats_get(sim->stepper, &st->integrator);
  st->steps = sim->step;
  st->remaps = sim->remaps;
  st->removed_energy_max = sim->removed_energy_max;
  st->rhs_explicit = sim->sys.n_explicit;
  st->rhs_implicit = sim->sys.n_implicit;
  st->linear_solves = sim->sys.n_solves;
  st->ffts_output = rec->ffts;
  st->ffts_step = sim->fft.count - rec->ffts;
  st->t_final = sim->t;
  snprintf(st->method, sizeof st->method, "%s", sim->stepper->method);
}

/* An output cadence: times t0 + k every, k = 1, 2, ... (computed, not accumulated,
 * so they do not drift); fixed-step runs count steps instead. */
typedef struct {
  double t0, every;
  long k;
} cadence;

static double cadence_next(const cadence *c) {
  return c->every > 0 ? c->t0 + (double)c->k * c->every : INFINITY;
}

/* Is step n at time t an output of c? Advances c if so. */
static bool due(const selm_scene *sc, long n, double t, cadence *c) {
  if (c->every <= 0) return false;
  const double h = sc->integrator.step;
  const bool hit = h > 0 ? n % lround(c->every / h) == 0
                         : t >= cadence_next(c) - 1e-12 * fabs(cadence_next(c));
  if (hit) c->k++;
  return hit;
}

int selm_run(const selm_scene *sc, const selm_run_options *opt, selm_run_stats *out) {
  const char *path = opt->output ? opt->output : sc->output.file;
  int rc = selm_h5_check_writable(path, opt->force);
  if (rc) return rc;
  const double t0 = 0.0, t_end = sc->duration;
  const bool fixed = sc->integrator.step > 0;
  selm_sim sim;
  if ((rc = selm_sim_create(sc, t0, &sim))) return rc;
  selm_record rec;
  if ((rc = selm_record_open(&rec, path, opt->force, sc, &sim.fluid,
                             sim.stepper->method))) {
    selm_sim_free(&sim);
    return rc;
  }
  const double wall0 = selm_wall_seconds();
  selm_progress prog;
  selm_progress_start(&prog, opt->progress, t0, t_end, 0, sc->units.time);

  cadence rows = {t0, sc->output.every, 1}, snaps = {t0, sc->output.snapshot_every, 1};
  long snap_step = -1;
  bool numerical = false;
  rc = selm_record_row(&rec, &sim.fluid, &sim.fft, 0, t0, selm_sim_fluid_state(&sim));
  if (!rc && sc->output.snapshot_every > 0) {
    rc = selm_record_snapshot(&rec, &sim.fluid, &sim.fft, 0, t0,
                              selm_sim_fluid_state(&sim));
    snap_step = 0;
  }
  while (!rc && (fixed ? sim.step < sc->steps : sim.t < t_end)) {
    const double tstop =
        fixed ? t_end : fmin(t_end, fmin(cadence_next(&rows), cadence_next(&snaps)));
    if ((rc = selm_sim_step(&sim, tstop))) {
      numerical = rc == SELM_ENUMERIC || rc == SELM_ESOLVER;
      break;
    }
    double complex *w = selm_sim_fluid_state(&sim);
    if (due(sc, sim.step, sim.t, &rows))
      rc = selm_record_row(&rec, &sim.fluid, &sim.fft, sim.step, sim.t, w);
    if (!rc && due(sc, sim.step, sim.t, &snaps)) {
      rc = selm_record_snapshot(&rec, &sim.fluid, &sim.fft, sim.step, sim.t, w);
      snap_step = sim.step;
    }
    selm_progress_update(&prog, sim.step, sim.t);
  }
  selm_progress_finish(&prog);

  char status[2100] = "completed";
  if (numerical) {
    /* Keep the last good state; the failure message is the run's status. */
    snprintf(status, sizeof status, "failed: %s", selm_last_error());
    rc = selm_record_snapshot(&rec, &sim.fluid, &sim.fft, sim.step, sim.t,
                              selm_sim_fluid_state(&sim));
  } else if (!rc && snap_step != sim.step) {
    rc = selm_record_snapshot(&rec, &sim.fluid, &sim.fft, sim.step, sim.t,
                              selm_sim_fluid_state(&sim));
  }
  selm_run_stats st = {0};
  collect(&sim, &rec, &st);
  st.wall_seconds = selm_wall_seconds() - wall0;
  const int rc_close = selm_record_close(&rec, &st, status, numerical || !rc);
  selm_sim_free(&sim);
  if (out) *out = st;
  if (numerical) return selm_fail(SELM_ENUMERIC, "%s", status + strlen("failed: "));
  return rc ? rc : rc_close;
}
