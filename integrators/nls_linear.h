/* A SUNNonlinearSolver for stage equations whose implicit part is linear and solved
 * exactly per Fourier mode (DESIGN.md §3, §4): ARKStep's stage equation
 *   G(z) = z - gamma f_I(z_pred + z) - s = 0,  f_I = J y (the sheared viscous term),
 * has the root z = (I - gamma J)^{-1} (s + gamma J z_pred), which the solver forms
 * from ARKStep's stage data (ARKStepGetNonlinearSystemData: s, gamma, the stage time)
 * in one pass over the state, with no residual, no convergence test and no
 * linear-solver wrapper. f_I at the stage then follows from the root (ARKStep's
 * deduced implicit RHS), so an implicit stage evaluates f_I not at all. Newton with
 * the modal SUNLinearSolver (stage_solver: newton) computes the same stage with about
 * twenty passes over the state more per implicit stage (the residual's f_I and sums,
 * a scaling, the linear solver interface's right-hand-side norm and copy, the update
 * and the convergence norm).
 *
 * ARKODE's counters then read: one nonlinear iteration and one (modal) solve per
 * implicit stage, and no f_I evaluations of its own for the stages. */
#ifndef SELM_NLS_LINEAR_H
#define SELM_NLS_LINEAR_H

#include <sundials/sundials_nonlinearsolver.h>

#include "system.h"

SUNNonlinearSolver selm_nls_linear(SUNContext ctx, selm_system *sys, void *arkstep_mem);

#endif
