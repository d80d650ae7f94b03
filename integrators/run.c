#include "run.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "progress.h"
#include "checkpoint.h"
#include "record.h"
#include "sim.h"

static void collect(const selm_sim *sim, const selm_record *rec, selm_run_stats *st) {
  if (sim->stepper)
    selm_stepper_stats_get(sim->stepper, &st->integrator);
  else /* the overdamped regime: fixed steps of our own */
    st->integrator.steps = st->integrator.attempts = sim->step;
  /* a fixed step's size, also where the last step was split at a remap */
  if (sim->scene->integrator.step > 0)
    st->integrator.last_step = sim->scene->integrator.step;
  st->steps = sim->step;
  st->remaps = sim->remaps;
  st->removed_energy_max = sim->removed_energy_max;
  st->removed_energy_mean = sim->remaps ? sim->removed_energy_sum / sim->remaps : 0.0;
  const long *variates = selm_sim_variates((selm_sim *)sim);
  st->variates = variates ? *variates : 0;
  st->particles = (long)sim->structures.np;
  st->bond_breaks = sim->breaks_total;
  st->fene_retries = sim->fene_retries;
  st->bond_reach = rec->bonds.reach;
  st->bond_near_fraction =
      rec->bonds.seen ? (double)rec->bonds.near / (double)rec->bonds.seen : 0.0;
  st->rhs_explicit = sim->sys.n_explicit;
  st->rhs_implicit = sim->sys.n_implicit;
  st->linear_solves = sim->sys.n_solves;
  st->mobility_solves = sim->overdamped ? sim->od.applications : 0;
  st->ffts_output = rec->ffts;
  st->ffts_step = sim->fft.count - rec->ffts;
  snprintf(st->method, sizeof st->method, "%s", selm_sim_method(sim));
}

/* An output cadence: times t0 + k every, k = 1, 2, ... (computed, not accumulated,
 * so they do not drift); fixed-step runs count steps instead. */
typedef struct {
  double t0, every;
  long k;    /* index of the next output */
  long last; /* step of the last output (-1: none) */
} cadence;

/* The cadence of a run that starts (or resumes) at time t. */
static cadence cadence_from(double t0, double every, double t) {
  cadence c = {t0, every, 1, -1};
  if (every > 0) c.k = (long)floor((t - t0) / every * (1 + 1e-12)) + 1;
  return c;
}

static double cadence_next(const cadence *c) {
  return c->every > 0 ? c->t0 + (double)c->k * c->every : INFINITY;
}

/* Does step n at time t fall on a cadence of period every (from t = 0)? */
static bool on_cadence(const selm_scene *sc, long n, double t, double every) {
  if (every <= 0) return false;
  const double h = sc->integrator.step;
  if (h > 0) return n % lround(every / h) == 0;
  const double k = round(t / every);
  return fabs(t - k * every) <= 1e-12 * fmax(fabs(t), every);
}

/* Is step n at time t an output of c? Advances c if so. */
static bool due(const selm_scene *sc, long n, double t, cadence *c) {
  if (c->every <= 0) return false;
  const double h = sc->integrator.step;
  const bool hit = h > 0 ? n % lround(c->every / h) == 0
                         : t >= cadence_next(c) - 1e-12 * fabs(cadence_next(c));
  if (hit) {
    c->k++;
    c->last = n;
  }
  return hit;
}

/* A checkpoint, with the bond breaks so far written to the output first: a run
 * resumed from it keeps the output's events up to its step. */
static int checkpoint(selm_record *rec, selm_sim *sim, const char *path, long *count) {
  /* the run goes on from here as its continuation will (an adaptive one restarts) */
  SELM_TRY(selm_sim_settle(sim));
  SELM_TRY(selm_record_events(rec, sim));
  /* the rows before this step: a run resumed here writes the row at this step again */
  sim->bond_tally = rec->last_row_step == sim->step ? rec->bonds_before : rec->bonds;
  /* what an output continued from it must reach: every row before its step (a row at
   * its step is written again by the continuation) */
  sim->output_row_step =
      rec->last_row_step == sim->step ? rec->row_before_step : rec->last_row_step;
  SELM_TRY(selm_checkpoint_write(sim, path));
  ++*count;
  return SELM_OK;
}

