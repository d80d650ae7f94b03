/* Networks: the bond-graph topology (models/topology.h) and the gel builder's closure
 * (models/build_gel.c).
 *
 * Topology on graphs with known answers: a ring inside the box (one loop, no
 * winding), tests/data/ring_wrap.yaml (one loop winding along x), a simple-cubic
 * network of 3^3 nodes bonded across the box's faces (55 loops, windings along all
 * three axes), and the paper's gel, a tree. The closure in a 180 nm box: every
 * closure link within tolerance sigma of its rest length in the minimum image, no
 * site past links_per_site, no pair linked twice, a link wraps exactly where its raw
 * vector is not its minimum image, reproducible from the seed; the network
 * percolates (windings along x, y and z), and without closure it is a tree.
 *
 * A network that winds along z is what a zero-frequency x-z modulus needs, not a
 * proof of one: at T = 0 the closed gel here is floppy (minimized at fixed strain
 * 0.01 its energy returned to within 0.05 of the unstrained minimum from the affine
 * 1.7e6: chains are stiff rods joined by at most two links a site, and closure links
 * pivot freely), so its modulus, if any, is entropic. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builders.h"
#include "error.h"
#include "testing.h"
#include "topology.h"

static int parse(selm_scene *sc, int n, const char *structures) {
  char text[4096];
  snprintf(text, sizeof text,
           "units: paper\ngrid: {N: %d, dx: 11.25}\n"
           "fluid: {viscosity: 6.0221e5, density: 6.0221e2}\n"
           "integrator: {method: imex, step: 1.0}\nrun: {steps: 1}\n"
           "structures:\n%s",
           n, structures);
  return selm_scene_parse(SELM_SOURCE_DIR "/tests/data/network.yaml", text, strlen(text),
                          sc);
}

static int build(int n, const char *structures, selm_scene *sc, selm_lattice *lat,
                 selm_structures *s) {
  REQUIRE_OK(parse(sc, n, structures));
  REQUIRE_OK(selm_lattice_init(lat, sc->n, sc->dx));
  selm_structures_init(s);
  REQUIRE_OK(selm_build_structures(sc, lat, 0.0, s));
  return 0;
}

static void print_topology(const char *what, const selm_topology *t) {
  char line[512];
  selm_topology_describe(t, line, sizeof line);
  printf("%s: %s\n", what, line);
}

/* A ring of 6 inside the box and the simple-cubic network, built by hand. */
static int check_known_graphs(void) {
  selm_lattice lat;
  const int n[3] = {12, 12, 12};
  REQUIRE_OK(selm_lattice_init(&lat, n, 1.0));
  selm_structures s;
  selm_structures_init(&s);
  const double par[2] = {1.0, 1.0};
  for (int k = 0; k < 6; k++) {
    const double x[3] = {6 + 2 * cos(k * M_PI / 3), 6 + 2 * sin(k * M_PI / 3), 6};
    selm_structures_add(&s, x, 0);
  }
  for (int k = 0; k < 6; k++) {
    const int m[2] = {k, (k + 1) % 6};
    REQUIRE_OK(selm_ix_list_add(&s.ix[SELM_IX_HARMONIC], m, par));
  }
  /* the cube: nodes 4 apart on 3^3 sites, bonds to the +x, +y, +z neighbours */
  const int c0 = (int)s.np;
  for (int i = 0; i < 27; i++) {
    const double x[3] = {1 + 4 * (i % 3), 1 + 4 * (i / 3 % 3), 1 + 4 * (i / 9)};
    selm_structures_add(&s, x, 1);
  }
  for (int i = 0; i < 27; i++)
    for (int c = 0; c < 3; c++) {
      int q[3] = {i % 3, i / 3 % 3, i / 9};
      q[c] = (q[c] + 1) % 3;
      const int m[2] = {c0 + i, c0 + q[0] + 3 * q[1] + 9 * q[2]};
      REQUIRE_OK(selm_ix_list_add(&s.ix[SELM_IX_HARMONIC], m, par));
    }
  selm_ix_mark_wrapping(&s.ix[SELM_IX_HARMONIC], &lat, s.x0, 0);
  selm_topology ring, cube;
  REQUIRE_OK(selm_topology_compute(&s, &lat, 0, s.x0, &ring));
  REQUIRE_OK(selm_topology_compute(&s, &lat, 1, s.x0, &cube));
  print_topology("ring inside the box", &ring);
  print_topology("simple-cubic network", &cube);
  CHECK(ring.particles == 6 && ring.bonds == 6 && ring.pieces == 1 &&
            ring.cycle_rank == 1 && ring.winding_rank == 0 && ring.axes == 0,
        "ring: %ld loops, winding rank %d", ring.cycle_rank, ring.winding_rank);
  CHECK(cube.particles == 27 && cube.bonds == 81 && cube.pieces == 1 &&
            cube.cycle_rank == 55 && cube.winding_rank == 3 && cube.axes == 7,
        "cube: %ld loops, winding rank %d, axes %d", cube.cycle_rank, cube.winding_rank,
        cube.axes);
  selm_structures_free(&s);
  return 0;
}

