#include "stress.h"

#include <math.h>
#include <string.h>

#include "error.h"

/* sum over the images m of one interaction of sum_{j<n} f_j (x*_top - x*_j) along d */
static void cut_planes(int n, const double *x, const double *f, int d, double L,
                       double tau[9]) {
  int order[3] = {0, 1, 2};
  for (int a = 1; a < n; a++) /* sort the members along d (n <= 3) */
    for (int b = a; b > 0 && x[3 * order[b] + d] < x[3 * order[b - 1] + d]; b--) {
      const int t = order[b];
      order[b] = order[b - 1];
      order[b - 1] = t;
    }
  const double lo = x[3 * order[0] + d], hi = x[3 * order[n - 1] + d];
  /* The images tile the line, so the sum is f_j (x*_top - x*_j) exactly: the virial
   * (test_stress checks the two agree). The images are summed as the paper does
   * while they are few; an interaction spanning many box lengths (only a blown-up
   * state's, which the run's last row records; 1e9 of them cost 19 s a bond) takes
   * the closed form. */
  if (hi - lo > 8 * L) {
    for (int j = 0; j + 1 < n; j++)
      for (int l = 0; l < 3; l++)
        tau[3 * d + l] += f[3 * order[j] + l] * (hi - x[3 * order[j] + d]);
    return;
  }
  /* the images x + m L with [lo, hi] + m L meeting (0, L) */
  for (long m = (long)floor(-hi / L); m <= (long)ceil(-lo / L) + 1; m++) {
    double z[3];
    for (int j = 0; j < n; j++) z[j] = fmin(fmax(x[3 * order[j] + d] + m * L, 0.0), L);
    for (int j = 0; j + 1 < n; j++)
      for (int l = 0; l < 3; l++)
        tau[3 * d + l] += f[3 * order[j] + l] * (z[n - 1] - z[j]);
  }
}

int selm_stress_cutplane(const selm_structures *st, const selm_lattice *lat, double s,
                         const double *X, double tau[9]) {
  memset(tau, 0, sizeof *tau * 9);
  for (int k = 0; k < SELM_IX_KINDS; k++) {
    const selm_ix_list *l = &st->ix[k];
    const int n = selm_ix_arity(l->kind), np = selm_ix_nparams(l->kind);
    for (size_t q = 0; q < l->n; q++) {
      if (!l->alive[q]) continue;
      double x[9], f[9], e;
      selm_ix_members(l, q, lat, s, X, x);
      if (!selm_ix_eval(l->kind, l->par + q * (size_t)np, x, f, &e))
        return selm_fail(SELM_ENUMERIC, "a %s interaction cannot be evaluated",
                         selm_ix_name(l->kind));
      for (int d = 0; d < 3; d++) cut_planes(n, x, f, d, lat->len[d], tau);
    }
  }
  const double V = lat->len[0] * lat->len[1] * lat->len[2];
  for (int i = 0; i < 9; i++) tau[i] /= V;
  return SELM_OK;
}

void selm_stress_orientation(const selm_structures *st, const double *X,
                             const unsigned char *is_dimers, double M[9], long *count) {
  memset(M, 0, sizeof *M * 9);
  long n = 0;
  for (size_t i = 0; i + 1 < st->np; i++) {
    /* pairs in order within each structure: i is always a pair's first particle */
    if (!is_dimers[st->owner[i]] || st->owner[i + 1] != st->owner[i]) continue;
    double z[3]; /* a dimer is built contiguous: its bond is its own, as in its force */
    for (int c = 0; c < 3; c++) z[c] = X[3 * (i + 1) + c] - X[3 * i + c];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) M[3 * a + b] += z[a] * z[b];
    n++;
    i++; /* the pair's second particle */
  }
  if (n > 0)
    for (int a = 0; a < 9; a++) M[a] /= n;
  *count = n;
}