/* The bond warning; samples says what near_fraction is a fraction of. */
static bool bond_warning(const char *samples, double near_fraction, double reach,
                         char *buf, size_t size) {
  if (!(near_fraction > 0)) {
    if (size) buf[0] = 0;
    return false;
  }
  snprintf(buf, size,
           "%.3g%% of %s within 10%% of half the box or beyond (largest reach %.3g half "
           "boxes): such a structure meets its own periodic images, a finite-size effect "
           "on its motion and stress, and one bonded across the box's faces is taken by "
           "another image past half the box (enlarge the box; docs/structures.md)",
           100 * near_fraction, samples, reach);
  return true;
}

bool selm_run_bond_warning(double near_fraction, double reach, char *buf, size_t size) {
  return bond_warning("the bond samples (bonds x rows) came", near_fraction, reach, buf,
                      size);
}

bool selm_run_bond_warning_now(selm_sim *sim, char *buf, size_t size) {
  long near = 0, seen = 0;
  const double reach =
      sim->have_structures
          ? selm_structures_bond_reach(
                &sim->structures, &sim->fluid.lat, selm_fluid_strain(&sim->fluid, sim->t),
                selm_sim_positions(sim), SELM_BOND_REACH_NEAR, &near, &seen)
          : 0;
  return bond_warning("the bonds reach", seen ? (double)near / (double)seen : 0, reach,
                      buf, size);
}

