/* The sheared Stokes fluid in Fourier space (DESIGN.md §2, §3).
 *
 * The state is w' = u - U, the periodic part of the velocity on the q-lattice, as the
 * unitary half spectrum of its three components (component-major, see lattice.h).
 * The background shear is U = rate(t) z e_x, zero on the plane z = 0 where the
 * lattice is at rest: the lattice moves at U (x = q1 + s q3) and w' evolves at fixed
 * q, so w' is carried at U, and the particles, which move at U + Gamma w', move with
 * their own flow. (Earlier versions had U = rate (z - zbar), zero mid-box, with zbar =
 * (N3 - 1) dx / 2, while the lattice still carried w' at rate z: every particle slipped
 * at rate zbar past its own flow, an Oseen drag at Reynolds number rho rate zbar a / mu,
 * 10% off the mobility at N = 16, rate 0.05; test_sheared_mobility.) The k = 0 mode of
 * w' is held at zero, so the fluid's mean velocity is U's lattice mean,
 * rate (N3 - 1) dx / 2. Per mode, with a = -mu l / rho:
 *
 *   dw/dt = (mu/rho) l(k, s) w                       implicit (stiff) part
 *         + rate s1 w3 d / |d|^2                     constraint motion, dP/dt w
 *         - rate'(t) sawtooth(m3) e_x [m1 = m2 = 0]  time-dependent U (DESIGN §2)
 *
 * followed by the projection P(s) after every step. */
#ifndef SELM_FLUID_H
#define SELM_FLUID_H

#include <complex.h>
#include <stdbool.h>

#include "fft.h"
#include "lattice.h"
#include "shear.h"
#include "symbols.h"

typedef struct {
  selm_lattice lat;
  selm_symbols sym;
  double mu, rho;
  selm_shear shear;
  int branch;               /* remap branch: s = S(t) - branch */
  double complex *sawtooth; /* unitary spectrum of q3 on modes (0, 0, m3), m3 != 0 */
  double complex *work;     /* one (m1) block of a spectrum, for the remap */
} selm_fluid;

int selm_fluid_init(selm_fluid *f, const int n[3], double dx, double mu, double rho,
                    const selm_shear *shear);
void selm_fluid_free(selm_fluid *f);

/* Number of doubles in the fluid state (3 complex components of the half spectrum). */
size_t selm_fluid_state_length(const selm_fluid *f);

/* Branch strain s(t) = S(t) - branch. */
double selm_fluid_strain(const selm_fluid *f, double t);

/* out = beta out + (mu/rho) l(s(t)) w (out is not read when beta = 0). */
void selm_fluid_rhs_implicit(const selm_fluid *f, double t, const double complex *w,
                             double beta, double complex *out);

/* out = rate s1 w3 d/|d|^2 - rate'(t) sawtooth e_x. */
void selm_fluid_rhs_explicit(const selm_fluid *f, double t, const double complex *w,
                             double complex *out);

/* x = (I - gamma J)^{-1} (b + gamma J p) per mode, J = (mu/rho) l(s(t)) the implicit
 * symbol (p NULL: x = (I - gamma J)^{-1} b, the exact solve). With p a stage's
 * predictor, x is the correction that solves the stage equation (integrators/
 * nls_linear.h), formed without the cancellation of (I - gamma J)^{-1} (b + p) - p.
 * x may be b or p. */
void selm_fluid_solve(const selm_fluid *f, double t, double gamma,
                      const double complex *b, const double complex *p,
                      double complex *x);

/* w <- P(s) w. */
void selm_fluid_project(const selm_fluid *f, double s, double complex *w);

/* dst = add + scale P(s) src / (mu (-l(s))): the steady Stokes response to the force
 * density src (zero at k = 0: no net flow), the fluid eliminated (DESIGN.md §6), plus
 * add (3 components; NULL: none) in the same pass. dst and add may each be src
 * exactly (in place), but none may overlap another in part; scale lets a caller fold
 * in FFT normalisations. */
void selm_fluid_stokes(const selm_fluid *f, double s, double scale,
                       const double complex *src, const double complex *add,
                       double complex *dst);

/* dst += scale P(s) src (the projected force density of structures, scale = 1/rho). */
void selm_fluid_add_projected(const selm_fluid *f, double s, const double complex *src,
                              double scale, double complex *dst);

/* Remap from the current branch to new_branch at time t: permute, then re-project on
 * the new branch's divergence-free space (DESIGN §3). If removed is not NULL it gets
 * the fraction of the kinetic energy the re-projection removed. */
void selm_fluid_remap(selm_fluid *f, double t, int new_branch, double complex *w,
                      double *removed);

/* The same for another field w that lived on the branch delta below the current one
 * (the fluid's branch is already the new one); returns the removed energy fraction. */
double selm_fluid_remap_field(const selm_fluid *f, double t, int delta,
                              double complex *w);

/* Kinetic energy (rho/2) sum_q |w'|^2 dx^3 (4.10), by Parseval. */
double selm_fluid_kinetic_energy(const selm_fluid *f, const double complex *w);

/* out (one component) = spectrum of the divergence i d(s).w. */
void selm_fluid_divergence(const selm_fluid *f, double s, const double complex *w,
                           double complex *out);

/* Largest |divergence| over the nodes; uses one inverse FFT of fft. */
double selm_fluid_max_divergence(const selm_fluid *f, double s, const double complex *w,
                                 selm_fft *fft);

/* Add the real field Re(a e^{i k.q}), k = 2 pi m / L (signed m), to w. */
void selm_fluid_add_mode(const selm_fluid *f, double complex *w, const int m[3],
                         const double complex a[3]);

/* Add -(U(t) - <U>) (the start-up problem: the fluid at rest in the frame of its mean
 * velocity, U's node mean, which w' cannot cancel). */
void selm_fluid_add_rest(const selm_fluid *f, double t, double complex *w);

/* The exact motion of the constraint for one mode (storage indices m) between branch
 * strains sa and sb: v is divergence-free at sa and becomes the norm-preserving
 * solution of dv/dt = rate s1 v3 d/|d|^2 at sb. With d = (s1, s2, D3), D3 = s3 - s s1
 * and c = s1^2 + s2^2 > 0:  v3 <- v3 |d_a|/|d_b|,
 * v_j <- v_j - s_j v3 |d_a| (D3_b/|d_b| - D3_a/|d_a|)/c (j = 1, 2). It depends on the
 * strain history only through sa and sb. */
void selm_fluid_rotate(const selm_fluid *f, const int m[3], double sa, double sb,
                       double complex v[3]);

/* nu int (-l) dt for a mode over a step with branch-strain moments int dt = dt,
 * int s dt = m1, int s^2 dt = m2: the exponent of its exact decay. */
double selm_fluid_decay_exponent(const selm_fluid *f, const int m[3], double dt,
                                 double m1, double m2);

/* The largest decay rate a = -mu l / rho over the modes, for strains |s| <= smax. */
double selm_fluid_max_rate(const selm_fluid *f, double smax);

#endif
