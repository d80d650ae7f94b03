#include "nls_linear.h"

#include <arkode/arkode_arkstep.h>
#include <stdlib.h>

typedef struct {
  selm_system *sys;
  void *mem;  /* the ARKStep memory */
  long iters; /* of the last solve (ARKODE adds them up) */
} nls_content;

#define CONTENT(S) ((nls_content *)(S)->content)

static SUNNonlinearSolver_Type nls_type(SUNNonlinearSolver S) {
  return SUNNONLINEARSOLVER_ROOTFIND;
}

static int nls_initialize(SUNNonlinearSolver S) {
  return CONTENT(S)->mem ? SUN_NLS_SUCCESS : SUN_NLS_MEM_NULL;
}

/* The stage's correction z = (I - gamma J)^{-1} (s + gamma J z_pred) from ARKStep's
 * stage data, in one pass (the stage equation with ARKStep's identity mass matrix: selm
 * sets none). Of the data only s, gamma and the stage time are used. */
static int nls_solve(SUNNonlinearSolver S, N_Vector zpred, N_Vector z, N_Vector w,
                     double tol, booleantype setup, void *mem) {
  nls_content *c = CONTENT(S);
  c->iters = 0;
  double t, gamma;
  N_Vector pred, zcur, fi, sdata;
  void *user;
  if (ARKStepGetNonlinearSystemData(c->mem, &t, &pred, &zcur, &fi, &gamma, &sdata, &user))
    return SUN_NLS_EXT_FAIL;
  selm_system_solve(c->sys, t, gamma, sdata, zpred, z);
  c->iters = 1;
  return SUN_NLS_SUCCESS;
}

static int nls_free(SUNNonlinearSolver S) {
  if (!S) return SUN_NLS_SUCCESS;
  free(S->content);
  S->content = NULL;
  SUNNonlinSolFreeEmpty(S);
  return SUN_NLS_SUCCESS;
}

/* ARKODE's system function G is not needed: the stage data give the root directly. */
static int nls_set_residual(SUNNonlinearSolver S, SUNNonlinSolSysFn fn) {
  return SUN_NLS_SUCCESS;
}

/* A convergence test and an iteration limit do not apply: one update is exact. */
static int nls_set_test(SUNNonlinearSolver S, SUNNonlinSolConvTestFn fn, void *data) {
  return SUN_NLS_SUCCESS;
}

static int nls_set_max_iters(SUNNonlinearSolver S, int maxiters) {
  return maxiters >= 1 ? SUN_NLS_SUCCESS : SUN_NLS_ILL_INPUT;
}

static int nls_num_iters(SUNNonlinearSolver S, long *n) {
  *n = CONTENT(S)->iters;
  return SUN_NLS_SUCCESS;
}

static int nls_cur_iter(SUNNonlinearSolver S, int *i) {
  *i = 0;
  return SUN_NLS_SUCCESS;
}

static int nls_conv_fails(SUNNonlinearSolver S, long *n) {
  *n = 0;
  return SUN_NLS_SUCCESS;
}

SUNNonlinearSolver selm_nls_linear(SUNContext ctx, selm_system *sys, void *arkstep_mem) {
  SUNNonlinearSolver S = SUNNonlinSolNewEmpty(ctx);
  if (!S) return NULL;
  nls_content *c = calloc(1, sizeof *c);
  if (!c) {
    SUNNonlinSolFreeEmpty(S);
    return NULL;
  }
  c->sys = sys;
  c->mem = arkstep_mem;
  S->content = c;
  S->ops->gettype = nls_type;
  S->ops->initialize = nls_initialize;
  S->ops->solve = nls_solve;
  S->ops->free = nls_free;
  S->ops->setsysfn = nls_set_residual;
  S->ops->setctestfn = nls_set_test;
  S->ops->setmaxiters = nls_set_max_iters;
  S->ops->getnumiters = nls_num_iters;
  S->ops->getcuriter = nls_cur_iter;
  S->ops->getnumconvfails = nls_conv_fails;
  return S;
}
