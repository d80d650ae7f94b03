#include "fluid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "remap.h"

int selm_fluid_init(selm_fluid *f, const int n[3], double dx, double mu, double rho,
                    const selm_shear *shear) {
  memset(f, 0, sizeof *f);
  int rc = selm_lattice_init(&f->lat, n, dx);
  if (rc) return rc;
  if (!(mu > 0) || !(rho > 0))
    return selm_fail(SELM_EINVAL, "fluid: viscosity and density must be positive");
  if ((rc = selm_symbols_init(&f->sym, &f->lat))) return rc;
  f->mu = mu;
  f->rho = rho;
  f->shear = *shear;
  f->branch = 0;
  const int n3 = n[2];
  f->sawtooth = calloc((size_t)n3, sizeof *f->sawtooth);
  f->work = malloc(sizeof *f->work * (size_t)n3 * (size_t)f->lat.n2h);
  if (!f->sawtooth || !f->work) {
    selm_fluid_free(f);
    return selm_fail(SELM_ENOMEM, "fluid: out of memory");
  }
  /* Unitary DFT of q3 over all nodes: only m1 = m2 = 0 survive, with
   * N^{-1/2} N1 N2 sum_i3 i3 dx e^{-2 pi i m3 i3 / N3}; m3 = 0, U's mean, is not a
   * degree of freedom of w' (k = 0 is held at zero). */
  const double scale = (double)n[0] * n[1] / sqrt((double)f->lat.nreal);
  for (int m3 = 0; m3 < n3; m3++) {
    double complex acc = 0;
    for (int i3 = 0; i3 < n3; i3++)
      acc += i3 * dx * cexp(-2.0 * M_PI * I * (double)m3 * i3 / n3);
    f->sawtooth[m3] = m3 == 0 ? 0 : scale * acc;
  }
  return SELM_OK;
}

void selm_fluid_free(selm_fluid *f) {
  selm_symbols_free(&f->sym);
  free(f->sawtooth);
  free(f->work);
  f->sawtooth = f->work = NULL;
}

size_t selm_fluid_state_length(const selm_fluid *f) {
  return 2 * 3 * f->lat.nspec;
}

double selm_fluid_strain(const selm_fluid *f, double t) {
  return selm_shear_strain(&f->shear, t) - f->branch;
}

/* J's symbol at a mode, (mu/rho) l: one expression for the implicit right-hand side and
 * the solve, whose exactness (the linear stage solver's one pass) needs them to agree. */
static inline double viscous_symbol(const selm_fluid *f, const selm_mode_row *r, int m2) {
  return f->mu / f->rho * selm_mode_row_lap(r, &f->sym, m2);
}

void selm_fluid_rhs_implicit(const selm_fluid *f, double t, const double complex *w,
                             double beta, double complex *out) {
  const double strain = selm_fluid_strain(f, t);
  const size_t ns = f->lat.nspec;
  const int n2h = (int)f->lat.n2h;
  SELM_FOR_ROWS(&f->sym, strain, r) {
    for (int m2 = 0; m2 < n2h; m2++) {
      const double a = viscous_symbol(f, &r, m2);
      for (int c = 0; c < 3; c++) {
        const size_t i = c * ns + r.row + (size_t)m2;
        out[i] = (beta == 0.0 ? 0.0 : beta * out[i]) + a * w[i];
      }
    }
  }
}

void selm_fluid_rhs_explicit(const selm_fluid *f, double t, const double complex *w,
                             double complex *out) {
  const double strain = selm_fluid_strain(f, t);
  const size_t ns = f->lat.nspec;
  const int n2h = (int)f->lat.n2h;
  const double rate = selm_shear_rate(&f->shear, t), *s2 = f->sym.s[1];
  if (rate == 0.0) {
    memset(out, 0, 3 * ns * sizeof *out);
  } else {
    SELM_FOR_ROWS(&f->sym, strain, r) {
      for (int m2 = 0; m2 < n2h; m2++) {
        const size_t i = r.row + (size_t)m2;
        const double d1 = s2[m2], dd = r.d0 * r.d0 + d1 * d1 + r.d2 * r.d2;
        const double complex g = dd > 0 ? rate * r.d0 * w[2 * ns + i] / dd : 0.0;
        out[i] = g * r.d0;
        out[ns + i] = g * d1;
        out[2 * ns + i] = g * r.d2;
      }
    }
  }
  const double dr = selm_shear_rate_derivative(&f->shear, t);
  if (dr != 0.0)
    for (int m3 = 0; m3 < f->lat.n[2]; m3++)
      out[selm_lattice_spec_index(&f->lat, 0, 0, m3)] -= dr * f->sawtooth[m3];
}

