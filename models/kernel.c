#include "kernel.h"

#include <math.h>
#include <stdbool.h>

#include "error.h"

int selm_kernel_init(selm_kernel *k, int width) {
  if (width < 1 || 4 * width > SELM_KERNEL_MAX_SUPPORT)
    return selm_fail(SELM_EINVAL, "kernel: width %d must lie in 1..4 (times dx)", width);
  k->width = width;
  k->support = 4 * width;
  return SELM_OK;
}

double selm_kernel_phi(double r) {
  const double x = fabs(r);
  if (x >= 2.0) return 0.0;
  if (x >= 1.0)
    return 0.125 * (5.0 - 2.0 * x - sqrt(fmax(0.0, -7.0 + 12.0 * x - 4.0 * x * x)));
  return 0.125 * (3.0 - 2.0 * x + sqrt(fmax(0.0, 1.0 + 4.0 * x - 4.0 * x * x)));
}

/* x into [0, L). Not fmod where it can be helped: its exact remainder costs a loop
 * over the quotient's exponent (30 ns a call for the x coordinate of particles
 * sheared far from the box, 3% of an overdamped step). x - L floor(x/L) is exact
 * inside the box and off by an ulp of x outside it, x's own precision, but only
 * while x/L is well below 2^53 (past it, a blow-up, y could land anywhere): fmod
 * beyond 2^40 boxes, which keeps every finite x in the box, so the stencil's node
 * stays an int. NaN and inf give NaN. */
static double wrap(double x, double L) {
  if (x >= 0 && x < L) return x;
  double y = fabs(x / L) < 0x1p40 ? x - L * floor(x / L) : fmod(x, L);
  if (y < 0) y += L;
  return y >= L ? 0.0 : y; /* NaN stays NaN */
}

void selm_kernel_qcoords(const selm_lattice *lat, double s, const double X[3],
                         double Q[3]) {
  Q[0] = wrap(X[0] - s * X[2], lat->len[0]);
  Q[1] = wrap(X[1], lat->len[1]);
  Q[2] = wrap(X[2], lat->len[2]);
}

void selm_kernel_stencil_at(const selm_kernel *k, const selm_lattice *lat,
                            const double Q[3], selm_kernel_stencil *st) {
  const double dx = lat->dx, a = k->width;
  for (int j = 0; j < 3; j++) {
    /* nodes i with |Q/dx - i| < 2a: i from floor(Q/dx) - 2a + 1. A coordinate that
     * is not finite (a blow-up inside a step) takes node 0, so the int conversion is
     * defined, and its weights stay NaN, which the step's end check reports. */
    const double u = Q[j] / dx, fl = isfinite(u) ? floor(u) : 0.0;
    const int first = (int)fl - 2 * k->width + 1;
    for (int i = 0; i < k->support; i++)
      st->node[j][i] = selm_lattice_wrap(first + i, lat->n[j]);
    if (k->width == 1) {
      /* phi(f + 1), phi(f), phi(f - 1), phi(f - 2) with f = u - floor(u) in [0, 1):
       * (B.1)'s square roots at these four points are all sqrt(1 + 4f - 4f^2) */
      const double f = u - fl, q = sqrt(1.0 + 4.0 * f * (1.0 - f)), c = 0.125 / dx;
      st->w[j][0] = c * (3.0 - 2.0 * f - q);
      st->w[j][1] = c * (3.0 - 2.0 * f + q);
      st->w[j][2] = c * (1.0 + 2.0 * f + q);
      st->w[j][3] = c * (1.0 + 2.0 * f - q);
    } else {
      for (int i = 0; i < k->support; i++)
        st->w[j][i] = selm_kernel_phi((u - (first + i)) / a) / (a * dx);
    }
  }
}

/* One loop serves both directions: the stencil's nodes and product weights. S, spread
 * and contig are compile-time constants where apply() instantiates it, so the loops
 * over the 4 x 4 x 4 nodes of the usual width unroll and the direction is not
 * re-tested. contig: the stencil's y nodes are consecutive (no periodic wrap inside
 * it), so each (x, z) row is S adjacent doubles per component and the loop over them
 * vectorizes; the interpolation then keeps one partial sum per y node. */
