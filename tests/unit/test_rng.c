/* The normal generator (core/rng.c, DESIGN.md §5): the vectorized block gives the same
 * bits as per-index calls (on the path this processor takes; ctest runs it again with
 * SELM_RNG_AVX512=0 for the portable one), and the variates are standard normal and
 * uncorrelated.
 *
 * Statistics from one fixed seed, n = 2^22 variates. Moments and correlations must lie
 * within 4 standard errors of their exact values (SE of the mean 1/sqrt(n), of the
 * second moment sqrt(2/n), of the fourth sqrt(96/n), of a correlation 1/sqrt(n), of
 * a correlation of squares 1/sqrt(n) too, since x^2 - 1 has variance 2 and the pair's
 * product of centred squares variance 4); the tail count (|x| beyond the ziggurat's
 * R = 3.654, drawn by the rejection tail) within 4 Poisson SE. Two histograms must
 * have a chi-square p-value above 1e-4 (the chance of a false failure, each): one of
 * 0.125-wide bins on [-6, 6] plus the two outer ones, and one, of 16M variates, whose
 * bins are the halves of the ziggurat's layers [x_{i-1}, x_i] on either side of 0
 * (edges from Marsaglia and Tsang's recursion, computed here), which sees an error of
 * the rare wedge test: a wrong acceptance moves mass between the halves of a layer,
 * a shift far below the resolution of the coarse histogram. */
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rng.h"
#include "testing.h"

static double normal_cdf(double x) {
  return 0.5 * erfc(-x / M_SQRT2);
}

static void check_block_matches_calls(uint64_t index0, size_t count) {
  double *blk = malloc(4 * count * sizeof *blk), one[4];
  selm_rng_normals4(42, SELM_STREAM_TEST, 7, index0, count, blk);
  size_t bad = 0;
  for (size_t k = 0; k < count; k++) {
    selm_rng_normals(42, SELM_STREAM_TEST, 7, index0 + k, 4, one);
    bad += memcmp(one, blk + 4 * k, sizeof one) != 0;
  }
  CHECK(bad == 0, "%zu of %zu indices from %llu differ between block and single calls",
        bad, count, (unsigned long long)index0);
  free(blk);
}

/* The chi-square p-value of 2^24 variates binned by the halves of the 256-layer
 * ziggurat's layers (|x| in [x_{i-1}, x_i], split at the midpoint; the tail split at
 * R + 0.3), either sign. */
static double layer_histogram(void) {
  enum { LAYERS = 256, HALF = 2 * LAYERS, NBINS = 2 * HALF };
  const double R = 3.6541528853610088, V = 0.00492867323399;
  double edge[HALF + 1]; /* |x| bin edges, increasing, edge[HALF] = inf */
  double x[LAYERS];      /* x[0] = 0, x[i] the layer edges, x[255] = R */
  x[LAYERS - 1] = R;
  for (int i = LAYERS - 2; i >= 1; i--)
    x[i] = sqrt(-2.0 * log(V / x[i + 1] + exp(-0.5 * x[i + 1] * x[i + 1])));
  x[0] = 0;
  for (int i = 0; i + 1 < LAYERS; i++) {
    edge[2 * i] = x[i];
    edge[2 * i + 1] = 0.5 * (x[i] + x[i + 1]);
  }
  edge[HALF - 2] = R;
  edge[HALF - 1] = R + 0.3;
  edge[HALF] = INFINITY;
  const size_t count = 1u << 22, n = 4 * count;
  double *v = malloc(n * sizeof *v);
  static long hist[NBINS];
  selm_rng_normals4(7, SELM_STREAM_NOISE, 9, 0, count, v);
  for (size_t i = 0; i < n; i++) {
    const double a = fabs(v[i]);
    int lo = 0, hi = HALF; /* edge[lo] <= a < edge[hi] */
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      if (a >= edge[mid])
        lo = mid;
      else
        hi = mid;
    }
    hist[lo + (v[i] < 0 ? HALF : 0)]++;
  }
  double chi2 = 0;
  for (int b = 0; b < NBINS; b++) {
    const int k = b % HALF;
    const double e = n * (normal_cdf(edge[k + 1]) - normal_cdf(edge[k]));
    chi2 += (hist[b] - e) * (hist[b] - e) / e;
  }
  free(v);
  const double p = gsl_cdf_chisq_Q(chi2, NBINS - 1);
  CHECK(p > 1e-4, "layer-half chi-square %.1f on %d dof, p = %.2e", chi2, NBINS - 1, p);
  return p;
}

