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

/* Where cut m (the end of part m) lies in substep j, as a fraction of it: outside
 * (0, 1) when the cut is in another substep. Within 1e-9 of the substep's ends it is
 * put on them, where a run at base_step takes the remap at its step's end, without
 * a cut (selm_sim_step's t_tol). Every use goes through here, and the pieces are told
 * apart by the cuts' indices, not by comparing positions, so rounding (a contracted
 * multiply-add) cannot make a part take its start for its end. */
static double cut_in_substep(const selm_step_part *part, int m, int r, int j) {
  const double x = part->end[m] * r - j;
  return fabs(x) < 1e-9 ? 0.0 : fabs(x - 1) < 1e-9 ? 1.0 : x;
}

/* g += sqrt(piece length) times the unit normal of the piece of substep j (its index
 * in the run k) that part->index covers, by the bridge of thermal.h: the cuts inside
 * (0, 1) up to the part's own are taken in order, those before it advance R, the
 * part's own ends the piece (else the piece runs to the substep's end). R and xi are
 * scratch. Returns the variates drawn. */
static long add_piece(const selm_thermal *th, uint64_t k, int j, int r,
                      const selm_step_part *part, size_t lo, size_t len, double *g,
                      double *R, double *xi) {
  const size_t n = 4 * len;
  long drawn = (long)n;
  selm_rng_normals4(th->seed, SELM_STREAM_NOISE, k, lo, len, R);
  double c = 0; /* where R begins */
  int q = 0;
  for (int m = 0; m <= part->index; m++) {
    const double x = cut_in_substep(part, m, r, j);
    if (x <= 0) continue;
    if (x >= 1) break;
    const double rest = (1 - x) / (1 - c), p = 1 - rest;
    selm_rng_normals4(th->seed, SELM_STREAM_BRIDGE, selm_rng_part_key(k, q++), lo, len,
                      xi);
    drawn += (long)n;
    if (m == part->index) { /* the piece ends at the part's own cut */
      const double a = sqrt(p * (x - c)), b = sqrt(rest * (x - c));
      for (size_t i = 0; i < n; i++) g[i] += a * R[i] + b * xi[i];
      return drawn;
    }
    for (size_t i = 0; i < n; i++) R[i] = sqrt(rest) * R[i] - sqrt(p) * xi[i];
    c = x;
  }
  const double a = sqrt(1 - c); /* the piece runs to the substep's end */
  for (size_t i = 0; i < n; i++) g[i] += a * R[i];
  return drawn;
}

/* The unit normals of part part->index of the step split at the remaps: the pieces of
 * the substeps it overlaps (those where its start lies before the end and its end
 * after the start), over the square root of its length in substeps. */
static long part_normals(const selm_thermal *th, uint64_t step, int r,
                         const selm_step_part *part, size_t lo, size_t len, double *g,
                         double *R, double *xi) {
  const int k = part->index;
  long drawn = 0;
  double length = 0;
  for (size_t i = 0; i < 4 * len; i++) g[i] = 0;
  for (int j = 0; j < r; j++) {
    const double xa = k > 0 ? fmax(0, cut_in_substep(part, k - 1, r, j)) : 0,
                 xb = fmin(1, cut_in_substep(part, k, r, j));
    if (!(xb > xa)) continue;
    length += xb - xa;
    drawn +=
        add_piece(th, step * (uint64_t)r + (uint64_t)j, j, r, part, lo, len, g, R, xi);
  }
  const double norm = 1 / sqrt(length);
  for (size_t i = 0; i < 4 * len; i++) g[i] *= norm;
  return drawn;
}

/* Add (or, with set, write) n at the mode and conj(n) at its stored partner. */
static void add_hermitian(const selm_lattice *lat, double complex *w, size_t idx,
                          size_t pidx, bool partner, const double complex n[3],
                          bool set) {
  for (int c = 0; c < 3; c++) {
    double complex *x = w + c * lat->nspec;
    x[idx] = set ? n[c] : x[idx] + n[c];
    if (partner && pidx != idx) x[pidx] = set ? conj(n[c]) : x[pidx] + conj(n[c]);
  }
}

/* What to add: one field from a scalar amplitude, or a correlated pair. */
typedef struct {
  selm_thermal_amplitude amp;        /* w += P amp zeta_path */
  selm_thermal_pair_amplitudes pair; /* w, W from zeta_path and zeta_extra */
  void *ctx;
  bool set;   /* w = the noise instead of w += (amp only) */
  double s_W; /* the strain of W's projection (pair only) */
} noise_spec;

/* The unit projected noise of the modes of row (m1, m3), m2 = 0 .. len - 1, from their
 * normals g (4 per mode), as real and imaginary parts u[2c][m2], u[2c+1][m2]. In the
 * range of P: (g0 + i g1)/sqrt2 e1 + (g2 + i g3)/sqrt2 e2 with the orthonormal basis
 * e1 = d x e_y / |d x e_y|, e2 = d x e1 / |d| of the plane normal to d (e1 is the same
 * along a row, where only d_2 varies, and varies smoothly with the strain along a
 * branch), or the three real normals at the self-conjugate modes, d = 0 (P = I).
 * Branch-free, so the loop vectorizes. */
