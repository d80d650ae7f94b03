/* Networks: the bond-graph topology (models/topology.h) and the gel builder's closure
 * (models/build_gel.c).
 *
 * Topology on graphs with known answers: a ring inside the box (one loop, no
 * winding), tests/data/ring_wrap.yaml (one loop winding along x), a simple-cubic
 * network of 3^3 nodes bonded across the box's faces (55 loops, windings along all
 * three axes), three loops winding by (6, 1, 0), (7, 1, 0), (0, 0, 1) (rank 3), and
 * the paper's gel, a tree. The closure in a 180 nm box and in one two cells high:
 * every closure link within tolerance sigma of its rest length in the minimum image,
 * no site past links_per_site, no pair linked twice, a link wraps exactly where its
 * raw vector is not its minimum image, no linkable pair left (brute force),
 * reproducible from the seed; the network percolates (windings along x, y and z),
 * and without closure it is a tree. A broken well takes the angle terms it is an arm
 * of, not one whose ends it joins.
 *
 * A network that winds along z is what a zero-frequency x-z modulus needs, not a
 * proof of one: at T = 0 the closed gel here is floppy (strained affinely by 0.01
 * and minimized at that strain, its energy returned from 2.2e6 to within 5e-4 of the
 * unstrained minimum: chains are stiff rods joined by at most two links a site, and
 * closure links pivot freely), so its modulus, if any, is entropic
 * (docs/structures.md#gel). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "builders.h"
#include "error.h"
#include "testing.h"
#include "topology.h"

/* grid: the value of grid.N (an integer, or a list of three) */
static int parse(selm_scene *sc, const char *grid, const char *structures) {
  char text[4096];
  snprintf(text, sizeof text,
           "units: paper\ngrid: {N: %s, dx: 11.25}\n"
           "fluid: {viscosity: 6.0221e5, density: 6.0221e2}\n"
           "integrator: {method: imex, step: 1.0}\nrun: {steps: 1}\n"
           "structures:\n%s",
           grid, structures);
  return selm_scene_parse(SELM_SOURCE_DIR "/tests/data/network.yaml", text, strlen(text),
                          sc);
}

