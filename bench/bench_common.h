/* Small helpers shared by the benchmarks (header only: each benchmark is one file). */
#ifndef SELM_BENCH_COMMON_H
#define SELM_BENCH_COMMON_H

#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"

/* Bytes of heap in use now (main arena and mmap'ed blocks: FFTW's arrays too). */
static inline size_t bench_heap_in_use(void) {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

/* Parse the scene text and build its simulation; on failure print the library's
 * message, free what was built and return 1. heap (may be NULL) receives the bytes
 * selm_sim_create allocated. */
static inline int bench_sim_open(const char *text, selm_scene *sc, selm_sim *sim,
                                 double *heap) {
  if (selm_scene_parse("bench", text, strlen(text), sc)) {
    fprintf(stderr, "bench: %s\n", selm_last_error());
    return 1;
  }
  const size_t heap0 = bench_heap_in_use();
  if (selm_sim_create(sc, 0, sim)) {
    fprintf(stderr, "bench: %s\n", selm_last_error());
    selm_scene_free(sc);
    return 1;
  }
  if (heap) *heap = (double)bench_heap_in_use() - (double)heap0;
  return 0;
}

static inline void bench_sim_close(selm_sim *sim, selm_scene *sc) {
  selm_sim_free(sim);
  selm_scene_free(sc);
}

/* Fill ncomp components of the plan's real array with a fixed, non-trivial field. */
static inline void bench_fft_fill(selm_fft *fft, int ncomp) {
  for (size_t i = 0; i < (size_t)ncomp * fft->lat->nreal; i++)
    fft->real[i] = (double)(i % 17) - 8;
}

static inline int bench_cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median of v[0 .. n) (n > 0); sorts v. */
static inline double bench_median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, bench_cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

#endif
