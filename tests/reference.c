#include "reference.h"

#include <math.h>

void ref_propagate_steady(const selm_fluid *f, double complex *w, double t0, double t1) {
  const size_t ns = f->lat.nspec;
  double m1, m2;
  selm_shear_branch_moments(&f->shear, t0, t1, f->branch, &m1, &m2);
  const double sa = selm_fluid_strain(f, t0), sb = selm_fluid_strain(f, t1);
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, &f->sym, sa); selm_mode_iter_next(&it, &md);) {
    double complex v[3] = {w[md.idx], w[ns + md.idx], w[2 * ns + md.idx]};
    selm_fluid_rotate(f, md.m, sa, sb, v);
    const double decay = exp(-selm_fluid_decay_exponent(f, md.m, t1 - t0, m1, m2));
    for (int c = 0; c < 3; c++) w[c * ns + md.idx] = decay * v[c];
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
