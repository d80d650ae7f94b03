#include "lattice.h"

#include <math.h>

#include "error.h"

int selm_lattice_init(selm_lattice *lat, const int n[3], double dx) {
  for (int j = 0; j < 3; j++)
    if (n[j] < 2)
      return selm_fail(SELM_EINVAL, "lattice: N%d = %d must be >= 2", j + 1, n[j]);
  if (!(dx > 0) || !isfinite(dx))
    return selm_fail(SELM_EINVAL, "lattice: dx = %g must be positive and finite", dx);
  for (int j = 0; j < 3; j++) {
    lat->n[j] = n[j];
    lat->len[j] = n[j] * dx;
  }
  lat->dx = dx;
  lat->n2h = n[1] / 2 + 1;
  lat->nreal = (size_t)n[0] * (size_t)n[1] * (size_t)n[2];
  lat->nspec = (size_t)n[0] * (size_t)n[2] * (size_t)lat->n2h;
  return SELM_OK;
}

/* One loop for both directions: to_xyz copies internal -> natural, else back. */
static void transpose(const selm_lattice *lat, const double *src, double *dst, int ncomp,
                      int to_xyz) {
  const int n1 = lat->n[0], n2 = lat->n[1], n3 = lat->n[2];
  for (int c = 0; c < ncomp; c++) {
    const size_t off = (size_t)c * lat->nreal;
    for (int i1 = 0; i1 < n1; i1++)
      for (int i2 = 0; i2 < n2; i2++)
        for (int i3 = 0; i3 < n3; i3++) {
          const size_t in = off + selm_lattice_real_index(lat, i1, i2, i3);
          const size_t nat = off + ((size_t)i1 * n2 + (size_t)i2) * n3 + (size_t)i3;
          if (to_xyz)
            dst[nat] = src[in];
          else
            dst[in] = src[nat];
        }
  }
}

void selm_lattice_to_xyz(const selm_lattice *lat, const double *internal, double *xyz,
                         int ncomp) {
  transpose(lat, internal, xyz, ncomp, 1);
}

void selm_lattice_from_xyz(const selm_lattice *lat, const double *xyz, double *internal,
                           int ncomp) {
  transpose(lat, xyz, internal, ncomp, 0);
}
