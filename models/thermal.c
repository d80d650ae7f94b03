#include "thermal.h"

#include <math.h>
#include <string.h>

#include "rng.h"

/* The stored index of the conjugate partner of a mode in a self-conjugate plane,
 * or the mode's own index where there is no stored partner. */
static size_t partner_index(const selm_lattice *lat, const selm_mode *md, bool *stored) {
  const bool plane = md->m[1] == 0 || 2 * md->m[1] == lat->n[1];
  *stored = plane;
  if (!plane) return md->idx;
  return selm_lattice_spec_index(lat, selm_lattice_wrap(-md->m[0], lat->n[0]), md->m[1],
                                 selm_lattice_wrap(-md->m[2], lat->n[2]));
}

/* Unit normals for a row of modes, the stored indices lo .. lo + len - 1 (one m1, m3;
 * all m2), 4 per mode: the normalised sum over the r substeps, so a coarse step's
 * normals are formed from its fine steps' (DESIGN.md §5). Drawn a row at a time so the
 * generator vectorizes across modes. Returns the variates drawn. */
static long row_normals(const selm_thermal *th, uint32_t stream, uint64_t step, int r,
                        size_t lo, size_t len, double *g, double *tmp) {
  selm_rng_normals4(th->seed, stream, step * (uint64_t)r, lo, len, g);
  for (int j = 1; j < r; j++) {
    selm_rng_normals4(th->seed, stream, step * (uint64_t)r + (uint64_t)j, lo, len, tmp);
    for (size_t i = 0; i < 4 * len; i++) g[i] += tmp[i];
  }
  if (r > 1)
    for (size_t i = 0; i < 4 * len; i++) g[i] /= sqrt((double)r);
  return 4L * r * (long)len;
}

/* Orthonormal e1, e2 spanning the plane normal to d (|d| > 0). e1 is d x e_y
 * normalised, which varies smoothly with the strain along a branch (d1 and d3 vanish
 * together independently of the strain). */
static void plane_basis(const double d[3], double e1[3], double e2[3]) {
  const double r = sqrt(d[0] * d[0] + d[2] * d[2]);
  if (r > 0) {
    e1[0] = -d[2] / r;
    e1[1] = 0;
    e1[2] = d[0] / r;
  } else {
    e1[0] = 1;
    e1[1] = e1[2] = 0;
  }
  const double n = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  e2[0] = (d[1] * e1[2] - d[2] * e1[1]) / n;
  e2[1] = (d[2] * e1[0] - d[0] * e1[2]) / n;
  e2[2] = (d[0] * e1[1] - d[1] * e1[0]) / n;
}

/* Add n at the mode and conj(n) at its stored partner. */
static void add_hermitian(const selm_lattice *lat, double complex *w, size_t idx,
                          size_t pidx, bool partner, const double complex n[3]) {
  for (int c = 0; c < 3; c++) {
    w[c * lat->nspec + idx] += n[c];
    if (partner && pidx != idx) w[c * lat->nspec + pidx] += conj(n[c]);
  }
}

/* What to add: one field from a scalar amplitude, or a correlated pair. */
typedef struct {
  selm_thermal_amplitude amp;        /* w += P amp zeta_path */
  selm_thermal_pair_amplitudes pair; /* w, W from zeta_path and zeta_extra */
  void *ctx;
} noise_spec;

/* The unit projected noise of a mode from four normals g (its range of P). */
static void unit_noise(const selm_mode *md, const double g[4], double complex u[3]) {
  if (md->dd == 0) { /* self-conjugate: a real mode, P = I */
    for (int c = 0; c < 3; c++) u[c] = g[c];
    return;
  }
  double e1[3], e2[3];
  plane_basis(md->d, e1, e2);
  const double complex z1 = (g[0] + I * g[1]) * M_SQRT1_2,
                       z2 = (g[2] + I * g[3]) * M_SQRT1_2;
  for (int c = 0; c < 3; c++) u[c] = e1[c] * z1 + e2[c] * z2;
}

/* The noise of one slab m1; returns the variates drawn. Each stored entry is written
 * by exactly one mode (a partner by its representative), so slabs run in parallel. */
