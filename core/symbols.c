#include "symbols.h"

#include <math.h>
#include <stdlib.h>

#include "error.h"

int selm_symbols_init(selm_symbols *sym, const selm_lattice *lat) {
  sym->lat = lat;
  for (int j = 0; j < 3; j++) sym->c[j] = sym->s[j] = NULL;
  for (int j = 0; j < 3; j++) {
    const int n = lat->n[j];
    sym->c[j] = malloc(sizeof(double) * (size_t)n);
    sym->s[j] = malloc(sizeof(double) * (size_t)n);
    if (!sym->c[j] || !sym->s[j]) {
      selm_symbols_free(sym);
      return selm_fail(SELM_ENOMEM, "symbols: out of memory");
    }
    const double h = lat->dx;
    for (int m = 0; m < n; m++) {
      /* theta = k dx = 2 pi m / N; the signed index gives exact zeros of sin at
       * m = N/2 only through sin(pi), so use the signed form for symmetry. */
      const double theta = 2.0 * M_PI * selm_lattice_signed(m, n) / n;
      sym->c[j][m] = (2.0 - 2.0 * cos(theta)) / (h * h);
      sym->s[j][m] = (2 * m == n) ? 0.0 : sin(theta) / h;
    }
  }
  return SELM_OK;
}

void selm_symbols_free(selm_symbols *sym) {
  for (int j = 0; j < 3; j++) {
    free(sym->c[j]);
    free(sym->s[j]);
    sym->c[j] = sym->s[j] = NULL;
  }
}
