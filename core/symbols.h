/* Fourier symbols of the sheared second-order operators (DESIGN.md §3).
 *
 * With k_j = 2 pi m_j / L_j, c_j = (2 - 2 cos k_j dx)/dx^2 and s_j = sin(k_j dx)/dx:
 *   sheared Laplacian  l(k, s) = -c1 (1 + s^2) - c2 - c3 + 2 s s1 s3   (4.5, 4.8, 4.9)
 *   divergence         i d,  d = (s1, s2, s3 - s s1)                      (4.6)
 * The minus sign in d comes from d/dx3 = d/dq3 - s d/dq1 for x = q1 + s q3 (DESIGN §2;
 * the paper's (4.4) prints the opposite sign). The projection (4.11) per mode is
 * P = I - d d^T/|d|^2 where |d| > 0, P = I where d = 0 (checkerboard modes of even N),
 * and the k = 0 mode is held at zero (zero total momentum).
 *
 * selm_mode_iter walks every stored mode of a half spectrum and hands out its symbols
 * at one strain. The operators applied at every step walk rows instead
 * (SELM_FOR_ROWS): along a row only m2 varies, so their inner loops vectorize. */
#ifndef SELM_SYMBOLS_H
#define SELM_SYMBOLS_H

#include <stdbool.h>
#include <stddef.h>

#include "lattice.h"

typedef struct {
  const selm_lattice *lat;
  double *c[3]; /* c_j per storage index m_j */
  double *s[3]; /* s_j per storage index m_j */
} selm_symbols;

int selm_symbols_init(selm_symbols *sym, const selm_lattice *lat);
void selm_symbols_free(selm_symbols *sym);

/* One stored mode and its symbols at the iterator's strain. */
typedef struct {
  size_t idx;  /* index into a component of the half spectrum */
  int m[3];    /* storage indices (m2 < N2/2 + 1) */
  double lap;  /* l(k, s) <= 0 */
  double d[3]; /* divergence symbol */
  double dd;   /* |d|^2 */
  bool zero;   /* k = 0: held at zero */
} selm_mode;

typedef struct {
  const selm_symbols *sym;
  double strain;
  int m1, m3, m2;
  int m1_end; /* iterate slabs m1 < m1_end */
} selm_mode_iter;

static inline void selm_mode_iter_init(selm_mode_iter *it, const selm_symbols *sym,
                                       double strain) {
  it->sym = sym;
  it->strain = strain;
  it->m1 = it->m3 = it->m2 = 0;
  it->m1_end = sym->lat->n[0];
}

/* An iterator over the one slab m1 (all m3, m2). */
static inline selm_mode_iter selm_mode_iter_slab(const selm_symbols *sym, double strain,
                                                 int m1) {
  selm_mode_iter it = {sym, strain, m1, 0, 0, m1 + 1};
  return it;
}

/* The sheared Laplacian symbol l(k, s) of the mode with storage indices m. */
static inline double selm_symbol_laplacian(const selm_symbols *sym, const int m[3],
                                           double s) {
  const double c1 = sym->c[0][m[0]], c2 = sym->c[1][m[1]], c3 = sym->c[2][m[2]];
  return -c1 * (1.0 + s * s) - c2 - c3 + 2.0 * s * sym->s[0][m[0]] * sym->s[2][m[2]];
}

static inline void selm_mode_at(const selm_symbols *sym, double s, int m1, int m2, int m3,
                                selm_mode *md) {
  const double s1 = sym->s[0][m1], s2 = sym->s[1][m2], s3 = sym->s[2][m3];
  md->m[0] = m1;
  md->m[1] = m2;
  md->m[2] = m3;
  md->idx = selm_lattice_spec_index(sym->lat, m1, m2, m3);
  md->lap = selm_symbol_laplacian(sym, md->m, s);
  md->d[0] = s1;
  md->d[1] = s2;
  md->d[2] = s3 - s * s1;
  md->dd = md->d[0] * md->d[0] + md->d[1] * md->d[1] + md->d[2] * md->d[2];
  md->zero = (m1 == 0 && m2 == 0 && m3 == 0);
}

