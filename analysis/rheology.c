/* Rheology from stress time series: see rheology.h for the estimators and
 * DESIGN.md §8 for the definitions. */
#include "rheology.h"

#include <gsl/gsl_multifit.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "stats.h"

/* MIN_INDEPENDENT: the steady fit needs 25 independent samples (50 autocorrelation
 * times) after the transient; STEADY_BINS: see selm_rheo_steady_fit */
enum { MSER_BATCH = 5, MIN_INDEPENDENT = 25, STEADY_BINS = 512, MAX_BLOCKS = 50 };

size_t selm_rheo_mser5(const double *x, size_t n) {
  const size_t nb = n / MSER_BATCH;
  /* at least two batches must be left: a single one has statistic 0 and would always
   * win (a run of 10-14 periods, two batches, was always cut at half); from three
   * batches on, d <= nb / 2 leaves two */
  if (nb < 3) return 0;
  double *b = malloc(sizeof *b * nb);
  if (!b) return 0;
  for (size_t j = 0; j < nb; j++)
    b[j] = gsl_stats_mean(x + j * MSER_BATCH, 1, MSER_BATCH);
  /* statistic(d) = sum_{j >= d} (b_j - mean_d)^2 / (nb - d)^2 over d <= nb / 2 */
  size_t best = 0;
  double best_stat = INFINITY;
  for (size_t d = 0; d <= nb / 2; d++) {
    const size_t m = nb - d;
    const double mean = gsl_stats_mean(b + d, 1, m);
    double ss = 0;
    for (size_t j = d; j < nb; j++) ss += (b[j] - mean) * (b[j] - mean);
    const double stat = ss / ((double)m * (double)m);
    if (stat < best_stat) {
      best_stat = stat;
      best = d;
    }
  }
  free(b);
  return best * MSER_BATCH;
}

/* Mean and sd/sqrt(B) of the means of B consecutive blocks of len values of x. */
static selm_estimate block_estimate(const double *x, size_t len, int blocks) {
  double means[MAX_BLOCKS];
  for (int j = 0; j < blocks; j++) means[j] = gsl_stats_mean(x + (size_t)j * len, 1, len);
  const double mean = gsl_stats_mean(means, 1, (size_t)blocks);
  return (selm_estimate){mean,
                         gsl_stats_sd_m(means, 1, (size_t)blocks, mean) / sqrt(blocks)};
}

static int steady_estimate(const double *x, size_t m, selm_estimate *e,
                           selm_stats_summary *s) {
  SELM_TRY(selm_stats_summarize_binned(x, m, STEADY_BINS, s));
  *e = (selm_estimate){s->mean, s->se};
  return SELM_OK;
}

static size_t first_at(const double *t, size_t n, double t0) {
  size_t i = 0;
  while (i < n && t[i] < t0) i++;
  return i;
}

