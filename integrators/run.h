/* Running a scene: build what it names, integrate, record (DESIGN.md §10).
 *
 * selm_run() builds everything the scene needs (and nothing else) and checks it
 * before the output file is created, so a scene that cannot run leaves no file. The
 * loop takes one integrator step at a time, checks the state, remaps when the strain
 * leaves [-1/2, 1/2], and records at the output cadence. A numerical failure stops
 * the run with a diagnostic naming the time, step and quantity; the output then ends
 * with the last good state and says the run failed. */
#ifndef SELM_RUN_H
#define SELM_RUN_H

#include <signal.h>
#include <stdbool.h>

#include "scene.h"
#include "sim.h"
#include "stepper.h"

typedef struct {
  const char *output; /* overrides the scene's output.file if not NULL */
  bool force;         /* overwrite an existing output file */
  bool progress;      /* progress line on stderr */
  bool print_stats;   /* integrator statistics on stderr at the end */
  const char *resume; /* continue from this checkpoint */
  /* Set (by a signal handler) to ask the run to stop: it finishes the current step,
   * writes a checkpoint, closes the output (status "interrupted") and returns
   * SELM_EINTR. May be NULL. */
  volatile sig_atomic_t *stop;
} selm_run_options;

typedef struct {
  long steps, remaps;
  selm_stepper_stats integrator;
  long rhs_explicit, rhs_implicit, linear_solves; /* counted by the system */
  long mobility_solves;        /* overdamped: applications of (-mu P L)^-1 */
  long ffts_step, ffts_output; /* component FFTs */
  double removed_energy_max;   /* by a remap's re-projection */
  double removed_energy_mean;  /* over the remaps */
  long variates;               /* normal variates drawn */
  long checkpoints;            /* checkpoint files written */
  long step0;                  /* the step the run started from */
  long particles, bond_breaks, fene_retries; /* structures */
  double bond_reach; /* largest bond reach over the rows (selm_structures_bond_reach) */
  double bond_near_fraction; /* of the bond samples of the rows, those beyond 0.9 */
  double wall_seconds;
  char method[96];
} selm_run_stats;

/* Check the files a run of the scene would write (output, the default or the scene's
 * output.file; its checkpoint) before any work: each is a regular file or does not
 * exist yet, in a writable directory; none is another of them or a file the run reads
 * (the scene, its structure files, its initial snapshot, the checkpoint resumed,
 * which may only be its own checkpoint); and, unless force or append (a resumed
 * run continuing its output), none exists yet — an output, the .part of a killed run,
 * or a checkpoint other than the one resumed. SELM_EINVAL with a message naming the
 * file and why (with the scene's file, line and key where the scene named it). */
int selm_run_check_files(const selm_scene *scene, const char *output, bool force,
                         const char *resume, bool append);

/* The same for selm check: the files the scene names (output.file, checkpoint.file)
 * must be writable, and no output may be another file of the run; nothing about
 * existing outputs or the default output's directory; nothing for a sweep. */
int selm_run_check_scene_files(const selm_scene *scene);

/* The warning for bonds that came near half the box (near_fraction of the bond samples
 * of the rows within 10% of it, the largest reach `reach` in half boxes) into buf, or
 * "" and false when there were none: such a bond may be taken by its other image, which
 * falsifies its force and the stress. One text for selm run, sweep and rheology. */
bool selm_run_bond_warning(double near_fraction, double reach, char *buf, size_t size);

/* The same warning for the bonds of sim's current state (selm check: a structure that
 * does not fit the box is flagged before a run). */
bool selm_run_bond_warning_now(selm_sim *sim, char *buf, size_t size);

/* Run the scene. stats may be NULL. Returns SELM_OK, SELM_EINVAL for a scene that
 * cannot be built (nothing written), SELM_ENUMERIC for a numerical failure (output
 * kept, marked failed), or another code. */
int selm_run(const selm_scene *scene, const selm_run_options *opt, selm_run_stats *stats);

#endif
