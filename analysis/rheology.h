/* Rheology from stress time series (DESIGN.md §8).
 *
 * Steady shear at rate g: eta_p = <tau_xz>/g and Psi_1 = <tau_xx - tau_zz>/g^2 (both
 * positive for dumbbells), and for dimers the orientation tensor M = <z z^T>, all
 * averaged after a transient and given with standard errors: each series' SE from
 * Geyer's initial positive sequence on its means in 512 to 1023 bins (stats.h,
 * selm_stats_summarize_binned), its own autocorrelation time (N1 and M relax more
 * slowly than tau_xz); B = m / (2 tau) independent samples, the fewer of tau_xz's
 * and N1's, at least 25, with B - 1 degrees of freedom for Student-t intervals.
 *
 * Oscillatory shear with strain g0 sin(w t): tau_xz(t) ~ g0 [G' sin(w t) + G'' cos(w t)]
 * + c by linear least squares (GSL) over each whole period after a transient; G', G''
 * are the means of the P per-period fits and their errors sd sqrt(2 tau / P), 2 tau
 * the statistical inefficiency (Geyer) of each per-period series, which accounts for
 * correlation between periods (below 16 periods they count as independent); B =
 * P / (2 tau) independent samples, at least 2 (B - 1 degrees of freedom).
 *
 * The transient, unless given, is detected by MSER-5 (White 1997): the series (for
 * steady shear tau_xz, for oscillatory shear the per-period fits of G' and G'', the
 * later cut), in batches of 5, is cut at the batch d where the squared standard error
 * of the remainder's mean, sum (b - mean)^2 / (nb - d)^2, is smallest, over the first
 * half and leaving at least two batches. */
#ifndef SELM_RHEOLOGY_H
#define SELM_RHEOLOGY_H

#include <stdbool.h>
#include <stddef.h>

typedef struct {
  double value, se;
} selm_estimate;

typedef struct {
  double t_transient; /* averaging starts here */
  bool detected;      /* by MSER-5 (else given) */
  size_t cut;         /* rows before t_transient (detected: MSER-5's cut and bins') */
  size_t samples;     /* rows averaged */
  int blocks;         /* independent samples B (B - 1 degrees of freedom) */
  double tau;         /* integrated autocorrelation time of tau_xz, rows */
  selm_estimate tau_xz, n1, eta_p, psi1;
  bool have_M;
  selm_estimate M[6]; /* xx, yy, zz, xy, xz, yz */
  selm_estimate trM;
} selm_rheo_steady;

/* The series are rows at times t[0..n); M (6 columns of n, may be NULL) the
 * orientation. t_transient < 0: detect. SELM_EINVAL where too little remains. */
int selm_rheo_steady_fit(const double *t, size_t n, const double *txz, const double *txx,
                         const double *tzz, const double *const M[6], double rate,
                         double t_transient, selm_rheo_steady *out);

typedef struct {
  double t_transient;
  bool detected;  /* by MSER-5 (else given) */
  bool too_short; /* to detect: under 15 periods (three batches), nothing was cut */
  int cut;        /* whole periods before t_transient (detected: MSER-5 cut them) */
  int periods;    /* whole periods fitted */
  int blocks;
  selm_estimate G1, G2; /* G' and G'' */
  selm_estimate offset; /* the constant c */
} selm_rheo_oscillatory;

/* G', G'' of tau_xz sampled at t[0..n) (at least 8 rows per period) under strain
 * g0 sin(w t). t_transient < 0: detect. */
int selm_rheo_oscillatory_fit(const double *t, size_t n, const double *txz, double omega,
                              double gamma0, double t_transient,
                              selm_rheo_oscillatory *out);

/* The MSER-5 truncation index of x[0..n): the first value to keep (0 with fewer than
 * 3 batches of 5). */
size_t selm_rheo_mser5(const double *x, size_t n);

#endif