static int build(const char *grid, const char *structures, selm_scene *sc,
                 selm_lattice *lat, selm_structures *s) {
  REQUIRE_OK(parse(sc, grid, structures));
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

/* A 12^3 box of dx = 1 and no structures yet, for the structures built by hand. */
static int hand_built(selm_lattice *lat, selm_structures *s) {
  const int n[3] = {12, 12, 12};
  REQUIRE_OK(selm_lattice_init(lat, n, 1.0));
  selm_structures_init(s);
  return 0;
}

/* A ring of 6 inside the box and the simple-cubic network, built by hand. */
static int check_known_graphs(void) {
  selm_lattice lat;
  selm_structures s;
  REQUIRE_OK(hand_built(&lat, &s));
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

/* Three loops from one hub particle winding by (6, 1, 0), (7, 1, 0) and (0, 0, 1) box
 * lengths: rank 3 (a Gram-Schmidt cutoff of 1/6 read 2: the first two leave a
 * remainder of 1/sqrt(37)). Each loop walks from the hub to its image in steps below
 * half the box, and its last bond, back to the hub, wraps. */
static int check_large_windings(void) {
  selm_lattice lat;
  selm_structures s;
  REQUIRE_OK(hand_built(&lat, &s));
  const double par[2] = {1.0, 1.0}, hub[3] = {6, 6, 6};
  const int w[3][3] = {{6, 1, 0}, {7, 1, 0}, {0, 0, 1}};
  selm_structures_add(&s, hub, 0);
  enum { STEPS = 40 };
  for (int l = 0; l < 3; l++) {
    int prev = 0;
    for (int k = 1; k < STEPS; k++) {
      double x[3];
      for (int c = 0; c < 3; c++) x[c] = hub[c] + 12.0 * w[l][c] * k / STEPS;
      const int cur = (int)selm_structures_add(&s, x, 0), m[2] = {prev, cur};
      REQUIRE_OK(selm_ix_list_add(&s.ix[SELM_IX_HARMONIC], m, par));
      prev = cur;
    }
    const int m[2] = {prev, 0};
    REQUIRE_OK(selm_ix_list_add(&s.ix[SELM_IX_HARMONIC], m, par));
  }
  selm_ix_mark_wrapping(&s.ix[SELM_IX_HARMONIC], &lat, s.x0, 0);
  selm_topology t;
  REQUIRE_OK(selm_topology_compute(&s, &lat, 0, s.x0, &t));
  print_topology("loops winding (6, 1, 0), (7, 1, 0), (0, 0, 1)", &t);
  CHECK(t.pieces == 1 && t.cycle_rank == 3 && t.winding_rank == 3 && t.axes == 7,
        "large windings: %ld loops, winding rank %d, axes %d", t.cycle_rank,
        t.winding_rank, t.axes);
  selm_structures_free(&s);
  return 0;
}

/* A broken well takes the angle terms it is an arm of (vertex to an end), not one
 * whose two ends it joins: with 4-point chains a closure link can join the ends of a
 * tree link's angle term (a, i, j), and its break killed that term. */
static void count_break(int i, int j, double r, void *ctx) {
  (void)i, (void)j, (void)r;
  ++*(int *)ctx;
}

static int check_break_arms(void) {
  selm_lattice lat;
  selm_structures s;
  REQUIRE_OK(hand_built(&lat, &s));
  const double x[3][3] = {{4, 6, 6}, {5, 6, 6}, {5, 7, 6}}; /* a, i, j */
  for (int k = 0; k < 3; k++) selm_structures_add(&s, x[k], 0);
  const double well[4] = {1.0, 1.0, 0.1, 0.3}, angle[2] = {1.0, M_PI / 2};
  const int ij[2] = {1, 2}, aj[2] = {0, 2}, aij[3] = {0, 1, 2};
  REQUIRE_OK(selm_ix_list_add(&s.ix[SELM_IX_WELL], aj, well)); /* joins the ends */
  REQUIRE_OK(selm_ix_list_add(&s.ix[SELM_IX_WELL], ij, well)); /* an arm */
  REQUIRE_OK(selm_ix_list_add(&s.ix[SELM_IX_ANGLE], aij, angle));
  double X[9];
  memcpy(X, x, sizeof X);
  X[0] = 3.0; /* a moves away: a-j stretched to 2.24, past 1 + 0.3; i-j intact */
  int broken = 0;
  selm_structures_break(&s, &lat, 0.0, X, count_break, &broken);
  const int alive_after_ends = s.ix[SELM_IX_ANGLE].alive[0];
  X[7] = 8.5; /* j moves away: i-j stretched to 2.5 */
  selm_structures_break(&s, &lat, 0.0, X, count_break, &broken);
  printf("breaks: a well joining an angle's ends left it %s; its arm's break left it "
         "%s (%d breaks)\n",
         alive_after_ends ? "intact" : "broken",
         s.ix[SELM_IX_ANGLE].alive[0] ? "intact" : "broken", broken);
  CHECK(broken == 2 && alive_after_ends && !s.ix[SELM_IX_ANGLE].alive[0],
        "angle terms taken by the wrong breaks (%d breaks, alive %d then %d)", broken,
        alive_after_ends, s.ix[SELM_IX_ANGLE].alive[0]);
  selm_structures_free(&s);
  return 0;
}

static int check_file_ring(void) {
  selm_scene sc;
  selm_lattice lat;
  selm_structures s;
  if (build("72", "  - {type: file, path: ring_wrap.yaml}\n", &sc, &lat, &s)) return 1;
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

/* A gel of the paper's chains; its links of rest length `rest`, width `sigma`. */
typedef struct {
  const char *grid;
  int chains, seed, lps;
  bool closure;
  double rest, sigma;
} gel_case;

static int build_gel(const gel_case *g, selm_scene *sc, selm_lattice *lat,
                     selm_structures *s) {
  char text[1024];
  snprintf(text, sizeof text,
           "  - type: gel\n    chains: %d\n    seed: %d\n    links_per_site: %d\n%s"
           "    chain: {K: 2.9932e5, rest: 30, bend: 2.9932e8}\n"
           "    link: {K: 2.9932e5, rest: %g, sigma: %g}\n"
           "    angle: {K: 2.9932e8, theta0: 70}\n",
           g->chains, g->seed, g->lps, g->closure ? "    closure: {tolerance: 1}\n" : "",
           g->rest, g->sigma);
  return build(g->grid, text, sc, lat, s);
}

static double min_image_length(const selm_structures *s, const selm_lattice *lat, int a,
                               int b) {
  double r[3];
  for (int c = 0; c < 3; c++) r[c] = s->x0[3 * b + c] - s->x0[3 * a + c];
  selm_lattice_min_image(lat, 0.0, r);
  return sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
}

/* The closure's rules, link by link (the tree's chains - 1 links come first), and
 * that it is maximal: no two sites on other chains, both with a free link, not
 * linked, within tolerance of each other are left (by brute force over the pairs,
 * which a cell list that missed neighbours would fail). */
static int check_closure_rules(const selm_structures *s, const selm_lattice *lat,
                               const gel_case *g) {
  const selm_ix_list *w = &s->ix[SELM_IX_WELL];
  const int P = 5, chains = g->chains;
  int *count = calloc(s->np, sizeof *count);
  unsigned char *linked = calloc((size_t)4 * chains * chains, 1); /* site pairs */
  int off = 0, twice = 0, wrap_wrong = 0, over = 0, wrapping = 0, missed = 0;
  /* site q (0 .. 2 chains - 1) is particle (q / 2) P + (1 or P - 2) */
#define SITE_OF(i) (2 * ((i) / P) + ((i) % P == 1 ? 0 : 1))
  for (size_t n = 0; n < w->n; n++) {
    const int a = w->idx[2 * n], b = w->idx[2 * n + 1];
    count[a]++;
    count[b]++;
    const int sa = SITE_OF(a), sb = SITE_OF(b);
    twice += linked[(size_t)sa * 2 * chains + sb];
    linked[(size_t)sa * 2 * chains + sb] = linked[(size_t)sb * 2 * chains + sa] = 1;
    double raw[3], r[3];
    for (int c = 0; c < 3; c++) raw[c] = r[c] = s->x0[3 * b + c] - s->x0[3 * a + c];
    selm_lattice_min_image(lat, 0.0, r);
    const bool wraps = raw[0] != r[0] || raw[1] != r[1] || raw[2] != r[2];
    wrap_wrong += wraps != w->wraps[n];
    wrapping += w->wraps[n];
    if (n >= (size_t)chains - 1)
      off += fabs(min_image_length(s, lat, a, b) - g->rest) > g->sigma;
  }
  for (size_t i = 0; i < s->np; i++) over += count[i] > g->lps;
  for (int p = 0; p < 2 * chains; p++)
    for (int q = p + 1; q < 2 * chains; q++) {
      const int i = (p / 2) * P + (p % 2 ? P - 2 : 1),
                j = (q / 2) * P + (q % 2 ? P - 2 : 1);
      if (p / 2 == q / 2 || count[i] >= g->lps || count[j] >= g->lps ||
          linked[(size_t)p * 2 * chains + q])
        continue;
      missed += fabs(min_image_length(s, lat, i, j) - g->rest) <= g->sigma;
    }
#undef SITE_OF
  printf("closure in %s: %zu links (%zu of the closure), %d wrap around the box; off "
         "the tolerance %d, linked twice %d, sites past links_per_site %d, wraps flag "
         "wrong %d, pairs left unlinked %d\n",
         g->grid, w->n, w->n - (size_t)(chains - 1), wrapping, off, twice, over,
         wrap_wrong, missed);
  CHECK(w->n > (size_t)chains - 1 + 20 && wrapping > 0,
        "the closure added %zu links, %d wrapping", w->n - (size_t)(chains - 1),
        wrapping);
  CHECK(off == 0 && twice == 0 && over == 0 && wrap_wrong == 0 && missed == 0,
        "closure rules broken: %d %d %d %d %d", off, twice, over, wrap_wrong, missed);
  free(count);
  free(linked);
  return 0;
}

static int check_closure(void) {
  selm_scene sc, sc2;
  selm_lattice lat;
  selm_structures s, s2;
  const gel_case gel = {"16", 200, 5, 2, true, 30, 5};
  if (build_gel(&gel, &sc, &lat, &s) || build_gel(&gel, &sc2, &lat, &s2)) return 1;
  CHECK(s.np == s2.np && s.ix[SELM_IX_WELL].n == s2.ix[SELM_IX_WELL].n &&
            !memcmp(s.x0, s2.x0, sizeof *s.x0 * 3 * s.np) &&
            !memcmp(s.ix[SELM_IX_WELL].idx, s2.ix[SELM_IX_WELL].idx,
                    sizeof(int) * 2 * s.ix[SELM_IX_WELL].n),
        "the closed gel is not reproducible from its seed");
  if (check_closure_rules(&s, &lat, &gel)) return 1;
  selm_topology t;
  REQUIRE_OK(selm_topology_compute(&s, &lat, 0, s.x0, &t));
  print_topology("closed gel, 200 chains in 180 nm", &t);
  CHECK(t.pieces == 1 && t.winding_rank == 3 && t.axes == 7,
        "the closed gel does not percolate: %ld pieces, winding rank %d", t.pieces,
        t.winding_rank);
  /* without closure the same seed gives the paper's tree */
  selm_scene sc3;
  selm_structures s3;
  gel_case tree = gel;
  tree.closure = false;
  if (build_gel(&tree, &sc3, &lat, &s3)) return 1;
  REQUIRE_OK(selm_topology_compute(&s3, &lat, 0, s3.x0, &t));
  print_topology("the same gel without closure", &t);
  CHECK(t.cycle_rank == 0 && t.pieces == 1 && t.winding_rank == 0,
        "the tree has %ld loops", t.cycle_rank);
  /* short links in a box two cells high (45 nm over a capture radius of 16) */
  selm_scene sc4;
  selm_structures s4;
  const gel_case thin = {"[16, 4, 16]", 150, 3, 3, true, 14, 2};
  if (build_gel(&thin, &sc4, &lat, &s4) || check_closure_rules(&s4, &lat, &thin))
    return 1;
  selm_structures_free(&s);
  selm_structures_free(&s2);
  selm_structures_free(&s3);
  selm_structures_free(&s4);
  selm_scene_free(&sc);
  selm_scene_free(&sc2);
  selm_scene_free(&sc3);
  selm_scene_free(&sc4);
  return 0;
}

int main(void) {
  if (check_known_graphs() || check_large_windings() || check_break_arms() ||
      check_file_ring() || check_closure())
    return 1;
  TEST_END();
}
