#include "remap.h"

#include <string.h>

void selm_remap_spectrum(const selm_lattice *lat, double complex *spec, int ncomp,
                         int delta, double complex *work) {
  const int n1 = lat->n[0], n3 = lat->n[2];
  const size_t row = (size_t)lat->n2h, block = (size_t)n3 * row;
  for (int c = 0; c < ncomp; c++) {
    for (int m1 = 0; m1 < n1; m1++) {
      double complex *b = spec + (size_t)c * lat->nspec + (size_t)m1 * block;
      const int shift = selm_lattice_wrap(delta * m1, n3);
      if (shift == 0) continue;
      memcpy(work, b, block * sizeof *b);
      /* new row r = old row r + shift */
      for (int r = 0; r < n3; r++)
        memcpy(b + (size_t)r * row, work + (size_t)((r + shift) % n3) * row,
               row * sizeof *b);
    }
  }
}
