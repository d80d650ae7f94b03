#include "splitting.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "butcher.h"
#include "rng.h"

int selm_splitting_init(selm_splitting *sp, const selm_scene *sc, const selm_fluid *f,
                        size_t particles) {
  memset(sp, 0, sizeof *sp);
  sp->th.seed = sc->noise.seed;
  sp->th.C0 = sc->units.kB * sc->temperature / (sc->density * sc->dx * sc->dx * sc->dx);
  sp->scheme = sc->noise.scheme;
  sp->substeps = sc->noise.substeps;
  sp->dt = sc->integrator.step;
  if (sp->scheme == SELM_NOISE_EXP) {
    sp->thermal = calloc(3 * f->lat.nspec, sizeof *sp->thermal);
    sp->thermal_good = calloc(3 * f->lat.nspec, sizeof *sp->thermal_good);
    if (particles > 0) {
      sp->W = malloc(sizeof *sp->W * 3 * f->lat.nspec);
      sp->displacement = malloc(sizeof *sp->displacement * 3 * particles);
    }
    if (!sp->thermal || !sp->thermal_good ||
        (particles > 0 && (!sp->W || !sp->displacement))) {
      selm_splitting_free(sp);
      return selm_fail(SELM_ENOMEM, "out of memory");
    }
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
  free(sp->thermal_good);
  free(sp->W);
  free(sp->displacement);
  sp->thermal = sp->thermal_good = sp->W = NULL;
  sp->displacement = NULL;
}

/* fdt: sqrt(C0 (1 - R^2)), R the step's stability function with the mode's rate at
 * each stage time. A mode with |R| > 1 (an explicit table past its stability limit,
 * run with stability_check: false) has no equilibrium; it gets sqrt(C0 (R^2 - 1)),
 * so that it grows from the noise as the instability makes it (with no noise a mode
 * that starts at 0 stayed there, and the run ended quietly with the wrong
 * equilibrium). */
static void fdt_amplitude(const selm_mode_row *r, int len, void *ctx, double *a) {
  const selm_splitting *sp = ctx;
  const selm_fluid *f = sp->fluid;
  const double hnu = sp->dt * f->mu / f->rho;
  for (int m2 = 0; m2 < len; m2++) {
    const int m[3] = {r->m1, m2, r->m3};
    double z[32];
    for (int i = 0; i < sp->table->stages; i++)
      z[i] = hnu * selm_symbol_laplacian(&f->sym, m, sp->stage_strain[i]);
    const double R = selm_butcher_stability(sp->table, z);
    a[m2] = sqrt(sp->th.C0 * fabs(1.0 - R * R));
  }
}

/* em: sqrt(2 a h C0) with the mode's rate a at the end of the step. */
static void em_amplitude(const selm_mode_row *r, int len, void *ctx, double *a) {
  const selm_splitting *sp = ctx;
  const double nu = -sp->fluid->mu / sp->fluid->rho; /* a = nu l */
  for (int m2 = 0; m2 < len; m2++)
    a[m2] =
        sqrt(2.0 * (nu * selm_mode_row_lap(r, &sp->fluid->sym, m2)) * sp->dt * sp->th.C0);
}

/* A = int a dt over the step of mode m2 of row r. */
static double row_decay_exponent(const selm_splitting *sp, const selm_mode_row *r,
                                 int m2) {
  const int m[3] = {r->m1, m2, r->m3};
  return selm_fluid_decay_exponent(sp->fluid, m, sp->dt, sp->m1, sp->m2);
}

/* exp: sqrt(C0 (1 - exp(-2 A))), A = int a dt over the step. */
static void exp_amplitude(const selm_mode_row *r, int len, void *ctx, double *a) {
  const selm_splitting *sp = ctx;
  for (int m2 = 0; m2 < len; m2++)
    a[m2] = sqrt(sp->th.C0 * -expm1(-2.0 * row_decay_exponent(sp, r, m2)));
}

/* r2 = e^{-A} - 1 + A and b = A - 2 + (A + 2) e^{-A}, without cancellation: below
 * A = 2 by their Taylor series in t_n = (-A)^n / n! (r2 = sum_{n>=2} t_n,
 * b = -sum_{n>=3} (n - 2) t_n; terms to n = 30 are below 1e-23 of the sums), where
 * the direct forms lose digits as A -> 0 (r2 ~ A^2/2, b ~ A^3/6); above, the direct
 * forms. Relative error within 2e-15 throughout. */
static void exp_remainders(double A, double *r2, double *b) {
  if (A >= 2) {
    const double e = exp(-A);
    *r2 = e - 1 + A;
    *b = A - 2 + (A + 2) * e;
    return;
  }
  double t = -A, s2 = 0, s3 = 0;
  for (int n = 2; n <= 30; n++) {
    t *= -A / n;
    s2 += t;
    s3 -= (n - 2) * t;
  }
  *r2 = s2;
  *b = s3;
}

/* exp with particles: the thermal velocity and its integral W over the step from the
 * path increment dB and an extra draw, with a = A/h the step's mean rate:
 *   I1 = int e^{-a(h-u)} dB,  w gains sqrt(2 a C0) I1,  W gains sqrt(2 a C0) (dB - I1)/a,
 * Var dB = h, Var I1 = (1 - e^{-2A})/2a, Cov = (1 - e^{-A})/a. With u = 1 - e^{-A},
 * c1 = Cov/h = u/A, the conditional variance of I1 given dB is
 *   Var I1 - c1^2 h = h u b / (2 A^2)   and   1 - c1 = r2 / A,
 * both O(A) or smaller: written with exp_remainders they keep every digit in double
 * precision (within 6e-16 of 60-digit values for A in [1e-9, 60]). The long double
 * differences they replace cost two expm1l per mode, a tenth of a fluctuating step
 * with particles, and still lost digits as A -> 0 (about 1e-18/A^2 of the variance,
 * 2e-10 of 1 - c1 at A = 1e-9). */
void selm_splitting_exp_pair(double A, double h, double C0, double out[4]) {
  double r2, b;
  exp_remainders(A, &r2, &b);
  const double sh = sqrt(h), u = -expm1(-A), a = A / h, sigma = sqrt(2 * a * C0);
  const double c1 = u / A, c2 = sqrt(fmax(0, h * u * b / (2 * A * A)));
  out[0] = sigma * c1 * sh;
  out[1] = sigma * c2;
  out[2] = sigma / a * sh * (r2 / A);
  out[3] = -sigma / a * c2;
}

static void exp_pair_amplitudes(const selm_mode_row *r, int len, void *ctx, double *out) {
  const selm_splitting *sp = ctx;
  for (int m2 = 0; m2 < len; m2++) {
    double a[4];
    selm_splitting_exp_pair(row_decay_exponent(sp, r, m2), sp->dt, sp->th.C0, a);
    for (int k = 0; k < 4; k++) out[k * len + m2] = a[k];
  }
}

/* Over [t0, t0 + dt] on the simulation's exact clock, as the amplitudes are: the
 * integrator's own time drifts from it by its running sum of steps (about 1e-5 h
 * after 1e6 steps), more than a part ending within 1e-9 h of a remap lasts. */
static void exp_step(selm_splitting *sp, const selm_fluid *f, selm_coupling *c,
                     double *X) {
  const size_t ns = f->lat.nspec;
  const double h = sp->dt, t = sp->t0 + h;
  const double sa = selm_fluid_strain(f, sp->t0), sb = selm_fluid_strain(f, t);
  selm_shear_branch_moments(&f->shear, sp->t0, t, f->branch, &sp->m1, &sp->m2);
  double complex *w = sp->thermal, *W = X ? sp->W : NULL;
  SELM_FOR_MODES(&f->sym, sb, md) {
    double complex v[3] = {w[md.idx], w[ns + md.idx], w[2 * ns + md.idx]};
    selm_fluid_rotate(f, md.m, sa, sb, v);
    const double A = selm_fluid_decay_exponent(f, md.m, h, sp->m1, sp->m2);
    const double decay = exp(-A);
    for (int k = 0; k < 3; k++) {
      /* W's mean: (1 - e^{-A})/a times the average of the start and rotated directions */
      if (W)
        W[k * ns + md.idx] =
            A > 0 ? -expm1(-A) * h / A * 0.5 * (w[k * ns + md.idx] + v[k]) : 0;
      w[k * ns + md.idx] = decay * v[k];
    }
  }
  sp->fluid = f;
  if (!W) {
    selm_thermal_add(&sp->th, f, sb, SELM_STREAM_NOISE, sp->step, sp->substeps,
                     exp_amplitude, sp, w);
    return;
  }
  /* W's noise in the projection of the part's mean strain: W adds up the velocity
   * over the part, and at the end strain (before) the tracers' <dx dz> per step read
   * 0.4 rate D dt^2 where the exact flow has none of it (the lattice mobility's M_xz
   * is odd in s) */
  const double s_mean = sp->m1 / h;
  selm_thermal_add_pair(&sp->th, f, sb, s_mean, sp->step, sp->substeps,
                        exp_pair_amplitudes, sp, w, W);
  selm_coupling_interpolate(c, f, sb, W, X, sp->displacement);
  /* The thermal displacement D grows through the part, and the flow advects what it
   * has grown to: x gains int rate(t) D_z(t) dt. With D_z(t) taken to grow linearly
   * (the mean of a time-symmetric increment given its end), that is kappa D_z,
   * kappa = (1/dt) int rate(t) (t - t0) dt = s_b - (mean s over the part). Without it
   * the tracers' <dx dz> lacked rate D dt^2 a step, the within-step Taylor term
   * (test_tracer_diffusion; the overdamped trapezoidal scheme has it). */
  const double kappa = sb - s_mean;
  for (size_t j = 0; j < c->st->np; j++) {
    const double *d = sp->displacement + 3 * j;
    X[3 * j] += d[0] + kappa * d[2];
    X[3 * j + 1] += d[1];
    X[3 * j + 2] += d[2];
  }
}

void selm_splitting_after_step(selm_splitting *sp, selm_system *sys, double t,
                               N_Vector y) {
  const selm_fluid *f = sys->fluid;
  selm_thermal_amplitude amp;
  if (sp->scheme == SELM_NOISE_EXP) {
    exp_step(sp, f, sys->coupling, selm_state_particles(y));
    return;
  }
  if (sp->scheme == SELM_NOISE_FDT) {
    for (int i = 0; i < sp->table->stages; i++)
      sp->stage_strain[i] = selm_fluid_strain(f, sp->t0 + sp->table->c[i] * sp->dt);
    amp = fdt_amplitude;
  } else {
    amp = em_amplitude;
  }
  sp->fluid = f;
  selm_thermal_add(&sp->th, f, selm_fluid_strain(f, t), SELM_STREAM_NOISE, sp->step,
                   sp->substeps, amp, sp, selm_state_fluid(y));
}

void selm_splitting_equilibrium(selm_splitting *sp, const selm_fluid *f, double s,
                                double complex *state) {
  selm_thermal_add(&sp->th, f, s, SELM_STREAM_INITIAL, 0, 1,
                   selm_thermal_equilibrium_amplitude, &sp->th,
                   selm_splitting_field(sp, state));
}

void selm_splitting_save(selm_splitting *sp, size_t nspec) {
  if (sp->thermal) memcpy(sp->thermal_good, sp->thermal, sizeof *sp->thermal * 3 * nspec);
}

void selm_splitting_restore(selm_splitting *sp, size_t nspec) {
  if (sp->thermal) memcpy(sp->thermal, sp->thermal_good, sizeof *sp->thermal * 3 * nspec);
}

bool selm_splitting_finite(const selm_splitting *sp, size_t nspec) {
  if (!sp->thermal) return true;
  double sum = 0;
  for (size_t i = 0; i < 3 * nspec; i++)
    sum += creal(sp->thermal[i]) * creal(sp->thermal[i]) +
           cimag(sp->thermal[i]) * cimag(sp->thermal[i]);
  return isfinite(sum);
}
