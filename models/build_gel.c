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
 * the tree left near each other are then linked too: the sites with a free link are
 * visited in a random order from the seed, and each links, while it has a free link,
 * to one chosen uniformly among its partners: the sites with a free link on other
 * chains, not linked to it yet, at a minimum-image distance r with
 * |r - link.rest| <= tolerance link.sigma. A closure link is a Gaussian well alone
 * (an angle term would start far from theta0 and push hard); it starts off its rest
 * length. Links between sites the tree placed in different images of the box wrap
 * around it (selm_ix_mark_wrapping). A network whose loops wind through the box's
 * faces (selm_topology_compute says whether it does) is what a zero-frequency
 * modulus needs; at T = 0 it is still floppy (docs/structures.md#gel). */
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

/* The distinct cells next to cell c of n along one axis (n < 3 has fewer). */
static int neighbour_cells(int c, int n, int out[3]) {
  if (n < 3) {
    for (int k = 0; k < n; k++) out[k] = k;
    return n;
  }
  for (int k = 0; k < 3; k++) out[k] = (c + k - 1 + n) % n;
  return 3;
}

/* The closure's sites with a free link after the tree, sorted into cells of at least
 * the capture radius over the periodic box (strain 0), with their positions in cell
 * order, so that a site's neighbourhood is a few contiguous runs. */
typedef struct {
  int nc[3];
  int *start; /* cell c holds sorted sites start[c] .. start[c + 1] - 1 */
  int *site;  /* sorted: the site index */
  double *x;  /* sorted: 3 per site */
} site_cells;

static void site_cells_free(site_cells *c) {
  free(c->start);
  free(c->site);
  free(c->x);
}

static int cell_of(const site_cells *c, const selm_lattice *lat, const double *x) {
  int ci[3];
  for (int k = 0; k < 3; k++) {
    const double L = lat->len[k], u = (x[k] - L * floor(x[k] / L)) / L;
    const int i = (int)(u * c->nc[k]); /* u may round to 1, or to -0 */
    ci[k] = i < 0 ? 0 : i >= c->nc[k] ? c->nc[k] - 1 : i;
  }
  return (ci[0] * c->nc[1] + ci[1]) * c->nc[2] + ci[2];
}

static int site_cells_build(const selm_scene_structure *g, const selm_lattice *lat,
                            const selm_structures *s, const long *site_particle,
                            const int *links, int nsites, double rmax, site_cells *c) {
  /* cells of at least rmax, at most 256 along an axis (larger cells are as right) */
  for (int k = 0; k < 3; k++) {
    const double n = floor(lat->len[k] / rmax);
    c->nc[k] = n < 1 ? 1 : n > 256 ? 256 : (int)n;
  }
  const size_t ncell = (size_t)c->nc[0] * c->nc[1] * c->nc[2];
  int *cell = malloc(sizeof *cell * (size_t)nsites);
  c->start = calloc(ncell + 1, sizeof *c->start);
  c->site = malloc(sizeof *c->site * (size_t)nsites);
  c->x = malloc(sizeof *c->x * 3 * (size_t)nsites);
  if (!cell || !c->start || !c->site || !c->x) {
    free(cell);
    site_cells_free(c);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  for (int q = 0; q < nsites; q++) {
    cell[q] =
        links[q] < g->links_per_site ? cell_of(c, lat, s->x0 + 3 * site_particle[q]) : -1;
    if (cell[q] >= 0) c->start[cell[q] + 1]++;
  }
  for (size_t k = 0; k < ncell; k++) c->start[k + 1] += c->start[k];
  int *fill = malloc(sizeof *fill * ncell);
  if (!fill) {
    free(cell);
    site_cells_free(c);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  memcpy(fill, c->start, sizeof *fill * ncell);
  for (int q = 0; q < nsites; q++) {
    if (cell[q] < 0) continue;
    const int at = fill[cell[q]]++;
    c->site[at] = q;
    memcpy(c->x + 3 * at, s->x0 + 3 * site_particle[q], 3 * sizeof *c->x);
  }
  free(fill);
  free(cell);
  return SELM_OK;
}

/* The sites p may link to now: with a free link, on another chain, not linked to p,
 * at |r - rest| <= tol sigma in the minimum image. Counts them, and with pick >= 0
 * returns the pick-th (in cell order) instead. */
static int partners(const selm_scene_structure *g, const selm_lattice *lat,
                    const site_cells *c, const int *links, const int *partner, int p,
                    const double xp[3], long pick, long *count) {
  int a[3][3], na[3], home[3];
  int cp = cell_of(c, lat, xp);
  for (int k = 2; k >= 0; k--) {
    home[k] = cp % c->nc[k];
    cp /= c->nc[k];
  }
  for (int k = 0; k < 3; k++) na[k] = neighbour_cells(home[k], c->nc[k], a[k]);
  long n = 0;
  const int L = g->links_per_site;
  for (int i = 0; i < na[0]; i++)
    for (int j = 0; j < na[1]; j++)
      for (int k = 0; k < na[2]; k++) {
        const int cell = (a[0][i] * c->nc[1] + a[1][j]) * c->nc[2] + a[2][k];
        for (int at = c->start[cell]; at < c->start[cell + 1]; at++) {
          const int q = c->site[at];
          if (q / 2 == p / 2 || links[q] == L) continue;
          bool linked = false;
          for (int e = 0; e < links[p]; e++) linked |= partner[p * L + e] == q;
          if (linked) continue;
          double r[3];
          for (int d = 0; d < 3; d++) r[d] = c->x[3 * at + d] - xp[d];
          selm_lattice_min_image(lat, 0.0, r);
          const double len = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
          if (fabs(len - g->link_rest) > g->closure_tolerance * g->link_sigma) continue;
          if (n++ == pick) return q;
        }
      }
  *count = n;
  return -1;
}

/* Random keys, one per site, for the order the closure visits them in. */
typedef struct {
  double key;
  int site;
} visit;

static int by_key(const void *a, const void *b) {
  const visit *x = a, *y = b;
  if (x->key != y->key) return x->key < y->key ? -1 : 1;
  return x->site - y->site;
}

/* Link the free sites near each other (the closure: see the top of the file). */
static int close_network(const selm_scene *sc, const selm_scene_structure *g, int owner,
                         const selm_lattice *lat, selm_structures *s,
                         const long *site_particle, int *links, int *partner,
                         int nsites) {
  /* a wrapping link is taken by its minimum image until it breaks at rest + break
   * sigma: past half the box another image would take it (and it would never break) */
  const double rmax = g->link_rest + g->closure_tolerance * g->link_sigma;
  const double rbreak = g->link_rest + g->link_break * g->link_sigma;
  const double half = 0.5 * fmin(lat->len[0], fmin(lat->len[1], lat->len[2]));
  if (!(rbreak < half))
    return selm_scene_error(sc, g->key,
                            "closure: a link's break length link.rest + link.break "
                            "link.sigma = %g is not below half the box (%g): a link "
                            "around the box would be taken by another image",
                            rbreak, half);
  site_cells cells;
  SELM_TRY(site_cells_build(g, lat, s, site_particle, links, nsites, rmax, &cells));
  visit *order = malloc(sizeof *order * (size_t)nsites);
  if (!order) {
    site_cells_free(&cells);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  /* counter indices from chains on: the tree drew 1 .. chains - 1 */
  const uint64_t base = (uint64_t)g->chains, L = (uint64_t)g->links_per_site;
  for (int q = 0; q < nsites; q++) {
    double u[2];
    selm_rng_uniforms(g->seed, SELM_STREAM_BUILD, (uint64_t)owner, base + (uint64_t)q, 2,
                      u);
    order[q] = (visit){u[0], q};
  }
  qsort(order, (size_t)nsites, sizeof *order, by_key);
  selm_ix_list *well = &s->ix[SELM_IX_WELL];
  const size_t from = well->n;
  const double wpar[4] = {g->link_K, g->link_rest, g->link_sigma,
                          g->link_break * g->link_sigma};
  int rc = SELM_OK;
  for (int v = 0; v < nsites && !rc; v++) {
    const int p = order[v].site;
    const double *xp = s->x0 + 3 * site_particle[p];
    while (links[p] < g->links_per_site) {
      long n = 0;
      partners(g, lat, &cells, links, partner, p, xp, -1, &n);
      if (n == 0) break;
      double u[2];
      selm_rng_uniforms(g->seed, SELM_STREAM_BUILD, (uint64_t)owner,
                        base + (uint64_t)nsites + (uint64_t)p * L + (uint64_t)links[p], 2,
                        u);
      const long pick = (long)(u[0] * (double)n);
      const int q =
          partners(g, lat, &cells, links, partner, p, xp, pick < n ? pick : n - 1, &n);
      partner[p * g->links_per_site + links[p]++] = q;
      partner[q * g->links_per_site + links[q]++] = p;
      const int bond[2] = {(int)site_particle[p], (int)site_particle[q]};
      if (selm_ix_list_add(well, bond, wpar)) {
        rc = selm_fail(SELM_ENOMEM, "out of memory");
        break;
      }
    }
  }
  free(order);
  site_cells_free(&cells);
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
