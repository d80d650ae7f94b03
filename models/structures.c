#include "structures.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

void selm_structures_init(selm_structures *s) {
  memset(s, 0, sizeof *s);
  for (int k = 0; k < SELM_IX_KINDS; k++) selm_ix_list_init(&s->ix[k], (selm_ix_kind)k);
}

void selm_structures_free(selm_structures *s) {
  free(s->x0);
  free(s->fext);
  free(s->owner);
  for (int k = 0; k < SELM_IX_KINDS; k++) selm_ix_list_free(&s->ix[k]);
  selm_structures_init(s);
}

long selm_structures_add(selm_structures *s, const double x[3], int owner) {
  if (s->np == s->cap) {
    const size_t cap = s->cap ? 2 * s->cap : 64;
    double *x0 = realloc(s->x0, sizeof *x0 * 3 * cap);
    if (x0) s->x0 = x0;
    double *fe = realloc(s->fext, sizeof *fe * 3 * cap);
    if (fe) s->fext = fe;
    int *ow = realloc(s->owner, sizeof *ow * cap);
    if (ow) s->owner = ow;
    if (!x0 || !fe || !ow) return -1;
    s->cap = cap;
  }
  memcpy(s->x0 + 3 * s->np, x, 3 * sizeof *x);
  memset(s->fext + 3 * s->np, 0, 3 * sizeof *s->fext);
  s->owner[s->np] = owner;
  if (owner >= s->nstruct) s->nstruct = owner + 1;
  return (long)s->np++;
}

size_t selm_structures_interactions(const selm_structures *s) {
  size_t n = 0;
  for (int k = 0; k < SELM_IX_KINDS; k++)
    for (size_t i = 0; i < s->ix[k].n; i++) n += s->ix[k].alive[i];
  return n;
}

int selm_structures_forces(const selm_structures *s, const selm_lattice *lat,
                           double strain, const double *X, double *F,
                           double energy[SELM_IX_KINDS], double W[9],
                           selm_ix_violation *viol) {
  memcpy(F, s->fext, sizeof *F * 3 * s->np);
  memset(W, 0, 9 * sizeof *W);
  int rc = SELM_OK;
  for (int k = 0; k < SELM_IX_KINDS; k++) {
    energy[k] = 0.0;
    const int r = selm_ix_forces(&s->ix[k], lat, strain, X, F, &energy[k], W, viol);
    if (r) rc = r;
  }
  return rc;
}

double selm_structures_bond_reach(const selm_structures *s, const selm_lattice *lat,
                                  double strain, const double *X, double near,
                                  long *beyond, long *bonds) {
  /* not FENE: its r < r0 < L/2 (checked at build) cannot wrap */
  static const selm_ix_kind pairs[2] = {SELM_IX_HARMONIC, SELM_IX_WELL};
  double reach = 0;
  for (int k = 0; k < 2; k++) {
    const selm_ix_list *l = &s->ix[pairs[k]];
    for (size_t n = 0; n < l->n; n++) {
      if (!l->alive[n]) continue;
      double x[6], r = 0;
      selm_ix_members(l, n, lat, strain, X, x);
      for (int c = 0; c < 3; c++)
        r = fmax(r, fabs(x[3 + c] - x[c]) / (0.5 * lat->len[c]));
      reach = fmax(reach, r);
      *beyond += r > near;
      ++*bonds;
    }
  }
  return reach;
}

