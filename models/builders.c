/* Builders of free particles, dimers and structures read from a file. */
#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "builders.h"
#include "error.h"
#include "files.h"
#include "rng.h"
#include "yamldoc.h"

int selm_build_structures(const selm_scene *sc, const selm_lattice *lat, double kT,
                          selm_structures *s) {
  for (int i = 0; i < sc->nstructures; i++) {
    const selm_scene_structure *x = &sc->structures[i];
    int rc = SELM_OK;
    switch (x->type) {
    case SELM_STRUCT_PARTICLES:
      rc = selm_build_particles(sc, x, i, s);
      break;
    case SELM_STRUCT_DIMERS:
      rc = selm_build_dimers(sc, x, i, lat, kT, s);
      break;
    case SELM_STRUCT_VESICLE:
      rc = selm_build_vesicle(sc, x, i, lat, s);
      break;
    case SELM_STRUCT_GEL:
      rc = selm_build_gel(sc, x, i, lat, s);
      break;
    case SELM_STRUCT_FILE:
      rc = selm_build_file(sc, x, i, lat, s);
      break;
    }
    if (rc) return rc;
  }
  return SELM_OK;
}

int selm_build_particles(const selm_scene *sc, const selm_scene_structure *x, int owner,
                         selm_structures *s) {
  for (int i = 0; i < x->npositions; i++) {
    const long p = selm_structures_add(s, x->positions + 3 * i, owner);
    if (p < 0) return selm_fail(SELM_ENOMEM, "out of memory");
    memcpy(s->fext + 3 * p, x->force, 3 * sizeof *x->force);
  }
  return SELM_OK;
}

/* Energy of a bond at r (FENE: +inf at r >= r0). */
static double bond_energy(const selm_scene_bond *b, double r) {
  if (b->fene) {
    const double q = 1 - (r / b->r0) * (r / b->r0);
    return q > 0 ? -0.5 * b->K * b->r0 * b->r0 * log(q) : INFINITY;
  }
  return 0.5 * b->K * (r - b->rest) * (r - b->rest);
}

enum { CDF_TABLE = 4096 };

/* The CDF of r^2 exp(-phi(r)/kT) on a uniform grid over [0, rmax] (trapezoidal). */
static double bond_cdf(const selm_scene_bond *b, double kT, double cdf[CDF_TABLE + 1]) {
  /* a Hookean bond's density beyond 12 of its widths sqrt(kT/K) is below e^-72 */
  const double rmax = b->fene ? b->r0 : b->rest + 12.0 * sqrt(kT / b->K);
  double emin = INFINITY, prev = 0;
  for (int i = 0; i <= CDF_TABLE; i++)
    emin = fmin(emin, bond_energy(b, rmax * i / CDF_TABLE));
  cdf[0] = 0;
  for (int i = 1; i <= CDF_TABLE; i++) {
    const double r = rmax * i / CDF_TABLE;
    double p = r * r * exp(-(bond_energy(b, r) - emin) / kT);
    if (!isfinite(p)) p = 0;
    cdf[i] = cdf[i - 1] + 0.5 * (prev + p);
    prev = p;
  }
  return rmax;
}

/* Invert the table at u in (0, 1), linearly between grid points. */
static double cdf_invert(const double cdf[CDF_TABLE + 1], double rmax, double u) {
  const double target = u * cdf[CDF_TABLE];
  int lo = 0, hi = CDF_TABLE;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (cdf[mid] < target)
      lo = mid;
    else
      hi = mid;
  }
  const double f = cdf[hi] > cdf[lo] ? (target - cdf[lo]) / (cdf[hi] - cdf[lo]) : 0.5;
  return rmax * (lo + f) / CDF_TABLE;
}

/* The bond's energy minimum, the length of a dimer built at kT = 0. */
static double minimum_length(const selm_scene_bond *b) {
  return b->fene ? 0.0 : b->rest;
}

