/* Benchmark: the cost of one noise injection (the fdt layer's per-step work: one
 * projected Gaussian field) beside one FFTW r2c + c2r pair of the three velocity
 * components, and nanoseconds per normal variate, measured in the same process.
 *
 * Output, one line per lattice, stable for comparison across commits:
 *   bench noise N=<n> threads=<t> inject_ms=<t> fft_pair3_ms=<t> ratio=<r>
 *     variates=<k> ns_per_variate=<t> rng_only_ns_per_variate=<t>
 *     single_call_ns_per_variate=<t> block_path=<avx512|portable>
 * rng_only draws rows of N/2 + 1 modes with selm_rng_normals4, as the noise layer
 * does; single_call draws one index (4 normals) per selm_rng_normals call. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include "fft.h"
#include "fluid.h"
#include "progress.h"
#include "rng.h"
#include "thermal.h"

static double seconds_per(void (*fn)(void *), void *ctx) {
  long reps = 0;
  double best = INFINITY;
  for (int trial = 0; trial < 5; trial++) { /* the best of 5 trials of 0.2 s */
    const double t0 = selm_wall_seconds();
    long n = 0;
    double el;
    do {
      fn(ctx);
      n++;
    } while ((el = selm_wall_seconds() - t0) < 0.2);
    best = fmin(best, el / n);
    reps += n;
  }
  return best;
}

typedef struct {
  selm_fluid *f;
  selm_fft *fft;
  selm_thermal *th;
  double complex *w;
  uint64_t step;
} ctx_t;

static void inject(void *p) {
  ctx_t *c = p;
  selm_thermal_add(c->th, c->f, 0.0, SELM_STREAM_NOISE, c->step++, 1,
                   selm_thermal_equilibrium_amplitude, c->th, c->w);
}

static void fft_pair(void *p) {
  ctx_t *c = p;
  selm_fft_forward(c->fft, 3);
  selm_fft_backward(c->fft, c->fft->spec, 3);
}

enum { RNG_INDICES = 1 << 16 };

static void rng_rows(void *p) {
  ctx_t *c = p;
  const size_t row = c->f->lat.n2h;
  double x[4 * row], acc = 0;
  for (size_t i = 0; i + row <= RNG_INDICES; i += row) {
    selm_rng_normals4(1, 1, c->step, i, row, x);
    acc += x[0];
  }
  c->step += acc > 1e300; /* keep the loop */
}

static void rng_single(void *p) {
  ctx_t *c = p;
  double x[4], acc = 0;
  for (int i = 0; i < RNG_INDICES; i++) {
    selm_rng_normals(1, 1, c->step, (uint64_t)i, 4, x);
    acc += x[0];
  }
  c->step += acc > 1e300;
}

int main(int argc, char **argv) {
  const int sizes[3] = {27, 36, 64};
  for (int k = 0; k < 3; k++) {
    const int n[3] = {sizes[k], sizes[k], sizes[k]};
    const selm_shear none = {.kind = SELM_SHEAR_NONE};
    selm_fluid f;
    selm_fft fft;
    selm_fluid_init(&f, n, 1.0, 1.0, 1.0, &none);
    selm_fft_init(&fft, &f.lat, SELM_FFT_MEASURE);
    selm_thermal th = {.seed = 1, .C0 = 1.0};
    ctx_t c = {&f, &fft, &th, calloc(3 * f.lat.nspec, sizeof(double complex)), 0};
    for (size_t i = 0; i < 3 * f.lat.nreal; i++) fft.real[i] = (double)(i % 13);
    const long v0 = th.variates;
    inject(&c);
    const long per = th.variates - v0;
    const double ti = seconds_per(inject, &c), tf = seconds_per(fft_pair, &c);
    const size_t row = f.lat.n2h;
    const double tr =
        seconds_per(rng_rows, &c) / (4.0 * (double)(RNG_INDICES / row * row));
    const double ts = seconds_per(rng_single, &c) / (4.0 * RNG_INDICES);
    printf("bench noise N=%d threads=%d inject_ms=%.4f fft_pair3_ms=%.4f ratio=%.3f "
           "variates=%ld ns_per_variate=%.2f rng_only_ns_per_variate=%.2f "
           "single_call_ns_per_variate=%.2f block_path=%s\n",
           sizes[k], omp_get_max_threads(), 1e3 * ti, 1e3 * tf, ti / tf, per,
           1e9 * ti / per, 1e9 * tr, 1e9 * ts, selm_rng_block_path());
    free(c.w);
    selm_fft_free(&fft);
    selm_fluid_free(&f);
  }
  return 0;
}
