#include "shear.h"

#include <math.h>

const char *selm_shear_kind_name(selm_shear_kind kind) {
  switch (kind) {
  case SELM_SHEAR_NONE:
    return "none";
  case SELM_SHEAR_STEADY:
    return "steady";
  case SELM_SHEAR_OSCILLATORY:
    return "oscillatory";
  }
  return "?";
}

double selm_shear_strain(const selm_shear *sh, double t) {
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    return 0.0;
  case SELM_SHEAR_STEADY:
    return sh->rate * t;
  case SELM_SHEAR_OSCILLATORY:
    return sh->amplitude * sin(sh->omega * t);
  }
  return 0.0;
}

double selm_shear_rate(const selm_shear *sh, double t) {
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    return 0.0;
  case SELM_SHEAR_STEADY:
    return sh->rate;
  case SELM_SHEAR_OSCILLATORY:
    return sh->amplitude * sh->omega * cos(sh->omega * t);
  }
  return 0.0;
}

double selm_shear_rate_derivative(const selm_shear *sh, double t) {
  if (sh->kind != SELM_SHEAR_OSCILLATORY) return 0.0;
  return -sh->amplitude * sh->omega * sh->omega * sin(sh->omega * t);
}

double selm_shear_max_rate(const selm_shear *sh) {
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    return 0.0;
  case SELM_SHEAR_STEADY:
    return fabs(sh->rate);
  case SELM_SHEAR_OSCILLATORY:
    return fabs(sh->amplitude * sh->omega);
  }
  return 0.0;
}

int selm_shear_branch(const selm_shear *sh, double t) {
  return (int)lround(selm_shear_strain(sh, t));
}

int selm_shear_branch_update(const selm_shear *sh, double t, int n) {
  const double S = selm_shear_strain(sh, t);
  return fabs(S - n) > 0.5 ? (int)lround(S) : n;
}

double selm_shear_next_remap(const selm_shear *sh, double t, int n, int *next) {
  *next = n;
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    return INFINITY;
  case SELM_SHEAR_STEADY: {
    /* S = rate t reaches n + 1/2 (rate > 0) or n - 1/2 (rate < 0) */
    const int dir = sh->rate > 0 ? 1 : -1;
    const double tc = (n + 0.5 * dir) / sh->rate;
    *next = n + dir;
    return tc > t ? tc : INFINITY;
  }
  case SELM_SHEAR_OSCILLATORY: {
    /* S = g0 sin(w t) crosses level l = n +- 1/2 where sin(w t) = l / g0; a level
     * equal to the amplitude is touched, not crossed. */
    double best = INFINITY;
    for (int dir = -1; dir <= 1; dir += 2) {
      const double level = n + 0.5 * dir;
      const double r = level / sh->amplitude;
      if (!(fabs(r) < 1.0)) continue;
      const double th = asin(r), period = 2.0 * M_PI;
      const double roots[2] = {th, M_PI - th};
      for (int k = 0; k < 2; k++) {
        /* the last root at or before w t, then the first whose time is after t (the
         * division can round a root just past w t back to t itself) */
        double phase = roots[k] + period * floor((sh->omega * t - roots[k]) / period);
        while (phase / sh->omega <= t) phase += period;
        const double tc = phase / sh->omega;
        if (tc < best) {
          best = tc;
          *next = n + dir;
        }
      }
    }
    return best;
  }
  }
  return INFINITY;
}

void selm_shear_branch_moments(const selm_shear *sh, double t0, double t1, int n,
                               double *m1, double *m2) {
  const double dt = t1 - t0;
  switch (sh->kind) {
  case SELM_SHEAR_NONE:
    *m1 = -n * dt;
    *m2 = (double)n * n * dt;
    return;
  case SELM_SHEAR_STEADY: {
    /* s is linear in t: exact from the branch strains at the ends, which stay O(1)
     * (the forms in t cancel catastrophically after many steps) */
    const double sa = sh->rate * t0 - n, sb = sh->rate * t1 - n;
    *m1 = 0.5 * dt * (sa + sb);
    *m2 = dt * (sa * sa + sa * sb + sb * sb) / 3.0;
    return;
  }
  case SELM_SHEAR_OSCILLATORY: {
    /* S = g sin(w t): int S = (g/w)(cos w t0 - cos w t1) = (2g/w) sin(w tm) sin(w dt/2),
     * int S^2 = g^2 (dt/2 - cos(2 w tm) sin(w dt) / (2 w)), tm the midpoint; in these
     * product forms nothing cancels for small steps at late times. */
    const double g = sh->amplitude, w = sh->omega, tm = 0.5 * (t0 + t1);
    const double i1 = 2.0 * g / w * sin(w * tm) * sin(0.5 * w * dt);
    const double i2 = g * g * (0.5 * dt - cos(2.0 * w * tm) * sin(w * dt) / (2.0 * w));
    *m1 = i1 - n * dt;
    *m2 = i2 - 2.0 * n * i1 + (double)n * n * dt;
    return;
  }
  }
  *m1 = *m2 = 0;
}
