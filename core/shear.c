#include "shear.h"

#include <math.h>

const char *selm_shear_kind_name(selm_shear_kind kind) {
  switch (kind) {
  case SELM_SHEAR_NONE:
    return "none";
  case SELM_SHEAR_STEADY:
    return "steady";
  case SELM_SHEAR_OSCILLATORY:
    return "oscillatory";
  }
  return "?";
}

double selm_shear_strain(const selm_shear *sh, double t) {
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    return 0.0;
  case SELM_SHEAR_STEADY:
    return sh->rate * t;
  case SELM_SHEAR_OSCILLATORY:
    return sh->amplitude * sin(sh->omega * t);
  }
  return 0.0;
}

double selm_shear_rate(const selm_shear *sh, double t) {
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    return 0.0;
  case SELM_SHEAR_STEADY:
    return sh->rate;
  case SELM_SHEAR_OSCILLATORY:
    return sh->amplitude * sh->omega * cos(sh->omega * t);
  }
  return 0.0;
}

double selm_shear_rate_derivative(const selm_shear *sh, double t) {
  if (sh->kind != SELM_SHEAR_OSCILLATORY) return 0.0;
  return -sh->amplitude * sh->omega * sh->omega * sin(sh->omega * t);
}

double selm_shear_max_rate(const selm_shear *sh) {
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    return 0.0;
  case SELM_SHEAR_STEADY:
    return fabs(sh->rate);
  case SELM_SHEAR_OSCILLATORY:
    return fabs(sh->amplitude * sh->omega);
  }
  return 0.0;
}

int selm_shear_branch(const selm_shear *sh, double t) {
  return (int)lround(selm_shear_strain(sh, t));
}
