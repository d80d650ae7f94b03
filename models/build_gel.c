/* The gel network (paper §6.3): chains of P points (default 5) with binding sites at
 * the 2nd and 4th points, bound into one connected network at rest.
 *
 * Within a chain: harmonic bonds (chain.K, chain.rest) and tangent bending
 * (chain.bend) on consecutive triples. Between chains: a Gaussian-well bond
 * (link.K, link.rest, link.sigma; breaks past link.break sigma) between two binding
 * sites i and j, with two angle terms (angle.K, theta0): (a, i, j) and (b, j, i),
 * where a and b are the chain neighbours of i and j towards their chains' middles.
 *
 * Construction, reproducible from the seed: chain 0 is straight through the centre
 * in a random direction. Each further chain binds to a binding site chosen uniformly
 * among the sites already in the network that have a free link (links_per_site):
 * the link leaves the site at theta0 from the site's inward chain direction, at a
 * random azimuth, with the rest length; the new chain's inward direction leaves its
 * own site at theta0 from the link, at a random azimuth, and the chain is straight.
 * So every bond is at its rest length, every chain straight and every angle at
 * theta0: the network is connected and its initial forces vanish. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builders.h"
#include "error.h"
#include "rng.h"

static void normalize(double v[3]) {
  const double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int c = 0; c < 3; c++) v[c] /= n;
}

/* A unit vector at angle theta from unit t, at azimuth phi about it. */
static void cone(const double t[3], double theta, double phi, double out[3]) {
  double a[3] = {1, 0, 0};
  if (fabs(t[0]) > 0.9) a[0] = 0, a[1] = 1;
  double e1[3] = {t[1] * a[2] - t[2] * a[1], t[2] * a[0] - t[0] * a[2],
                  t[0] * a[1] - t[1] * a[0]};
  normalize(e1);
  const double e2[3] = {t[1] * e1[2] - t[2] * e1[1], t[2] * e1[0] - t[0] * e1[2],
                        t[0] * e1[1] - t[1] * e1[0]};
  for (int c = 0; c < 3; c++)
    out[c] = cos(theta) * t[c] + sin(theta) * (cos(phi) * e1[c] + sin(phi) * e2[c]);
}

/* The binding sites with a free link, as a Fenwick tree of 0/1 counts over the site
 * indices, so that choosing the i-th free site in index order takes O(log n): the
 * network of 10^6 chains is built in seconds, the same as by counting. */
typedef struct {
  int *t, n;
} free_sites;

static void sites_add(free_sites *f, int q, int d) {
  for (int i = q + 1; i <= f->n; i += i & -i) f->t[i] += d;
}

static int sites_count(const free_sites *f) {
  int c = 0;
  for (int i = f->n; i > 0; i -= i & -i) c += f->t[i];
  return c;
}

/* The index of the free site with i free sites before it. */
static int sites_find(const free_sites *f, int i) {
  int q = 0, step = 1;
  while (2 * step <= f->n) step *= 2;
  for (; step; step /= 2)
    if (q + step <= f->n && f->t[q + step] <= i) {
      q += step;
      i -= f->t[q];
    }
  return q;
}

/* +1 if a chain's middle lies at higher indices than its point `site` (of P), else -1:
 * where the site's inward neighbour is. (P - 1)/2 in integers would put site 1 of
 * P = 4 at the middle and its neighbour at the chain's end. */
static int inward(int P, int site) {
  return 2 * site < P - 1 ? 1 : -1;
}

/* Add a straight chain whose point `site` sits at x with its inward neighbour (towards
 * the middle) in direction dir; returns the first particle's index or -1. */
static long add_chain(const selm_scene_structure *g, int owner, selm_structures *s,
                      const double x[3], int site, const double dir[3]) {
  const int P = g->points;
  const double sign = inward(P, site); /* index increases along +dir towards the middle */
  const long first = (long)s->np;
  for (int p = 0; p < P; p++) {
    double q[3];
    for (int c = 0; c < 3; c++) q[c] = x[c] + sign * (p - site) * g->chain_rest * dir[c];
    if (selm_structures_add(s, q, owner) < 0) return -1;
  }
  for (int p = 0; p + 1 < P; p++) {
    const int m[2] = {(int)(first + p), (int)(first + p + 1)};
    const double par[2] = {g->chain_K, g->chain_rest};
    if (selm_ix_list_add(&s->ix[SELM_IX_HARMONIC], m, par)) return -1;
  }
  for (int p = 0; p + 2 < P; p++) {
    const int m[3] = {(int)(first + p), (int)(first + p + 1), (int)(first + p + 2)};
    const double par[1] = {g->chain_bend};
    if (selm_ix_list_add(&s->ix[SELM_IX_BENDING], m, par)) return -1;
  }
  return first;
}