int selm_structures_stiffness(const selm_structures *s, const selm_lattice *lat,
                              double strain, const double *X, double *lambda) {
  *lambda = 0;
  const size_t m = 3 * s->np;
  if (m == 0 || selm_structures_interactions(s) == 0) return SELM_OK;
  double *v = malloc(sizeof *v * m), *Hv = malloc(sizeof *Hv * m);
  double *Xe = malloc(sizeof *Xe * m), *Fp = malloc(sizeof *Fp * m);
  double *Fm = malloc(sizeof *Fm * m);
  int rc = v && Hv && Xe && Fp && Fm ? SELM_OK : selm_fail(SELM_ENOMEM, "out of memory");
  /* a start with a component along every mode (no symmetry of the structures makes
   * these values orthogonal to one), not random so the warning is reproducible */
  for (size_t i = 0; i < m && !rc; i++) v[i] = sin(1.0 + 0.7548 * (double)i);
  /* a displacement far below the bonds' scales, far above rounding of |X| */
  const double eps = 1e-6 * lat->dx;
  double E[SELM_IX_KINDS], W[9], est = 0;
  selm_ix_violation viol = {0};
  /* 60 iterations: the estimate is a warning's, within a few % once the top two
   * eigenvalues differ by 10% (0.9^60 = 2e-3); it is a lower bound at any count */
  for (int it = 0; it < 60 && !rc; it++) {
    double norm = 0;
    for (size_t i = 0; i < m; i++) norm += v[i] * v[i];
    norm = sqrt(norm);
    if (!(norm > 0)) break;
    for (size_t i = 0; i < m; i++) v[i] /= norm;
    for (int sgn = -1; sgn <= 1 && !rc; sgn += 2) {
      for (size_t i = 0; i < m; i++) Xe[i] = X[i] + sgn * eps * v[i];
      rc = selm_structures_forces(s, lat, strain, Xe, sgn > 0 ? Fp : Fm, E, W, &viol);
    }
    if (rc) break;
    double rayleigh = 0; /* v . H v, H v = -(F(X + eps v) - F(X - eps v)) / (2 eps) */
    for (size_t i = 0; i < m; i++) {
      Hv[i] = -(Fp[i] - Fm[i]) / (2 * eps);
      rayleigh += v[i] * Hv[i];
    }
    est = fabs(rayleigh);
    memcpy(v, Hv, sizeof *v * m);
  }
  *lambda = est;
  free(v), free(Hv), free(Xe), free(Fp), free(Fm);
  return rc;
}

int selm_structures_check(const selm_structures *s, const selm_lattice *lat,
                          double strain, const double *X, selm_ix_violation *viol) {
  const selm_ix_list *l = &s->ix[SELM_IX_FENE];
  for (size_t n = 0; n < l->n; n++) {
    const int i = l->idx[2 * n], j = l->idx[2 * n + 1];
    double x[6], r[3];
    selm_ix_members(l, n, lat, strain, X, x);
    for (int c = 0; c < 3; c++) r[c] = x[3 + c] - x[c];
    const double rr = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    if (rr >= l->par[2 * n + 1]) {
      *viol = (selm_ix_violation){true, i, j, rr, l->par[2 * n + 1]};
      return SELM_ENUMERIC;
    }
  }
  return SELM_OK;
}

typedef struct {
  selm_structures *s;
  void (*on_break)(int, int, double, void *);
  void *ctx;
} break_ctx;

/* A broken bond takes its angle terms with it: those it is an arm of, joining the
 * vertex (the middle member) to an end. (Any two members was too wide: with 4-point
 * chains a gel's closure link can join the two ends of a tree link's angle term.) */
static void broke(int i, int j, double r, void *p) {
  break_ctx *b = p;
  selm_ix_list *a = &b->s->ix[SELM_IX_ANGLE];
  for (size_t n = 0; n < a->n; n++) {
    const int *m = a->idx + 3 * n;
    const int other = m[1] == i ? j : m[1] == j ? i : -1;
    if (other >= 0 && (m[0] == other || m[2] == other)) a->alive[n] = 0;
  }
  if (b->on_break) b->on_break(i, j, r, b->ctx);
}

int selm_structures_break(selm_structures *s, const selm_lattice *lat, double strain,
                          const double *X,
                          void (*on_break)(int i, int j, double r, void *ctx),
                          void *ctx) {
  break_ctx b = {s, on_break, ctx};
  return selm_ix_break(&s->ix[SELM_IX_WELL], lat, strain, X, broke, &b);
}