int selm_rheo_steady_fit(const double *t, size_t n, const double *txz, const double *txx,
                         const double *tzz, const double *const M[6], double rate,
                         double t_transient, selm_rheo_steady *out) {
  if (n < 16)
    return selm_fail(SELM_EINVAL, "steady-shear fit: %zu rows are too few (at least 16)",
                     n);
  const size_t i0 =
      t_transient < 0 ? selm_rheo_mser5(txz, n) : first_at(t, n, t_transient);
  out->detected = t_transient < 0;
  if (i0 + 16 > n) {
    if (i0 >= n)
      return selm_fail(SELM_EINVAL,
                       "steady-shear fit: no rows after the transient t = %g (the run "
                       "ends at t = %g)",
                       t_transient, t[n - 1]);
    return selm_fail(SELM_EINVAL,
                     "steady-shear fit: %zu rows after the transient (t = %g, %s) are "
                     "too few (at least 16; the run ends at t = %g): run longer",
                     n - i0, t[i0], t_transient < 0 ? "detected" : "given", t[n - 1]);
  }
  /* Each series' mean and SE from Geyer's sequence on STEADY_BINS to 2 STEADY_BINS - 1
   * bin means (stats.h: on the raw rows the fast solvent and bond noise hides the
   * chains' slow relaxation, and the SE read 1.31x low for a slow part of 5% of the
   * variance relaxing over 100 of 8000 rows; test_rheology_fit's "two-timescale" case).
   * All series have the same rows, so the same bins. */
  const size_t m = n - i0;
  double *n1 = malloc(sizeof *n1 * m);
  if (!n1) return selm_fail(SELM_ENOMEM, "out of memory");
  for (size_t i = 0; i < m; i++) n1[i] = txx[i0 + i] - tzz[i0 + i];
  selm_stats_summary sxz, sn1;
  int rc = steady_estimate(txz + i0, m, &out->tau_xz, &sxz);
  if (!rc) rc = steady_estimate(n1, m, &out->n1, &sn1);
  out->have_M = M != NULL;
  if (M && !rc) {
    selm_stats_summary sm;
    for (int c = 0; c < 6 && !rc; c++)
      rc = steady_estimate(M[c] + i0, m, &out->M[c], &sm);
    for (size_t i = 0; i < m; i++) n1[i] = M[0][i0 + i] + M[1][i0 + i] + M[2][i0 + i];
    if (!rc) rc = steady_estimate(n1, m, &out->trM, &sm);
  }
  free(n1);
  if (rc) return rc;
  out->t_transient = t[i0 + sxz.first];
  out->cut = i0 + sxz.first;
  out->samples = sxz.n;
  out->tau = sxz.tau;
  /* independent samples: the fewer of tau_xz's and N1's */
  const double indep = fmin(sxz.n / (2 * sxz.tau), sn1.n / (2 * sn1.tau));
  out->blocks = (int)floor(indep);
  if (indep < MIN_INDEPENDENT)
    return selm_fail(SELM_EINVAL,
                     "steady-shear fit: %zu rows after t = %g hold %.3g independent "
                     "samples of tau_xz and N_1 (autocorrelation times %.3g and %.3g "
                     "rows), fewer than %d: run longer",
                     sxz.n, t[i0 + sxz.first], indep, sxz.tau, sn1.tau, MIN_INDEPENDENT);
  /* eta_p = tau_xz / rate, Psi_1 = N_1 / rate^2 (DESIGN §8); undefined at rate 0 */
  const double r = fabs(rate) > 0 ? rate : NAN;
  out->eta_p = (selm_estimate){out->tau_xz.value / r, out->tau_xz.se / fabs(r)};
  out->psi1 = (selm_estimate){out->n1.value / (r * r), out->n1.se / (r * r)};
  return SELM_OK;
}

/* Least squares of tau_xz(t) = g0 [G' sin wt + G'' cos wt] + c over rows [a, b). */
static int fit_period(const double *t, const double *txz, size_t a, size_t b,
                      double omega, double gamma0, double coef[3]) {
  const size_t m = b - a;
  gsl_matrix *X = gsl_matrix_alloc(m, 3);
  gsl_vector *y = gsl_vector_alloc(m), *c = gsl_vector_alloc(3);
  gsl_matrix *cov = gsl_matrix_alloc(3, 3);
  gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc(m, 3);
  int rc = SELM_OK;
  if (!X || !y || !c || !cov || !w) {
    rc = selm_fail(SELM_ENOMEM, "out of memory");
  } else {
    for (size_t i = 0; i < m; i++) {
      gsl_matrix_set(X, i, 0, gamma0 * sin(omega * t[a + i]));
      gsl_matrix_set(X, i, 1, gamma0 * cos(omega * t[a + i]));
      gsl_matrix_set(X, i, 2, 1.0);
      gsl_vector_set(y, i, txz[a + i]);
    }
    double chisq;
    if (gsl_multifit_linear(X, y, c, cov, &chisq, w))
      rc = selm_fail(SELM_ENUMERIC, "oscillatory fit: least squares failed");
    for (int k = 0; k < 3; k++) coef[k] = gsl_vector_get(c, (size_t)k);
  }
  gsl_multifit_linear_free(w);
  gsl_matrix_free(cov);
  gsl_vector_free(c);
  gsl_vector_free(y);
  gsl_matrix_free(X);
  return rc;
}

