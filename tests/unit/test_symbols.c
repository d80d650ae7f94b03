/* The Fourier symbols equal the real-space stencils (4.6)-(4.9) with DESIGN's sign
 * of the sheared z-derivative, for even and odd N and random strains; the projection
 * is idempotent and symmetric and its output divergence-free (DESIGN.md §3, §11).
 * The row form that the operators loop over (selm_mode_row: the implicit right-hand
 * side, the solve, the Stokes division, the noise amplitudes) equals the per-mode
 * symbols checked here at every mode, bit for bit (the same operations), and the Stokes
 * division (its own vectorized kernel) is (-mu l)^-1 P mode by mode, to roundoff. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "fft.h"
#include "fluid.h"
#include "testing.h"

static const selm_lattice *L_;
static double at(const double *f, int i1, int i2, int i3) {
  const int *n = L_->n;
  return f[selm_lattice_real_index(L_, selm_lattice_wrap(i1, n[0]),
                                   selm_lattice_wrap(i2, n[1]),
                                   selm_lattice_wrap(i3, n[2]))];
}

/* (4.8): second difference along axis a; (4.9): cross difference along a, b. */
static double d2(const double *f, int i, int j, int k, int a) {
  int e[3] = {0, 0, 0};
  e[a] = 1;
  return at(f, i + e[0], j + e[1], k + e[2]) - 2 * at(f, i, j, k) +
         at(f, i - e[0], j - e[1], k - e[2]);
}
static double dcross13(const double *f, int i, int j, int k) {
  return (at(f, i + 1, j, k + 1) - at(f, i - 1, j, k + 1) - at(f, i + 1, j, k - 1) +
          at(f, i - 1, j, k - 1)) /
         4;
}
/* (4.6): central difference along axis a (times 2 dx). */
static double d1(const double *f, int i, int j, int k, int a) {
  int e[3] = {0, 0, 0};
  e[a] = 1;
  return (at(f, i + e[0], j + e[1], k + e[2]) - at(f, i - e[0], j - e[1], k - e[2])) / 2;
}

static double max_abs(const double *f, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; i++) m = fmax(m, fabs(f[i]));
  return m;
}

/* Weighted real inner product of two half spectra (Parseval for real fields). */
static double inner(const selm_fluid *f, const double complex *a,
                    const double complex *b) {
  double s = 0;
  const size_t ns = f->lat.nspec;
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, &f->sym, 0); selm_mode_iter_next(&it, &md);)
    for (int c = 0; c < 3; c++)
      s += selm_mode_weight(&f->lat, md.m[1]) *
           creal(conj(a[c * ns + md.idx]) * b[c * ns + md.idx]);
  return s;
}

/* The row form against the per-mode symbols at strain s, and the Stokes division of
 * the field wh against (-mu l)^-1 P built from the per-mode symbols. */
static int check_rows(selm_fluid *f, double s, const double complex *wh) {
  const selm_symbols *sym = &f->sym;
  const size_t ns = f->lat.nspec;
  long differ = 0, modes = 0;
  for (int m1 = 0; m1 < f->lat.n[0]; m1++)
    for (int m3 = 0; m3 < f->lat.n[2]; m3++) {
      selm_mode_row r;
      selm_mode_row_at(sym, s, m1, m3, &r);
      for (int m2 = 0; m2 < (int)f->lat.n2h; m2++, modes++) {
        selm_mode md;
        selm_mode_at(sym, s, m1, m2, m3, &md);
        differ += r.row + (size_t)m2 != md.idx ||
                  selm_mode_row_lap(&r, sym, m2) != md.lap || r.d0 != md.d[0] ||
                  sym->s[1][m2] != md.d[1] || r.d2 != md.d[2] ||
                  (r.zero && m2 == 0) != md.zero;
      }
    }
  CHECK(differ == 0,
        "s = %g: the row form differs from the per-mode symbols at %ld of %ld "
        "modes",
        s, differ, modes);

  const double mu = 0.7, scale = 1.3;
  f->mu = mu;
  double complex *u = malloc(sizeof *u * 3 * ns);
  selm_fluid_stokes(f, s, scale, wh, NULL, u);
  double err = 0, big = 0;
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, sym, s); selm_mode_iter_next(&it, &md);) {
    const double complex *x = wh + md.idx;
    const double complex p =
        md.dd > 0 ? (md.d[0] * x[0] + md.d[1] * x[ns] + md.d[2] * x[2 * ns]) / md.dd : 0;
    for (int c = 0; c < 3; c++) {
      const double complex want =
          md.zero ? 0 : scale * (x[c * ns] - p * md.d[c]) / (-mu * md.lap);
      const double d = cabs(u[md.idx + c * ns] - want);
      if (!(d <= err)) err = d; /* a NaN too */
      big = fmax(big, cabs(want));
    }
  }
  /* with an addend (here wh itself) the pass gives u + wh, to the last bit */
  double complex *ua = malloc(sizeof *ua * 3 * ns);
  CHECK(ua != NULL, "out of memory");
  if (!ua) return 1;
  selm_fluid_stokes(f, s, scale, wh, wh, ua);
  long add_off = 0;
  for (size_t i = 0; i < 3 * ns; i++) add_off += ua[i] != wh[i] + u[i];
  free(ua);
  free(u);
  f->mu = 1.0;
  printf("%*s rows: %ld modes as the per-mode symbols; Stokes division |u - (-mu l)^-1 P "
         "x| / max = %.1e; with an addend, %ld of %zu values differ from u + add\n",
         28, "", modes, err / big, add_off, 3 * ns);
  CHECK(err <= 1e-13 * big, "s = %g: the Stokes division is off (-mu l)^-1 P by %.3e", s,
        err / big);
  CHECK(add_off == 0,
        "s = %g: the Stokes division with an addend differs from u + add at "
        "%ld values",
        s, add_off);
  return 0;
}

