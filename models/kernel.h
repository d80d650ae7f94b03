/* The Peskin 4-point kernel and the coupling operators Gamma (interpolate) and
 * Lambda (spread) in sheared coordinates (DESIGN.md §4, paper (4.25), (4.26), (B.1)).
 *
 * delta_a(r) = a^-3 phi(r1/a) phi(r2/a) phi(r3/a) with a = n dx, evaluated in the
 * q-coordinates of the lattice: a particle at lab X sits at
 * Q = (X1 - s X3, X2, X3) (mod L), s the branch strain, which is the same for all of
 * its Lees-Edwards images (N1 = N3). The map has Jacobian 1, so
 *   (Gamma w)_j = sum_m delta_a(q_m - Q_j) w_m dx^3,  (Lambda F)_m = sum_j F_j
 * delta_a(q_m - Q_j) are adjoint exactly: <Gamma w, F> = <w, Lambda F> dx^3. Both use the
 * same weights. */
#ifndef SELM_KERNEL_H
#define SELM_KERNEL_H

#include <stdbool.h>

#include "lattice.h"

enum { SELM_KERNEL_MAX_SUPPORT = 4 * 4 }; /* nodes per direction for width <= 4 dx */

/* The kernel's effective hydrodynamic radius in units of dx at kernel_width 1: the
 * Stokes drag 6 pi mu a of a particle (test_mobility measures it over N = 16..48,
 * spread below 0.5%, and checks this value to 2e-4; docs/structures.md). */
#define SELM_KERNEL_RADIUS 1.2522

typedef struct {
  int width;   /* a = width dx, width >= 1 */
  int support; /* nodes per direction: 4 width */
} selm_kernel;

int selm_kernel_init(selm_kernel *k, int width);

/* Peskin's 4-point function phi(r) (B.1), support |r| < 2. */
double selm_kernel_phi(double r);

/* The q-coordinates of lab position X at branch strain s, wrapped into [0, L). */
void selm_kernel_qcoords(const selm_lattice *lat, double s, const double X[3],
                         double Q[3]);

/* The nodes and weights of a particle at Q: node[j][i] is the i-th node index along
 * direction j (wrapped into the lattice, so spreading and interpolation need no
 * modulo), w[j][i] its 1-D weight phi(r/a)/(a dx), the kernel in lattice units a = width.
 */
typedef struct {
  int node[3][SELM_KERNEL_MAX_SUPPORT];
  double w[3][SELM_KERNEL_MAX_SUPPORT];
} selm_kernel_stencil;

void selm_kernel_stencil_at(const selm_kernel *k, const selm_lattice *lat,
                            const double Q[3], selm_kernel_stencil *st);

/* v = Gamma w at the stencil: w has ncomp real components in the internal layout. */
void selm_kernel_interpolate(const selm_kernel *k, const selm_lattice *lat,
                             const selm_kernel_stencil *st, const double *w, int ncomp,
                             double *v);

/* selm_kernel_prefetch asks the cache for the field's nodes under the stencil st, to
 * be read (interpolation) or written (spreading) soon, unless the stencil prev (the
 * particle before it in the loop; NULL: none) lies near it in z, which most likely
 * overlaps it, so that its nodes are in cache already. The particles' stencils touch
 * 16 scattered rows per component, each a cache miss on a field larger than the
 * cache: issued a particle or two ahead, the misses overlap instead of stalling one by
 * one. */
/* How far ahead spreading and gathering prefetch, in particles (1 to 4 measured alike
 * at N = 64, 6 and 8 slower). */
enum { SELM_KERNEL_PREFETCH_AHEAD = 2 };

void selm_kernel_prefetch_rows(const selm_kernel *k, const selm_lattice *lat,
                               const selm_kernel_stencil *st, const double *field,
                               int ncomp, bool write);

/* (Inline: along a chain it is called for every particle and does nothing; the test
 * in all three directions cost 10-15% there, in z alone about half that.) */
static inline void selm_kernel_prefetch(const selm_kernel *k, const selm_lattice *lat,
                                        const selm_kernel_stencil *st,
                                        const selm_kernel_stencil *prev,
                                        const double *field, int ncomp, bool write) {
  if (prev) { /* prev near st in z, cyclically: most likely they overlap */
    const int a = st->node[2][0] - prev->node[2][0], n = lat->n[2];
    if ((a < k->support && a > -k->support) || a >= n - k->support || a <= k->support - n)
      return;
  }
  selm_kernel_prefetch_rows(k, lat, st, field, ncomp, write);
}

/* Whether prefetching pays for np particles: when their stencils cover the lattice at
 * most once (np support^3 <= N1 N2 N3). bench_kernel measured, plain over prefetched
 * (spreading; gathering), for particles at independent points: 1.7-1.9 and 1.3-1.7 at
 * N = 64 with 1000 (three runs), 1.7-2.0 and 1.0-1.3 at N = 128 with 1000 or 10000,
 * but 0.55-0.65 and 0.45-0.65 at N = 36 with 10000 and 0.7-0.8 and 0.9 at N = 48:
 * where the stencils overlap, most nodes are in cache from the particles before, and
 * the prefetches only cost. Along a chain (each particle 0.5 dx from the one before)
 * every prefetch cost, 0.5-0.7 at every size without prev's test; with it 0.8-1.0
 * (what is left is the test). */
bool selm_kernel_prefetch_pays(const selm_kernel *k, const selm_lattice *lat, size_t np);

/* f += Lambda F at the stencil (force density, ncomp components). */
void selm_kernel_spread(const selm_kernel *k, const selm_lattice *lat,
                        const selm_kernel_stencil *st, const double *F, int ncomp,
                        double *f);

#endif
