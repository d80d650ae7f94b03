/* Thermal fluctuations of the fluid: projected Gaussian noise per Fourier mode
 * (DESIGN.md §5, paper (4.13)-(4.17)).
 *
 * At equilibrium every mode has covariance C0 P_k, C0 = k_B T / (rho dx^3) (unitary
 * transforms), so the per-node variance of each component is C0 (1/3N) sum_k tr P_k.
 * The noise of a mode lives in the range of P: two complex unit normals in an
 * orthonormal basis of the plane normal to d (no projection needed), or three real
 * ones at the self-conjugate modes where d = 0. Conjugate partners in the planes
 * m2 = 0 and m2 = N2/2 get conjugate noise, so the field stays real. Variates are
 * keyed by (seed, stream, step, mode) (core/rng.h). */
#ifndef SELM_THERMAL_H
#define SELM_THERMAL_H

#include <complex.h>
#include <stdint.h>

#include "fluid.h"

/* The part of a step that the path increments are drawn for. A fixed step at T > 0
 * is split at the remaps inside it (integrators/sim.c), and the Brownian increment of
 * each of its r substeps (noise.base_step) is shared among the parts it overlaps by a
 * Brownian bridge, so that the parts' increments are independent and add up to the
 * whole step's. Within a substep cut at x_1 < x_2 < ... (fractions of it, x_0 = 0),
 * with R_0 its unit normal and rest_q = (1 - x_{q+1}) / (1 - x_q), the piece from x_q
 * to x_{q+1} has the unit normal
 *   u_q = sqrt(1 - rest_q) R_q + sqrt(rest_q) xi_q,
 *   R_{q+1} = sqrt(rest_q) R_q - sqrt(1 - rest_q) xi_q
 * (an orthogonal map of the unit normals (R_q, xi_q)), the last piece R. xi_q is drawn
 * from SELM_STREAM_BRIDGE keyed by the substep's index and q, so the path is the same
 * at every integrator.step with the same base_step, also across the remaps: a run at
 * base_step cuts its own step at the same times with the same keys. */
enum { SELM_STEP_PARTS = 8 };
typedef struct {
  int index;                   /* the part being drawn */
  double end[SELM_STEP_PARTS]; /* where part j <= index ends, in fractions of the step
                                  (1 for the last); end[0] = 0: a whole step (zeroed) */
} selm_step_part;

typedef struct {
  uint64_t seed;
  double C0;           /* k_B T / (rho dx^3) */
  long variates;       /* normals drawn so far */
  selm_step_part part; /* of the step the path stream (SELM_STREAM_NOISE) is drawn for */
} selm_thermal;

/* a[m2], m2 = 0 .. len - 1: the standard deviations that multiply the unit projected
 * noises of the modes of row r (at the strain of the draw; selm_mode_row_lap gives
 * their l). A row at a time, so the callbacks' loops vectorize. The value at k = 0 is
 * not used (that mode is held at zero). */
typedef void (*selm_thermal_amplitude)(const selm_mode_row *r, int len, void *ctx,
                                       double *a);

/* w += amp(md) P(s) zeta_k for every mode. zeta_k is drawn from stream at step; with
 * substeps r > 1 it is the sum of the r unit increments keyed step*r .. step*r+r-1,
 * over sqrt(r): the Brownian increment of a coarse step is the sum of those of the
 * fine steps it covers (same-path refinement). On stream SELM_STREAM_NOISE it is that
 * of the part th->part of the step (the bridge above; a whole step unless split),
 * over the square root of the part's length in substeps. */
void selm_thermal_add(selm_thermal *th, const selm_fluid *f, double s, uint32_t stream,
                      uint64_t step, int substeps, selm_thermal_amplitude amp, void *ctx,
                      double complex *w);

/* As selm_thermal_add into a field of zeros, whatever w held: w = amp(md) P(s) zeta_k
 * (the same numbers, one pass over w instead of clearing it first). */
void selm_thermal_set(selm_thermal *th, const selm_fluid *f, double s, uint32_t stream,
                      uint64_t step, int substeps, selm_thermal_amplitude amp, void *ctx,
                      double complex *w);

/* Amplitudes of a correlated pair of noise fields made of the path increment zeta_p
 * (stream SELM_STREAM_NOISE with substeps, of the part th->part) and an extra
 * independent draw zeta_e (SELM_STREAM_EXP, keyed by the step and the part):
 * w += P(s) (a[0] zeta_p + a[1] zeta_e), W += P(s_W) (a[2] zeta_p + a[3] zeta_e), the
 * same normals in the projections of two strains. The exp scheme uses it for the
 * velocity at the end of a part (s its end strain) and the velocity's integral over the
 * part (s_W its mean strain); the amplitudes' row (r) is at s. */
typedef void (*selm_thermal_pair_amplitudes)(const selm_mode_row *r, int len, void *ctx,
                                             double *a); /* a[k * len + m2], k < 4 */

void selm_thermal_add_pair(selm_thermal *th, const selm_fluid *f, double s, double s_W,
                           uint64_t step, int substeps, selm_thermal_pair_amplitudes amps,
                           void *ctx, double complex *w, double complex *W);

/* Variance restoration after a remap to the fluid's current branch from the branch
 * delta below it (DESIGN §3): the re-projection removed C0 P_new (I - P_old) P_new;
 * add it back, sqrt(C0) (P_new dhat_old) zeta per mode (rank one). zeta is keyed by
 * key: the run's count of remaps before this one, the same at every step size now
 * that every remap is taken where the strain reaches +-1/2. */
void selm_thermal_restore_remap(selm_thermal *th, const selm_fluid *f, double s_new,
                                int delta, uint64_t key, double complex *w);

/* The exact equilibrium per-node variance C0 (1/3N) sum_k tr P_k at strain s. */
double selm_thermal_node_variance(const selm_thermal *th, const selm_fluid *f, double s);

/* Amplitude sqrt(C0) (an equilibrium sample); ctx is the selm_thermal. */
void selm_thermal_equilibrium_amplitude(const selm_mode_row *r, int len, void *ctx,
                                        double *a);

#endif
