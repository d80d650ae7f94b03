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

/* Geyer's initial positive sequence on x[0..n) with mean `mean`: the integrated
 * autocorrelation time in samples (at least 1/2). */
static double geyer_tau(const double *x, size_t n, double mean) {
  const size_t maxlag = n / 2;
  double c0 = 0;
  for (size_t i = 0; i < n; i++) c0 += (x[i] - mean) * (x[i] - mean);
  double tau = 0.5;
  if (c0 > 0) {
    for (size_t m = 0; 2 * m + 1 < maxlag; m++) {
      double pair = 0;
      for (size_t k = 2 * m; k <= 2 * m + 1; k++) {
        double ck = 0;
        for (size_t i = 0; i + k < n; i++) ck += (x[i] - mean) * (x[i + k] - mean);
        pair += ck / c0;
      }
      if (m == 0) pair -= 1.0; /* rho_0 = 1 is the 1/2 + 1/2 already counted */
      if (pair <= 0 && m > 0) break;
      tau += pair;
    }
  }
  return fmax(tau, 0.5);
}

int selm_stats_summarize(const double *x, size_t n, selm_stats_summary *s) {
  if (n < 16) return selm_fail(SELM_EINVAL, "statistics: %zu samples are too few", n);
  s->n = n;
  s->mean = gsl_stats_mean(x, 1, n);
  s->sd = gsl_stats_sd_m(x, 1, n, s->mean);
  s->tau = geyer_tau(x, n, s->mean);
  s->se = s->sd * sqrt(2.0 * s->tau / (double)n);
  s->first = 0;
  return SELM_OK;
}

int selm_stats_summarize_binned(const double *x, size_t n, size_t bins,
                                selm_stats_summary *s) {
  if (n < 16) return selm_fail(SELM_EINVAL, "statistics: %zu samples are too few", n);
  const size_t b = bins >= 16 && n >= 2 * bins ? n / bins : 1, k = n / b;
  if (b == 1) return selm_stats_summarize(x, n, s);
  double *y = malloc(sizeof *y * k);
  if (!y) return selm_fail(SELM_ENOMEM, "out of memory");
  const size_t first = n - k * b; /* fewer than b samples at the start are left out */
  for (size_t j = 0; j < k; j++) y[j] = gsl_stats_mean(x + first + j * b, 1, b);
  selm_stats_summary bs;
  const int rc = selm_stats_summarize(y, k, &bs);
  free(y);
  if (rc) return rc;
  s->n = k * b;
  s->first = first;
  s->mean = bs.mean;
  s->sd = gsl_stats_sd(x + first, 1, k * b);
  s->se = bs.se;
  /* the same variance of the mean from the samples: sd^2 2 tau / n = se^2 */
  s->tau = s->sd > 0 ? 0.5 * (double)s->n * (s->se * s->se) / (s->sd * s->sd) : 0.5;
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
