/* The periodic lattice of the sheared frame and its storage layouts (DESIGN.md §3).
 *
 * Nodes sit at q = (i1, i2, i3) * dx, i_j = 0..N_j-1. Integer z-planes are what make
 * the remap an exact permutation (DESIGN §3), so nodes are not cell-centred.
 *
 * Real-space fields are stored [i1][i3][i2] (y fastest) and their r2c spectra
 * [m1][m3][m2] with m2 = 0..N2/2: the halved dimension is y, which neither the
 * shear nor the remap touches, so a remap is a permutation inside the stored half.
 * A field with several components stores them one after another (component-major). */
#ifndef SELM_LATTICE_H
#define SELM_LATTICE_H

#include <stddef.h>

typedef struct {
  int n[3];      /* N1, N2, N3 (x, y, z) */
  double dx;     /* lattice spacing */
  double len[3]; /* L_j = N_j dx */
  int n2h;       /* N2/2 + 1 */
  size_t nreal;  /* N1 N2 N3 */
  size_t nspec;  /* N1 N3 (N2/2+1): stored modes per component */
} selm_lattice;

/* Fill lat; fails (SELM_EINVAL) unless every N_j >= 2 and dx > 0 is finite. */
int selm_lattice_init(selm_lattice *lat, const int n[3], double dx);

static inline size_t selm_lattice_real_index(const selm_lattice *lat, int i1, int i2,
                                             int i3) {
  return ((size_t)i1 * (size_t)lat->n[2] + (size_t)i3) * (size_t)lat->n[1] + (size_t)i2;
}

static inline size_t selm_lattice_spec_index(const selm_lattice *lat, int m1, int m2,
                                             int m3) {
  return ((size_t)m1 * (size_t)lat->n[2] + (size_t)m3) * (size_t)lat->n2h + (size_t)m2;
}

/* Storage index m in [0, n) to the signed wave index in (-n/2, n/2]. */
static inline int selm_lattice_signed(int m, int n) {
  return 2 * m > n ? m - n : m;
}

/* Signed wave index to storage index in [0, n). */
static inline int selm_lattice_wrap(int m, int n) {
  int r = m % n;
  return r < 0 ? r + n : r;
}

/* The sheared minimum image of a displacement r in the Lees-Edwards cell at branch
 * strain s (DESIGN.md §4): crossing z = L shifts x by s L3 (mod L1, with N1 = N3),
 * then x and y are periodic. Every structure's bonds use it, so forces do not depend
 * on where the structure sits or which image its particles are in. */
static inline void selm_lattice_min_image(const selm_lattice *lat, double s,
                                          double r[3]) {
  const double n3 = __builtin_round(r[2] / lat->len[2]);
  r[2] -= n3 * lat->len[2];
  r[0] -= n3 * s * lat->len[2];
  r[0] -= lat->len[0] * __builtin_round(r[0] / lat->len[0]);
  r[1] -= lat->len[1] * __builtin_round(r[1] / lat->len[1]);
}

/* Copy ncomp real fields between the internal layout [c][i1][i3][i2] and the
 * natural layout [c][i1][i2][i3] (x, y, z; z fastest) used in output files. */
void selm_lattice_to_xyz(const selm_lattice *lat, const double *internal, double *xyz,
                         int ncomp);
void selm_lattice_from_xyz(const selm_lattice *lat, const double *xyz, double *internal,
                           int ncomp);

#endif