static int check_file_ring(void) {
  selm_scene sc;
  selm_lattice lat;
  selm_structures s;
  if (build(72, "  - {type: file, path: ring_wrap.yaml}\n", &sc, &lat, &s)) return 1;
  selm_topology t;
  REQUIRE_OK(selm_topology_compute(&s, &lat, 0, s.x0, &t));
  print_topology("ring_wrap.yaml", &t);
  CHECK(t.cycle_rank == 1 && t.winding_rank == 1 && t.axes == 1,
        "ring_wrap: %ld loops, winding rank %d, axes %d", t.cycle_rank, t.winding_rank,
        t.axes);
  selm_structures_free(&s);
  selm_scene_free(&sc);
  return 0;
}

static const char gel_text[] = "  - type: gel\n    chains: %d\n    seed: %d\n"
                               "    links_per_site: %d\n%s"
                               "    chain: {K: 2.9932e5, rest: 30, bend: 2.9932e8}\n"
                               "    link: {K: 2.9932e5, rest: 30, sigma: 5}\n"
                               "    angle: {K: 2.9932e8, theta0: 70}\n";

static int build_gel(int n, int chains, int seed, int lps, bool closure, selm_scene *sc,
                     selm_lattice *lat, selm_structures *s) {
  char text[1024];
  snprintf(text, sizeof text, gel_text, chains, seed, lps,
           closure ? "    closure: {tolerance: 1}\n" : "");
  return build(n, text, sc, lat, s);
}

/* The closure's rules, link by link; the tree's chains - 1 links come first. */
static int check_closure_rules(const selm_structures *s, const selm_lattice *lat,
                               int chains, int lps) {
  const selm_ix_list *w = &s->ix[SELM_IX_WELL];
  int *count = calloc(s->np, sizeof *count);
  int off = 0, twice = 0, wrap_wrong = 0, over = 0, wrapping = 0;
  for (size_t n = 0; n < w->n; n++) {
    const int a = w->idx[2 * n], b = w->idx[2 * n + 1];
    count[a]++;
    count[b]++;
    double raw[3], r[3];
    for (int c = 0; c < 3; c++) raw[c] = r[c] = s->x0[3 * b + c] - s->x0[3 * a + c];
    selm_lattice_min_image(lat, 0.0, r);
    const bool wraps = raw[0] != r[0] || raw[1] != r[1] || raw[2] != r[2];
    wrap_wrong += wraps != w->wraps[n];
    wrapping += w->wraps[n];
    if (n >= (size_t)chains - 1)
      off += fabs(sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - 30) > 5;
    for (size_t m = 0; m < n; m++) {
      const int c = w->idx[2 * m], d = w->idx[2 * m + 1];
      twice += (a == c && b == d) || (a == d && b == c);
    }
  }
  for (size_t i = 0; i < s->np; i++) over += count[i] > lps;
  printf("closure: %zu links (%zu of the closure), %d wrap around the box; off the "
         "tolerance %d, linked twice %d, sites past links_per_site %d, wraps flag "
         "wrong %d\n",
         w->n, w->n - (size_t)(chains - 1), wrapping, off, twice, over, wrap_wrong);
  CHECK(w->n > (size_t)chains - 1 + 50 && wrapping > 0,
        "the closure added %zu links, %d wrapping", w->n - (size_t)(chains - 1),
        wrapping);
  CHECK(off == 0 && twice == 0 && over == 0 && wrap_wrong == 0,
        "closure rules broken: %d %d %d %d", off, twice, over, wrap_wrong);
  free(count);
  return 0;
}

static int check_closure(void) {
  selm_scene sc, sc2;
  selm_lattice lat;
  selm_structures s, s2;
  enum { N = 16, CHAINS = 200, LPS = 2 };
  if (build_gel(N, CHAINS, 5, LPS, true, &sc, &lat, &s) ||
      build_gel(N, CHAINS, 5, LPS, true, &sc2, &lat, &s2))
    return 1;
  CHECK(s.np == s2.np && s.ix[SELM_IX_WELL].n == s2.ix[SELM_IX_WELL].n &&
            !memcmp(s.x0, s2.x0, sizeof *s.x0 * 3 * s.np) &&
            !memcmp(s.ix[SELM_IX_WELL].idx, s2.ix[SELM_IX_WELL].idx,
                    sizeof(int) * 2 * s.ix[SELM_IX_WELL].n),
        "the closed gel is not reproducible from its seed");
  if (check_closure_rules(&s, &lat, CHAINS, LPS)) return 1;
  selm_topology t;
  REQUIRE_OK(selm_topology_compute(&s, &lat, 0, s.x0, &t));
  print_topology("closed gel, 200 chains in 180 nm", &t);
  CHECK(t.pieces == 1 && t.winding_rank == 3 && t.axes == 7,
        "the closed gel does not percolate: %ld pieces, winding rank %d", t.pieces,
        t.winding_rank);
  /* without closure the same seed gives the paper's tree */
  selm_scene sc3;
  selm_structures s3;
  if (build_gel(N, CHAINS, 5, LPS, false, &sc3, &lat, &s3)) return 1;
  REQUIRE_OK(selm_topology_compute(&s3, &lat, 0, s3.x0, &t));
  print_topology("the same gel without closure", &t);
  CHECK(t.cycle_rank == 0 && t.pieces == 1 && t.winding_rank == 0,
        "the tree has %ld loops", t.cycle_rank);
  selm_structures_free(&s);
  selm_structures_free(&s2);
  selm_structures_free(&s3);
  selm_scene_free(&sc);
  selm_scene_free(&sc2);
  selm_scene_free(&sc3);
  return 0;
}

int main(void) {
  if (check_known_graphs() || check_file_ring() || check_closure()) return 1;
  TEST_END();
}