void selm_fluid_solve(const selm_fluid *f, double t, double gamma,
                      const double complex *b, const double complex *p,
                      double complex *x) {
  const double strain = selm_fluid_strain(f, t);
  const size_t ns = f->lat.nspec;
  const int n2h = (int)f->lat.n2h;
  SELM_FOR_ROWS(&f->sym, strain, r) {
    for (int m2 = 0; m2 < n2h; m2++) {
      const double a = viscous_symbol(f, &r, m2), inv = 1.0 / (1.0 - gamma * a);
      for (int c = 0; c < 3; c++) {
        const size_t i = c * ns + r.row + (size_t)m2;
        x[i] = inv * (p ? b[i] + gamma * (a * p[i]) : b[i]);
      }
    }
  }
}

/* The coefficient p of a mode's component along its discrete divergence direction
 * d = (d0, d1, d2): a = P a + p d (DESIGN.md §3), 0 where d = 0 (there P = I). */
static inline double complex along_d(const selm_mode_row *r, double d1, double complex a0,
                                     double complex a1, double complex a2) {
  const double dd = r->d0 * r->d0 + d1 * d1 + r->d2 * r->d2;
  return dd > 0 ? (r->d0 * a0 + d1 * a1 + r->d2 * a2) / dd : 0.0;
}

void selm_fluid_project(const selm_fluid *f, double s, double complex *w) {
  const size_t ns = f->lat.nspec;
  const int n2h = (int)f->lat.n2h;
  const double *s2 = f->sym.s[1];
  SELM_FOR_ROWS(&f->sym, s, r) {
    double complex *w0 = w + r.row, *w1 = w0 + ns, *w2 = w1 + ns;
    if (r.zero) w0[0] = w1[0] = w2[0] = 0; /* zero total momentum */
    for (int m2 = r.zero ? 1 : 0; m2 < n2h; m2++) {
      const double d1 = s2[m2];
      const double complex p = along_d(&r, d1, w0[m2], w1[m2], w2[m2]);
      w0[m2] -= p * r.d0;
      w1[m2] -= p * d1;
      w2[m2] -= p * r.d2;
    }
  }
}

double selm_fluid_remap_field(const selm_fluid *f, double t, int delta,
                              double complex *w) {
  const double e0 = selm_fluid_kinetic_energy(f, w);
  selm_remap_spectrum(&f->lat, w, 3, delta, f->work);
  selm_fluid_project(f, selm_fluid_strain(f, t), w);
  return e0 > 0 ? 1.0 - selm_fluid_kinetic_energy(f, w) / e0 : 0.0;
}

void selm_fluid_remap(selm_fluid *f, double t, int new_branch, double complex *w,
                      double *removed) {
  const int delta = new_branch - f->branch;
  f->branch = new_branch;
  const double r = selm_fluid_remap_field(f, t, delta, w);
  if (removed) *removed = r;
}

double selm_fluid_kinetic_energy(const selm_fluid *f, const double complex *w) {
  const selm_lattice *lat = &f->lat;
  const size_t ns = lat->nspec;
  double sum = 0.0;
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, &f->sym, 0.0); selm_mode_iter_next(&it, &md);) {
    double e = 0.0;
    for (int c = 0; c < 3; c++) {
      const double complex v = w[c * ns + md.idx];
      e += creal(v) * creal(v) + cimag(v) * cimag(v);
    }
    sum += selm_mode_weight(lat, md.m[1]) * e;
  }
  return 0.5 * f->rho * lat->dx * lat->dx * lat->dx * sum;
}

void selm_fluid_divergence(const selm_fluid *f, double s, const double complex *w,
                           double complex *out) {
  const size_t ns = f->lat.nspec;
  SELM_FOR_MODES(&f->sym, s, md)
  out[md.idx] =
      I * (md.d[0] * w[md.idx] + md.d[1] * w[ns + md.idx] + md.d[2] * w[2 * ns + md.idx]);
}