SELM_ROW_KERNEL static void row_unit_noise(const selm_symbols *sym, double s, int m1,
                                           int m3, int len, const double *g, double *u) {
  const double d0 = sym->s[0][m1], d2 = sym->s[2][m3] - s * d0, *s2 = sym->s[1];
  const double r = sqrt(d0 * d0 + d2 * d2);
  const double e10 = r > 0 ? -d2 / r : 1.0, e12 = r > 0 ? d0 / r : 0.0;
#pragma omp simd /* u and g do not overlap */
  for (int m2 = 0; m2 < len; m2++) {
    const double d1 = s2[m2], dd = d0 * d0 + d1 * d1 + d2 * d2;
    const double in = dd > 0 ? 1.0 / sqrt(dd) : 1.0;
    const double e20 = d1 * e12 * in, e21 = (d2 * e10 - d0 * e12) * in,
                 e22 = -d1 * e10 * in;
    const double *x = g + 4 * m2;
    const double z1r = x[0] * M_SQRT1_2, z1i = x[1] * M_SQRT1_2, z2r = x[2] * M_SQRT1_2,
                 z2i = x[3] * M_SQRT1_2;
    u[0 * len + m2] = dd > 0 ? e10 * z1r + e20 * z2r : x[0];
    u[1 * len + m2] = dd > 0 ? e10 * z1i + e20 * z2i : 0.0;
    u[2 * len + m2] = dd > 0 ? e21 * z2r : x[1];
    u[3 * len + m2] = dd > 0 ? e21 * z2i : 0.0;
    u[4 * len + m2] = dd > 0 ? e12 * z1r + e22 * z2r : x[2];
    u[5 * len + m2] = dd > 0 ? e12 * z1i + e22 * z2i : 0.0;
  }
}

/* The noise a up + b ue of mode m2 of a row (unit noises as row_unit_noise lays them
 * out; ue NULL where no extra draw was needed). */
static void mode_noise(int len, int m2, double a, double b, const double *up,
                       const double *ue, double complex n[3]) {
  for (int c = 0; c < 3; c++) {
    double re = a * up[2 * c * len + m2], im = a * up[(2 * c + 1) * len + m2];
    if (ue) {
      re += b * ue[2 * c * len + m2];
      im += b * ue[(2 * c + 1) * len + m2];
    }
    n[c] = selm_cmplx(re, im);
  }
}

/* w += a up + b ue over the modes m2 in [lo, hi) of the row starting at stored index
 * row, which have no stored partner; with set (and no ue), w = a up. */
static void add_row(const selm_lattice *lat, double complex *w, size_t row, int len,
                    int lo, int hi, const double *a, const double *b, const double *up,
                    const double *ue, bool set) {
  for (int c = 0; c < 3; c++) {
    double *restrict wc = (double *)(w + c * lat->nspec + row); /* re, im pairs */
    const double *restrict ur = up + 2 * c * len, *restrict ui = ur + len;
    if (ue) {
      const double *restrict er = ue + 2 * c * len, *restrict ei = er + len;
      for (int m2 = lo; m2 < hi; m2++) {
        wc[2 * m2] += a[m2] * ur[m2] + b[m2] * er[m2];
        wc[2 * m2 + 1] += a[m2] * ui[m2] + b[m2] * ei[m2];
      }
    } else { /* set is the same for the whole loop (hoisted) */
      for (int m2 = lo; m2 < hi; m2++) {
        wc[2 * m2] = (set ? 0.0 : wc[2 * m2]) + a[m2] * ur[m2];
        wc[2 * m2 + 1] = (set ? 0.0 : wc[2 * m2 + 1]) + a[m2] * ui[m2];
      }
    }
  }
}

/* The noise of one slab m1; returns the variates drawn. Each stored entry is written
 * by exactly one mode (a partner by its representative), so slabs run in parallel.
 * Row by row: the amplitudes per mode (callbacks), the unit noises of the whole row,
 * then the modes without partners in one loop and the two plane modes (m2 = 0, N2/2)
 * with theirs. */
