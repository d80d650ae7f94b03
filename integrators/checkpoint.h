/* Checkpoints: everything needed to continue a run bit for bit (DESIGN.md §5).
 *
 * The integrator's state, the thermal part of the exp scheme, the time, the step
 * count, the remap branch and the counters, in one HDF5 file written atomically
 * (a temporary name, then rename). Variates are keyed by the step count, so a run
 * resumed at step n draws exactly the numbers the uninterrupted run drew. */
#ifndef SELM_CHECKPOINT_H
#define SELM_CHECKPOINT_H

#include "sim.h"

int selm_checkpoint_write(const selm_sim *sim, const char *path);

/* Before the simulation of a resumed run is built: FFTW's wisdom from the checkpoint
 * (/checkpoint/fftw_wisdom), so the resumed run's plans are those of the run that
 * wrote it, whatever the planner's timings now (core/fft.h). A checkpoint without it
 * (a run without FFTs, or an older selm) imports nothing. */
int selm_checkpoint_import_plans(const char *path);

/* Load a checkpoint into a simulation freshly built from the same scene; checks that
 * the checkpoint belongs to a compatible scene (lattice, fluid, shear, step, noise). */
int selm_checkpoint_read(selm_sim *sim, const char *path);

#endif