double selm_fluid_max_divergence(const selm_fluid *f, double s, const double complex *w,
                                 selm_fft *fft) {
  selm_fluid_divergence(f, s, w, fft->spec);
  selm_fft_backward(fft, fft->spec, 1);
  double mx = 0.0;
  for (size_t i = 0; i < f->lat.nreal; i++) mx = fmax(mx, fabs(fft->real[i]));
  return mx;
}

/* Add value to the stored coefficient of signed mode m, if m is in the stored half
 * (the other half is implied by conjugate symmetry). */
static void add_coefficient(const selm_lattice *lat, double complex *w, int c,
                            const int m[3], double complex value) {
  const int m1 = selm_lattice_wrap(m[0], lat->n[0]);
  const int m2 = selm_lattice_wrap(m[1], lat->n[1]);
  const int m3 = selm_lattice_wrap(m[2], lat->n[2]);
  if (m2 >= lat->n2h) return;
  w[(size_t)c * lat->nspec + selm_lattice_spec_index(lat, m1, m2, m3)] += value;
}

void selm_fluid_add_mode(const selm_fluid *f, double complex *w, const int m[3],
                         const double complex a[3]) {
  /* Re(a e^{ikq}) = (a e^{ikq} + conj(a) e^{-ikq}) / 2; unitary coefficients carry
   * a factor sqrt(N). */
  const double h = 0.5 * sqrt((double)f->lat.nreal);
  const int mneg[3] = {-m[0], -m[1], -m[2]};
  for (int c = 0; c < 3; c++) {
    add_coefficient(&f->lat, w, c, m, h * a[c]);
    add_coefficient(&f->lat, w, c, mneg, h * conj(a[c]));
  }
}

void selm_fluid_add_rest(const selm_fluid *f, double t, double complex *w) {
  const double rate = selm_shear_rate(&f->shear, t);
  for (int m3 = 0; m3 < f->lat.n[2]; m3++)
    w[selm_lattice_spec_index(&f->lat, 0, 0, m3)] -= rate * f->sawtooth[m3];
}

double selm_fluid_max_rate(const selm_fluid *f, double smax) {
  /* -l is convex in s, so its maximum over |s| <= smax is at s = +-smax. */
  double amax = 0.0;
  const double strains[2] = {smax, -smax};
  for (int k = 0; k < 2; k++) {
    selm_mode_iter it;
    selm_mode md;
    for (selm_mode_iter_init(&it, &f->sym, strains[k]); selm_mode_iter_next(&it, &md);)
      amax = fmax(amax, -md.lap);
  }
  return amax * f->mu / f->rho;
}

void selm_fluid_rotate(const selm_fluid *f, const int m[3], double sa, double sb,
                       double complex v[3]) {
  const double s1 = f->sym.s[0][m[0]], s2 = f->sym.s[1][m[1]], s3 = f->sym.s[2][m[2]];
  const double c = s1 * s1 + s2 * s2;
  if (c == 0 || sa == sb) return;
  const double d3a = s3 - sa * s1, d3b = s3 - sb * s1;
  const double na = sqrt(c + d3a * d3a), nb = sqrt(c + d3b * d3b);
  const double g = (d3b / nb - d3a / na) * na / c;
  const double complex v3 = v[2];
  v[0] -= s1 * v3 * g;
  v[1] -= s2 * v3 * g;
  v[2] = v3 * na / nb;
}

double selm_fluid_decay_exponent(const selm_fluid *f, const int m[3], double dt,
                                 double m1, double m2) {
  const double c1 = f->sym.c[0][m[0]], c2 = f->sym.c[1][m[1]], c3 = f->sym.c[2][m[2]];
  const double s1 = f->sym.s[0][m[0]], s3 = f->sym.s[2][m[2]];
  return f->mu / f->rho * ((c1 + c2 + c3) * dt + c1 * m2 - 2 * s1 * s3 * m1);
}

