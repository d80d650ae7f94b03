/* The cut-plane stress estimator (paper (5.1)-(5.6), DESIGN.md §8):
 *  - it equals the virial -sum_j x_j (x) f_j / V (image-consistent x) for pair
 *    interactions, three-body interactions and a mixture of all kinds, at random
 *    strains, with structures that straddle the periodic and Lees-Edwards boundaries
 *    (the test checks that some of them do, so the image sum is exercised);
 *  - it does not change when a structure moves rigidly across any boundary, or when
 *    it is given with one of its particles in a periodic or Lees-Edwards image (it
 *    then wraps: selm_ix_mark_wrapping);
 *  - one stretched Hookean bond along z gives tau_zz = K r^2 / V > 0 (tension
 *    positive) and nothing else, also stretched over 7 box lengths (the images
 *    summed) and 20 (the closed form models/stress.c takes past 8).
 * Tolerance: 1e-12 of the largest component (roundoff). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "stress.h"
#include "testing.h"

static double urand(void) {
  return (double)rand() / RAND_MAX;
}

static double max_abs(const double *a, int n) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
  return m;
}

/* A random compact cluster of np particles around c (within 1.5 of it). */
static void cluster(selm_structures *st, int np, const double c[3]) {
  for (int i = 0; i < np; i++) {
    const double x[3] = {c[0] + 3 * (urand() - 0.5), c[1] + 3 * (urand() - 0.5),
                         c[2] + 3 * (urand() - 0.5)};
    selm_structures_add(st, x, 0);
  }
}

/* Interactions of the kinds in mask (bit k: kind k) among np particles. */
static void connect(selm_structures *st, int np, unsigned mask) {
  const double par[SELM_IX_KINDS][4] = {
      {2.0, 0.8}, {1.5, 6.0}, {0.7}, {1.2, 0.9, 0.5, 50.0}, {0.9, 1.2}};
  for (int k = 0; k < SELM_IX_KINDS; k++) {
    if (!(mask & 1u << k)) continue;
    for (int q = 0; q < 2 * np; q++) {
      int m[3] = {rand() % np, rand() % np, rand() % np};
      if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;
      selm_ix_list_add(&st->ix[k], m, par[k]);
    }
  }
}

/* Largest |cut-plane - virial| relative to the stress; *straddles counts the
 * interactions whose members' coordinates leave [0, L) along some axis. */
static double against_virial(const selm_structures *st, const selm_lattice *lat, double s,
                             const double *X, long *straddles) {
  double tau[9], W[9] = {0}, E[SELM_IX_KINDS] = {0};
  double *F = calloc(3 * st->np, sizeof *F);
  selm_structures_forces(st, lat, s, X, F, E, W, NULL);
  free(F);
  selm_stress_cutplane(st, lat, s, X, tau);
  const double V = lat->len[0] * lat->len[1] * lat->len[2];
  double d[9];
  for (int i = 0; i < 9; i++) d[i] = tau[i] + W[i] / V;
  for (int k = 0; k < SELM_IX_KINDS; k++)
    for (size_t q = 0; q < st->ix[k].n; q++) {
      double x[9];
      selm_ix_members(&st->ix[k], q, lat, s, X, x);
      bool out = false;
      for (int j = 0; j < selm_ix_arity((selm_ix_kind)k); j++)
        for (int c = 0; c < 3; c++)
          out |= x[3 * j + c] < 0 || x[3 * j + c] >= lat->len[c];
      *straddles += out;
    }
  return max_abs(d, 9) / max_abs(tau, 9);
}