int main(void) {
  check_block_matches_calls(0, 1000);
  check_block_matches_calls((1ull << 32) - 100, 300); /* across the 32-bit word */
  check_block_matches_calls(5, 63);                   /* shorter than a chunk */
  /* every split of a row between 16-counter kernel blocks and single counters */
  const size_t rows[] = {1, 2, 3, 14, 16, 17, 18, 19, 33, 35, 64, 65, 130};
  for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++)
    check_block_matches_calls(3 * rows[r], rows[r]);
  printf("block path: %s\n", selm_rng_block_path());

  /* a draw's prefix does not depend on how many are asked for */
  double six[6], eight[8];
  selm_rng_normals(3, SELM_STREAM_NOISE, 11, 99, 6, six);
  selm_rng_normals(3, SELM_STREAM_NOISE, 11, 99, 8, eight);
  CHECK(memcmp(six, eight, sizeof six) == 0, "normals(6) is not a prefix of normals(8)");

  const size_t count = 1u << 20, n = 4 * count;
  double *x = malloc(n * sizeof *x);
  selm_rng_normals4(20261216, SELM_STREAM_NOISE, 3, 1000, count, x);

  double m1 = 0, m2 = 0, m4 = 0, c_lane = 0, c_index = 0, c_sq = 0;
  long tail = 0;
  enum { NB = 96 + 2 };
  long hist[NB] = {0};
  for (size_t i = 0; i < n; i++) {
    const double v = x[i], v2 = v * v;
    m1 += v;
    m2 += v2;
    m4 += v2 * v2;
    tail += fabs(v) > 3.6541528853610088;
    const int b = v < -6 ? 0 : v >= 6 ? NB - 1 : 1 + (int)floor((v + 6) / 0.125);
    hist[b]++;
    if (i % 4 != 3) { /* next word of the same counter */
      c_lane += v * x[i + 1];
      c_sq += (v2 - 1) * (x[i + 1] * x[i + 1] - 1) / 2;
    }
    if (i + 4 < n) c_index += v * x[i + 4]; /* same word, next index */
  }
  const double N = (double)n, nl = 0.75 * N, ni = N - 4;
  CHECK(fabs(m1 / N) < 4 / sqrt(N), "mean %.3e, SE %.1e", m1 / N, 1 / sqrt(N));
  CHECK(fabs(m2 / N - 1) < 4 * sqrt(2 / N), "<x^2> - 1 = %.3e, SE %.1e", m2 / N - 1,
        sqrt(2 / N));
  CHECK(fabs(m4 / N - 3) < 4 * sqrt(96 / N), "<x^4> - 3 = %.3e, SE %.1e", m4 / N - 3,
        sqrt(96 / N));
  CHECK(fabs(c_lane / nl) < 4 / sqrt(nl), "lane correlation %.3e", c_lane / nl);
  CHECK(fabs(c_index / ni) < 4 / sqrt(ni), "index correlation %.3e", c_index / ni);
  CHECK(fabs(c_sq / nl) < 4 / sqrt(nl), "correlation of squares %.3e", c_sq / nl);
  const double tail_mean = N * 2 * normal_cdf(-3.6541528853610088);
  CHECK(fabs(tail - tail_mean) < 4 * sqrt(tail_mean), "tail count %ld, expected %.1f",
        tail, tail_mean);

  double chi2 = 0;
  for (int b = 0; b < NB; b++) {
    const double lo = b == 0 ? -INFINITY : -6 + 0.125 * (b - 1);
    const double hi = b == NB - 1 ? INFINITY : -6 + 0.125 * b;
    const double e = N * (normal_cdf(hi) - normal_cdf(lo));
    chi2 += (hist[b] - e) * (hist[b] - e) / e;
  }
  const double p = gsl_cdf_chisq_Q(chi2, NB - 1);
  CHECK(p > 1e-4, "histogram chi-square %.1f on %d dof, p = %.2e", chi2, NB - 1, p);
  const double p_layers = layer_histogram();
  printf("mean %.2e  <x^2>-1 %.2e  <x^4>-3 %.2e  corr lane %.1e index %.1e sq %.1e  "
         "tail %ld (%.1f)  chi2 %.1f/%d p=%.3f; layer halves p=%.3f\n",
         m1 / N, m2 / N - 1, m4 / N - 3, c_lane / nl, c_index / ni, c_sq / nl, tail,
         tail_mean, chi2, NB - 1, p, p_layers);
  free(x);
  TEST_END();
}