int selm_build_gel(const selm_scene *sc, const selm_scene_structure *g, int owner,
                   const selm_lattice *lat, selm_structures *s) {
  const int P = g->points, sites[2] = {1, P - 2}, mid = (P - 1) / 2;
  long *chain0 = malloc(sizeof *chain0 * (size_t)g->chains);
  int *links = calloc(2 * (size_t)g->chains, sizeof *links); /* per chain site */
  free_sites fs = {calloc(2 * (size_t)g->chains + 1, sizeof *fs.t), 2 * g->chains};
  if (!chain0 || !links || !fs.t) {
    free(chain0);
    free(links);
    free(fs.t);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  double centre[3], u[4], n[4];
  for (int c = 0; c < 3; c++)
    centre[c] = g->has_center ? g->center[c] : 0.5 * lat->len[c];
  selm_rng_normals(g->seed, SELM_STREAM_BUILD, (uint64_t)owner, 0, 4, n);
  double dir[3] = {n[0], n[1], n[2]};
  normalize(dir);
  /* chain 0: its middle point at the centre */
  double x0[3];
  for (int c = 0; c < 3; c++)
    x0[c] = centre[c] - (mid - sites[0]) * g->chain_rest * dir[c];
  int rc = (chain0[0] = add_chain(g, owner, s, x0, sites[0], dir)) < 0
               ? selm_fail(SELM_ENOMEM, "out of memory")
               : SELM_OK;
  sites_add(&fs, 0, 1);
  sites_add(&fs, 1, 1);
  for (int k = 1; k < g->chains && !rc; k++) {
    selm_rng_uniforms(g->seed, SELM_STREAM_BUILD, (uint64_t)owner, (uint64_t)k, 4, u);
    /* a free site among chains 0..k-1, uniformly */
    const int nfree = sites_count(&fs);
    if (nfree == 0) {
      rc = selm_scene_error(
          sc, g->key, "no free binding site left for chain %d; raise links_per_site", k);
      break;
    }
    const int q = sites_find(&fs, (int)(u[0] * nfree));
    const int host = q / 2, hsite = sites[q % 2];
    const long hi = chain0[host] + hsite;
    const long ha = chain0[host] + hsite + inward(P, hsite); /* inward neighbour */
    double tin[3], link[3], back[3], ndir[3], xj[3];
    for (int c = 0; c < 3; c++) tin[c] = s->x0[3 * ha + c] - s->x0[3 * hi + c];
    normalize(tin);
    cone(tin, g->angle_theta0, 2 * M_PI * u[1], link);
    for (int c = 0; c < 3; c++) {
      xj[c] = s->x0[3 * hi + c] + g->link_rest * link[c];
      back[c] = -link[c];
    }
    cone(back, g->angle_theta0, 2 * M_PI * u[2], ndir);
    const int nsite = u[3] < 0.5 ? 0 : 1;
    if ((chain0[k] = add_chain(g, owner, s, xj, sites[nsite], ndir)) < 0) {
      rc = selm_fail(SELM_ENOMEM, "out of memory");
      break;
    }
    const long j = chain0[k] + sites[nsite];
    const long b = j + inward(P, sites[nsite]);
    const int used[2] = {q, 2 * k + nsite};
    sites_add(&fs, 2 * k, 1);
    sites_add(&fs, 2 * k + 1, 1);
    for (int e = 0; e < 2; e++)
      if (++links[used[e]] == g->links_per_site) sites_add(&fs, used[e], -1);
    const int bond[2] = {(int)hi, (int)j};
    const double wpar[4] = {g->link_K, g->link_rest, g->link_sigma,
                            g->link_break * g->link_sigma};
    const int a1[3] = {(int)ha, (int)hi, (int)j}, a2[3] = {(int)b, (int)j, (int)hi};
    const double apar[2] = {g->angle_K, g->angle_theta0};
    if (selm_ix_list_add(&s->ix[SELM_IX_WELL], bond, wpar) ||
        selm_ix_list_add(&s->ix[SELM_IX_ANGLE], a1, apar) ||
        selm_ix_list_add(&s->ix[SELM_IX_ANGLE], a2, apar))
      rc = selm_fail(SELM_ENOMEM, "out of memory");
  }
  free(chain0);
  free(links);
  free(fs.t);
  return rc;
}
