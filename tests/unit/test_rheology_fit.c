/* The rheology fits on synthetic signals with known answers (analysis/rheology.h).
 *
 * Oscillatory: tau(t) = g0 [G' sin wt + G'' cos wt] + c + e(t) with AR(1) noise e of
 * correlation time comparable to a tenth of a period. Over R = 400 realizations the
 * Student-t 95% intervals (B - 1 degrees of freedom) must cover the truth at the
 * nominal rate: the count is binomial(R, 0.95), and we accept within 4 of its
 * standard deviations (0.95 +- 0.044). The mean of the R estimates must lie within 4
 * standard errors of the truth (no bias), and a purely viscous signal must give G'
 * consistent with zero. In a fourth case the response's amplitude fluctuates slowly:
 * noise a(t) sin wt + b(t) cos wt with a, b AR(1) of correlation 0.8 from one period
 * to the next (2 tau = 9 periods of the per-period fits), over 200 periods, and the SE
 * must account for that correlation. Steady: the
 * same for the block-averaged mean of an AR(1) series, the integrated autocorrelation
 * time against its exact value (1 + phi) / (2 (1 - phi)), and MSER-5 must cut an
 * exponential start-up transient. MSER-5 must leave two batches: a series of two batches
 * (10-14 values, e.g. the per-period fits of a 10-period run) is not cut (a lone batch
 * has statistic 0, so the rule without that bound always cut such a run at half), while
 * three batches with an outlying first one are. Two-timescale steady: white noise
 * with 5% of its variance in a slow AR(1) part of correlation time 100 rows, as a
 * polymer stress (the solvent's fast noise over the chains' slow relaxation), 8000
 * rows: the intervals of tau_xz and N1 must cover at the nominal rate (Geyer's
 * sequence on the raw rows stopped short of the slow tail and covered 0.86). */
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

#include "error.h"
#include "rheology.h"
#include "testing.h"

enum { R = 400, ROWS_PER_PERIOD = 32, PERIODS = 40 };

/* AR(1) noise of stationary standard deviation sd and lag-one correlation phi. */
static void ar1(gsl_rng *rng, double phi, double sd, size_t n, double *e) {
  double x = gsl_ran_gaussian(rng, sd);
  for (size_t i = 0; i < n; i++) {
    e[i] = x;
    x = phi * x + gsl_ran_gaussian(rng, sd * sqrt(1 - phi * phi));
  }
}

typedef struct {
  double G1, G2, c, gamma0, omega, phi, sd, transient;
  int periods;      /* 0: PERIODS */
  double mphi, msd; /* amplitude noise: lag-one correlation (rows), sd */
} signal;

static void oscillatory_signal(gsl_rng *rng, const signal *s, size_t n, double *t,
                               double *x) {
  ar1(rng, s->phi, s->sd, n, x);
  double *a = calloc(2 * n, sizeof *a), *b = a + n;
  if (s->msd > 0) {
    ar1(rng, s->mphi, s->msd, n, a);
    ar1(rng, s->mphi, s->msd, n, b);
  }
  const double dt = 2 * M_PI / s->omega / ROWS_PER_PERIOD;
  for (size_t i = 0; i < n; i++) {
    t[i] = i * dt;
    const double wt = s->omega * t[i];
    x[i] += s->gamma0 * ((s->G1 + a[i]) * sin(wt) + (s->G2 + b[i]) * cos(wt)) + s->c +
            s->transient * exp(-t[i] / (3 * 2 * M_PI / s->omega));
  }
  free(a);
}

static int covers(selm_estimate e, int blocks, double truth) {
  const double q = gsl_cdf_tdist_Pinv(0.975, blocks - 1);
  return fabs(e.value - truth) <= q * e.se;
}

