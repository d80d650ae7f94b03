#include "topology.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

typedef struct {
  long i, j;   /* local particle indices */
  double d[3]; /* the bond's displacement from i to j, as the forces take it */
} edge;

/* The rank of the integer vectors w[0..n) (3 each), exactly: 1 if one is nonzero, 2 if
 * two have a nonzero cross product, 3 if three have a nonzero determinant. Windings
 * are small integers, so these products are exact in double; a Gram-Schmidt remainder
 * with a cutoff is not (windings (6, 1, 0) and (7, 1, 0) leave 1/sqrt(37)). The
 * independent vectors found so far are kept in basis (at most 3). */
static void add_winding(const double w[3], double basis[3][3], int *rank) {
  if (w[0] == 0 && w[1] == 0 && w[2] == 0) return;
  if (*rank == 3) return;
  bool independent;
  if (*rank == 0) {
    independent = true;
  } else {
    const double *a = basis[0];
    const double c[3] = {a[1] * w[2] - a[2] * w[1], a[2] * w[0] - a[0] * w[2],
                         a[0] * w[1] - a[1] * w[0]};
    if (*rank == 1) {
      independent = c[0] != 0 || c[1] != 0 || c[2] != 0;
    } else { /* rank 2: w off the plane of basis[0], basis[1] */
      const double *b = basis[1];
      independent = b[0] * c[0] + b[1] * c[1] + b[2] * c[2] != 0;
    }
  }
  if (!independent) return;
  for (int k = 0; k < 3; k++) basis[*rank][k] = w[k];
  (*rank)++;
}

int selm_topology_compute(const selm_structures *s, const selm_lattice *lat, int owner,
                          const double *X, selm_topology *t) {
  const size_t np = s->np;
  long *local = malloc(sizeof *local * (np ? np : 1));
  if (!local) return selm_fail(SELM_ENOMEM, "out of memory");
  long nv = 0;
  for (size_t i = 0; i < np; i++)
    local[i] = owner < 0 || s->owner[i] == owner ? nv++ : -1;
  static const selm_ix_kind bonds[3] = {SELM_IX_HARMONIC, SELM_IX_FENE, SELM_IX_WELL};
  size_t ne_max = 0;
  for (int k = 0; k < 3; k++) ne_max += s->ix[bonds[k]].n;
  edge *e = malloc(sizeof *e * (ne_max ? ne_max : 1));
  long *start = calloc((size_t)nv + 1, sizeof *start);
  long *adj = malloc(sizeof *adj * 2 * (ne_max ? ne_max : 1));
  long *queue = malloc(sizeof *queue * (nv ? nv : 1));
  double *Y = malloc(sizeof *Y * 3 * (nv ? nv : 1));
  unsigned char *seen = calloc((size_t)nv + 1, 1), *tree = calloc(ne_max + 1, 1);
  int rc = SELM_OK;
  if (!e || !start || !adj || !queue || !Y || !seen || !tree) {
    rc = selm_fail(SELM_ENOMEM, "out of memory");
    goto done;
  }
  long ne = 0;
  for (int k = 0; k < 3; k++) {
    const selm_ix_list *l = &s->ix[bonds[k]];
    for (size_t n = 0; n < l->n; n++) {
      const int a = l->idx[2 * n], b = l->idx[2 * n + 1];
      if (local[a] < 0 || local[b] < 0) continue; /* broken or not: as built */
      double x[6];
      selm_ix_members(l, n, lat, 0.0, X, x);
      e[ne] = (edge){local[a], local[b], {x[3] - x[0], x[4] - x[1], x[5] - x[2]}};
      start[e[ne].i + 1]++;
      start[e[ne].j + 1]++;
      ne++;
    }
  }
  for (long v = 0; v < nv; v++) start[v + 1] += start[v];
  {
    long *fill = queue; /* as the next free slot per vertex, before the walk */
    for (long v = 0; v < nv; v++) fill[v] = start[v];
    for (long k = 0; k < ne; k++) {
      adj[fill[e[k].i]++] = k;
      adj[fill[e[k].j]++] = k;
    }
  }
  /* breadth-first spanning forest: Y follows the bonds' displacements from each
   * piece's first particle, and the bonds that close a loop give its winding */
  t->pieces = 0;
  for (long r = 0; r < nv; r++) {
    if (seen[r]) continue;
    t->pieces++;
    seen[r] = 1;
    for (int c = 0; c < 3; c++) Y[3 * r + c] = 0;
    long head = 0, tail = 0;
    queue[tail++] = r;
    while (head < tail) {
      const long v = queue[head++];
      for (long a = start[v]; a < start[v + 1]; a++) {
        const edge *b = &e[adj[a]];
        const long u = b->i == v ? b->j : b->i;
        const double sign = b->i == v ? 1.0 : -1.0;
        if (seen[u]) continue;
        seen[u] = 1;
        tree[adj[a]] = 1;
        for (int c = 0; c < 3; c++) Y[3 * u + c] = Y[3 * v + c] + sign * b->d[c];
        queue[tail++] = u;
      }
    }
  }
  double basis[3][3];
  t->winding_rank = 0;
  t->axes = 0;
  for (long k = 0; k < ne; k++) {
    if (tree[k]) continue;
    double w[3];
    for (int c = 0; c < 3; c++) {
      w[c] = round((Y[3 * e[k].i + c] + e[k].d[c] - Y[3 * e[k].j + c]) / lat->len[c]);
      if (w[c] != 0) t->axes |= 1 << c;
    }
    add_winding(w, basis, &t->winding_rank);
  }
  t->particles = nv;
  t->bonds = ne;
  t->cycle_rank = ne - nv + t->pieces;
done:
  free(local);
  free(e);
  free(start);
  free(adj);
  free(queue);
  free(Y);
  free(seen);
  free(tree);
  return rc;
}

void selm_topology_describe(const selm_topology *t, char *buf, size_t size) {
  char axes[16] = "";
  for (int c = 0; c < 3; c++)
    if (t->axes & 1 << c) {
      const size_t k = strlen(axes);
      snprintf(axes + k, sizeof axes - k, "%s%c", k ? ", " : "", "xyz"[c]);
    }
  const char *meaning =
      t->cycle_rank == 0 ? "a tree: no loops, no zero-frequency shear modulus"
      : t->axes == 0     ? "its loops close inside the box: no zero-frequency modulus"
      : !(t->axes & 4)   ? "no loop winds along z: no zero-frequency x-z modulus"
      : t->winding_rank < 3
          ? "percolates along z, as a zero-frequency x-z modulus needs"
          : "percolates along all three axes, as a zero-frequency modulus needs";
  snprintf(buf, size,
           "%ld particles, %ld bonds in %ld piece%s; %ld independent loop%s%s%s; %s",
           t->particles, t->bonds, t->pieces, t->pieces == 1 ? "" : "s", t->cycle_rank,
           t->cycle_rank == 1 ? "" : "s", t->axes ? ", winding along " : "", axes,
           meaning);
}
