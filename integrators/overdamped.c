#include "overdamped.h"

#include <math.h>
#include <stdbool.h>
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
  od->R = malloc(sizeof *od->R * n);
  od->Xt = malloc(sizeof *od->Xt * n);
  od->At = malloc(sizeof *od->At * n);
  od->keep = malloc(sizeof *od->keep * n);
  if (od->kT > 0) od->noise = malloc(sizeof *od->noise * 3 * f->lat.nspec);
  if (!od->X || !od->A || !od->B || !od->Xp || !od->Xm || !od->W || !od->R || !od->Xt ||
      !od->At || !od->keep || (od->kT > 0 && !od->noise)) {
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
  free(od->R);
  free(od->Xt);
  free(od->At);
  free(od->keep);
  free(od->noise);
  memset(od, 0, sizeof *od);
}

/* c->fft->real += Lambda(X) (sign F), the force density at the nodes (strain s). */
static void spread(selm_overdamped *od, double s, const double *X, const double *F,
                   double sign) {
  selm_coupling_stencils(od->c, od->fluid, s, X);
  selm_coupling_spread(od->c, od->fluid, F, sign);
}

/* The node field becomes scale (-mu P L)^-1 of the force density on it (forced) plus,
 * with noise, the step's Brownian field od->noise; without forcing it becomes the
 * Brownian field alone, without the forward transform. The transforms' two factors
 * N^{-1/2} are folded into the Stokes division, and the Brownian field is added in
 * its pass, in place. */
static void solve(selm_overdamped *od, double s, double scale, bool forced, bool noise) {
  selm_fft *fft = od->c->fft;
  const size_t n = 3 * od->fluid->lat.nspec;
  if (forced) {
    selm_fft_forward_unscaled(fft, 3);
    selm_fluid_stokes(od->fluid, s, scale * fft->norm * fft->norm, fft->spec,
                      noise ? od->noise : NULL, fft->spec);
    od->applications++;
  } else {
    memcpy(fft->spec, od->noise, sizeof *od->noise * n);
  }
  selm_fft_backward_unscaled(fft, 3);
}