static inline __attribute__((always_inline)) void
apply_nodes(int S, const selm_lattice *lat, const selm_kernel_stencil *st, double *field,
            int ncomp, double *vec, int spread, int contig) {
  const double vol = lat->dx * lat->dx * lat->dx;
  double acc[3][SELM_KERNEL_MAX_SUPPORT];
  for (int c = 0; c < ncomp; c++)
    for (int b = 0; b < S; b++) acc[c][b] = 0;
  for (int a = 0; a < S; a++) {
    for (int c3 = 0; c3 < S; c3++) {
      const size_t row = selm_lattice_real_index(lat, st->node[0][a], 0, st->node[2][c3]);
      const double w13 = st->w[0][a] * st->w[2][c3];
      for (int c = 0; c < ncomp; c++) {
        double *fc = field + (size_t)c * lat->nreal + row;
        for (int b = 0; b < S; b++) {
          const int y = contig ? st->node[1][0] + b : st->node[1][b];
          const double wt = w13 * st->w[1][b];
          if (spread)
            fc[y] += wt * vec[c];
          else
            acc[c][b] += wt * fc[y];
        }
      }
    }
  }
  if (!spread)
    for (int c = 0; c < ncomp; c++) {
      double sum = 0;
      for (int b = 0; b < S; b++) sum += acc[c][b];
      vec[c] = sum * vol;
    }
}

static inline __attribute__((always_inline)) void
apply(const selm_kernel *k, const selm_lattice *lat, const selm_kernel_stencil *st,
      double *field, int ncomp, double *vec, int spread) {
  if (k->support == 4 && ncomp == 3) { /* width 1, three components: the common case */
    const bool contig = st->node[1][3] == st->node[1][0] + 3;
    if (spread && contig)
      apply_nodes(4, lat, st, field, 3, vec, 1, 1);
    else if (spread)
      apply_nodes(4, lat, st, field, 3, vec, 1, 0);
    else if (contig)
      apply_nodes(4, lat, st, field, 3, vec, 0, 1);
    else
      apply_nodes(4, lat, st, field, 3, vec, 0, 0);
  } else {
    apply_nodes(k->support, lat, st, field, ncomp, vec, spread, 0);
  }
}

/* One stencil's rows: the first node of every 8 (a cache line) and the last. */
static inline __attribute__((always_inline)) void
prefetch_rows(const selm_kernel *k, const selm_lattice *lat,
              const selm_kernel_stencil *st, const double *field, int ncomp, int write) {
  const int S = k->support;
  for (int a = 0; a < S; a++)
    for (int c3 = 0; c3 < S; c3++) {
      const size_t row = selm_lattice_real_index(lat, st->node[0][a], 0, st->node[2][c3]);
      for (int c = 0; c < ncomp; c++) {
        const double *fc = field + (size_t)c * lat->nreal + row;
        for (int b = 0; b < S + 7; b += 8) {
          const double *p = fc + st->node[1][b < S ? b : S - 1];
          if (write)
            __builtin_prefetch(p, 1, 3);
          else
            __builtin_prefetch(p, 0, 3);
        }
      }
    }
}

void selm_kernel_prefetch_rows(const selm_kernel *k, const selm_lattice *lat,
                               const selm_kernel_stencil *st, const double *field,
                               int ncomp, bool write) {
  if (write)
    prefetch_rows(k, lat, st, field, ncomp, 1);
  else
    prefetch_rows(k, lat, st, field, ncomp, 0);
}

bool selm_kernel_prefetch_pays(const selm_kernel *k, const selm_lattice *lat, size_t np) {
  const double nodes = (double)lat->n[0] * lat->n[1] * lat->n[2];
  return (double)np * k->support * k->support * k->support <= nodes;
}

void selm_kernel_interpolate(const selm_kernel *k, const selm_lattice *lat,
                             const selm_kernel_stencil *st, const double *w, int ncomp,
                             double *v) {
  apply(k, lat, st, (double *)w, ncomp, v, 0);
}

void selm_kernel_spread(const selm_kernel *k, const selm_lattice *lat,
                        const selm_kernel_stencil *st, const double *F, int ncomp,
                        double *f) {
  apply(k, lat, st, f, ncomp, (double *)F, 1);
}
