#include "system.h"

#include "nvector_selm.h"

#include "error.h"
#include "splitting.h"

int selm_state_create(SUNContext ctx, const selm_system *sys, N_Vector *y) {
  N_Vector parts[1];
  parts[0] = selm_nvector_new((sunindextype)selm_fluid_state_length(sys->fluid), ctx);
  if (!parts[0]) return selm_fail(SELM_ENOMEM, "state: cannot allocate the fluid vector");
  *y = N_VNew_ManyVector(1, parts, ctx);
  if (!*y) {
    N_VDestroy(parts[0]);
    return selm_fail(SELM_ENOMEM, "state: cannot create the ManyVector");
  }
  N_VConst(0.0, *y);
  return SELM_OK;
}

void selm_state_destroy(N_Vector y) {
  if (!y) return;
  const sunindextype n = N_VGetNumSubvectors_ManyVector(y);
  N_Vector parts[2];
  for (sunindextype i = 0; i < n && i < 2; i++)
    parts[i] = N_VGetSubvector_ManyVector(y, i);
  N_VDestroy(y);
  for (sunindextype i = 0; i < n && i < 2; i++) N_VDestroy(parts[i]);
}

double complex *selm_state_fluid(N_Vector y) {
  return (double complex *)N_VGetSubvectorArrayPointer_ManyVector(y, 0);
}

int selm_system_rhs_explicit(double t, N_Vector y, N_Vector ydot, void *user) {
  selm_system *sys = user;
  selm_fluid_rhs_explicit(sys->fluid, t, selm_state_fluid(y), selm_state_fluid(ydot));
  sys->n_explicit++;
  return 0;
}

int selm_system_rhs_implicit(double t, N_Vector y, N_Vector ydot, void *user) {
  selm_system *sys = user;
  selm_fluid_rhs_implicit(sys->fluid, t, selm_state_fluid(y), 0.0,
                          selm_state_fluid(ydot));
  sys->n_implicit++;
  return 0;
}

int selm_system_rhs_full(double t, N_Vector y, N_Vector ydot, void *user) {
  selm_system *sys = user;
  double complex *w = selm_state_fluid(y), *out = selm_state_fluid(ydot);
  selm_fluid_rhs_explicit(sys->fluid, t, w, out);
  selm_fluid_rhs_implicit(sys->fluid, t, w, 1.0, out);
  sys->n_explicit++;
  sys->n_implicit++;
  return 0;
}

void selm_system_solve(selm_system *sys, double t, double gamma, N_Vector b, N_Vector x) {
  selm_fluid_solve(sys->fluid, t, gamma, selm_state_fluid(b), selm_state_fluid(x));
  sys->n_solves++;
}

void selm_system_project(selm_system *sys, double t, N_Vector y) {
  selm_fluid_project(sys->fluid, selm_fluid_strain(sys->fluid, t), selm_state_fluid(y));
}

void selm_system_after_step(selm_system *sys, double t, N_Vector y) {
  selm_system_project(sys, t, y);
  if (sys->noise)
    selm_splitting_after_step(sys->noise, sys->fluid, t, selm_state_fluid(y));
}
