/* Statistics of correlated time series (for equilibrium checks, stresses and fits).
 *
 * The mean of n correlated samples has variance s^2 (2 tau) / n, with tau the
 * integrated autocorrelation time in samples, tau = 1/2 + sum_{k>=1} rho_k. It is
 * estimated with Geyer's initial positive sequence (sums of adjacent autocorrelation
 * pairs, truncated where a pair first turns non-positive), which needs no choice of
 * a window. Batch means give an independent check.
 *
 * A series with a slow component of small variance beside fast noise (a polymer
 * stress: the solvent's and the bonds' fast fluctuations over the slow relaxation
 * of the chains) hides the slow correlations in the noise of the raw
 * autocorrelation estimates: Geyer's sequence stops before their tail, and the SE
 * reads low (1.31x for a slow part of 5% of the variance relaxing over 100 samples
 * of 8000). The same sequence on the series averaged in bins (a few hundred of
 * them) sees the tail: selm_stats_summarize_binned. Its cost: a lightly damped
 * oscillation in the autocorrelation (period near the bin length) makes the binned
 * SE too large, up to 2x in a review's AR(2) test. */
#ifndef SELM_STATS_H
#define SELM_STATS_H

#include <stddef.h>

typedef struct {
  double mean;
  double sd;    /* sample standard deviation */
  double tau;   /* integrated autocorrelation time, samples */
  double se;    /* standard error of the mean, sd sqrt(2 tau / n) */
  size_t n;     /* samples the mean is of */
  size_t first; /* of x: the samples used are x[first..first + n) */
} selm_stats_summary;

/* Summary of x[0..n). Returns 0, or SELM_EINVAL for n < 16. */
int selm_stats_summarize(const double *x, size_t n, selm_stats_summary *out);

/* The same with tau and se from Geyer's sequence on the means of consecutive bins of
 * b = n / bins samples (b = 1, unbinned, below 2 bins samples), the fewer than b
 * samples left over taken off the start; tau is then the equivalent time of the
 * samples, n se^2 / (2 sd^2). */
int selm_stats_summarize_binned(const double *x, size_t n, size_t bins,
                                selm_stats_summary *out);

/* Mean and standard error by nbatch batch means. */
int selm_stats_batch_means(const double *x, size_t n, size_t nbatch, double *mean,
                           double *se);

/* Normalized autocorrelation rho_k of x at lags 0..maxlag (out has maxlag+1 values). */
int selm_stats_autocorrelation(const double *x, size_t n, size_t maxlag, double *out);

#endif