int selm_run(const selm_scene *sc, const selm_run_options *opt, selm_run_stats *out) {
  const char *path = opt->output ? opt->output : sc->output.file;
  /* A resumed run continues the earlier output (PATH, or PATH.part after a kill)
   * unless --force asks for a fresh file. */
  char part[4096];
  snprintf(part, sizeof part, "%s.part", path);
  const bool append =
      opt->resume && !opt->force && (access(path, F_OK) == 0 || access(part, F_OK) == 0);
  int rc = selm_run_check_files(sc, opt->output, opt->force, opt->resume, append);
  if (!rc && append) rc = selm_record_check_continuation(path, opt->resume);
  if (rc) return rc;
  const double t0 = 0.0, t_end = sc->duration;
  const bool fixed = sc->integrator.step > 0;
  selm_sim sim;
  if (opt->resume && (rc = selm_checkpoint_import_plans(opt->resume))) return rc;
  if ((rc = selm_sim_create(sc, t0, &sim))) return rc;
  if (opt->resume && (rc = selm_checkpoint_read(&sim, opt->resume))) {
    selm_sim_free(&sim);
    return rc;
  }
  char stiff[512]; /* shown also with -q, as the bond warning */
  if (selm_sim_stiffness_warning(&sim, stiff, sizeof stiff))
    fprintf(stderr, "selm: warning: %s\n", stiff);
  char ckpt[4096];
  snprintf(ckpt, sizeof ckpt, "%s", sc->checkpoint.file ? sc->checkpoint.file : "");
  if (!ckpt[0]) snprintf(ckpt, sizeof ckpt, "%s.ckpt", path);
  selm_record rec;
  if ((rc = selm_record_open(&rec, path, opt->force, append, &sim))) {
    selm_sim_free(&sim);
    return rc;
  }
  const double wall0 = selm_wall_seconds(), t_start = sim.t;
  const long step0 = sim.step;
  selm_progress prog;
  selm_progress_start(&prog, opt->progress, t_start, t_end, step0, sc->units.time);

  cadence rows = cadence_from(t0, sc->output.every, t_start);
  cadence snaps = cadence_from(t0, sc->output.snapshot_every, t_start);
  cadence ckpts = cadence_from(t0, sc->checkpoint.every, t_start);
  long snap_step = -1, checkpoints = 0;
  bool numerical = false;
  /* The starting state is recorded, except when continuing an earlier output off
   * its cadence: then the file reads as if the run had never stopped. */
  if (!append || on_cadence(sc, sim.step, sim.t, sc->output.every))
    rc = selm_record_row(&rec, &sim);
  if (!rc && sc->output.snapshot_every > 0 &&
      (!append || on_cadence(sc, sim.step, sim.t, sc->output.snapshot_every))) {
    rc = selm_record_snapshot(&rec, &sim);
    snap_step = sim.step;
  }
  bool interrupted = false;
  /* A signal stops the run at the next settled step boundary (selm_sim_settled), so
   * that the checkpoint's continuation is the run that would have gone on: an
   * adaptive run takes at most SELM_SETTLE_AFTER more steps to reach one (if it ends
   * meanwhile, it completes). */
  while (!rc && (fixed ? sim.step < sc->steps : sim.t < t_end)) {
    if (opt->stop && *opt->stop && selm_sim_settled(&sim)) {
      interrupted = true;
      break;
    }
    const double tstop =
        fixed ? t_end
              : fmin(t_end, fmin(cadence_next(&rows),
                                 fmin(cadence_next(&snaps), cadence_next(&ckpts))));
    if ((rc = selm_sim_step(&sim, tstop))) {
      numerical = rc == SELM_ENUMERIC || rc == SELM_ESOLVER;
      break;
    }
    if (due(sc, sim.step, sim.t, &rows)) rc = selm_record_row(&rec, &sim);
    if (!rc && due(sc, sim.step, sim.t, &snaps)) {
      rc = selm_record_snapshot(&rec, &sim);
      snap_step = sim.step;
    }
    if (!rc && due(sc, sim.step, sim.t, &ckpts))
      rc = checkpoint(&rec, &sim, ckpt, &checkpoints);
    selm_progress_update(&prog, sim.step, sim.t);
  }
  selm_progress_finish(&prog);

  char status[SELM_STATUS_LEN] = "completed";
  if (interrupted && !rc) {
    /* Stopped by a signal: the state goes to a checkpoint, and the output says so. */
    rc = checkpoint(&rec, &sim, ckpt, &checkpoints);
    snprintf(status, sizeof status,
             "interrupted at step %ld, t = %.9g; continue with --resume %s", sim.step,
             sim.t, ckpt);
    if (!rc && snap_step != sim.step) rc = selm_record_snapshot(&rec, &sim);
  } else if (numerical) {
    /* Keep the last good state; the failure message is the run's status. */
    snprintf(status, sizeof status, "failed: %s", selm_last_error());
    rc = selm_record_snapshot(&rec, &sim);
  } else if (!rc && snap_step != sim.step) {
    rc = selm_record_snapshot(&rec, &sim);
  }
  /* A finished run that checkpoints leaves its final state to be continued. */
  if (!rc && !numerical && !interrupted && sc->checkpoint.every > 0 &&
      ckpts.last != sim.step)
    rc = checkpoint(&rec, &sim, ckpt, &checkpoints);
  /* The last state (the last good one after a failure) ends the time series, off
   * the cadence if need be, so its positions and bond breaks are not lost (a resumed
   * run drops rows from its checkpoint's step on, so this stays bit-identical). */
  if ((!rc || numerical) && rec.last_row_step != sim.step) {
    const int rc_row = selm_record_row(&rec, &sim);
    if (!rc) rc = rc_row;
  }
  selm_run_stats st = {0};
  collect(&sim, &rec, &st);
  st.checkpoints = checkpoints;
  st.step0 = step0;
  st.wall_seconds = selm_wall_seconds() - wall0;
  /* Any other failure (a checkpoint or a row that could not be written) keeps the rows
   * written so far, with the error as the status: not "failed", which a numerical
   * failure is and would be again (selm sweep keeps such a point; this one it runs
   * on). */
  if (rc && !numerical) snprintf(status, sizeof status, "error: %s", selm_last_error());
  const int rc_close = selm_record_close(&rec, &st, status, true);
  selm_sim_free(&sim);
  if (out) *out = st;
  if (numerical) return selm_fail(SELM_ENUMERIC, "%s", status + strlen("failed: "));
  if (interrupted && !rc && !rc_close) return selm_fail(SELM_EINTR, "%s", status);
  return rc ? rc : rc_close;
}
