#include "stats.h"

#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"

int selm_stats_autocorrelation(const double *x, size_t n, size_t maxlag, double *out) {
  if (n < 2 || maxlag >= n)
    return selm_fail(SELM_EINVAL, "autocorrelation: too few samples");
  const double mean = gsl_stats_mean(x, 1, n);
  double c0 = 0;
  for (size_t i = 0; i < n; i++) c0 += (x[i] - mean) * (x[i] - mean);
  for (size_t k = 0; k <= maxlag; k++) {
    double ck = 0;
    for (size_t i = 0; i + k < n; i++) ck += (x[i] - mean) * (x[i + k] - mean);
    out[k] = c0 > 0 ? ck / c0 : (k == 0);
  }
  return SELM_OK;
}

int selm_stats_summarize(const double *x, size_t n, selm_stats_summary *s) {
  if (n < 16) return selm_fail(SELM_EINVAL, "statistics: %zu samples are too few", n);
  s->n = n;
  s->mean = gsl_stats_mean(x, 1, n);
  s->sd = gsl_stats_sd_m(x, 1, n, s->mean);
  /* autocovariances by direct sums up to where Geyer's sequence stops */
  const size_t maxlag = n / 2;
  double c0 = 0;
  for (size_t i = 0; i < n; i++) c0 += (x[i] - s->mean) * (x[i] - s->mean);
  double tau = 0.5;
  if (c0 > 0) {
    for (size_t m = 0; 2 * m + 1 < maxlag; m++) {
      double pair = 0;
      for (size_t k = 2 * m; k <= 2 * m + 1; k++) {
        double ck = 0;
        for (size_t i = 0; i + k < n; i++) ck += (x[i] - s->mean) * (x[i + k] - s->mean);
        pair += ck / c0;
      }
      if (m == 0) pair -= 1.0; /* rho_0 = 1 is the 1/2 + 1/2 already counted */
      if (pair <= 0 && m > 0) break;
      tau += pair;
    }
  }
  s->tau = fmax(tau, 0.5);
  s->se = s->sd * sqrt(2.0 * s->tau / (double)n);
  return SELM_OK;
}

int selm_stats_batch_means(const double *x, size_t n, size_t nbatch, double *mean,
                           double *se) {
  if (nbatch < 2 || n < nbatch)
    return selm_fail(SELM_EINVAL, "batch means: too few samples");
  const size_t len = n / nbatch;
  double *b = malloc(sizeof *b * nbatch);
  if (!b) return selm_fail(SELM_ENOMEM, "out of memory");
  for (size_t j = 0; j < nbatch; j++) b[j] = gsl_stats_mean(x + j * len, 1, len);
  *mean = gsl_stats_mean(b, 1, nbatch);
  *se = gsl_stats_sd_m(b, 1, nbatch, *mean) / sqrt((double)nbatch);
  free(b);
  return SELM_OK;
}