int selm_rheo_oscillatory_fit(const double *t, size_t n, const double *txz, double omega,
                              double gamma0, double t_transient,
                              selm_rheo_oscillatory *out) {
  if (!(omega > 0) || !(gamma0 != 0) || n < 2)
    return selm_fail(SELM_EINVAL,
                     "oscillatory fit: needs omega > 0, gamma0 != 0 and rows");
  const double period = 2 * M_PI / omega;
  const double dt = (t[n - 1] - t[0]) / (double)(n - 1);
  if (period < 8 * dt)
    return selm_fail(SELM_EINVAL,
                     "oscillatory fit: %.3g rows per period are too few (at least 8): "
                     "write rows more often",
                     period / dt);
  /* every whole period from the first row (or the given transient) on */
  const size_t start = t_transient < 0 ? 0 : first_at(t, n, t_transient);
  if (start >= n)
    return selm_fail(SELM_EINVAL, "oscillatory fit: nothing after t = %g", t_transient);
  const double t0 = t[start];
  const int K = (int)floor((t[n - 1] - t0 + 0.5 * dt) / period);
  if (K < 1) return selm_fail(SELM_EINVAL, "oscillatory fit: less than one whole period");
  double *g = malloc(sizeof *g * 3 * (size_t)K); /* G', G'', c per period */
  if (!g) return selm_fail(SELM_ENOMEM, "out of memory");
  int rc = SELM_OK;
  size_t a = start;
  for (int k = 0; k < K && !rc; k++) {
    size_t b = first_at(t, n, t0 + (k + 1) * period - 0.5 * dt);
    double coef[3];
    rc = fit_period(t, txz, a, b, omega, gamma0, coef);
    g[k] = coef[0];
    g[K + k] = coef[1];
    g[2 * K + k] = coef[2];
    a = b;
  }
  if (rc) {
    free(g);
    return rc;
  }
  /* transient: the later of the MSER-5 cut points of the per-period G' and G'' */
  int k0 = 0;
  if (t_transient < 0) {
    const size_t c1 = selm_rheo_mser5(g, (size_t)K),
                 c2 = selm_rheo_mser5(g + K, (size_t)K);
    k0 = (int)(c1 > c2 ? c1 : c2);
  }
  out->detected = t_transient < 0;
  out->too_short = out->detected && K < 3 * MSER_BATCH;
  out->t_transient = t0 + k0 * period;
  out->cut = k0;
  const int P = K - k0;
  if (P < 2) {
    free(g);
    return selm_fail(
        SELM_EINVAL,
        "oscillatory fit: %d whole period%s after the transient (at t = %g): "
        "at least 2 are needed; run longer",
        P, P == 1 ? "" : "s", out->t_transient);
  }
  /* The means of the per-period fits, with SE = sd sqrt(2 tau / P) from the integrated
   * autocorrelation time tau (Geyer) of each per-period series, which accounts for the
   * correlation between periods. (Block means of round(2 tau) periods, used before,
   * were 25% low for correlated periods, as blocks about one inefficiency long are
   * correlated with their neighbours; test_rheology_fit's "correlated" case.)
   * Below 16 periods tau cannot be estimated and the periods count as independent.
   * blocks is the number of independent samples the SE stands on, P / (2 tau) (for
   * Student-t intervals with blocks - 1 degrees of freedom); fewer than 2 is an error,
   * as tau itself is then not estimated. */
  out->periods = P;
  double inefficiency = 1;
  selm_estimate *const est[3] = {&out->G1, &out->G2, &out->offset};
  for (int j = 0; j < 3 && !rc; j++) {
    const double *x = g + (size_t)j * K + k0;
    if (P >= 16) {
      selm_stats_summary s;
      rc = selm_stats_summarize(x, (size_t)P, &s);
      *est[j] = (selm_estimate){s.mean, s.se};
      if (j < 2) inefficiency = fmax(inefficiency, 2 * s.tau);
    } else {
      *est[j] = block_estimate(x, 1, P);
    }
  }
  out->blocks = (int)floor(P / inefficiency);
  free(g);
  if (!rc && out->blocks < 2)
    rc =
        selm_fail(SELM_EINVAL,
                  "oscillatory fit: %d whole periods after the transient (at t = %g) are "
                  "fewer than 2 independent samples (the per-period fits are correlated "
                  "over %.3g periods): run longer",
                  P, out->t_transient, inefficiency);
  return rc;
}