static long add_slab(const selm_thermal *th, const selm_fluid *f, double s,
                     uint32_t stream, uint64_t step, int substeps, const noise_spec *spec,
                     double complex *w, double complex *W, int m1) {
  const selm_lattice *lat = &f->lat;
  const int len = (int)lat->n2h, hi = lat->n[1] % 2 == 0 ? len - 1 : len;
  double g[4 * len], ge[4 * len], tmp[4 * len], xi[4 * len], up[6 * len], ue[6 * len],
      upW[6 * len], ueW[6 * len], amp[4][len];
  const bool split = stream == SELM_STREAM_NOISE && th->part.end[0] > 0;
  long drawn = 0;
  for (int m3 = 0; m3 < lat->n[2]; m3++) {
    selm_mode_row r;
    selm_mode_row_at(&f->sym, s, m1, m3, &r);
    const size_t row = r.row;
    if (spec->pair) {
      spec->pair(&r, len, spec->ctx, &amp[0][0]);
    } else {
      spec->amp(&r, len, spec->ctx, amp[0]);
      for (int m2 = 0; m2 < len; m2++) amp[1][m2] = 0;
    }
    if (r.zero) /* k = 0: held at zero (its amplitude may be 0/0) */
      for (int k = 0; k < 4; k++) amp[k][0] = 0;
    bool extra = false;
    if (spec->pair)
      for (int m2 = 0; m2 < len; m2++) extra |= amp[1][m2] != 0 || amp[3][m2] != 0;
    drawn +=
        split ? part_normals(th, step, substeps, &th->part, row, (size_t)len, g, tmp, xi)
              : row_normals(th, stream, step, substeps, row, (size_t)len, g, tmp);
    row_unit_noise(&f->sym, s, m1, m3, len, g, up);
    if (extra) {
      drawn += row_normals(th, SELM_STREAM_EXP, selm_rng_part_key(step, th->part.index),
                           1, row, (size_t)len, ge, tmp);
      row_unit_noise(&f->sym, s, m1, m3, len, ge, ue);
    }
    const double *e = extra ? ue : NULL;
    /* W's noise in its own projection, from the same normals */
    const double *pW = up, *eW = e;
    if (W && spec->s_W != s) {
      row_unit_noise(&f->sym, spec->s_W, m1, m3, len, g, upW);
      if (extra) row_unit_noise(&f->sym, spec->s_W, m1, m3, len, ge, ueW);
      pW = upW;
      eW = extra ? ueW : NULL;
    }
    add_row(lat, w, row, len, 1, hi, amp[0], amp[1], up, e, spec->set);
    if (W) add_row(lat, W, row, len, 1, hi, amp[2], amp[3], pW, eW, false);
    const int planes[2] = {0, len - 1}, nplanes = hi < len ? 2 : 1;
    for (int p = 0; p < nplanes; p++) {
      const int m2 = planes[p];
      selm_mode md;
      selm_mode_at(&f->sym, s, m1, m2, m3, &md);
      bool plane;
      const size_t pidx = partner_index(lat, &md, &plane);
      if (pidx < md.idx) continue;     /* written with its partner */
      double complex n[3] = {0, 0, 0}; /* k = 0 is held at zero */
      if (!md.zero) mode_noise(len, m2, amp[0][m2], amp[1][m2], up, e, n);
      if (!md.zero || spec->set) add_hermitian(lat, w, md.idx, pidx, plane, n, spec->set);
      if (W && !md.zero) {
        mode_noise(len, m2, amp[2][m2], amp[3][m2], pW, eW, n);
        add_hermitian(lat, W, md.idx, pidx, plane, n, false);
      }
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
  const noise_spec spec = {amp, NULL, ctx, false, s};
  add_field(th, f, s, stream, step, substeps, &spec, w, NULL);
}

void selm_thermal_set(selm_thermal *th, const selm_fluid *f, double s, uint32_t stream,
                      uint64_t step, int substeps, selm_thermal_amplitude amp, void *ctx,
                      double complex *w) {
  const noise_spec spec = {amp, NULL, ctx, true, s};
  add_field(th, f, s, stream, step, substeps, &spec, w, NULL);
}

void selm_thermal_add_pair(selm_thermal *th, const selm_fluid *f, double s, double s_W,
                           uint64_t step, int substeps, selm_thermal_pair_amplitudes amps,
                           void *ctx, double complex *w, double complex *W) {
  const noise_spec spec = {NULL, amps, ctx, false, s_W};
  add_field(th, f, s, SELM_STREAM_NOISE, step, substeps, &spec, w, W);
}

static long restore_slab(const selm_thermal *th, const selm_fluid *f, double s_new,
                         int delta, uint64_t key, double complex *w, int m1) {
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
    selm_rng_normals(th->seed, SELM_STREAM_REMAP, key, md.idx, 4, g);
    drawn += 4;
    const double complex z = (g[0] + I * g[1]) * M_SQRT1_2;
    double complex n[3];
    for (int c = 0; c < 3; c++) n[c] = sc * v[c] * z;
    add_hermitian(lat, w, md.idx, pidx, plane, n, false);
  }
  return drawn;
}

void selm_thermal_restore_remap(selm_thermal *th, const selm_fluid *f, double s_new,
                                int delta, uint64_t key, double complex *w) {
  long drawn = 0;
#pragma omp parallel for schedule(static) reduction(+ : drawn)
  for (int m1 = 0; m1 < f->lat.n[0]; m1++)
    drawn += restore_slab(th, f, s_new, delta, key, w, m1);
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

void selm_thermal_equilibrium_amplitude(const selm_mode_row *r, int len, void *ctx,
                                        double *a) {
  const double c = sqrt(((const selm_thermal *)ctx)->C0);
  for (int m2 = 0; m2 < len; m2++) a[m2] = c;
}
