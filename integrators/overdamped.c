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
  od->Xt = malloc(sizeof *od->Xt * n);
  od->At = malloc(sizeof *od->At * n);
  od->keep = malloc(sizeof *od->keep * n);
  if (!od->X || !od->A || !od->B || !od->Xp || !od->Xm || !od->W || !od->D || !od->R ||
      !od->Xt || !od->At || !od->keep) {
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
  free(od->Xt);
  free(od->At);
  free(od->keep);
  memset(od, 0, sizeof *od);
}

/* c->fft->real += Lambda(X) (sign F), the force density at the nodes (strain s). */
static void spread(selm_overdamped *od, double s, const double *X, const double *F,
                   double sign) {
  selm_coupling_stencils(od->c, od->fluid, s, X);
  selm_coupling_spread(od->c, od->fluid, F, sign);
}

/* The node field becomes the velocity (-mu P L)^-1 of the force density on it: the
 * transforms' two factors N^{-1/2} are folded into the Stokes division, in place. */
static void solve(selm_overdamped *od, double s) {
  selm_fft *fft = od->c->fft;
  selm_fft_forward_unscaled(fft, 3);
  selm_fluid_stokes(od->fluid, s, fft->norm * fft->norm, fft->spec, fft->spec);
  selm_fft_backward_unscaled(fft, 3);
  od->applications++;
}

/* V = H F at the stencils in c->stencil (one set serves the spreading and the
 * interpolation). */
static void mobility_at_stencils(selm_overdamped *od, double s, const double *F,
                                 double *V) {
  selm_coupling_clear(od->c, od->fluid);
  selm_coupling_spread(od->c, od->fluid, F, 1.0);
  solve(od, s);
  selm_coupling_gather(od->c, od->fluid, V);
}

void selm_overdamped_mobility(selm_overdamped *od, double s, const double *X,
                              const double *F, double *V) {
  selm_coupling_stencils(od->c, od->fluid, s, X);
  mobility_at_stencils(od, s, F, V);
}

/* The Brownian field's amplitude per mode: sqrt(2 kT h / dx^3) / sqrt(mu (-l)), times
 * the backward transform's N^{-1/2}. */
SELM_ROW_KERNEL static void brownian_amplitude(const selm_mode_row *r, int len, void *ctx,
                                               double *a) {
  const selm_overdamped *od = ctx;
  const double dx = od->fluid->lat.dx, norm = od->c->fft->norm;
  const double c = 2 * od->kT * od->h / (dx * dx * dx), mu = od->fluid->mu;
  for (int m2 = 0; m2 < len; m2++)
    a[m2] = norm * sqrt(c / (mu * -selm_mode_row_lap(r, &od->fluid->sym, m2)));
}

/* A = H F + U at (t, X) (forces into the coupling's buffer), where c->stencil holds
 * the stencils of X at strain(t) (the callers have them for an interpolation too). */
static int drift(selm_overdamped *od, double t, const double *X, double *A) {
  const selm_fluid *f = od->fluid;
  const double s = selm_fluid_strain(f, t), rate = selm_shear_rate(&f->shear, t);
  const size_t np = od->c->st->np;
  if (od->c->forces_on) {
    const int rc = selm_coupling_forces(od->c, f, s, X);
    if (rc) return rc;
    mobility_at_stencils(od, s, od->c->forces, A);
  } else {
    memset(A, 0, sizeof *A * 3 * np);
  }
  for (size_t j = 0; j < np; j++) A[3 * j] += rate * X[3 * j + 2]; /* U */
  return SELM_OK;
}

/* The Brownian velocity field of step n, sqrt(2 kT h) P B xi_n, on the nodes
 * (c->fft->real): drawn into the transform's own spectrum with its N^{-1/2} in the
 * amplitude, then transformed in place. */
static void brownian_field(selm_overdamped *od, double s, uint64_t n) {
  selm_fft *fft = od->c->fft;
  selm_thermal_set(&od->th, od->fluid, s, SELM_STREAM_NOISE, n, 1, brownian_amplitude, od,
                   fft->spec);
  selm_fft_backward_unscaled(fft, 3);
}

void selm_overdamped_brownian(selm_overdamped *od, double s, uint64_t n, const double *X,
                              double *dX) {
  brownian_field(od, s, n);
  selm_coupling_interpolate_again(od->c, od->fluid, s, X, dX);
}

/* drift() at X with X's stencils computed first. */
static int drift_at(selm_overdamped *od, double t, const double *X, double *A) {
  selm_coupling_stencils(od->c, od->fluid, selm_fluid_strain(od->fluid, t), X);
  return drift(od, t, X, A);
}

/* The random displacements of step n: W (od->W) and X +- delta W/2 (od->Xp, od->Xm). */
static void rfd_points(selm_overdamped *od, uint64_t n, const double *X) {
  for (size_t j = 0; j < od->c->st->np; j++) {
    double w[4];
    selm_rng_normals(od->th.seed, SELM_STREAM_RFD, n, j, 4, w);
    for (int k = 0; k < 3; k++) {
      od->W[3 * j + k] = w[k];
      od->Xp[3 * j + k] = X[3 * j + k] + 0.5 * od->delta * w[k];
      od->Xm[3 * j + k] = X[3 * j + k] - 0.5 * od->delta * w[k];
    }
  }
  od->th.variates += 4 * (long)od->c->st->np;
}

