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
 * theta0: the network is connected and its initial forces vanish.
 *
 * That network is a tree: it has no closed loop, so it cannot hold a shear at zero
 * frequency (its G' falls to 0 as omega -> 0). With closure, the free binding sites
 * the tree left near each other are then linked too: every pair of free sites on
 * different chains, not yet linked, whose minimum-image distance r has
 * |r - link.rest| <= tolerance link.sigma, taken in a random order from the seed, is
 * linked while both sites have a free link. A closure link is a Gaussian well alone
 * (an angle term would start far from theta0 and push hard); it starts off its rest
 * length. Links between sites the tree placed in different images of the box wrap
 * around it (selm_ix_mark_wrapping), and a network that loops through the box's faces
 * is a periodic solid with a zero-frequency modulus (selm_structures_topology says
 * whether it does). */
#include <math.h>
#include <stdint.h>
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

/* A candidate closure link: sites p < q, taken in the order of key. */
typedef struct {
  int p, q;
  double key;
} candidate;

static int by_key(const void *a, const void *b) {
  const candidate *x = a, *y = b;
  if (x->key != y->key) return x->key < y->key ? -1 : 1;
  return x->p != y->p ? x->p - y->p : x->q - y->q;
}

/* The distinct cells next to cell c of n along one axis (n < 3 has fewer). */
static int neighbour_cells(int c, int n, int out[3]) {
  if (n < 3) {
    for (int k = 0; k < n; k++) out[k] = k;
    return n;
  }
  for (int k = 0; k < 3; k++) out[k] = (c + k - 1 + n) % n;
  return 3;
}

/* Sites with a free link, in cells of at least the capture radius over the periodic
 * box (strain 0), and the pairs of them at |r - rest| <= tol sigma. */
static int closure_candidates(const selm_scene_structure *g, const selm_lattice *lat,
                              const selm_structures *s, const long *site_particle,
                              const int *links, const int *partner, int nsites,
                              uint64_t owner, candidate **out, size_t *count) {
  const double rmax = g->link_rest + g->closure_tolerance * g->link_sigma;
  int nc[3], *cell = malloc(sizeof *cell * (size_t)nsites);
  for (int c = 0; c < 3; c++) {
    nc[c] = (int)floor(lat->len[c] / rmax);
    if (nc[c] < 1) nc[c] = 1;
  }
  const size_t ncell = (size_t)nc[0] * nc[1] * nc[2];
  int *head = malloc(sizeof *head * ncell), *next = malloc(sizeof *next * (size_t)nsites);
  candidate *cand = NULL;
  size_t n = 0, cap = 0;
  int rc = cell && head && next ? SELM_OK : selm_fail(SELM_ENOMEM, "out of memory");
  for (size_t k = 0; !rc && k < ncell; k++) head[k] = -1;
  for (int q = nsites - 1; !rc && q >= 0; q--) {
    if (links[q] == g->links_per_site) continue;
    int ci[3];
    for (int c = 0; c < 3; c++) {
      const double x = s->x0[3 * site_particle[q] + c], L = lat->len[c];
      ci[c] = (int)floor((x - L * floor(x / L)) / L * nc[c]) % nc[c];
    }
    cell[q] = (ci[0] * nc[1] + ci[1]) * nc[2] + ci[2];
    next[q] = head[cell[q]];
    head[cell[q]] = q;
  }
  for (int p = 0; !rc && p < nsites; p++) {
    if (links[p] == g->links_per_site) continue;
    const int c2 = cell[p] % nc[2], c1 = cell[p] / nc[2] % nc[1],
              c0 = cell[p] / nc[2] / nc[1];
    int a[3], b[3], d[3];
    const int na = neighbour_cells(c0, nc[0], a), nb = neighbour_cells(c1, nc[1], b),
              nd = neighbour_cells(c2, nc[2], d);
    for (int i = 0; i < na && !rc; i++)
      for (int j = 0; j < nb && !rc; j++)
        for (int k = 0; k < nd && !rc; k++)
          for (int q = head[(a[i] * nc[1] + b[j]) * nc[2] + d[k]]; q >= 0 && !rc;
               q = next[q]) {
            if (q <= p || q / 2 == p / 2) continue; /* once per pair; other chains */
            bool linked = false;
            for (int e = 0; e < links[p]; e++)
              linked |= partner[p * g->links_per_site + e] == q;
            if (linked) continue;
            double r[3];
            for (int c = 0; c < 3; c++)
              r[c] = s->x0[3 * site_particle[q] + c] - s->x0[3 * site_particle[p] + c];
            selm_lattice_min_image(lat, 0.0, r);
            const double len = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
            if (fabs(len - g->link_rest) > g->closure_tolerance * g->link_sigma) continue;
            if (n == cap) {
              cap = cap ? 2 * cap : 256;
              candidate *grown = realloc(cand, sizeof *cand * cap);
              if (!grown) {
                rc = selm_fail(SELM_ENOMEM, "out of memory");
                break;
              }
              cand = grown;
            }
            double u[2];
            /* indices from chains on: the tree drew 1 .. chains - 1 */
            selm_rng_uniforms(g->seed, SELM_STREAM_BUILD, owner, (uint64_t)g->chains + n,
                              2, u);
            cand[n++] = (candidate){p, q, u[0]};
          }
  }
  free(cell);
  free(head);
  free(next);
  if (rc) {
    free(cand);
    return rc;
  }
  qsort(cand, n, sizeof *cand, by_key);
  *out = cand;
  *count = n;
  return SELM_OK;
}

/* Link the free sites near each other (the closure: see the top of the file). */
static int close_network(const selm_scene *sc, const selm_scene_structure *g, int owner,
                         const selm_lattice *lat, selm_structures *s,
                         const long *site_particle, int *links, int *partner,
                         int nsites) {
  const double rmax = g->link_rest + g->closure_tolerance * g->link_sigma;
  const double half = 0.5 * fmin(lat->len[0], fmin(lat->len[1], lat->len[2]));
  if (!(rmax < half))
    return selm_scene_error(sc, g->key,
                            "closure: link.rest + tolerance link.sigma = %g is not below "
                            "half the box (%g)",
                            rmax, half);
  candidate *cand;
  size_t n;
  SELM_TRY(closure_candidates(g, lat, s, site_particle, links, partner, nsites,
                              (uint64_t)owner, &cand, &n));
  selm_ix_list *well = &s->ix[SELM_IX_WELL];
  const size_t from = well->n;
  int rc = SELM_OK;
  const double wpar[4] = {g->link_K, g->link_rest, g->link_sigma,
                          g->link_break * g->link_sigma};
  for (size_t k = 0; k < n && !rc; k++) {
    const int p = cand[k].p, q = cand[k].q;
    if (links[p] == g->links_per_site || links[q] == g->links_per_site) continue;
    partner[p * g->links_per_site + links[p]++] = q;
    partner[q * g->links_per_site + links[q]++] = p;
    const int bond[2] = {(int)site_particle[p], (int)site_particle[q]};
    if (selm_ix_list_add(well, bond, wpar)) rc = selm_fail(SELM_ENOMEM, "out of memory");
  }
  free(cand);
  /* a link to a site the tree put in another image of the box wraps around it */
  if (!rc) selm_ix_mark_wrapping(well, lat, s->x0, from);
  return rc;
}

int selm_build_gel(const selm_scene *sc, const selm_scene_structure *g, int owner,
                   const selm_lattice *lat, selm_structures *s) {
  const int P = g->points, sites[2] = {1, P - 2}, mid = (P - 1) / 2;
  long *chain0 = malloc(sizeof *chain0 * (size_t)g->chains);
  const int nsites = 2 * g->chains, L = g->links_per_site;
  int *links = calloc((size_t)nsites, sizeof *links);          /* per chain site */
  int *partner = malloc(sizeof *partner * (size_t)nsites * L); /* the sites linked */
  long *site_particle = malloc(sizeof *site_particle * (size_t)nsites);
  free_sites fs = {calloc((size_t)nsites + 1, sizeof *fs.t), nsites};
  if (!chain0 || !links || !partner || !site_particle || !fs.t) {
    free(chain0);
    free(links);
    free(partner);
    free(site_particle);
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
    for (int e = 0; e < 2; e++) {
      partner[used[e] * L + links[used[e]]] = used[1 - e];
      if (++links[used[e]] == L) sites_add(&fs, used[e], -1);
    }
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
  if (!rc && g->closure) {
    for (int q = 0; q < nsites; q++) site_particle[q] = chain0[q / 2] + sites[q % 2];
    rc = close_network(sc, g, owner, lat, s, site_particle, links, partner, nsites);
  }
  free(chain0);
  free(links);
  free(partner);
  free(site_particle);
  free(fs.t);
  return rc;
}
