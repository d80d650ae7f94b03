/* A SUNNonlinearSolver for stage equations whose implicit part is linear and solved
 * exactly per Fourier mode (DESIGN.md §3, §4): ARKStep's stage equation
 *   G(z) = z - gamma f_I(z_pred + z) - s = 0,  f_I = J y (the sheared viscous term),
 * has the solution z = z0 - (I - gamma J)^{-1} G(z0) from any z0, so the solver forms
 * the residual once (ARKODE's own system function) and applies the modal inverse
 * fused with the update, with no convergence test and no linear-solver wrapper.
 * Newton with the modal SUNLinearSolver computes the same stage; this one does it
 * with about ten passes over the state fewer per implicit stage (a scaling, the
 * linear solver interface's right-hand-side norm and copy, the update and the
 * convergence norm).
 *
 * It asks the integrator for gamma and the stage time through the same query as the
 * modal linear solver. ARKODE's counters then read: one nonlinear iteration and one
 * (modal) solve per implicit stage. */
#ifndef SELM_NLS_LINEAR_H
#define SELM_NLS_LINEAR_H

#include <sundials/sundials_nonlinearsolver.h>

#include "linsol_modal.h"
#include "system.h"

SUNNonlinearSolver selm_nls_linear(SUNContext ctx, selm_system *sys,
                                   selm_linsol_query query, void *integrator_mem);

#endif
