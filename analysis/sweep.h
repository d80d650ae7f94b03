/* Sweeps: one scene run at every value of one of its parameters (selm sweep).
 *
 * The scene's sweep section names a scalar of the scene by its dotted path and the
 * values it takes (core/scene.h). Point i is the scene text with that scalar
 * replaced (selm_scene_sweep_point), run to DIR/point_<i>.h5 with its checkpoint
 * beside it (DIR/point_<i>.h5.ckpt). Every point is parsed and built before the first
 * one runs, so a value the scene cannot take is rejected before any work.
 *
 * Re-running a sweep completes only what is missing: a point whose output exists
 * with status "completed" (or "failed") and the same scene text is kept as it is; an
 * interrupted point (status "interrupted", or the .part a kill leaves) continues from
 * its checkpoint, else starts again; a point output written by a different scene is
 * an error unless forced. A signal stops the sweep after checkpointing the running
 * point. At the end the summary, DIR/summary.h5 and DIR/summary.csv, holds one row
 * per point: the parameter and the fits of output_fit.h (oscillatory: G', G'' of the
 * polymer and of the solvent; steady: eta_p, Psi_1, M_xz, tr M, each with its
 * standard error). */
#ifndef SELM_SWEEP_H
#define SELM_SWEEP_H

#include <signal.h>
#include <stdbool.h>

#include "scene.h"

typedef struct {
  const char *directory; /* NULL: the scene's sweep.directory, else <scene stem>_sweep */
  bool force;            /* run every point afresh */
  bool quiet;            /* no messages per point */
  bool progress;         /* each run's progress line */
  volatile sig_atomic_t *stop; /* set by a signal handler to stop (may be NULL) */
} selm_sweep_options;

typedef struct {
  int points;
  int kept;    /* completed by an earlier run of the sweep */
  int resumed; /* continued from a checkpoint */
  int ran;     /* run from the start */
  int failed;  /* points whose output is failed, in this run or kept (the sweep goes
                * on past them, and then returns SELM_ENUMERIC) */
} selm_sweep_stats;

/* Parse and build every point as selm_sweep_run does first, run nothing (selm check
 * of a sweep scene). */
int selm_sweep_check(const selm_scene *base);

/* Run the sweep; SELM_EINTR when stopped by a signal (the summary then lists what is
 * done), SELM_EINVAL for an invalid point, SELM_ENUMERIC when every point was run or
 * kept but some failed (the summary is written). stats may be NULL. */
int selm_sweep_run(const selm_scene *base, const selm_sweep_options *opt,
                   selm_sweep_stats *stats);

#endif