void selm_overdamped_thermal_drift(selm_overdamped *od, double s, uint64_t n,
                                   const double *X, double *dX) {
  const size_t m = 3 * od->c->st->np;
  rfd_points(od, n, X);
  selm_overdamped_mobility(od, s, od->Xp, od->W, dX);
  selm_overdamped_mobility(od, s, od->Xm, od->W, od->B);
  const double scale = od->h * od->kT / od->delta;
  for (size_t i = 0; i < m; i++) dX[i] = scale * (dX[i] - od->B[i]);
}

/* The spreading half of the thermal drift, h kT Gamma(X) (-mu P L)^-1 (div_X Lambda):
 * (h kT/delta) Gamma(X) (-mu P L)^-1 [Lambda(X + delta W/2) - Lambda(X - delta W/2)] W,
 * one solve. The trapezoidal scheme's average of Gamma over the step makes the other
 * half (Delong et al., J. Chem. Phys. 140, 134110 (2014), the "trapezoidal" scheme). */
static void spreading_drift(selm_overdamped *od, double s, uint64_t n, const double *X,
                            double *dX) {
  const size_t m = 3 * od->c->st->np;
  rfd_points(od, n, X);
  selm_coupling_clear(od->c, od->fluid);
  spread(od, s, od->Xp, od->W, 1.0);
  spread(od, s, od->Xm, od->W, -1.0);
  solve(od, s);
  selm_coupling_interpolate_again(od->c, od->fluid, s, X, dX);
  const double scale = od->h * od->kT / od->delta;
  for (size_t i = 0; i < m; i++) dX[i] *= scale;
}

/* Euler-Maruyama: X += h A(X) + sqrt(2 kT h) Gamma(X) P B xi + RFD (weak order 1). */
static int step_em(selm_overdamped *od, double t, uint64_t n) {
  const size_t m = 3 * od->c->st->np;
  double *X = od->X, *A = od->A;
  const int rc = drift_at(od, t, X, A);
  if (rc) return rc;
  for (size_t i = 0; i < m; i++) X[i] += od->h * A[i];
  if (od->kT > 0) {
    const double s = selm_fluid_strain(od->fluid, t);
    brownian_field(od, s, n); /* at the start, whose stencils the drift left */
    selm_coupling_gather(od->c, od->fluid, od->D);
    selm_overdamped_thermal_drift(od, s, n, od->keep, od->R);
    for (size_t i = 0; i < m; i++) X[i] += od->D[i] + od->R[i];
  }
  return SELM_OK;
}

/* The trapezoidal predictor-corrector: the predictor is an Euler-Maruyama step
 * without the thermal drift; the corrector averages the drift and the interpolation
 * of one Brownian field over the start and the predicted point, and adds the
 * spreading half of the thermal drift. Second order for the deterministic drift and
 * for additive noise. The spreading drift, which needs only the start, comes first:
 * it ends on the stencils of the start, which the drift and the Brownian field's
 * interpolation there then share. */
static int step_trapezoidal(selm_overdamped *od, double t, uint64_t n) {
  const size_t m = 3 * od->c->st->np;
  const double h = od->h, s = selm_fluid_strain(od->fluid, t);
  double *X = od->X, *A = od->A, *Xt = od->Xt, *At = od->At;
  int rc;
  if (od->kT > 0) {
    spreading_drift(od, s, n, X, od->R); /* ends on the stencils of X at s */
    if ((rc = drift(od, t, X, A))) return rc;
    brownian_field(od, s, n);
    selm_coupling_gather(od->c, od->fluid, od->D);
  } else {
    if ((rc = drift_at(od, t, X, A))) return rc;
    memset(od->D, 0, sizeof *od->D * m);
  }
  for (size_t i = 0; i < m; i++) Xt[i] = X[i] + h * A[i] + od->D[i];
  /* the same field at the predicted point: still on the nodes, so without another
   * transform (before the drift at Xt reuses them), on the lattice moved on to t + h as
   * the drift there is. The lattice moves at U, so Xt's own advection h U(X) does not
   * displace it against the field: at strain s the field was sampled h rate z off in x,
   * so the scheme depended on where U vanishes (0.26 dx at the top of hookean_sweep's
   * box at w = 0.033) */
  if (od->kT > 0)
    selm_coupling_interpolate_again(od->c, od->fluid, selm_fluid_strain(od->fluid, t + h),
                                    Xt, od->B);
  if ((rc = drift_at(od, t + h, Xt, At))) return rc;
  for (size_t i = 0; i < m; i++) X[i] += 0.5 * h * (A[i] + At[i]);
  if (od->kT > 0)
    for (size_t i = 0; i < m; i++) X[i] += 0.5 * (od->D[i] + od->B[i]) + od->R[i];
  return SELM_OK;
}

int selm_overdamped_step(selm_overdamped *od, double t, uint64_t n) {
  memcpy(od->keep, od->X, sizeof *od->X * 3 * od->c->st->np);
  return od->scheme == SELM_METHOD_TRAPEZOIDAL ? step_trapezoidal(od, t, n)
                                               : step_em(od, t, n);
}