static int check_lattice(const int n[3], double dx, unsigned seed) {
  srand(seed);
  const double s = 1.2 * ((double)rand() / RAND_MAX - 0.5);
  selm_shear none = {.kind = SELM_SHEAR_NONE};
  selm_fluid f;
  selm_fft fft;
  REQUIRE_OK(selm_fluid_init(&f, n, dx, 1.0, 1.0, &none));
  REQUIRE_OK(selm_fft_init(&fft, &f.lat, SELM_FFT_ESTIMATE));
  L_ = &f.lat;
  const size_t nr = f.lat.nreal, ns = f.lat.nspec;
  double *w = malloc(sizeof *w * 3 * nr), *ref = malloc(sizeof *ref * 3 * nr);
  double complex *wh = malloc(sizeof *wh * 3 * ns), *tmp = malloc(sizeof *tmp * 3 * ns);
  for (size_t i = 0; i < 3 * nr; i++) w[i] = 2.0 * rand() / RAND_MAX - 1.0;
  memcpy(fft.real, w, sizeof *w * 3 * nr);
  selm_fft_forward(&fft, 3);
  memcpy(wh, fft.spec, sizeof *wh * 3 * ns);

  /* Sheared Laplacian (4.5, 4.8, 4.9): (1+s^2) D11 + D22 + D33 - 2 s D13. */
  for (int c = 0; c < 3; c++)
    for (int i = 0; i < n[0]; i++)
      for (int j = 0; j < n[1]; j++)
        for (int k = 0; k < n[2]; k++) {
          const double *fc = w + c * nr;
          ref[c * nr + selm_lattice_real_index(&f.lat, i, j, k)] =
              ((1 + s * s) * d2(fc, i, j, k, 0) + d2(fc, i, j, k, 1) +
               d2(fc, i, j, k, 2) - 2 * s * dcross13(fc, i, j, k)) /
              (dx * dx);
        }
  selm_mode_iter it;
  selm_mode md;
  double lap_max = -INFINITY;
  int lap_zero_off_origin = 0;
  for (selm_mode_iter_init(&it, &f.sym, s); selm_mode_iter_next(&it, &md);) {
    for (int c = 0; c < 3; c++) tmp[c * ns + md.idx] = md.lap * wh[c * ns + md.idx];
    if (!md.zero) {
      lap_max = fmax(lap_max, md.lap);
      lap_zero_off_origin += md.lap >= 0;
    }
  }
  selm_fft_backward(&fft, tmp, 3);
  double err = 0;
  for (size_t i = 0; i < 3 * nr; i++) err = fmax(err, fabs(fft.real[i] - ref[i]));
  const double scale = max_abs(ref, 3 * nr);
  printf("N = %d x %d x %d, s = %+.4f: Laplacian  |symbol - stencil| / max = %.2e\n",
         n[0], n[1], n[2], s, err / scale);
  CHECK(err <= 1e-12 * scale, "Laplacian symbol differs from the stencils by %.3e",
        err / scale);
  CHECK(lap_zero_off_origin == 0, "l >= 0 at %d modes with k != 0 (max %.3e)",
        lap_zero_off_origin, lap_max);

  if (check_rows(&f, s, wh)) return 1;

  /* Divergence (4.6) with d/dx3 = d/dq3 - s d/dq1. */
  for (int i = 0; i < n[0]; i++)
    for (int j = 0; j < n[1]; j++)
      for (int k = 0; k < n[2]; k++)
        ref[selm_lattice_real_index(&f.lat, i, j, k)] =
            (d1(w, i, j, k, 0) + d1(w + nr, i, j, k, 1) + d1(w + 2 * nr, i, j, k, 2) -
             s * d1(w + 2 * nr, i, j, k, 0)) /
            dx;
  selm_fluid_divergence(&f, s, wh, tmp);
  selm_fft_backward(&fft, tmp, 1);
  err = 0;
  for (size_t i = 0; i < nr; i++) err = fmax(err, fabs(fft.real[i] - ref[i]));
  const double dscale = max_abs(ref, nr);
  printf("%*s divergence |symbol - stencil| / max = %.2e\n", 28, "", err / dscale);
  CHECK(err <= 1e-12 * dscale, "divergence symbol differs from the stencil by %.3e",
        err / dscale);

  /* Projection: idempotent, symmetric, divergence-free output (stencil divergence). */
  double complex *pw = malloc(sizeof *pw * 3 * ns), *ppw = malloc(sizeof *ppw * 3 * ns);
  memcpy(pw, wh, sizeof *pw * 3 * ns);
  selm_fluid_project(&f, s, pw);
  memcpy(ppw, pw, sizeof *pw * 3 * ns);
  selm_fluid_project(&f, s, ppw);
  double idem = 0, norm = 0;
  for (size_t i = 0; i < 3 * ns; i++) {
    idem = fmax(idem, cabs(ppw[i] - pw[i]));
    norm = fmax(norm, cabs(pw[i]));
  }
  CHECK(idem <= 1e-14 * norm, "P P w != P w: %.3e", idem / norm);
  /* symmetry: <P a, b> = <a, P b> with b another (permuted) random field */
  double complex *b = malloc(sizeof *b * 3 * ns), *pb = malloc(sizeof *pb * 3 * ns);
  for (size_t i = 0; i < 3 * ns; i++) b[i] = wh[(i * 104729 + 13) % (3 * ns)];
  memcpy(pb, b, sizeof *b * 3 * ns);
  selm_fluid_project(&f, s, pb);
  const double lhs = inner(&f, pw, b), rhs = inner(&f, wh, pb);
  CHECK(fabs(lhs - rhs) <= 1e-12 * (fabs(lhs) + fabs(rhs)),
        "<Pa,b> = %.15g != <a,Pb> = %.15g", lhs, rhs);
  selm_fft_backward(&fft, pw, 3);
  memcpy(w, fft.real, sizeof *w * 3 * nr);
  err = 0;
  for (int i = 0; i < n[0]; i++)
    for (int j = 0; j < n[1]; j++)
      for (int k = 0; k < n[2]; k++)
        err =
            fmax(err, fabs(d1(w, i, j, k, 0) + d1(w + nr, i, j, k, 1) +
                           d1(w + 2 * nr, i, j, k, 2) - s * d1(w + 2 * nr, i, j, k, 0)) /
                          dx);
  const double vscale = max_abs(w, 3 * nr) / dx;
  printf("%*s projection: |PPw - Pw| = %.1e, <Pa,b>-<a,Pb> = %.1e, max|div Pw| = %.1e\n",
         28, "", idem / norm, fabs(lhs - rhs) / fabs(lhs), err / vscale);
  CHECK(err <= 1e-13 * vscale, "projected field not divergence-free: %.3e", err / vscale);

  /* The modal solve inverts (I - gamma nu l) exactly. */
  const double gamma = 0.37;
  selm_fluid_solve(&f, 0.0, gamma, wh, NULL, tmp);
  double res = 0;
  for (selm_mode_iter_init(&it, &f.sym, 0.0); selm_mode_iter_next(&it, &md);)
    for (int c = 0; c < 3; c++) {
      const size_t i = c * ns + md.idx;
      res = fmax(res, cabs(tmp[i] - gamma * md.lap * tmp[i] - wh[i]));
    }
  CHECK(res <= 1e-13 * norm, "modal solve residual %.3e", res / norm);

  free(w);
  free(ref);
  free(wh);
  free(tmp);
  free(pw);
  free(ppw);
  free(b);
  free(pb);
  selm_fft_free(&fft);
  selm_fluid_free(&f);
  return 0;
}

int main(void) {
  const int lattices[][3] = {{8, 8, 8}, {9, 9, 9}, {6, 7, 10}, {12, 5, 12}, {16, 16, 16}};
  for (int i = 0; i < 5; i++)
    for (unsigned seed = 1; seed <= 3; seed++)
      if (check_lattice(lattices[i], 0.5 + 0.25 * i, 100 * i + seed)) return 1;
  TEST_END();
}