/* Advance to the next mode; returns false after the last one. */
static inline bool selm_mode_iter_next(selm_mode_iter *it, selm_mode *md) {
  const selm_lattice *lat = it->sym->lat;
  if (it->m1 >= it->m1_end) return false;
  selm_mode_at(it->sym, it->strain, it->m1, it->m2, it->m3, md);
  if (++it->m2 == lat->n2h) {
    it->m2 = 0;
    if (++it->m3 == lat->n[2]) {
      it->m3 = 0;
      ++it->m1;
    }
  }
  return true;
}

/* for (each mode md of the half spectrum at strain s) body;
 * the slabs m1 = const are shared out among OpenMP threads, so the body may write only
 * data that belongs to its own mode (per-mode operations are then deterministic
 * whatever the thread count). Reductions use selm_mode_iter sequentially instead. */
// clang-format off
#define SELM_FOR_MODES(sym, s, md)                                                  \
  _Pragma("omp parallel for schedule(static)")                                      \
  for (int selm_slab_ = 0; selm_slab_ < (sym)->lat->n[0]; selm_slab_++)             \
    for (selm_mode_iter selm_it_ = selm_mode_iter_slab((sym), (s), selm_slab_),     \
                        *selm_once_ = &selm_it_; selm_once_; selm_once_ = NULL)     \
      for (selm_mode md; selm_mode_iter_next(&selm_it_, &md);)
// clang-format on

/* One row of the half spectrum: m1 and m3 fixed, m2 = 0 .. N2/2 at the contiguous
 * stored indices row + m2. Along it only c2 and s2 vary, so with the row's constants
 *   l(m2) = a1 - c2[m2] - c3 + a3   (the operations of selm_symbol_laplacian),
 *   d(m2) = (d0, s2[m2], d2),       zero: the row holds k = 0 (at m2 = 0). */
typedef struct {
  size_t row;
  int m1, m3;
  double a1, c3, a3, d0, d2;
  bool zero;
} selm_mode_row;

static inline void selm_mode_row_at(const selm_symbols *sym, double s, int m1, int m3,
                                    selm_mode_row *r) {
  const double s1 = sym->s[0][m1], s3 = sym->s[2][m3];
  r->row = selm_lattice_spec_index(sym->lat, m1, 0, m3);
  r->m1 = m1;
  r->m3 = m3;
  r->a1 = -sym->c[0][m1] * (1.0 + s * s);
  r->c3 = sym->c[2][m3];
  r->a3 = 2.0 * s * s1 * s3;
  r->d0 = s1;
  r->d2 = s3 - s * s1;
  r->zero = m1 == 0 && m3 == 0;
}

static inline double selm_mode_row_lap(const selm_mode_row *r, const selm_symbols *sym,
                                       int m2) {
  return r->a1 - sym->c[1][m2] - r->c3 + r->a3;
}

/* for (each row r of the half spectrum at strain s) body; rows are shared out among
 * OpenMP threads, so the body may write only data of its own row's modes. */
// clang-format off
#define SELM_FOR_ROWS(sym, s, r)                                                    \
  _Pragma("omp parallel for collapse(2) schedule(static)")                          \
  for (int selm_m1_ = 0; selm_m1_ < (sym)->lat->n[0]; selm_m1_++)                   \
    for (int selm_m3_ = 0; selm_m3_ < (sym)->lat->n[2]; selm_m3_++)                 \
      for (selm_mode_row r, *selm_once_ = &r;                                       \
           selm_once_ && (selm_mode_row_at((sym), (s), selm_m1_, selm_m3_, &r), 1); \
           selm_once_ = NULL)
// clang-format on

/* For a row kernel bound by arithmetic, not memory (divisions and square roots per
 * mode): compiled also for AVX-512F and AVX2, the processor's widest clone chosen at
 * load time. None of the clones contracts a * b + c into an FMA (ISO C mode; avx2 and
 * avx512f do not enable FMA), so all give the same bits. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SELM_ROW_KERNEL __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SELM_ROW_KERNEL
#endif

/* The stored multiplicity of a mode in a real field's half spectrum: 1 on the
 * self-conjugate planes m2 = 0 and m2 = N2/2 (even N2), else 2 (the mode and its
 * conjugate partner). Parseval sums over the half spectrum weight by it. */
static inline double selm_mode_weight(const selm_lattice *lat, int m2) {
  return (m2 == 0 || 2 * m2 == lat->n[1]) ? 1.0 : 2.0;
}

#endif
