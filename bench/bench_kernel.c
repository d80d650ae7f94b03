/* Benchmark: the kernel's spreading and interpolation per particle, with and without
 * asking the cache for the next particles' nodes (selm_kernel_prefetch, as
 * integrators/coupling.c does), on one thread, both measured in the same process.
 *
 * Particles sit at uniform random points of an N^3 lattice (3 components, the kernel of
 * width 1: 4 x 4 x 4 nodes), so each touches 16 scattered rows of 4 nodes per
 * component; on a field larger than the cache (N >= 64: 6.3 MB) those are misses, and
 * the figure to read is the gain, plain over prefetched. Times are medians of whole
 * passes over the particles, plain and prefetched in turn, each after the cache was
 * refilled with other data (as in a step, where FFTs run between spreading and
 * gathering). Layout uniform: particles at independent points; chain: each 0.5 dx from
 * the one before, as the neighbours of a polymer or a membrane in index order.
 *
 * One line per case, stable for comparison across commits:
 *   bench kernel N=<n> particles=<p> layout=<uniform|chain> spread_ns=<prefetched>
 *     spread_plain_ns=<t>
 *     gather_ns=<prefetched> gather_plain_ns=<t> spread_gain=<plain/prefetched>
 *     gather_gain=<plain/prefetched> selm_prefetches=<yes|no: what the coupling does
 *     for this case, selm_kernel_prefetch_pays> */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_common.h"
#include "kernel.h"
#include "progress.h"

enum {
  PASSES = 15,
  AHEAD = SELM_KERNEL_PREFETCH_AHEAD,
  FLUSH_DOUBLES = 1 << 23
}; /* 64 MB of other data */

typedef enum { SPREAD, GATHER } pass_kind;

/* Seconds per particle of one pass over the particles. */
static double pass(const selm_kernel *k, const selm_lattice *lat,
                   const selm_kernel_stencil *st, int np, double *field, pass_kind kind,
                   bool prefetch, double *flush) {
  for (size_t i = 0; i < FLUSH_DOUBLES; i += 8) flush[i] += 1.0;
  double v[3] = {1.0, -2.0, 0.5}, acc = 0;
  const double t0 = selm_wall_seconds();
  for (int j = 0; j < np; j++) {
    if (prefetch && j + AHEAD < np)
      selm_kernel_prefetch(k, lat, &st[j + AHEAD], &st[j + AHEAD - 1], field, 3,
                           kind == SPREAD);
    if (kind == SPREAD) {
      selm_kernel_spread(k, lat, &st[j], v, 3, field);
    } else {
      selm_kernel_interpolate(k, lat, &st[j], field, 3, v);
      acc += v[0];
    }
  }
  const double t = (selm_wall_seconds() - t0) / np;
  if (acc == 1e300) puts(""); /* keep the loop */
  return t;
}

/* The median pass without (med[0]) and with (med[1]) prefetching, the two taken in
 * turn: timed one after the other, whichever came second read 10-50 ns a particle
 * slower, with or without prefetching. */
static void median_passes(const selm_kernel *k, const selm_lattice *lat,
                          const selm_kernel_stencil *st, int np, double *field,
                          pass_kind kind, double *flush, double med[2]) {
  double t[2][PASSES];
  for (int r = 0; r < PASSES; r++)
    for (int pf = 0; pf < 2; pf++)
      t[pf][r] = pass(k, lat, st, np, field, kind, pf, flush);
  for (int pf = 0; pf < 2; pf++) med[pf] = bench_median(t[pf], PASSES);
}

static int bench(int n, int np, bool chain, double *flush) {
  selm_lattice lat;
  selm_kernel k;
  const int dims[3] = {n, n, n};
  if (selm_lattice_init(&lat, dims, 1.0) || selm_kernel_init(&k, 1)) {
    fprintf(stderr, "bench: %s\n", selm_last_error());
    return 1;
  }
  double *field = calloc(3 * lat.nreal, sizeof *field);
  selm_kernel_stencil *st = malloc(sizeof *st * (size_t)np);
  if (!field || !st) {
    free(field);
    free(st);
    fprintf(stderr, "bench: out of memory\n");
    return 1;
  }
  srand(1);
  double Q[3];
  for (int c = 0; c < 3; c++) Q[c] = n * (rand() / (RAND_MAX + 1.0));
  for (int j = 0; j < np; j++) {
    /* uniform, or a chain: each particle 0.5 dx from the one before (a random
     * direction), as a polymer's or a membrane's neighbours in index order */
    double step[3], norm = 0;
    for (int c = 0; c < 3; c++) {
      step[c] = rand() / (RAND_MAX + 1.0) - 0.5;
      norm += step[c] * step[c];
    }
    for (int c = 0; c < 3; c++) {
      Q[c] = chain ? Q[c] + 0.5 * step[c] / sqrt(norm) : n * (rand() / (RAND_MAX + 1.0));
      Q[c] -= n * floor(Q[c] / n);
    }
    selm_kernel_stencil_at(&k, &lat, Q, &st[j]);
  }
  double t[4];
  for (int kind = 0; kind < 2; kind++)
    median_passes(&k, &lat, st, np, field, kind, flush, t + 2 * kind);
  printf("bench kernel N=%d particles=%d layout=%s spread_ns=%.1f spread_plain_ns=%.1f "
         "gather_ns=%.1f gather_plain_ns=%.1f spread_gain=%.2f gather_gain=%.2f "
         "selm_prefetches=%s\n",
         n, np, chain ? "chain" : "uniform", 1e9 * t[1], 1e9 * t[0], 1e9 * t[3],
         1e9 * t[2], t[0] / t[1], t[2] / t[3],
         selm_kernel_prefetch_pays(&k, &lat, (size_t)np) ? "yes" : "no");
  fflush(stdout);
  free(field);
  free(st);
  return 0;
}

int main(void) {
  double *flush = calloc(FLUSH_DOUBLES, sizeof *flush);
  if (!flush) return 1;
  const int sizes[4] = {36, 48, 64, 128}, counts[2] = {1000, 10000};
  int rc = 0;
  for (int i = 0; i < 4 && !rc; i++)
    for (int j = 0; j < 2 && !rc; j++)
      for (int chain = 0; chain < 2 && !rc; chain++)
        rc = bench(sizes[i], counts[j], chain, flush);
  free(flush);
  return rc;
}
