/* A matrix-embedded SUNLinearSolver that solves (I - gamma J_I) x = b exactly, one
 * Fourier mode at a time (DESIGN.md §3: the sheared Laplacian is a scalar per mode,
 * so the solve is a division and needs no FFT).
 *
 * The solver owns no matrix: on every solve it asks its integrator for the current
 * gamma and stage time through the attached query (ARKStepGetCurrentGamma/Time,
 * CVodeGetCurrentGamma/Time), since neither ARKODE nor CVODE rescale the result of a
 * matrix-embedded solve. */
#ifndef SELM_LINSOL_MODAL_H
#define SELM_LINSOL_MODAL_H

#include <sundials/sundials_linearsolver.h>

#include "system.h"

/* Reports the gamma and time of the system the integrator is solving now. */
typedef int (*selm_linsol_query)(void *integrator_mem, double *t, double *gamma);

SUNLinearSolver selm_linsol_modal(SUNContext ctx, selm_system *sys);

/* Attach the integrator whose gamma and time the solver reads. */
void selm_linsol_modal_attach(SUNLinearSolver ls, selm_linsol_query query, void *mem);

#endif
