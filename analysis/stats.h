/* Statistics of correlated time series (for equilibrium checks, stresses and fits).
 *
 * The mean of n correlated samples has variance s^2 (2 tau) / n, with tau the
 * integrated autocorrelation time in samples, tau = 1/2 + sum_{k>=1} rho_k. It is
 * estimated with Geyer's initial positive sequence (sums of adjacent autocorrelation
 * pairs, truncated where a pair first turns non-positive), which needs no choice of
 * a window. Batch means give an independent check. */
#ifndef SELM_STATS_H
#define SELM_STATS_H

#include <stddef.h>

typedef struct {
  double mean;
  double sd;  /* sample standard deviation */
  double tau; /* integrated autocorrelation time, samples */
  double se;  /* standard error of the mean, sd sqrt(2 tau / n) */
  size_t n;
} selm_stats_summary;

/* Summary of x[0..n). Returns 0, or SELM_EINVAL for n < 16. */
int selm_stats_summarize(const double *x, size_t n, selm_stats_summary *out);

/* Mean and standard error by nbatch batch means. */
int selm_stats_batch_means(const double *x, size_t n, size_t nbatch, double *mean,
                           double *se);

/* Normalized autocorrelation rho_k of x at lags 0..maxlag (out has maxlag+1 values). */
int selm_stats_autocorrelation(const double *x, size_t n, size_t maxlag, double *out);

#endif