int selm_build_dimers(const selm_scene *sc, const selm_scene_structure *x, int owner,
                      const selm_lattice *lat, double kT, selm_structures *s) {
  const double par[2] = {x->bond.K, x->bond.fene ? x->bond.r0 : x->bond.rest};
  selm_ix_list *list = &s->ix[x->bond.fene ? SELM_IX_FENE : SELM_IX_HARMONIC];
  double *cdf = malloc(sizeof *cdf * (CDF_TABLE + 1)), rmax = 0;
  if (!cdf) return selm_fail(SELM_ENOMEM, "out of memory");
  const bool sample = x->length < 0 && kT > 0;
  if (sample) rmax = bond_cdf(&x->bond, kT, cdf);
  for (int d = 0; d < x->count; d++) {
    double u[4], g[4];
    selm_rng_uniforms(x->seed, SELM_STREAM_BUILD, (uint64_t)owner, (uint64_t)d, 4, u);
    selm_rng_normals(x->seed, SELM_STREAM_BUILD, (uint64_t)owner, (uint64_t)d, 4, g);
    const double r = x->length >= 0 ? x->length
                     : sample       ? cdf_invert(cdf, rmax, u[3])
                                    : minimum_length(&x->bond);
    const double gn = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    double a[3], b[3];
    for (int c = 0; c < 3; c++) {
      const double centre = u[c] * lat->len[c], e = gn > 0 ? g[c] / gn : (c == 0);
      a[c] = centre - 0.5 * r * e;
      b[c] = centre + 0.5 * r * e;
    }
    const long i = selm_structures_add(s, a, owner), j = selm_structures_add(s, b, owner);
    const int m[2] = {(int)i, (int)j};
    if (i < 0 || j < 0 || selm_ix_list_add(list, m, par)) {
      free(cdf);
      return selm_fail(SELM_ENOMEM, "out of memory");
    }
  }
  free(cdf);
  return SELM_OK;
}

/* --- structures from a file (docs/scene-format.md, "structure files") --- */

static int file_interaction(const selm_ynode *it, long first, long np,
                            selm_structures *s) {
  static const char *const types[] = {"harmonic",      "fene",  "bending",
                                      "gaussian_well", "angle", NULL};
  static const char *const keys[] = {"type",  "K",      "rest",    "r0", "sigma",
                                     "break", "theta0", "members", NULL};
  if (it->node->type != YAML_MAPPING_NODE)
    return selm_yaml_error(it, NULL, "an interaction is a mapping with a type");
  SELM_YAML_TRY(selm_yaml_keys(it, keys));
  int type = 0;
  SELM_YAML_TRY(selm_yaml_needed(it, "type", selm_yaml_enum(it, "type", types, &type)));
  const selm_ix_kind kind = (selm_ix_kind)type;
  double p[4] = {0, 0, 0, 3};
  SELM_YAML_TRY(selm_yaml_needed(it, "K", selm_yaml_double(it, "K", &p[0])));
  if (!(p[0] > 0)) return selm_yaml_error(it, "K", "must be positive");
  switch (kind) {
  case SELM_IX_HARMONIC:
    SELM_YAML_TRY(selm_yaml_double(it, "rest", &p[1]));
    break;
  case SELM_IX_FENE:
  case SELM_IX_WELL:
    SELM_YAML_TRY(selm_yaml_needed(it, "r0", selm_yaml_double(it, "r0", &p[1])));
    if (!(p[1] > 0)) return selm_yaml_error(it, "r0", "must be positive");
    if (kind == SELM_IX_WELL) {
      SELM_YAML_TRY(selm_yaml_needed(it, "sigma", selm_yaml_double(it, "sigma", &p[2])));
      SELM_YAML_TRY(selm_yaml_double(it, "break", &p[3]));
      if (!(p[2] > 0) || !(p[3] > 0))
        return selm_yaml_error(it, "sigma", "sigma and break must be positive");
      p[3] *= p[2]; /* break_at in length units */
    }
    break;
  case SELM_IX_ANGLE: {
    double deg = 0;
    SELM_YAML_TRY(selm_yaml_needed(it, "theta0", selm_yaml_double(it, "theta0", &deg)));
    p[1] = deg * M_PI / 180;
    break;
  }
  default:
    break;
  }
  selm_ynode mem;
  SELM_YAML_TRY(selm_yaml_needed(
      it, "members", selm_yaml_child(it, "members", YAML_SEQUENCE_NODE, &mem)));
  const int arity = selm_ix_arity(kind);
  for (size_t i = 0; i < selm_yaml_seq_len(&mem); i++) {
    selm_ynode t;
    selm_yaml_seq_item(&mem, i, &t);
    if (t.node->type != YAML_SEQUENCE_NODE || (int)selm_yaml_seq_len(&t) != arity)
      return selm_yaml_error(&t, NULL, "a %s interaction lists %d particle indices",
                             selm_ix_name(kind), arity);
    int m[3];
    for (int k = 0; k < arity; k++) {
      selm_ynode v;
      long idx;
      selm_yaml_seq_item(&t, (size_t)k, &v);
      SELM_YAML_TRY(selm_yaml_item_long(&v, 0, np - 1, &idx));
      m[k] = (int)(first + idx);
      for (int j = 0; j < k; j++) /* a bond of a particle to itself has no direction */
        if (m[j] == m[k])
          return selm_yaml_error(&t, NULL,
                                 "a %s interaction joins distinct particles: %ld is "
                                 "listed twice",
                                 selm_ix_name(kind), idx);
    }
    if (selm_ix_list_add(&s->ix[kind], m, p))
      return selm_fail(SELM_ENOMEM, "out of memory");
  }
  return SELM_OK;
}

