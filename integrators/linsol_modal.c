#include "linsol_modal.h"

#include <stdlib.h>

typedef struct {
  selm_system *sys;
  selm_linsol_query query;
  void *mem;
  int last_flag;
} modal_content;

#define CONTENT(S) ((modal_content *)(S)->content)

static SUNLinearSolver_Type modal_type(SUNLinearSolver S) {
  return SUNLINEARSOLVER_MATRIX_EMBEDDED;
}

static SUNLinearSolver_ID modal_id(SUNLinearSolver S) {
  return SUNLINEARSOLVER_CUSTOM;
}

static int modal_initialize(SUNLinearSolver S) {
  return CONTENT(S)->query ? SUNLS_SUCCESS : SUNLS_MEM_NULL;
}

static int modal_setup(SUNLinearSolver S, SUNMatrix A) {
  return SUNLS_SUCCESS; /* nothing to factor: the solve reads gamma itself */
}

static int modal_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b,
                       double tol) {
  modal_content *c = CONTENT(S);
  double t, gamma;
  if (c->query(c->mem, &t, &gamma)) return c->last_flag = SUNLS_MEM_FAIL;
  selm_system_solve(c->sys, t, gamma, b, NULL, x);
  return c->last_flag = SUNLS_SUCCESS;
}

static sunindextype modal_last_flag(SUNLinearSolver S) {
  return CONTENT(S)->last_flag;
}

static int modal_free(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  free(S->content);
  S->content = NULL;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

SUNLinearSolver selm_linsol_modal(SUNContext ctx, selm_system *sys) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return NULL;
  modal_content *c = calloc(1, sizeof *c);
  if (!c) {
    SUNLinSolFreeEmpty(S);
    return NULL;
  }
  c->sys = sys;
  S->content = c;
  S->ops->gettype = modal_type;
  S->ops->getid = modal_id;
  S->ops->initialize = modal_initialize;
  S->ops->setup = modal_setup;
  S->ops->solve = modal_solve;
  S->ops->lastflag = modal_last_flag;
  S->ops->free = modal_free;
  return S;
}

void selm_linsol_modal_attach(SUNLinearSolver ls, selm_linsol_query query, void *mem) {
  CONTENT(ls)->query = query;
  CONTENT(ls)->mem = mem;
}
