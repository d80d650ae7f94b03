#include "overdamped.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "rng.h"

int selm_overdamped_init(selm_overdamped *od, const selm_scene *sc, selm_fluid *f,
                         selm_coupling *c) {
  memset(od, 0, sizeof *od);
  od->fluid = f;
  od->c = c;
  od->scheme = sc->integrator.method;
  od->h = sc->integrator.step;
  od->kT = sc->units.kB * sc->temperature;
  od->delta = 1e-6 * f->lat.dx;
  od->th.seed = sc->noise.seed;
  od->th.C0 = 1.0;
  const size_t n = 3 * c->st->np;
  od->X = malloc(sizeof *od->X * n);
  od->A = malloc(sizeof *od->A * n);
  od->B = malloc(sizeof *od->B * n);
  od->Xp = malloc(sizeof *od->Xp * n);
  od->Xm = malloc(sizeof *od->Xm * n);
  od->W = malloc(sizeof *od->W * n);
  od->D = malloc(sizeof *od->D * n);
  od->R = malloc(sizeof *od->R * n);
  od->keep = malloc(sizeof *od->keep * n);
  od->spec = malloc(sizeof *od->spec * 3 * f->lat.nspec);
  if (!od->X || !od->A || !od->B || !od->Xp || !od->Xm || !od->W || !od->D || !od->R ||
      !od->keep || !od->spec) {
    selm_overdamped_free(od);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  memcpy(od->X, c->st->x0, sizeof *od->X * n);
  return SELM_OK;
}

void selm_overdamped_free(selm_overdamped *od) {
  free(od->X);
  free(od->A);
  free(od->B);
  free(od->Xp);
  free(od->Xm);
  free(od->W);
  free(od->D);
  free(od->R);
  free(od->keep);
  free(od->spec);
  memset(od, 0, sizeof *od);
}

void selm_overdamped_mobility(selm_overdamped *od, double s, const double *X,
                              const double *F, double *V) {
  const selm_fluid *f = od->fluid;
  selm_coupling *c = od->c;
  const size_t np = c->st->np;
  memset(c->fft->real, 0, sizeof *c->fft->real * 3 * f->lat.nreal);
  for (size_t j = 0; j < np; j++) {
    double Q[3];
    selm_kernel_qcoords(&f->lat, s, X + 3 * j, Q);
    selm_kernel_stencil_at(&c->kernel, &f->lat, Q, &c->stencil[j]);
    selm_kernel_spread(&c->kernel, &f->lat, &c->stencil[j], F + 3 * j, 3, c->fft->real);
  }
  selm_fft_forward(c->fft, 3);
  selm_fluid_stokes(f, s, c->fft->spec, od->spec);
  selm_coupling_interpolate(c, f, s, od->spec, X, V);
  od->applications++;
}

/* The Brownian field's amplitude per mode: sqrt(2 kT h / dx^3) / sqrt(mu (-l)). */
static double brownian_amplitude(const selm_mode *md, void *ctx) {
  const selm_overdamped *od = ctx;
  const double dx = od->fluid->lat.dx;
  return sqrt(2 * od->kT * od->h / (dx * dx * dx) / (od->fluid->mu * -md->lap));
}

/* A = H F + U at (t, X) (forces into the coupling's buffer). */
static int drift(selm_overdamped *od, double t, const double *X, double *A) {
  const selm_fluid *f = od->fluid;
  const double s = selm_fluid_strain(f, t), rate = selm_shear_rate(&f->shear, t);
  const size_t np = od->c->st->np;
  if (od->c->forces_on) {
    const int rc = selm_coupling_forces(od->c, f, s, X);
    if (rc) return rc;
    selm_overdamped_mobility(od, s, X, od->c->forces, A);
  } else {
    memset(A, 0, sizeof *A * 3 * np);
  }
  for (size_t j = 0; j < np; j++) A[3 * j] += rate * (X[3 * j + 2] - f->zbar);
  return SELM_OK;
}

void selm_overdamped_brownian(selm_overdamped *od, double s, uint64_t n, const double *X,
                              double *dX) {
  memset(od->spec, 0, sizeof *od->spec * 3 * od->fluid->lat.nspec);
  selm_thermal_add(&od->th, od->fluid, s, SELM_STREAM_NOISE, n, 1, brownian_amplitude, od,
                   od->spec);
  selm_coupling_interpolate(od->c, od->fluid, s, od->spec, X, dX);
}

void selm_overdamped_thermal_drift(selm_overdamped *od, double s, uint64_t n,
                                   const double *X, double *dX) {
  const size_t np = od->c->st->np;
  for (size_t j = 0; j < np; j++) {
    double w[4];
    selm_rng_normals(od->th.seed, SELM_STREAM_RFD, n, j, 4, w);
    for (int k = 0; k < 3; k++) {
      od->W[3 * j + k] = w[k];
      od->Xp[3 * j + k] = X[3 * j + k] + 0.5 * od->delta * w[k];
      od->Xm[3 * j + k] = X[3 * j + k] - 0.5 * od->delta * w[k];
    }
  }
  od->th.variates += 4 * (long)np;
  selm_overdamped_mobility(od, s, od->Xp, od->W, dX);
  selm_overdamped_mobility(od, s, od->Xm, od->W, od->B);
  const double scale = od->h * od->kT / od->delta;
  for (size_t i = 0; i < 3 * np; i++) dX[i] = scale * (dX[i] - od->B[i]);
}

int selm_overdamped_step(selm_overdamped *od, double t, uint64_t n) {
  const size_t m = 3 * od->c->st->np;
  const double h = od->h;
  double *X = od->X, *A = od->A;
  int rc = drift(od, t, X, A);
  if (rc) return rc;
  double *D = od->D;
  if (od->kT > 0) { /* the random part of the step, at its start (Ito) */
    const double s = selm_fluid_strain(od->fluid, t);
    selm_overdamped_brownian(od, s, n, X, D);
    selm_overdamped_thermal_drift(od, s, n, X, od->R);
    for (size_t i = 0; i < m; i++) D[i] += od->R[i];
  } else {
    memset(D, 0, sizeof *D * m);
  }
  if (od->scheme == SELM_METHOD_HEUN) {
    /* predictor, then the trapezoidal rule on the deterministic drift */
    double *Xt = od->Xp, *At = od->Xm;
    for (size_t i = 0; i < m; i++) Xt[i] = X[i] + h * A[i] + D[i];
    if ((rc = drift(od, t + h, Xt, At))) return rc;
    for (size_t i = 0; i < m; i++) X[i] += 0.5 * h * (A[i] + At[i]) + D[i];
  } else {
    for (size_t i = 0; i < m; i++) X[i] += h * A[i] + D[i];
  }
  return SELM_OK;
}