void selm_overdamped_mobility(selm_overdamped *od, double s, const double *X,
                              const double *F, double *V) {
  selm_coupling_clear(od->c, od->fluid);
  spread(od, s, X, F, 1.0);
  solve(od, s, 1.0, true, false);
  selm_coupling_gather(od->c, od->fluid, V);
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

/* xi_n = sqrt(2 kT h) P B zeta_n, the Brownian velocity field of step n times h, as
 * the half spectrum that the backward transform takes to the nodes (od->noise), at
 * strain s. */
static void draw_noise(selm_overdamped *od, double s, uint64_t n) {
  selm_thermal_set(&od->th, od->fluid, s, SELM_STREAM_NOISE, n, 1, brownian_amplitude, od,
                   od->noise);
}

void selm_overdamped_brownian(selm_overdamped *od, double s, uint64_t n, const double *X,
                              double *dX) {
  draw_noise(od, s, n);
  solve(od, s, 0, false, true);
  selm_coupling_stencils(od->c, od->fluid, s, X);
  selm_coupling_gather(od->c, od->fluid, dX);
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

/* The displacement of step n from (t, X) in one solve:
 *   G = h [H F + U](X) + Gamma(X) xi_n
 *       + rfd (h kT/delta) Gamma(X) (-mu P L)^-1 [Lambda(X + delta W/2) - Lambda(X -
 * delta W/2)] W, the Brownian field xi_n (od->noise, drawn at the start of the step) when
 * kT > 0 and the random finite difference of Lambda (the spreading half of h kT div H)
 * with weight rfd. Returns SELM_ENUMERIC where the forces cannot be evaluated (FENE past
 * r0). */
static int displacement(selm_overdamped *od, double t, uint64_t n, const double *X,
                        double rfd, double *G) {
  const selm_fluid *f = od->fluid;
  const double s = selm_fluid_strain(f, t), rate = selm_shear_rate(&f->shear, t);
  const size_t np = od->c->st->np;
  const bool forced = od->c->forces_on || rfd != 0, noise = od->kT > 0;
  if (forced || noise) {
    selm_coupling_clear(od->c, f);
    if (rfd != 0) {
      rfd_points(od, n, X);
      spread(od, s, od->Xp, od->W, rfd * od->kT / od->delta);
      spread(od, s, od->Xm, od->W, -rfd * od->kT / od->delta);
    }
    selm_coupling_stencils(od->c, f, s, X);
    if (od->c->forces_on) {
      const int rc = selm_coupling_forces(od->c, f, s, X);
      if (rc) return rc;
      selm_coupling_spread(od->c, f, od->c->forces, 1.0);
    }
    solve(od, s, od->h, forced, noise);
    selm_coupling_gather(od->c, f, G);
  } else {
    memset(G, 0, sizeof *G * 3 * np);
  }
  for (size_t j = 0; j < np; j++) G[3 * j] += od->h * rate * X[3 * j + 2]; /* h U */
  return SELM_OK;
}

/* Euler-Maruyama: X += h A(X) + Gamma(X) xi + RFD of H (weak order 1). */
static int step_em(selm_overdamped *od, double t, uint64_t n) {
  const size_t m = 3 * od->c->st->np;
  double *X = od->X, *G = od->A, *R = od->R;
  const int rc = displacement(od, t, n, X, 0, G);
  if (rc) return rc;
  if (od->kT > 0)
    selm_overdamped_thermal_drift(od, selm_fluid_strain(od->fluid, t), n, X, R);
  else
    memset(R, 0, sizeof *R * m);
  for (size_t i = 0; i < m; i++) X[i] += G[i] + R[i];
  return SELM_OK;
}

/* The trapezoidal predictor-corrector in two solves:
 *   X~ = X + G,   G = h A(X) + Gamma(X) xi + 2 R,
 *   X <- X + (G + G~)/2,   G~ = h A~(X~) + Gamma(X~) xi,
 * with A = HF + U, xi the step's Brownian field and R the random finite difference of
 * Lambda at X (the spreading half of h kT div H). The corrector is Delong et al.'s
 * (J. Chem. Phys. 140, 134110, 2014): the drift averaged over X and X~, and one
 * Brownian field interpolated at both, whose average carries the Gamma half of
 * h kT div H, plus R. R rides in the predictor's solve at twice its weight so that
 * the corrector's half of G supplies it; it moves X~ by O(h), which changes the step
 * by O(h^2) with the mean of a second-order term (weak order 1 with multiplicative
 * noise either way; nothing changes at T = 0). X~ is sampled on the lattice moved on
 * to t + h, as the drift there is: the lattice moves at U, so X~'s own advection
 * h U(X) does not displace it against the field (at strain s the field was sampled
 * h rate z off in x, so the scheme depended on where U vanishes: 0.26 dx at the top of
 * hookean_sweep's box at w = 0.033). */
static int step_trapezoidal(selm_overdamped *od, double t, uint64_t n) {
  const size_t m = 3 * od->c->st->np;
  double *X = od->X, *G = od->A, *Xt = od->Xt, *Gt = od->At;
  int rc = displacement(od, t, n, X, od->kT > 0 ? 2.0 : 0.0, G);
  if (rc) return rc;
  for (size_t i = 0; i < m; i++) Xt[i] = X[i] + G[i];
  if ((rc = displacement(od, t + od->h, n, Xt, 0, Gt))) return rc;
  for (size_t i = 0; i < m; i++) X[i] += 0.5 * (G[i] + Gt[i]);
  return SELM_OK;
}

int selm_overdamped_step(selm_overdamped *od, double t, uint64_t n) {
  memcpy(od->keep, od->X, sizeof *od->X * 3 * od->c->st->np);
  if (od->kT > 0) draw_noise(od, selm_fluid_strain(od->fluid, t), n);
  return od->scheme == SELM_METHOD_TRAPEZOIDAL ? step_trapezoidal(od, t, n)
                                               : step_em(od, t, n);
}
