#include "nls_linear.h"

#include <stdlib.h>

typedef struct {
  selm_system *sys;
  selm_linsol_query query;
  void *mem;
  SUNNonlinSolSysFn residual;
  N_Vector r; /* the residual G(z0) */
  long iters; /* of the last solve (ARKODE adds them up) */
} nls_content;

#define CONTENT(S) ((nls_content *)(S)->content)

static SUNNonlinearSolver_Type nls_type(SUNNonlinearSolver S) {
  return SUNNONLINEARSOLVER_ROOTFIND;
}

static int nls_initialize(SUNNonlinearSolver S) {
  const nls_content *c = CONTENT(S);
  return c->residual && c->query ? SUN_NLS_SUCCESS : SUN_NLS_MEM_NULL;
}

/* z -= (I - gamma J)^{-1} G(z): exact for the linear stage equation. */
static int nls_solve(SUNNonlinearSolver S, N_Vector zpred, N_Vector z, N_Vector w,
                     double tol, booleantype setup, void *mem) {
  nls_content *c = CONTENT(S);
  c->iters = 0;
  if (!c->r && !(c->r = N_VClone(z))) return SUN_NLS_MEM_FAIL;
  const int rc = c->residual(z, c->r, mem);
  if (rc) return rc; /* > 0: recoverable (the integrator retries) */
  double t, gamma;
  if (c->query(c->mem, &t, &gamma)) return SUN_NLS_EXT_FAIL;
  selm_system_solve(c->sys, t, gamma, -1.0, c->r, 1.0, z);
  c->iters = 1;
  return SUN_NLS_SUCCESS;
}

static int nls_free(SUNNonlinearSolver S) {
  if (!S) return SUN_NLS_SUCCESS;
  if (S->content) N_VDestroy(CONTENT(S)->r);
  free(S->content);
  S->content = NULL;
  SUNNonlinSolFreeEmpty(S);
  return SUN_NLS_SUCCESS;
}

static int nls_set_residual(SUNNonlinearSolver S, SUNNonlinSolSysFn fn) {
  CONTENT(S)->residual = fn;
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

SUNNonlinearSolver selm_nls_linear(SUNContext ctx, selm_system *sys,
                                   selm_linsol_query query, void *integrator_mem) {
  SUNNonlinearSolver S = SUNNonlinSolNewEmpty(ctx);
  if (!S) return NULL;
  nls_content *c = calloc(1, sizeof *c);
  if (!c) {
    SUNNonlinSolFreeEmpty(S);
    return NULL;
  }
  c->sys = sys;
  c->query = query;
  c->mem = integrator_mem;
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
