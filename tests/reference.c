#include "reference.h"

#include <math.h>

void ref_propagate_steady(const selm_fluid *f, double complex *w, double t0, double t1) {
  const size_t ns = f->lat.nspec;
  const double rate = f->shear.rate, nu = f->mu / f->rho;
  const double sa = rate * t0 - f->branch, sb = rate * t1 - f->branch, dt = t1 - t0;
  /* int s dt and int s^2 dt over [t0, t1] for s linear in t */
  const double is1 = rate != 0 ? (sb * sb - sa * sa) / (2 * rate) : sa * dt;
  const double is2 =
      rate != 0 ? (sb * sb * sb - sa * sa * sa) / (3 * rate) : sa * sa * dt;
  selm_mode_iter it;
  selm_mode m0;
  for (selm_mode_iter_init(&it, &f->sym, sa); selm_mode_iter_next(&it, &m0);) {
    const int *m = m0.m;
    const double c1 = f->sym.c[0][m[0]], c2 = f->sym.c[1][m[1]], c3 = f->sym.c[2][m[2]];
    const double s1 = f->sym.s[0][m[0]], s2 = f->sym.s[1][m[1]], s3 = f->sym.s[2][m[2]];
    const double ilap = -(c1 + c2 + c3) * dt - c1 * is2 + 2 * s1 * s3 * is1;
    const double decay = exp(nu * ilap);
    double complex *v[3] = {w + m0.idx, w + ns + m0.idx, w + 2 * ns + m0.idx};
    const double c = s1 * s1 + s2 * s2;
    if (c > 0) {
      const double d3a = s3 - sa * s1, d3b = s3 - sb * s1;
      const double na = sqrt(c + d3a * d3a), nb = sqrt(c + d3b * d3b);
      const double complex v3 = *v[2];
      const double g = (d3b / nb - d3a / na) * na / c;
      *v[0] -= s1 * v3 * g;
      *v[1] -= s2 * v3 * g;
      *v[2] = v3 * na / nb;
    }
    for (int k = 0; k < 3; k++) *v[k] *= decay;
  }
}

double ref_rel_diff(const selm_fluid *f, const double complex *a,
                    const double complex *b) {
  double num = 0, den = 0;
  for (size_t i = 0; i < 3 * f->lat.nspec; i++) {
    num = fmax(num, cabs(a[i] - b[i]));
    den = fmax(den, cabs(b[i]));
  }
  return den > 0 ? num / den : num;
}

/* int_{t0}^{t1} e^{-a (t1 - u)} sin(om u) du */
static double forced(double a, double om, double t0, double t1) {
  const double den = a * a + om * om;
  const double at1 = a * sin(om * t1) - om * cos(om * t1);
  const double at0 = a * sin(om * t0) - om * cos(om * t0);
  return (at1 - exp(-a * (t1 - t0)) * at0) / den;
}

void ref_propagate_sawtooth(const selm_fluid *f, double complex *w, double t0,
                            double t1) {
  const double nu = f->mu / f->rho, g0 = f->shear.amplitude, om = f->shear.omega;
  for (int m3 = 0; m3 < f->lat.n[2]; m3++) {
    const size_t idx = selm_lattice_spec_index(&f->lat, 0, 0, m3);
    const double a = nu * f->sym.c[2][m3];
    /* dw/dt = -a w + g0 om^2 sin(om t) sawtooth */
    w[idx] = exp(-a * (t1 - t0)) * w[idx] +
             g0 * om * om * f->sawtooth[m3] * forced(a, om, t0, t1);
  }
}