/* Coverage of the 95% intervals for G', G'' over R realizations; mean within 4 SE. */
static int check_oscillatory(gsl_rng *rng, const signal *s, double t_transient,
                             const char *what) {
  const size_t n = (size_t)ROWS_PER_PERIOD * (s->periods ? s->periods : PERIODS) + 1;
  double *t = malloc(sizeof *t * n), *x = malloc(sizeof *x * n);
  int cover1 = 0, cover2 = 0;
  double sum1 = 0, sum2 = 0, sq1 = 0, sq2 = 0, tt = 0;
  for (int r = 0; r < R; r++) {
    oscillatory_signal(rng, s, n, t, x);
    selm_rheo_oscillatory f;
    REQUIRE_OK(selm_rheo_oscillatory_fit(t, n, x, s->omega, s->gamma0, t_transient, &f));
    CHECK(f.cut == lround(f.t_transient * s->omega / (2 * M_PI)),
          "%s: %d periods cut, but the averaging starts at t = %g", what, f.cut,
          f.t_transient);
    cover1 += covers(f.G1, f.blocks, s->G1);
    cover2 += covers(f.G2, f.blocks, s->G2);
    sum1 += f.G1.value;
    sum2 += f.G2.value;
    sq1 += f.G1.value * f.G1.value;
    sq2 += f.G2.value * f.G2.value;
    tt += f.t_transient;
    if (r == 0)
      printf("%s: first realization G' = %.4f +- %.4f, G'' = %.4f +- %.4f (%d blocks, "
             "%d periods, from t = %.3g)\n",
             what, f.G1.value, f.G1.se, f.G2.value, f.G2.se, f.blocks, f.periods,
             f.t_transient);
  }
  const double lo = 0.95 - 4 * sqrt(0.95 * 0.05 / R),
               hi = 0.95 + 4 * sqrt(0.95 * 0.05 / R);
  const double m1 = sum1 / R, m2 = sum2 / R;
  const double se1 = sqrt((sq1 / R - m1 * m1) / (R - 1)),
               se2 = sqrt((sq2 / R - m2 * m2) / (R - 1));
  printf("%s: coverage G' %.3f, G'' %.3f (accept [%.3f, %.3f]); mean G' %.4f +- %.4f "
         "(truth %g), G'' %.4f +- %.4f (truth %g); mean transient cut %.3g\n",
         what, (double)cover1 / R, (double)cover2 / R, lo, hi, m1, se1, s->G1, m2, se2,
         s->G2, tt / R);
  CHECK(cover1 >= lo * R && cover1 <= hi * R, "%s: G' coverage %d / %d", what, cover1, R);
  CHECK(cover2 >= lo * R && cover2 <= hi * R, "%s: G'' coverage %d / %d", what, cover2,
        R);
  CHECK(fabs(m1 - s->G1) <= 4 * se1, "%s: G' biased: %g vs %g", what, m1, s->G1);
  CHECK(fabs(m2 - s->G2) <= 4 * se2, "%s: G'' biased: %g vs %g", what, m2, s->G2);
  free(t);
  free(x);
  return 0;
}