/* The box lengths by which the minimum image (zero strain) moves displacement d. */
static void image_shift(const selm_lattice *lat, const double d[3], long k[3]) {
  double m[3] = {d[0], d[1], d[2]};
  selm_lattice_min_image(lat, 0.0, m);
  for (int c = 0; c < 3; c++) k[c] = lround((m[c] - d[c]) / lat->len[c]);
}

/* Make a structure contiguous: particles given in different periodic images are moved
 * next to the particles they are bonded to (minimum images at zero strain). Each
 * particle is moved by whole box lengths, the fewest bonds across the boundary from
 * its piece's first particle (a breadth-first walk in which a bond that needs no image
 * costs 0 and one that does costs 1), so a structure given in one piece is not moved
 * at all, and one that wraps around the box (a network bonded across its faces) keeps
 * its wrapping bonds across the boundary, where the minimum image takes them. */
static int reassemble(selm_structures *s, long first, long np, const selm_lattice *lat) {
  size_t pairs = 0;
  for (int k = 0; k < SELM_IX_KINDS; k++)
    pairs += s->ix[k].n * (size_t)(selm_ix_arity(s->ix[k].kind) - 1);
  /* the deque holds at most every push: a root per piece, one per improving bond */
  const size_t cap = 2 * pairs + (size_t)np + 1;
  long *row = calloc((size_t)np + 1, sizeof *row),
       *adj = malloc(sizeof *adj * (2 * pairs + 1));
  long *dq = malloc(sizeof *dq * cap), *dist = malloc(sizeof *dist * np);
  long *shift = calloc(3 * (size_t)np, sizeof *shift);
  bool *done = calloc((size_t)np, sizeof *done);
  int rc = row && adj && dq && dist && shift && done
               ? SELM_OK
               : selm_fail(SELM_ENOMEM, "out of memory");
  /* the adjacency in compressed rows: each member of an interaction with its first */
  for (int pass = 0; pass < 2 && !rc; pass++) {
    for (int k = 0; k < SELM_IX_KINDS; k++) {
      const selm_ix_list *l = &s->ix[k];
      const int a = selm_ix_arity(l->kind);
      for (size_t n = 0; n < l->n; n++)
        for (int q = 1; q < a; q++) {
          const long u = l->idx[n * a] - first, v = l->idx[n * a + q] - first;
          if (u < 0 || v < 0) continue;
          if (pass == 0) {
            row[u + 1]++;
            row[v + 1]++;
          } else {
            adj[row[u]++] = v;
            adj[row[v]++] = u;
          }
        }
    }
    if (pass == 0)
      for (long u = 0; u < np; u++) row[u + 1] += row[u];
    else /* the fill moved each row's start to its end: back by one row */
      for (long u = np; u >= 0; u--) row[u] = u ? row[u - 1] : 0;
  }
  for (long u = 0; u < np && !rc; u++) dist[u] = LONG_MAX;
  for (long root = 0; root < np && !rc; root++) {
    if (done[root]) continue;
    size_t head = 0, tail = 0;
    dist[root] = 0;
    dq[tail++] = root;
    while (head != tail) {
      const long u = dq[head];
      head = (head + 1) % cap;
      if (done[u]) continue;
      done[u] = true;
      const double *xu = s->x0 + 3 * (first + u);
      for (long e = row[u]; e < row[u + 1]; e++) {
        const long v = adj[e];
        if (done[v]) continue;
        double d[3];
        long k[3];
        for (int c = 0; c < 3; c++) d[c] = s->x0[3 * (first + v) + c] - xu[c];
        image_shift(lat, d, k);
        const long w = k[0] || k[1] || k[2];
        if (dist[u] + w >= dist[v]) continue;
        dist[v] = dist[u] + w;
        for (int c = 0; c < 3; c++) shift[3 * v + c] = shift[3 * u + c] + k[c];
        if (w) { /* cost 1: to the back; cost 0: to the front */
          dq[tail] = v;
          tail = (tail + 1) % cap;
        } else {
          head = (head + cap - 1) % cap;
          dq[head] = v;
        }
      }
    }
  }
  /* the displacements above are between the particles as given: move them now */
  for (long u = 0; u < np && !rc; u++)
    for (int c = 0; c < 3; c++)
      if (shift[3 * u + c]) s->x0[3 * (first + u) + c] += shift[3 * u + c] * lat->len[c];
  free(row);
  free(adj);
  free(dq);
  free(dist);
  free(shift);
  free(done);
  return rc;
}