static void check_case(const char *name, unsigned mask, const selm_lattice *lat) {
  double worst = 0, moved = 0;
  long straddles = 0;
  for (int trial = 0; trial < 40; trial++) {
    selm_structures st;
    selm_structures_init(&st);
    const int np = 6;
    /* centres near the faces, edges and corners of the cell as well as inside */
    const double c[3] = {(trial % 3) * 0.5 * lat->len[0], urand() * lat->len[1],
                         (trial % 2) * lat->len[2] + (urand() - 0.5)};
    cluster(&st, np, c);
    connect(&st, np, mask);
    const double s = urand() - 0.5;
    double *X = st.x0, *Y = malloc(sizeof *Y * 3 * np), tau[9], tau2[9];
    worst = fmax(worst, against_virial(&st, lat, s, X, &straddles));
    selm_stress_cutplane(&st, lat, s, X, tau);
    /* a rigid move across the boundaries, and particles into other images */
    const double shift[3] = {lat->len[0] * (urand() - 0.5), lat->len[1] * (urand() - 0.5),
                             lat->len[2] * (urand() - 0.5)};
    for (int i = 0; i < np; i++)
      for (int k = 0; k < 3; k++) Y[3 * i + k] = X[3 * i + k] + shift[k];
    selm_stress_cutplane(&st, lat, s, Y, tau2);
    for (int i = 0; i < 9; i++)
      moved = fmax(moved, fabs(tau2[i] - tau[i]) / max_abs(tau, 9));
    memcpy(Y, X, sizeof *Y * 3 * np);
    const int p = trial % np, k3 = 1 + trial % 2;
    Y[3 * p + 0] += k3 * s * lat->len[2] - lat->len[0];
    Y[3 * p + 1] += lat->len[1];
    Y[3 * p + 2] += k3 * lat->len[2];
    for (int k = 0; k < SELM_IX_KINDS; k++) selm_ix_mark_wrapping(&st.ix[k], lat, Y, 0);
    selm_stress_cutplane(&st, lat, s, Y, tau2);
    for (int i = 0; i < 9; i++)
      moved = fmax(moved, fabs(tau2[i] - tau[i]) / max_abs(tau, 9));
    free(Y);
    selm_structures_free(&st);
  }
  printf("%-8s cut-plane against virial %.1e, moved/imaged %.1e (%ld interactions "
         "straddling a boundary)\n",
         name, worst, moved, straddles);
  CHECK(worst < 1e-12, "%s: the cut-plane estimator differs from the virial (%.3g)", name,
        worst);
  CHECK(moved < 1e-12, "%s: the stress changes when the structure moves (%.3g)", name,
        moved);
  CHECK(straddles > 20, "%s: too few interactions straddle a boundary (%ld)", name,
        straddles);
}

int main(void) {
  srand(11);
  selm_lattice lat;
  const int n[3] = {8, 6, 8};
  REQUIRE_OK(selm_lattice_init(&lat, n, 1.0));
  const unsigned pair = 1u << SELM_IX_HARMONIC | 1u << SELM_IX_FENE | 1u << SELM_IX_WELL;
  const unsigned triple = 1u << SELM_IX_BENDING | 1u << SELM_IX_ANGLE;
  check_case("pair", pair, &lat);
  check_case("triple", triple, &lat);
  check_case("mixed", pair | triple, &lat);

  /* one Hookean bond along z across the top boundary: tension positive; also
   * stretched over 7 box lengths (the images summed) and 20 (the closed form) */
  const double lengths[3] = {2.0, 56.0, 160.0};
  for (int c = 0; c < 3; c++) {
    selm_structures st;
    selm_structures_init(&st);
    const double r = lengths[c], K = 2.0;
    const double a[3] = {3.0, 2.0, 7.5}, b[3] = {3.0, 2.0, 7.5 + r};
    selm_structures_add(&st, a, 0);
    selm_structures_add(&st, b, 0);
    const int m[2] = {0, 1};
    const double par[2] = {K, 0.0};
    selm_ix_list_add(&st.ix[SELM_IX_HARMONIC], m, par);
    double tau[9];
    REQUIRE_OK(selm_stress_cutplane(&st, &lat, 0.3, st.x0, tau));
    const double V = 8 * 6 * 8, want = K * r * r / V;
    double other = 0;
    for (int i = 0; i < 8; i++) other = fmax(other, fabs(tau[i]));
    printf("one Hookean bond along z, r = %g: tau_zz = %.15g (K r^2/V = %.15g), "
           "others %.1e\n",
           r, tau[8], want, other);
    CHECK(fabs(tau[8] - want) < 1e-14 * want, "r = %g: tau_zz = %.17g, expected %.17g", r,
          tau[8], want);
    CHECK(other < 1e-15 * want, "r = %g: a bond along z gives other components (%.3g)", r,
          other);
    selm_structures_free(&st);
  }
  TEST_END();
}