static int check_steady(gsl_rng *rng) {
  const size_t n = 8000;
  const double phi = 0.9, sd = 0.3, mean = 0.8, rate = 0.5, n1 = 0.4;
  const double tau_exact = (1 + phi) / (2 * (1 - phi));
  double *t = malloc(sizeof *t * n), *xz = malloc(sizeof *xz * n),
         *xx = malloc(sizeof *xx * n), *zz = malloc(sizeof *zz * n);
  int cover = 0, cover_n1 = 0;
  double tau_sum = 0, cut_sum = 0;
  for (int r = 0; r < R; r++) {
    ar1(rng, phi, sd, n, xz);
    ar1(rng, phi, sd, n, xx);
    ar1(rng, phi, sd, n, zz);
    for (size_t i = 0; i < n; i++) {
      t[i] = 0.1 * i;
      /* a start-up transient decaying over 50 rows, ten standard deviations tall */
      xz[i] += mean + 10 * sd * exp(-(double)i / 50);
      xx[i] += n1;
    }
    selm_rheo_steady f;
    REQUIRE_OK(selm_rheo_steady_fit(t, n, xz, xx, zz, NULL, rate, -1, &f));
    CHECK(f.cut == (size_t)lround(f.t_transient / 0.1),
          "steady: %zu rows cut, but the averaging starts at t = %g", f.cut,
          f.t_transient);
    cover += covers(f.tau_xz, f.blocks, mean);
    cover_n1 += covers(f.n1, f.blocks, n1);
    tau_sum += f.tau;
    cut_sum += f.t_transient;
    CHECK(fabs(f.eta_p.value - f.tau_xz.value / rate) < 1e-14 &&
              fabs(f.psi1.value - f.n1.value / (rate * rate)) < 1e-14,
          "eta_p and Psi_1 are not tau_xz / rate and N1 / rate^2");
    if (r == 0)
      printf("steady: first realization tau_xz = %.4f +- %.4f (%d blocks, tau %.2f rows, "
             "cut at t = %.3g)\n",
             f.tau_xz.value, f.tau_xz.se, f.blocks, f.tau, f.t_transient);
  }
  const double lo = 0.95 - 4 * sqrt(0.95 * 0.05 / R),
               hi = 0.95 + 4 * sqrt(0.95 * 0.05 / R);
  printf("steady: coverage tau_xz %.3f, N1 %.3f (accept [%.3f, %.3f]); mean tau %.2f "
         "rows (exact %.2f); mean cut at row %.0f\n",
         (double)cover / R, (double)cover_n1 / R, lo, hi, tau_sum / R, tau_exact,
         cut_sum / R / 0.1);
  CHECK(cover >= lo * R && cover <= hi * R, "steady coverage %d / %d", cover, R);
  CHECK(cover_n1 >= lo * R && cover_n1 <= hi * R, "N1 coverage %d / %d", cover_n1, R);
  /* Geyer's estimate from 8000 rows: a few percent; 10% is a loose but failing bound */
  CHECK(fabs(tau_sum / R - tau_exact) < 0.1 * tau_exact, "tau %g vs %g", tau_sum / R,
        tau_exact);
  /* the transient (10 sd at row 0, 1 sd at row 115) must be cut, and not much more */
  CHECK(cut_sum / R / 0.1 > 100 && cut_sum / R / 0.1 < 1000, "MSER cut at row %g",
        cut_sum / R / 0.1);
  /* too short a series is refused with a reason */
  selm_rheo_steady f;
  CHECK(selm_rheo_steady_fit(t, 200, xz, xx, zz, NULL, rate, 0, &f) == SELM_EINVAL,
        "a 200-row series of tau 10 rows was accepted");
  free(t);
  free(xz);
  free(xx);
  free(zz);
  return 0;
}

/* Fast noise of variance (1 - a) sd^2 plus an AR(1) part of variance a sd^2 and
 * correlation time lambda rows, around `mean`. */
static void two_timescale(gsl_rng *rng, double a, double lambda, double sd, double mean,
                          size_t n, double *x) {
  ar1(rng, exp(-1 / lambda), sqrt(a) * sd, n, x);
  for (size_t i = 0; i < n; i++) x[i] += mean + gsl_ran_gaussian(rng, sqrt(1 - a) * sd);
}

static int check_steady_two_timescale(gsl_rng *rng) {
  const size_t n = 8000;
  const double a = 0.05, lambda = 100, sd = 1.0, mean = 0.8, n1 = 0.4, rate = 0.5;
  double *t = malloc(sizeof *t * n), *xz = malloc(sizeof *xz * n),
         *xx = malloc(sizeof *xx * n), *zz = malloc(sizeof *zz * n);
  int cover = 0, cover_n1 = 0;
  double se_sum = 0, sum = 0, sq = 0;
  for (int r = 0; r < R; r++) {
    two_timescale(rng, a, lambda, sd, mean, n, xz);
    two_timescale(rng, a, lambda, sd, n1, n, xx);
    two_timescale(rng, a, lambda, sd, 0, n, zz);
    for (size_t i = 0; i < n; i++) t[i] = i;
    selm_rheo_steady f;
    REQUIRE_OK(selm_rheo_steady_fit(t, n, xz, xx, zz, NULL, rate, 0, &f));
    cover += covers(f.tau_xz, f.blocks, mean);
    cover_n1 += covers(f.n1, f.blocks, n1);
    se_sum += f.tau_xz.se;
    sum += f.tau_xz.value;
    sq += f.tau_xz.value * f.tau_xz.value;
  }
  const double lo = 0.95 - 4 * sqrt(0.95 * 0.05 / R),
               hi = 0.95 + 4 * sqrt(0.95 * 0.05 / R);
  const double m = sum / R, scatter = sqrt((sq / R - m * m) * R / (R - 1));
  printf("two-timescale steady: coverage tau_xz %.3f, N1 %.3f (accept [%.3f, %.3f]); "
         "scatter of tau_xz over the mean SE %.3f (exact SE %.4f)\n",
         (double)cover / R, (double)cover_n1 / R, lo, hi, scatter / (se_sum / R),
         sd * sqrt((1 - a + a * (1 + exp(-1 / lambda)) / (1 - exp(-1 / lambda))) / n));
  CHECK(cover >= lo * R && cover <= hi * R, "two-timescale coverage %d / %d", cover, R);
  CHECK(cover_n1 >= lo * R && cover_n1 <= hi * R, "two-timescale N1 coverage %d / %d",
        cover_n1, R);
  free(t);
  free(xz);
  free(xx);
  free(zz);
  return 0;
}