static int parse_structure_file(selm_yaml *y, int owner, const selm_lattice *lat,
                                selm_structures *s) {
  static const char *const keys[] = {"particles", "forces", "interactions", NULL};
  selm_ynode root, parts, ix, forces;
  SELM_YAML_TRY(selm_yaml_root(y, &root));
  SELM_YAML_TRY(selm_yaml_keys(&root, keys));
  SELM_YAML_TRY(
      selm_yaml_needed(&root, "particles",
                       selm_yaml_child(&root, "particles", YAML_SEQUENCE_NODE, &parts)));
  const long first = (long)s->np, np = (long)selm_yaml_seq_len(&parts);
  if (np == 0) return selm_yaml_error(&root, "particles", "lists no particle");
  for (long i = 0; i < np; i++) {
    selm_ynode p, v;
    selm_yaml_seq_item(&parts, (size_t)i, &p);
    if (p.node->type != YAML_SEQUENCE_NODE || selm_yaml_seq_len(&p) != 3)
      return selm_yaml_error(&p, NULL, "a particle is a position [x, y, z]");
    double x[3];
    for (int c = 0; c < 3; c++) {
      selm_yaml_seq_item(&p, (size_t)c, &v);
      SELM_YAML_TRY(selm_yaml_item_double(&v, &x[c]));
    }
    if (selm_structures_add(s, x, owner) < 0)
      return selm_fail(SELM_ENOMEM, "out of memory");
  }
  /* optional constant external forces, one per particle */
  int rc = selm_yaml_child(&root, "forces", YAML_SEQUENCE_NODE, &forces);
  if (rc && rc != SELM_YAML_ABSENT) return rc;
  if (rc == SELM_OK) {
    if ((long)selm_yaml_seq_len(&forces) != np)
      return selm_yaml_error(&root, "forces", "must list one force per particle (%ld)",
                             np);
    for (long i = 0; i < np; i++) {
      selm_ynode p, v;
      selm_yaml_seq_item(&forces, (size_t)i, &p);
      if (p.node->type != YAML_SEQUENCE_NODE || selm_yaml_seq_len(&p) != 3)
        return selm_yaml_error(&p, NULL, "a force is a vector [fx, fy, fz]");
      for (int c = 0; c < 3; c++) {
        selm_yaml_seq_item(&p, (size_t)c, &v);
        SELM_YAML_TRY(selm_yaml_item_double(&v, &s->fext[3 * (first + i) + c]));
      }
    }
  }
  size_t before[SELM_IX_KINDS]; /* the lists' lengths before this file's interactions */
  for (int k = 0; k < SELM_IX_KINDS; k++) before[k] = s->ix[k].n;
  if (selm_yaml_child(&root, "interactions", YAML_SEQUENCE_NODE, &ix) == SELM_OK)
    for (size_t i = 0; i < selm_yaml_seq_len(&ix); i++) {
      selm_ynode it;
      selm_yaml_seq_item(&ix, i, &it);
      SELM_YAML_TRY(file_interaction(&it, first, np, s));
    }
  SELM_TRY(reassemble(s, first, np, lat));
  /* what reassembly could not make contiguous wraps around the box (the builders'
   * structures are contiguous by construction, however long their bonds) */
  for (int k = 0; k < SELM_IX_KINDS; k++)
    selm_ix_mark_wrapping(&s->ix[k], lat, s->x0, before[k]);
  return SELM_OK;
}

int selm_build_file(const selm_scene *sc, const selm_scene_structure *x, int owner,
                    const selm_lattice *lat, selm_structures *s) {
  char *text = NULL;
  size_t len = 0;
  int rc = selm_file_read(x->path, "the structure file", &text, &len);
  if (rc) return rc;
  selm_yaml y;
  rc = selm_yaml_open(&y, x->path, text, len);
  if (!rc) rc = parse_structure_file(&y, owner, lat, s);
  selm_yaml_close(&y);
  free(text);
  return rc == SELM_YAML_ABSENT ? SELM_OK : rc;
}