static long add_slab(const selm_thermal *th, const selm_fluid *f, double s,
                     uint32_t stream, uint64_t step, int substeps, const noise_spec *spec,
                     double complex *w, double complex *W, int m1) {
  const selm_lattice *lat = &f->lat;
  const size_t len = lat->n2h, none = (size_t)-1;
  double path[4 * len], extra[4 * len], tmp[4 * len]; /* the current row's normals */
  size_t path_row = none, extra_row = none;
  long drawn = 0;
  selm_mode_iter it = selm_mode_iter_slab(&f->sym, s, m1);
  selm_mode md;
  while (selm_mode_iter_next(&it, &md)) {
    if (md.zero) continue;
    bool plane;
    const size_t pidx = partner_index(lat, &md, &plane);
    if (plane && pidx < md.idx) continue; /* written with its partner */
    const size_t row = md.idx / len, at = 4 * (md.idx - row * len);
    double a[4] = {0, 0, 0, 0};
    if (spec->pair)
      spec->pair(&md, spec->ctx, a);
    else
      a[0] = spec->amp(&md, spec->ctx);
    double complex up[3], ue[3] = {0, 0, 0}, n[3];
    if (row != path_row)
      drawn += row_normals(th, stream, step, substeps, row * len, len, path, tmp);
    path_row = row;
    unit_noise(&md, path + at, up);
    if (a[1] != 0 || a[3] != 0) {
      if (row != extra_row)
        drawn += row_normals(th, SELM_STREAM_EXP, step, 1, row * len, len, extra, tmp);
      extra_row = row;
      unit_noise(&md, extra + at, ue);
    }
    for (int c = 0; c < 3; c++) n[c] = a[0] * up[c] + a[1] * ue[c];
    add_hermitian(lat, w, md.idx, pidx, plane, n);
    if (W) {
      for (int c = 0; c < 3; c++) n[c] = a[2] * up[c] + a[3] * ue[c];
      add_hermitian(lat, W, md.idx, pidx, plane, n);
    }
  }
  return drawn;
}

static void add_field(selm_thermal *th, const selm_fluid *f, double s, uint32_t stream,
                      uint64_t step, int substeps, const noise_spec *spec,
                      double complex *w, double complex *W) {
  long drawn = 0;
#pragma omp parallel for schedule(static) reduction(+ : drawn)
  for (int m1 = 0; m1 < f->lat.n[0]; m1++)
    drawn += add_slab(th, f, s, stream, step, substeps, spec, w, W, m1);
  th->variates += drawn;
}

void selm_thermal_add(selm_thermal *th, const selm_fluid *f, double s, uint32_t stream,
                      uint64_t step, int substeps, selm_thermal_amplitude amp, void *ctx,
                      double complex *w) {
  const noise_spec spec = {amp, NULL, ctx};
  add_field(th, f, s, stream, step, substeps, &spec, w, NULL);
}

void selm_thermal_add_pair(selm_thermal *th, const selm_fluid *f, double s, uint64_t step,
                           int substeps, selm_thermal_pair_amplitudes amps, void *ctx,
                           double complex *w, double complex *W) {
  const noise_spec spec = {NULL, amps, ctx};
  add_field(th, f, s, SELM_STREAM_NOISE, step, substeps, &spec, w, W);
}

static long restore_slab(const selm_thermal *th, const selm_fluid *f, double s_new,
                         int delta, uint64_t step, double complex *w, int m1) {
  const selm_lattice *lat = &f->lat;
  const double s_old = s_new + delta, sc = sqrt(th->C0);
  long drawn = 0;
  selm_mode_iter it = selm_mode_iter_slab(&f->sym, s_new, m1);
  selm_mode md;
  while (selm_mode_iter_next(&it, &md)) {
    if (md.zero || md.dd == 0) continue; /* P_new = I = P_old: nothing removed */
    bool plane;
    const size_t pidx = partner_index(lat, &md, &plane);
    if (plane && pidx < md.idx) continue;
    /* the mode's label before the remap: m3_old = m3 + delta m1 */
    selm_mode old;
    selm_mode_at(&f->sym, s_old, md.m[0], md.m[1],
                 selm_lattice_wrap(md.m[2] + delta * md.m[0], lat->n[2]), &old);
    if (old.dd == 0) continue;
    /* v = P_new dhat_old */
    const double no = sqrt(old.dd);
    double v[3], dot = 0;
    for (int c = 0; c < 3; c++) dot += md.d[c] * old.d[c] / no;
    for (int c = 0; c < 3; c++) v[c] = old.d[c] / no - dot * md.d[c] / md.dd;
    double g[4];
    selm_rng_normals(th->seed, SELM_STREAM_REMAP, step, md.idx, 4, g);
    drawn += 4;
    const double complex z = (g[0] + I * g[1]) * M_SQRT1_2;
    double complex n[3];
    for (int c = 0; c < 3; c++) n[c] = sc * v[c] * z;
    add_hermitian(lat, w, md.idx, pidx, plane, n);
  }
  return drawn;
}

void selm_thermal_restore_remap(selm_thermal *th, const selm_fluid *f, double s_new,
                                int delta, uint64_t step, double complex *w) {
  long drawn = 0;
#pragma omp parallel for schedule(static) reduction(+ : drawn)
  for (int m1 = 0; m1 < f->lat.n[0]; m1++)
    drawn += restore_slab(th, f, s_new, delta, step, w, m1);
  th->variates += drawn;
}

double selm_thermal_node_variance(const selm_thermal *th, const selm_fluid *f, double s) {
  const selm_lattice *lat = &f->lat;
  double sum = 0;
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, &f->sym, s); selm_mode_iter_next(&it, &md);) {
    if (md.zero) continue;
    sum += selm_mode_weight(lat, md.m[1]) * (md.dd > 0 ? 2.0 : 3.0);
  }
  return th->C0 * sum / (3.0 * (double)lat->nreal);
}

double selm_thermal_equilibrium_amplitude(const selm_mode *md, void *ctx) {
  return sqrt(((const selm_thermal *)ctx)->C0);
}
