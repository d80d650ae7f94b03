#include "splitting.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "butcher.h"
#include "rng.h"

int selm_splitting_init(selm_splitting *sp, const selm_scene *sc, const selm_fluid *f) {
  memset(sp, 0, sizeof *sp);
  sp->th.seed = sc->noise.seed;
  sp->th.C0 = sc->units.kB * sc->temperature / (sc->density * sc->dx * sc->dx * sc->dx);
  sp->scheme = sc->noise.scheme;
  sp->substeps = sc->noise.substeps;
  sp->h = sc->integrator.step;
  if (sp->scheme == SELM_NOISE_EXP) {
    sp->thermal = calloc(3 * f->lat.nspec, sizeof *sp->thermal);
    if (!sp->thermal) return selm_fail(SELM_ENOMEM, "out of memory");
  }
  return SELM_OK;
}

int selm_splitting_attach(selm_splitting *sp, const selm_scene *sc,
                          ARKodeButcherTable table) {
  sp->table = table;
  if (sp->scheme == SELM_NOISE_FDT && (!table || table->stages > 32))
    return selm_scene_error(sc, "noise.scheme",
                            "fdt needs the integrator's Butcher table");
  return SELM_OK;
}

void selm_splitting_free(selm_splitting *sp) {
  free(sp->thermal);
  sp->thermal = NULL;
}

/* fdt: sqrt(C0 (1 - R^2)), R the step's stability function with the mode's rate at
 * each stage time. */
static double fdt_amplitude(const selm_mode *md, void *ctx) {
  const selm_splitting *sp = ctx;
  const selm_fluid *f = sp->fluid;
  const double hnu = sp->h * f->mu / f->rho;
  double z[32];
  for (int i = 0; i < sp->table->stages; i++)
    z[i] = hnu * selm_symbol_laplacian(&f->sym, md->m, sp->stage_strain[i]);
  const double R = selm_butcher_stability(sp->table, z);
  return sqrt(sp->th.C0 * fmax(0.0, 1.0 - R * R));
}

/* em: sqrt(2 a h C0) with the mode's rate at the end of the step. */
static double em_amplitude(const selm_mode *md, void *ctx) {
  const selm_splitting *sp = ctx;
  const double a = -sp->fluid->mu / sp->fluid->rho * md->lap;
  return sqrt(2.0 * a * sp->h * sp->th.C0);
}

/* exp: sqrt(C0 (1 - exp(-2 A))), A = int a dt over the step. */
static double exp_amplitude(const selm_mode *md, void *ctx) {
  const selm_splitting *sp = ctx;
  const double A = selm_fluid_decay_exponent(sp->fluid, md->m, sp->h, sp->m1, sp->m2);
  return sqrt(sp->th.C0 * -expm1(-2.0 * A));
}

void selm_splitting_after_step(selm_splitting *sp, const selm_fluid *f, double t,
                               double complex *w) {
  selm_thermal_amplitude amp;
  if (sp->scheme == SELM_NOISE_FDT) {
    for (int i = 0; i < sp->table->stages; i++)
      sp->stage_strain[i] = selm_fluid_strain(f, sp->t0 + sp->table->c[i] * sp->h);
    amp = fdt_amplitude;
  } else if (sp->scheme == SELM_NOISE_EM) {
    amp = em_amplitude;
  } else {
    return; /* exp moves its own thermal part */
  }
  sp->fluid = f;
  selm_thermal_add(&sp->th, f, selm_fluid_strain(f, t), SELM_STREAM_NOISE, sp->step,
                   sp->substeps, amp, sp, w);
}

void selm_splitting_exp_step(selm_splitting *sp, const selm_fluid *f, double t) {
  const size_t ns = f->lat.nspec;
  const double sa = selm_fluid_strain(f, sp->t0), sb = selm_fluid_strain(f, t);
  selm_shear_branch_moments(&f->shear, sp->t0, t, f->branch, &sp->m1, &sp->m2);
  double complex *w = sp->thermal;
  SELM_FOR_MODES(&f->sym, sb, md) {
    double complex v[3] = {w[md.idx], w[ns + md.idx], w[2 * ns + md.idx]};
    selm_fluid_rotate(f, md.m, sa, sb, v);
    const double decay =
        exp(-selm_fluid_decay_exponent(f, md.m, t - sp->t0, sp->m1, sp->m2));
    for (int c = 0; c < 3; c++) w[c * ns + md.idx] = decay * v[c];
  }
  sp->fluid = f;
  selm_thermal_add(&sp->th, f, sb, SELM_STREAM_NOISE, sp->step, sp->substeps,
                   exp_amplitude, sp, w);
}

void selm_splitting_equilibrium(selm_splitting *sp, const selm_fluid *f, double s,
                                double complex *state) {
  selm_thermal_add(&sp->th, f, s, SELM_STREAM_INITIAL, 0, 1,
                   selm_thermal_equilibrium_amplitude, &sp->th,
                   selm_splitting_field(sp, state));
}