static void check_mser_short(gsl_rng *rng) {
  double x[15];
  int cut = 0;
  for (int r = 0; r < R; r++) {
    for (int i = 0; i < 15; i++) x[i] = gsl_ran_gaussian(rng, 1.0);
    for (size_t n = 10; n <= 14; n++) cut += selm_rheo_mser5(x, n) != 0;
  }
  CHECK(cut == 0, "MSER-5 cut %d of %d two-batch series", cut, 5 * R);
  for (int i = 0; i < 5; i++) x[i] += 10;
  CHECK(selm_rheo_mser5(x, 15) == 5, "MSER-5 kept a first batch 10 sd off (cut %zu)",
        selm_rheo_mser5(x, 15));
}

/* An oscillatory fit over 14 periods cannot detect a transient (MSER-5 needs three
 * batches of 5): it says so (too_short) instead of reporting one as detected; over 15
 * it can. */
static int check_too_short(gsl_rng *rng, const signal *s) {
  for (int periods = 14; periods <= 15; periods++) {
    signal q = *s;
    q.periods = periods;
    const size_t n = (size_t)ROWS_PER_PERIOD * periods + 1;
    double *t = malloc(sizeof *t * n), *x = malloc(sizeof *x * n);
    oscillatory_signal(rng, &q, n, t, x);
    selm_rheo_oscillatory f;
    REQUIRE_OK(selm_rheo_oscillatory_fit(t, n, x, q.omega, q.gamma0, -1, &f));
    CHECK(f.too_short == (periods < 15) && f.detected,
          "%d periods: too_short %d, detected %d", periods, f.too_short, f.detected);
    free(t);
    free(x);
  }
  return 0;
}

int main(void) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 20261215);
  /* viscoelastic: noise correlated over ~3 rows of 32 per period */
  const signal ve = {
      .G1 = 2.0, .G2 = 1.5, .c = 0.3, .gamma0 = 0.1, .omega = 0.7, .phi = 0.7, .sd = 0.2};
  if (check_oscillatory(rng, &ve, 0, "viscoelastic")) return 1;
  /* purely viscous: G' = 0 */
  const signal visc = {
      .G1 = 0.0, .G2 = 3.0, .gamma0 = 0.05, .omega = 2.0, .phi = 0.5, .sd = 0.3};
  if (check_oscillatory(rng, &visc, 0, "viscous")) return 1;
  /* a start-up transient the fit must detect (MSER-5 over the per-period fits) */
  signal tr = ve;
  tr.transient = 3.0;
  if (check_oscillatory(rng, &tr, -1, "transient")) return 1;
  /* amplitudes correlated 0.8 from one period to the next */
  signal co = ve;
  co.mphi = pow(0.8, 1.0 / ROWS_PER_PERIOD);
  co.msd = 0.5;
  co.periods = 200;
  if (check_oscillatory(rng, &co, 0, "correlated")) return 1;
  if (check_steady(rng)) return 1;
  if (check_steady_two_timescale(rng)) return 1;
  check_mser_short(rng);
  if (check_too_short(rng, &ve)) return 1;
  gsl_rng_free(rng);
  TEST_END();
}
