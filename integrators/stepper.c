#include "stepper.h"

int selm_stepper_create(const selm_scene *sc, selm_system *sys, SUNContext ctx, double t0,
                        N_Vector y0, selm_stepper *out) {
  switch (sc->integrator.method) {
  case SELM_METHOD_IMEX:
    return selm_stepper_create_ark(sc, sys, ctx, t0, y0, out);
  case SELM_METHOD_CVODE:
    return selm_stepper_create_cvode(sc, sys, ctx, t0, y0, out);
  case SELM_METHOD_ERK:
    return selm_stepper_create_erk(sc, sys, ctx, t0, y0, out);
  }
  return selm_scene_error(sc, "integrator.method", "unknown method");
}