void selm_fluid_add_projected(const selm_fluid *f, double s, const double complex *src,
                              double scale, double complex *dst) {
  const size_t ns = f->lat.nspec;
  const int n2h = (int)f->lat.n2h;
  const double *s2 = f->sym.s[1];
  SELM_FOR_ROWS(&f->sym, s, r) {
    const double complex *a0 = src + r.row, *a1 = a0 + ns, *a2 = a1 + ns;
    double complex *o0 = dst + r.row, *o1 = o0 + ns, *o2 = o1 + ns;
    /* k = 0 skipped: zero total momentum, no back-flow mode */
    for (int m2 = r.zero ? 1 : 0; m2 < n2h; m2++) {
      const double d1 = s2[m2];
      const double complex p = along_d(&r, d1, a0[m2], a1[m2], a2[m2]);
      o0[m2] += scale * (a0[m2] - p * r.d0);
      o1[m2] += scale * (a1[m2] - p * d1);
      o2[m2] += scale * (a2[m2] - p * r.d2);
    }
  }
}

/* One row of selm_fluid_stokes: dst = add + scale (-mu L)^-1 P src (x, y, z the
 * components of src, u, v, w of dst, a the first of add's, ns apart; in place
 * allowed). with_add is a constant where it is called, so the loop carries no test. */
static inline __attribute__((always_inline)) void
stokes_row_body(const selm_symbols *sym, const selm_mode_row *r, double mu, double scale,
                const double complex *x, const double complex *y, const double complex *z,
                const double complex *a, size_t ns, int with_add, double complex *u,
                double complex *v, double complex *w) {
  const int n2h = (int)sym->lat->n2h;
  /* a local copy: the stores below could alias *r, which would reload its constants */
  const selm_mode_row row = *r;
  const double d0 = row.d0, d2 = row.d2, *s2 = sym->s[1];
  /* each iteration reads, then writes, only its own mode: safe in place */
#pragma omp simd
  for (int m2 = 0; m2 < n2h; m2++) {
    /* real and imaginary parts apart, and selects instead of branches (the
     * divisions never by 0), so it vectorizes; k = 0 (lap = 0): no net flow */
    const double lap = selm_mode_row_lap(&row, sym, m2), d1 = s2[m2];
    const double dd = d0 * d0 + d1 * d1 + d2 * d2;
    const double rdd = (dd > 0 ? 1.0 : 0.0) / (dd > 0 ? dd : 1.0);
    const double inv = (lap < 0 ? scale : 0.0) / (mu * (lap < 0 ? -lap : 1.0));
    const double xr = creal(x[m2]), xi = cimag(x[m2]), yr = creal(y[m2]),
                 yi = cimag(y[m2]), zr = creal(z[m2]), zi = cimag(z[m2]);
    const double pr = (d0 * xr + d1 * yr + d2 * zr) * rdd,
                 pi = (d0 * xi + d1 * yi + d2 * zi) * rdd;
    const double complex ur = selm_cmplx(inv * (xr - pr * d0), inv * (xi - pi * d0));
    const double complex vr = selm_cmplx(inv * (yr - pr * d1), inv * (yi - pi * d1));
    const double complex wr = selm_cmplx(inv * (zr - pr * d2), inv * (zi - pi * d2));
    u[m2] = with_add ? a[m2] + ur : ur;
    v[m2] = with_add ? a[ns + m2] + vr : vr;
    w[m2] = with_add ? a[2 * ns + m2] + wr : wr;
  }
}

SELM_ROW_KERNEL static void stokes_row(const selm_symbols *sym, const selm_mode_row *r,
                                       double mu, double scale, const double complex *x,
                                       const double complex *a, size_t ns,
                                       double complex *u) {
  if (a)
    stokes_row_body(sym, r, mu, scale, x, x + ns, x + 2 * ns, a, ns, 1, u, u + ns,
                    u + 2 * ns);
  else
    stokes_row_body(sym, r, mu, scale, x, x + ns, x + 2 * ns, a, ns, 0, u, u + ns,
                    u + 2 * ns);
}

void selm_fluid_stokes(const selm_fluid *f, double s, double scale,
                       const double complex *src, const double complex *add,
                       double complex *dst) {
  const size_t ns = f->lat.nspec;
  SELM_FOR_ROWS(&f->sym, s, r) {
    stokes_row(&f->sym, &r, f->mu, scale, src + r.row, add ? add + r.row : NULL, ns,
               dst + r.row);
  }
}
