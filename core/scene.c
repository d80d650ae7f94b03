/* The scene schema: which keys exist, their types, ranges and consistency rules
 * (docs/scene-format.md is the user's reference and must match this file). */
#include "scene.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"
#include "files.h"
#include "yamldoc.h"

#define NEED(map, key, expr) SELM_YAML_TRY(selm_yaml_needed((map), (key), (expr)))

/* A mapping section that may be absent: returns SELM_YAML_ABSENT if so. */
static int section(const selm_ynode *root, const char *key, const char *const keys[],
                   selm_ynode *sec) {
  int rc = selm_yaml_child(root, key, YAML_MAPPING_NODE, sec);
  if (rc) return rc;
  return selm_yaml_keys(sec, keys);
}

static int positive(const selm_ynode *map, const char *key, double x) {
  return x > 0 ? SELM_OK : selm_yaml_error(map, key, "must be positive (got %g)", x);
}

/* A cadence (rows, snapshots, checkpoints) of at most 1e9 events over the run, as a
 * run's fixed steps: an adaptive run stops at each, and one too close to the last
 * cannot be told from it in floating point (every: 1e-300 failed at the first stop). */
static int cadence_count(const selm_ynode *map, const char *key, double every,
                         double duration) {
  return duration / every <= 1e9
             ? SELM_OK
             : selm_yaml_error(map, key,
                               "%g is %.3g times over the run (%g), more than 1e9", every,
                               duration / every, duration);
}

static int parse_units(const selm_ynode *root, selm_scene *s) {
  char *name = NULL;
  int rc = selm_yaml_string(root, "units", &name);
  if (rc == SELM_YAML_ABSENT) return selm_units_lookup("paper", &s->units);
  if (rc) return rc;
  rc = selm_units_lookup(name, &s->units);
  if (rc)
    rc = selm_yaml_error(root, "units", "must be one of: paper, si, reduced (not %s)",
                         name);
  free(name);
  return rc;
}

static int parse_grid(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"N", "dx", NULL};
  selm_ynode g, nn;
  NEED(root, "grid", section(root, "grid", keys, &g));
  NEED(&g, "N", selm_yaml_child(&g, "N", 0, &nn));
  if (nn.node->type == YAML_SEQUENCE_NODE) {
    if (selm_yaml_seq_len(&nn) != 3)
      return selm_yaml_error(&g, "N", "must be one integer or a list of three");
    for (int j = 0; j < 3; j++) {
      selm_ynode it;
      long v;
      selm_yaml_seq_item(&nn, (size_t)j, &it);
      SELM_YAML_TRY(selm_yaml_item_long(&it, 4, 4096, &v));
      s->n[j] = (int)v;
    }
  } else {
    long v;
    SELM_YAML_TRY(selm_yaml_item_long(&nn, 4, 4096, &v));
    s->n[0] = s->n[1] = s->n[2] = (int)v;
  }
  /* A grid that cannot fit is refused before any work (SUNDIALS 6.4 does not survive
   * a failed allocation of its work vectors). The figures are lower bounds of the
   * heap a simulation allocates, measured by bench_regimes (heap_B_per_pt): the
   * overdamped regime's transforms, 48 bytes a node, and the fluctuating regime's
   * state and integrator work vectors besides, 347 to 449 for ARKStep. */
  const double per_node = s->overdamped ? 48.0 : 300.0;
  const double nodes = (double)s->n[0] * s->n[1] * s->n[2], need = per_node * nodes;
  const double have = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGE_SIZE);
  if (have > 0 && need > have)
    return selm_yaml_error(&g, "N",
                           "a %d x %d x %d grid needs more than %.3g GiB (at least %.0f "
                           "bytes a node in the %s regime); this machine has %.3g GiB",
                           s->n[0], s->n[1], s->n[2], need / 0x1p30, per_node,
                           s->overdamped ? "overdamped" : "fluctuating", have / 0x1p30);
  NEED(&g, "dx", selm_yaml_double(&g, "dx", &s->dx));
  return positive(&g, "dx", s->dx);
}

static int parse_fluid(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"viscosity", "density", NULL};
  selm_ynode f;
  NEED(root, "fluid", section(root, "fluid", keys, &f));
  NEED(&f, "viscosity", selm_yaml_double(&f, "viscosity", &s->viscosity));
  SELM_YAML_TRY(positive(&f, "viscosity", s->viscosity));
  if (s->overdamped && !selm_yaml_has(&f, "density")) {
    s->density = 1.0; /* the overdamped regime has no fluid inertia: unused */
    return SELM_OK;
  }
  NEED(&f, "density", selm_yaml_double(&f, "density", &s->density));
  return positive(&f, "density", s->density);
}

/* k * unit for an integer k, to relative roundoff. */
static bool is_multiple(double x, double unit) {
  const double k = round(x / unit);
  return k >= 1 && fabs(x - k * unit) <= 1e-9 * x;
}

static int parse_regime(const selm_ynode *root, selm_scene *s) {
  static const char *const regimes[] = {"fluctuating", "overdamped", NULL};
  int r = 0;
  SELM_YAML_TRY(selm_yaml_enum(root, "regime", regimes, &r));
  s->overdamped = r == 1;
  if (s->overdamped && !selm_yaml_has(root, "structures"))
    return selm_yaml_error(root, "regime",
                           "the overdamped regime moves structures; the scene has none");
  return SELM_OK;
}

static int parse_temperature(const selm_ynode *root, selm_scene *s) {
  s->temperature = 0.0;
  SELM_YAML_TRY(selm_yaml_double(root, "temperature", &s->temperature));
  if (s->temperature < 0)
    return selm_yaml_error(root, "temperature", "must be >= 0 (got %g)", s->temperature);
  return SELM_OK;
}

/* Refuse a fixed step that strains the lattice by more than `bound`, at
 * integrator.step, saying why (`why`) and which step would do. */
static int strain_per_step(const selm_ynode *root, const selm_scene *s, double bound,
                           const char *why) {
  const double ds = selm_shear_max_rate(&s->shear) * s->integrator.step;
  if (!(ds > bound)) return SELM_OK;
  selm_ynode in = *root; /* integrator is there: the step was given */
  SELM_YAML_TRY(selm_yaml_child(root, "integrator", YAML_MAPPING_NODE, &in));
  return selm_yaml_error(&in, "step",
                         "the strain per step, max |rate| * step = %g, exceeds %g (%s); "
                         "use step <= %g",
                         ds, bound, why, bound * s->integrator.step / ds);
}

/* noise: the stochastic splitting layer; needs temperature > 0 and a fixed step. */
static int parse_noise(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"scheme", "seed", "base_step", NULL};
  static const char *const schemes[] = {"fdt", "em", "exp", NULL};
  selm_ynode nz = *root;
  s->noise.scheme = SELM_NOISE_FDT;
  s->noise.seed = 1;
  s->noise.base_step = s->integrator.step;
  s->noise.substeps = 1;
  int rc = section(root, "noise", keys, &nz);
  if (rc && rc != SELM_YAML_ABSENT) return rc;
  if (s->temperature == 0) {
    if (rc == SELM_OK)
      return selm_yaml_error(root, "noise",
                             "needs temperature > 0 (there is no noise at 0)");
    return SELM_OK;
  }
  if (s->integrator.method == SELM_METHOD_CVODE)
    return selm_yaml_error(
        root, "temperature",
        "thermal noise is injected between fixed steps; CVODE is adaptive "
        "(use method imex or erk with a fixed step)");
  if (!(s->integrator.step > 0))
    return selm_yaml_error(
        root, "temperature",
        "thermal noise needs a fixed integrator.step (the splitting layer "
        "injects it between steps)");
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (s->overdamped && (selm_yaml_has(&nz, "scheme") || selm_yaml_has(&nz, "base_step")))
    return selm_yaml_error(
        &nz, selm_yaml_has(&nz, "scheme") ? "scheme" : "base_step",
        "the overdamped regime has one noise, Brownian increments; only "
        "seed applies");
  int scheme = SELM_NOISE_FDT;
  SELM_YAML_TRY(selm_yaml_enum(&nz, "scheme", schemes, &scheme));
  s->noise.scheme = (selm_noise_scheme)scheme;
  long seed = 1;
  SELM_YAML_TRY(selm_yaml_long(&nz, "seed", 0, 9223372036854775807L, &seed));
  s->noise.seed = (unsigned long long)seed;
  SELM_YAML_TRY(selm_yaml_double(&nz, "base_step", &s->noise.base_step));
  SELM_YAML_TRY(positive(&nz, "base_step", s->noise.base_step));
  const double r = s->integrator.step / s->noise.base_step;
  if (fabs(r - round(r)) > 1e-9 * r || round(r) < 1)
    return selm_yaml_error(
        &nz, "base_step",
        "the integrator step %g must be a whole multiple of base_step %g",
        s->integrator.step, s->noise.base_step);
  if (round(r) > 4096)
    return selm_yaml_error(&nz, "base_step", "step / base_step = %g exceeds 4096",
                           round(r));
  s->noise.substeps = (int)lround(r);
  return SELM_OK;
}

/* checkpoint: periodic restart files (selm run --resume FILE). */
static int parse_checkpoint(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"every", "file", NULL};
  selm_ynode ck;
  s->checkpoint.every = 0;
  int rc = section(root, "checkpoint", keys, &ck);
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (rc) return rc;
  NEED(&ck, "every", selm_yaml_double(&ck, "every", &s->checkpoint.every));
  SELM_YAML_TRY(positive(&ck, "every", s->checkpoint.every));
  SELM_YAML_TRY(cadence_count(&ck, "every", s->checkpoint.every, s->duration));
  if (s->integrator.step > 0 && !is_multiple(s->checkpoint.every, s->integrator.step))
    return selm_yaml_error(&ck, "every", "%g is not a whole number of fixed steps of %g",
                           s->checkpoint.every, s->integrator.step);
  SELM_YAML_TRY(selm_yaml_string(&ck, "file", &s->checkpoint.file));
  return SELM_OK;
}

static int parse_shear(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"protocol", "rate",  "amplitude",
                                     "omega",    "start", NULL};
  static const char *const protocols[] = {"none", "steady", "oscillatory", NULL};
  static const char *const starts[] = {"rest", "sheared", NULL};
  selm_ynode sh;
  s->shear.kind = SELM_SHEAR_NONE;
  s->start_at_rest = false;
  int rc = section(root, "shear", keys, &sh);
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (rc) return rc;
  int kind = 0, start = 1;
  NEED(&sh, "protocol", selm_yaml_enum(&sh, "protocol", protocols, &kind));
  s->shear.kind = (selm_shear_kind)kind;
  /* Each protocol takes exactly its own parameters. */
  static const char *const own[3][3] = {
      {NULL}, {"rate", NULL}, {"amplitude", "omega", NULL}};
  static const char *const params[] = {"rate", "amplitude", "omega", "start", NULL};
  for (int i = 0; params[i]; i++) {
    bool used = s->shear.kind != SELM_SHEAR_NONE && !strcmp(params[i], "start");
    for (int j = 0; own[kind][j]; j++) used |= !strcmp(own[kind][j], params[i]);
    if (!used && selm_yaml_has(&sh, params[i]))
      return selm_yaml_error(&sh, params[i], "is not a parameter of protocol %s",
                             protocols[kind]);
    if (used && strcmp(params[i], "start"))
      SELM_YAML_TRY(selm_yaml_require_key(&sh, params[i]));
  }
  switch (s->shear.kind) {
  case SELM_SHEAR_NONE:
    break;
  case SELM_SHEAR_STEADY:
    SELM_YAML_TRY(selm_yaml_double(&sh, "rate", &s->shear.rate));
    if (s->shear.rate == 0)
      return selm_yaml_error(&sh, "rate", "must be nonzero (use protocol: none)");
    break;
  case SELM_SHEAR_OSCILLATORY:
    SELM_YAML_TRY(selm_yaml_double(&sh, "amplitude", &s->shear.amplitude));
    SELM_YAML_TRY(positive(&sh, "amplitude", s->shear.amplitude));
    SELM_YAML_TRY(selm_yaml_double(&sh, "omega", &s->shear.omega));
    SELM_YAML_TRY(positive(&sh, "omega", s->shear.omega));
    break;
  }
  SELM_YAML_TRY(selm_yaml_enum(&sh, "start", starts, &start));
  s->start_at_rest = (start == 0);
  if (s->overdamped && s->start_at_rest)
    return selm_yaml_error(&sh, "start",
                           "the overdamped regime imposes U instantly: there is no fluid "
                           "to start at rest");
  if (s->shear.kind != SELM_SHEAR_NONE && s->n[0] != s->n[2])
    return selm_yaml_error(
        &sh, "protocol",
        "Lees-Edwards shear needs N1 = N3 so that the remap is an exact "
        "permutation (grid.N is %d x %d x %d)",
        s->n[0], s->n[1], s->n[2]);
  return SELM_OK;
}

static int parse_integrator(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {
      "method",    "table",           "step",         "rtol", "atol",
      "max_order", "stability_check", "stage_solver", NULL};
  static const char *const methods[] = {"imex", "cvode",       "erk",
                                        "em",   "trapezoidal", NULL};
  selm_ynode in;
  NEED(root, "integrator", section(root, "integrator", keys, &in));
  int method = s->overdamped ? SELM_METHOD_EM : SELM_METHOD_IMEX;
  SELM_YAML_TRY(selm_yaml_enum(&in, "method", methods, &method));
  s->integrator.method = (selm_method)method;
  const bool od_method = method == SELM_METHOD_EM || method == SELM_METHOD_TRAPEZOIDAL;
  if (od_method != s->overdamped)
    return selm_yaml_error(&in, "method",
                           s->overdamped
                               ? "the overdamped regime takes method em or trapezoidal"
                               : "em and trapezoidal are for regime: overdamped; the "
                                 "fluctuating regime takes imex, cvode or erk");
  if (s->overdamped) {
    static const char *const fluid_only[] = {
        "table", "rtol", "atol", "max_order", "stability_check", "stage_solver", NULL};
    for (int i = 0; fluid_only[i]; i++)
      if (selm_yaml_has(&in, fluid_only[i]))
        return selm_yaml_error(&in, fluid_only[i],
                               "is not used in the overdamped regime");
    SELM_YAML_TRY(selm_yaml_needed(&in, "step",
                                   selm_yaml_double(&in, "step", &s->integrator.step)));
    return positive(&in, "step", s->integrator.step);
  }
  SELM_YAML_TRY(selm_yaml_string(&in, "table", &s->integrator.table));
  if (s->integrator.method == SELM_METHOD_CVODE && s->integrator.table)
    return selm_yaml_error(&in, "table",
                           "CVODE (BDF) takes no Butcher table; use max_order");
  if (!s->integrator.table)
    s->integrator.table = strdup(
        s->integrator.method == SELM_METHOD_ERK ? "ARK324L2SA_ERK_4_2_3" : "ARK324L2SA");
  long order = 5;
  if (s->integrator.method != SELM_METHOD_CVODE && selm_yaml_has(&in, "max_order"))
    return selm_yaml_error(&in, "max_order", "applies to method cvode only");
  SELM_YAML_TRY(selm_yaml_long(&in, "max_order", 1, 5, &order));
  s->integrator.max_order = (int)order;
  if (s->integrator.method != SELM_METHOD_IMEX && selm_yaml_has(&in, "stage_solver"))
    return selm_yaml_error(&in, "stage_solver", "applies to method imex only");
  static const char *const stage_solvers[] = {"linear", "newton", NULL};
  int stage = SELM_STAGE_LINEAR;
  SELM_YAML_TRY(selm_yaml_enum(&in, "stage_solver", stage_solvers, &stage));
  s->integrator.stage_solver = (selm_stage_solver)stage;

  const bool fixed = selm_yaml_has(&in, "step");
  const bool rtol = selm_yaml_has(&in, "rtol"), atol = selm_yaml_has(&in, "atol");
  if (fixed && (rtol || atol))
    return selm_yaml_error(&in, rtol ? "rtol" : "atol",
                           "give either step (fixed steps) or rtol and atol (adaptive), "
                           "not both");
  if (!fixed && !(rtol && atol))
    return selm_yaml_error(&in, !rtol && !atol ? NULL : (rtol ? "atol" : "rtol"),
                           !rtol && !atol
                               ? "needs either step (fixed steps) or rtol and atol "
                                 "(adaptive)"
                               : "is required with the other tolerance");
  if (fixed && s->integrator.method == SELM_METHOD_CVODE)
    return selm_yaml_error(&in, "step",
                           "CVODE (BDF) chooses its own steps; give rtol and atol");
  /* The stability check guards fixed explicit steps; elsewhere it would do nothing. */
  if (selm_yaml_has(&in, "stability_check") &&
      !(fixed && s->integrator.method == SELM_METHOD_ERK))
    return selm_yaml_error(&in, "stability_check",
                           "applies to method erk with a fixed step only");
  s->integrator.stability_check = true;
  SELM_YAML_TRY(selm_yaml_bool(&in, "stability_check", &s->integrator.stability_check));
  if (fixed) {
    SELM_YAML_TRY(selm_yaml_double(&in, "step", &s->integrator.step));
    SELM_YAML_TRY(positive(&in, "step", s->integrator.step));
    /* a fixed step is split at every remap inside it (docs/output-format.md): a
     * strain of 1e8 per step was 1e8 sub-steps in one step, which no signal could
     * stop; a few remaps a step are supported (test_shear_remaps takes 1.5) */
    SELM_YAML_TRY(strain_per_step(root, s, 4, "more than four remaps in a step"));
  } else {
    SELM_YAML_TRY(selm_yaml_double(&in, "rtol", &s->integrator.rtol));
    if (!(s->integrator.rtol > 0 && s->integrator.rtol < 1))
      return selm_yaml_error(&in, "rtol", "must lie in (0, 1) (got %g)",
                             s->integrator.rtol);
    SELM_YAML_TRY(selm_yaml_double(&in, "atol", &s->integrator.atol));
    SELM_YAML_TRY(positive(&in, "atol", s->integrator.atol));
  }
  return SELM_OK;
}

static int parse_run(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"duration", "steps", NULL};
  selm_ynode r;
  NEED(root, "run", section(root, "run", keys, &r));
  const bool has_d = selm_yaml_has(&r, "duration"), has_s = selm_yaml_has(&r, "steps");
  if (has_d == has_s)
    return selm_yaml_error(&r, has_s ? "steps" : NULL,
                           "give exactly one of duration, steps");
  if (has_d) {
    SELM_YAML_TRY(selm_yaml_double(&r, "duration", &s->duration));
    SELM_YAML_TRY(positive(&r, "duration", s->duration));
    if (s->integrator.step > 0) {
      if (!(s->duration / s->integrator.step <= 1e9)) /* as run.steps */
        return selm_yaml_error(&r, "duration",
                               "%g is %.3g fixed steps of %g, more than 1e9", s->duration,
                               s->duration / s->integrator.step, s->integrator.step);
      if (!is_multiple(s->duration, s->integrator.step))
        return selm_yaml_error(&r, "duration",
                               "%g is not a whole number of fixed steps of %g",
                               s->duration, s->integrator.step);
      s->steps = lround(s->duration / s->integrator.step);
    }
  } else {
    if (!(s->integrator.step > 0))
      return selm_yaml_error(&r, "steps", "needs a fixed integrator.step");
    SELM_YAML_TRY(selm_yaml_long(&r, "steps", 1, 1000000000L, &s->steps));
    s->duration = s->steps * s->integrator.step;
  }
  return SELM_OK;
}

static char *default_output(const char *scene_path) {
  const char *base = strrchr(scene_path, '/');
  base = base ? base + 1 : scene_path;
  const char *dot = strrchr(base, '.'); /* drop the extension only: a.b.yaml -> a.b.h5 */
  const size_t n = dot && dot != base ? (size_t)(dot - base) : strlen(base);
  char *out = malloc(n + 4);
  if (out) snprintf(out, n + 4, "%.*s.h5", (int)n, base);
  return out;
}

static int parse_output(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"file", "every", "snapshot_every", NULL};
  selm_ynode o = *root; /* messages about defaults point at the root */
  int rc = section(root, "output", keys, &o);
  if (rc && rc != SELM_YAML_ABSENT) return rc;
  const bool have = rc == SELM_OK;
  s->output.every = s->duration / 100;
  s->output.snapshot_every = 0;
  if (have) {
    SELM_YAML_TRY(selm_yaml_string(&o, "file", &s->output.file));
    s->output.file_given = s->output.file != NULL;
    SELM_YAML_TRY(selm_yaml_double(&o, "every", &s->output.every));
    SELM_YAML_TRY(positive(&o, "every", s->output.every));
    SELM_YAML_TRY(selm_yaml_double(&o, "snapshot_every", &s->output.snapshot_every));
    if (s->output.snapshot_every < 0)
      return selm_yaml_error(&o, "snapshot_every", "must be >= 0");
    if (s->overdamped && s->output.snapshot_every > 0)
      return selm_yaml_error(&o, "snapshot_every",
                             "the overdamped regime has no fluid field to snapshot");
  }
  if (!s->output.file && !(s->output.file = default_output(s->file)))
    return selm_fail(SELM_ENOMEM, "out of memory");
  const double h = s->integrator.step;
  const char *which[2] = {"every", "snapshot_every"};
  const double val[2] = {s->output.every, s->output.snapshot_every};
  for (int i = 0; i < 2; i++) {
    if (val[i] == 0) continue;
    if (val[i] > s->duration * (1 + 1e-12))
      return selm_yaml_error(&o, which[i], "%g is longer than the run (%g)", val[i],
                             s->duration);
    SELM_YAML_TRY(cadence_count(&o, which[i], val[i], s->duration));
    if (h > 0 && have && selm_yaml_has(&o, which[i]) && !is_multiple(val[i], h))
      return selm_yaml_error(&o, which[i],
                             "%g is not a whole number of fixed steps of %g", val[i], h);
  }
  if (h > 0 && !is_multiple(s->output.every, h)) /* the default cadence */
    s->output.every = h * fmax(1.0, round(s->output.every / h));
  return SELM_OK;
}

static int parse_mode(const selm_ynode *item, const selm_scene *s, selm_scene_mode *md) {
  static const char *const keys[] = {"m", "amplitude", "phase", NULL};
  if (item->node->type != YAML_MAPPING_NODE)
    return selm_yaml_error(item, NULL,
                           "a mode is a mapping with keys m, amplitude, phase");
  SELM_YAML_TRY(selm_yaml_keys(item, keys));
  const char *vec[2] = {"m", "amplitude"};
  for (int v = 0; v < 2; v++) {
    selm_ynode seq;
    NEED(item, vec[v], selm_yaml_child(item, vec[v], YAML_SEQUENCE_NODE, &seq));
    if (selm_yaml_seq_len(&seq) != 3)
      return selm_yaml_error(item, vec[v], "must be a list of three numbers");
    for (int j = 0; j < 3; j++) {
      selm_ynode it;
      selm_yaml_seq_item(&seq, (size_t)j, &it);
      if (v == 0) {
        long m;
        const long half = s->n[j] / 2;
        SELM_YAML_TRY(selm_yaml_item_long(&it, -(s->n[j] - 1) / 2, half, &m));
        md->m[j] = (int)m;
      } else {
        SELM_YAML_TRY(selm_yaml_item_double(&it, &md->amplitude[j]));
      }
    }
  }
  if (!md->m[0] && !md->m[1] && !md->m[2])
    return selm_yaml_error(item, "m", "the k = 0 mode is held at zero (zero momentum)");
  md->phase = 0;
  SELM_YAML_TRY(selm_yaml_double(item, "phase", &md->phase));
  return SELM_OK;
}

/* A path given in the scene, relative to the scene file's directory. */
static char *resolve(const char *scene_path, const char *p) {
  const char *slash = strrchr(scene_path, '/');
  if (p[0] == '/' || !slash) return strdup(p);
  const int dir = (int)(slash - scene_path);
  const size_t n = (size_t)dir + strlen(p) + 2;
  char *out = malloc(n);
  if (out) snprintf(out, n, "%.*s/%s", dir, scene_path, p);
  return out;
}

/* An input file the scene names must be readable, and not a directory. */
static int readable_file(const selm_ynode *n, const char *key, const char *path) {
  struct stat st;
  if (stat(path, &st) || access(path, R_OK))
    return selm_yaml_error(n, key, "cannot read %s: %s", path, strerror(errno));
  if (S_ISDIR(st.st_mode))
    return selm_yaml_error(n, key, "cannot read %s: it is a directory", path);
  return SELM_OK;
}

static int parse_initial(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"type", "modes", "file", "thermal", NULL};
  static const char *const types[] = {"zero", "modes", "snapshot", NULL};
  selm_ynode in;
  s->initial.kind = SELM_INIT_ZERO;
  s->initial.thermal = false;
  if (s->overdamped && selm_yaml_has(root, "initial"))
    return selm_yaml_error(root, "initial", "the overdamped regime has no fluid state");
  int rc = section(root, "initial", keys, &in);
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (rc) return rc;
  SELM_YAML_TRY(selm_yaml_bool(&in, "thermal", &s->initial.thermal));
  if (s->initial.thermal && s->temperature == 0)
    return selm_yaml_error(&in, "thermal", "an equilibrium sample needs temperature > 0");
  int kind = 0;
  NEED(&in, "type", selm_yaml_enum(&in, "type", types, &kind));
  s->initial.kind = (selm_init_kind)kind;
  if (kind != SELM_INIT_MODES && selm_yaml_has(&in, "modes"))
    return selm_yaml_error(&in, "modes", "is used only with type: modes");
  if (kind != SELM_INIT_SNAPSHOT && selm_yaml_has(&in, "file"))
    return selm_yaml_error(&in, "file", "is used only with type: snapshot");
  if (kind == SELM_INIT_MODES) {
    selm_ynode seq;
    NEED(&in, "modes", selm_yaml_child(&in, "modes", YAML_SEQUENCE_NODE, &seq));
    const size_t n = selm_yaml_seq_len(&seq);
    if (n == 0) return selm_yaml_error(&in, "modes", "must list at least one mode");
    s->initial.modes = calloc(n, sizeof *s->initial.modes);
    if (!s->initial.modes) return selm_fail(SELM_ENOMEM, "out of memory");
    s->initial.nmodes = (int)n;
    for (size_t i = 0; i < n; i++) {
      selm_ynode it;
      selm_yaml_seq_item(&seq, i, &it);
      SELM_YAML_TRY(parse_mode(&it, s, &s->initial.modes[i]));
    }
  }
  if (kind == SELM_INIT_SNAPSHOT && s->start_at_rest)
    return selm_yaml_error(
        &in, "type",
        "a snapshot already holds w' = u - U; with shear.start: rest the "
        "background would be subtracted twice (use start: sheared)");
  if (kind == SELM_INIT_SNAPSHOT) {
    char *file = NULL;
    NEED(&in, "file", selm_yaml_string(&in, "file", &file));
    s->initial.file = resolve(s->file, file);
    free(file);
    if (!s->initial.file) return selm_fail(SELM_ENOMEM, "out of memory");
    SELM_YAML_TRY(readable_file(&in, "file", s->initial.file));
  }
  return SELM_OK;
}

/* A list of three numbers at map[key]. */
static int vec3(const selm_ynode *map, const char *key, double out[3]) {
  selm_ynode seq;
  int rc = selm_yaml_child(map, key, YAML_SEQUENCE_NODE, &seq);
  if (rc) return rc;
  if (selm_yaml_seq_len(&seq) != 3)
    return selm_yaml_error(map, key, "must be a list of three numbers");
  for (size_t j = 0; j < 3; j++) {
    selm_ynode it;
    selm_yaml_seq_item(&seq, j, &it);
    SELM_YAML_TRY(selm_yaml_item_double(&it, &out[j]));
  }
  return SELM_OK;
}

/* Required positive number. */
static int need_positive(const selm_ynode *map, const char *key, double *out) {
  NEED(map, key, selm_yaml_double(map, key, out));
  return positive(map, key, *out);
}

static int parse_bond(const selm_ynode *st, selm_scene_bond *b) {
  static const char *const keys[] = {"type", "K", "r0", "rest", NULL};
  static const char *const types[] = {"harmonic", "fene", NULL};
  selm_ynode bn;
  NEED(st, "bond", section(st, "bond", keys, &bn));
  int t = 0;
  NEED(&bn, "type", selm_yaml_enum(&bn, "type", types, &t));
  b->fene = t;
  SELM_YAML_TRY(need_positive(&bn, "K", &b->K));
  if (b->fene) {
    if (selm_yaml_has(&bn, "rest"))
      return selm_yaml_error(&bn, "rest", "a FENE bond has no rest length (give r0)");
    SELM_YAML_TRY(need_positive(&bn, "r0", &b->r0));
  } else {
    if (selm_yaml_has(&bn, "r0"))
      return selm_yaml_error(&bn, "r0", "is for FENE bonds only");
    b->rest = 0;
    SELM_YAML_TRY(selm_yaml_double(&bn, "rest", &b->rest));
    if (b->rest < 0) return selm_yaml_error(&bn, "rest", "must be >= 0");
  }
  return SELM_OK;
}

static int parse_particles(const selm_ynode *st, selm_scene_structure *x) {
  selm_ynode seq;
  NEED(st, "positions", selm_yaml_child(st, "positions", YAML_SEQUENCE_NODE, &seq));
  const size_t n = selm_yaml_seq_len(&seq);
  if (n == 0) return selm_yaml_error(st, "positions", "must list at least one position");
  x->positions = malloc(sizeof *x->positions * 3 * n);
  if (!x->positions) return selm_fail(SELM_ENOMEM, "out of memory");
  x->npositions = (int)n;
  for (size_t i = 0; i < n; i++) {
    selm_ynode it, row;
    selm_yaml_seq_item(&seq, i, &it);
    if (it.node->type != YAML_SEQUENCE_NODE || selm_yaml_seq_len(&it) != 3)
      return selm_yaml_error(&it, NULL, "a position is a list of three numbers");
    for (size_t j = 0; j < 3; j++) {
      selm_yaml_seq_item(&it, j, &row);
      SELM_YAML_TRY(selm_yaml_item_double(&row, &x->positions[3 * i + j]));
    }
  }
  SELM_YAML_TRY(vec3(st, "force", x->force));
  return SELM_OK;
}

static int parse_dimers(const selm_ynode *st, selm_scene_structure *x) {
  long count;
  NEED(st, "count", selm_yaml_long(st, "count", 1, 10000000, &count));
  x->count = (int)count;
  SELM_YAML_TRY(parse_bond(st, &x->bond));
  x->length = -1; /* equilibrium */
  selm_ynode len;
  if (selm_yaml_child(st, "length", 0, &len) == SELM_OK) {
    const char *txt = len.node->type == YAML_SCALAR_NODE
                          ? (const char *)len.node->data.scalar.value
                          : "";
    if (strcmp(txt, "equilibrium")) {
      SELM_YAML_TRY(selm_yaml_double(st, "length", &x->length));
      SELM_YAML_TRY(positive(st, "length", x->length));
      if (x->bond.fene && x->length >= x->bond.r0)
        return selm_yaml_error(st, "length", "%g is not below the FENE r0 = %g",
                               x->length, x->bond.r0);
    }
  }
  return SELM_OK;
}

static int parse_vesicle(const selm_ynode *st, selm_scene_structure *x) {
  SELM_YAML_TRY(need_positive(st, "diameter", &x->diameter));
  long level = 2;
  SELM_YAML_TRY(selm_yaml_long(st, "level", 0, 6, &level));
  x->level = (int)level;
  SELM_YAML_TRY(need_positive(st, "K_stretch", &x->K_stretch));
  SELM_YAML_TRY(need_positive(st, "K_bend", &x->K_bend));
  return SELM_OK;
}

static int parse_gel(const selm_ynode *st, selm_scene_structure *x) {
  static const char *const chain_keys[] = {"K", "rest", "bend", NULL};
  static const char *const link_keys[] = {"K", "rest", "sigma", "break", NULL};
  static const char *const angle_keys[] = {"K", "theta0", NULL};
  long chains, points = 5, links = 1;
  NEED(st, "chains", selm_yaml_long(st, "chains", 1, 1000000, &chains));
  SELM_YAML_TRY(selm_yaml_long(st, "points", 4, 64, &points));
  SELM_YAML_TRY(selm_yaml_long(st, "links_per_site", 1, 8, &links));
  x->chains = (int)chains;
  x->points = (int)points;
  x->links_per_site = (int)links;
  selm_ynode c, l, a;
  NEED(st, "chain", section(st, "chain", chain_keys, &c));
  SELM_YAML_TRY(need_positive(&c, "K", &x->chain_K));
  SELM_YAML_TRY(need_positive(&c, "rest", &x->chain_rest));
  SELM_YAML_TRY(need_positive(&c, "bend", &x->chain_bend));
  NEED(st, "link", section(st, "link", link_keys, &l));
  SELM_YAML_TRY(need_positive(&l, "K", &x->link_K));
  SELM_YAML_TRY(need_positive(&l, "rest", &x->link_rest));
  SELM_YAML_TRY(need_positive(&l, "sigma", &x->link_sigma));
  x->link_break = 3.0;
  SELM_YAML_TRY(selm_yaml_double(&l, "break", &x->link_break));
  SELM_YAML_TRY(positive(&l, "break", x->link_break));
  NEED(st, "angle", section(st, "angle", angle_keys, &a));
  SELM_YAML_TRY(need_positive(&a, "K", &x->angle_K));
  double deg = 70.0;
  SELM_YAML_TRY(selm_yaml_double(&a, "theta0", &deg));
  if (!(deg > 0 && deg < 180))
    return selm_yaml_error(&a, "theta0", "must lie in (0, 180) degrees (got %g)", deg);
  x->angle_theta0 = deg * M_PI / 180.0;
  /* closure: links between free sites the tree left near each other (build_gel.c) */
  static const char *const closure_keys[] = {"tolerance", NULL};
  selm_ynode cl;
  const int rc = section(st, "closure", closure_keys, &cl);
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (rc) return rc;
  x->closure = true;
  x->closure_tolerance = 1.0;
  SELM_YAML_TRY(selm_yaml_double(&cl, "tolerance", &x->closure_tolerance));
  SELM_YAML_TRY(positive(&cl, "tolerance", x->closure_tolerance));
  if (!(x->closure_tolerance < x->link_break))
    return selm_yaml_error(
        &cl, "tolerance", "must be below link.break = %g (a link past it breaks at once)",
        x->link_break);
  return SELM_OK;
}

static int parse_structures(const selm_ynode *root, selm_scene *s) {
  static const char *const types[] = {"particles", "dimers", "vesicle",
                                      "gel",       "file",   NULL};
  static const char *const keys[][12] = {
      {"type", "positions", "force", NULL},
      {"type", "count", "bond", "length", "seed", NULL},
      {"type", "diameter", "level", "K_stretch", "K_bend", "center", NULL},
      {"type", "chains", "points", "links_per_site", "chain", "link", "angle", "closure",
       "center", "seed", NULL},
      {"type", "path", NULL}};
  selm_ynode seq;
  int rc = selm_yaml_child(root, "structures", YAML_SEQUENCE_NODE, &seq);
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (rc) return rc;
  const size_t n = selm_yaml_seq_len(&seq);
  if (n == 0) return selm_yaml_error(root, "structures", "is an empty list");
  s->structures = calloc(n, sizeof *s->structures);
  if (!s->structures) return selm_fail(SELM_ENOMEM, "out of memory");
  s->nstructures = (int)n;
  for (size_t i = 0; i < n; i++) {
    selm_scene_structure *x = &s->structures[i];
    selm_ynode st;
    selm_yaml_seq_item(&seq, i, &st);
    snprintf(x->key, sizeof x->key, "structures[%zu]", i);
    if (st.node->type != YAML_MAPPING_NODE)
      return selm_yaml_error(&st, NULL, "a structure is a mapping with a type");
    int type = 0;
    NEED(&st, "type", selm_yaml_enum(&st, "type", types, &type));
    x->type = (selm_struct_type)type;
    SELM_YAML_TRY(selm_yaml_keys(&st, keys[type]));
    rc = vec3(&st, "center", x->center);
    if (rc && rc != SELM_YAML_ABSENT) return rc;
    x->has_center = rc == SELM_OK;
    long seed = 1;
    SELM_YAML_TRY(selm_yaml_long(&st, "seed", 0, 9223372036854775807L, &seed));
    x->seed = (unsigned long long)seed;
    switch (x->type) {
    case SELM_STRUCT_PARTICLES:
      SELM_YAML_TRY(parse_particles(&st, x));
      break;
    case SELM_STRUCT_DIMERS:
      SELM_YAML_TRY(parse_dimers(&st, x));
      break;
    case SELM_STRUCT_VESICLE:
      SELM_YAML_TRY(parse_vesicle(&st, x));
      break;
    case SELM_STRUCT_GEL:
      SELM_YAML_TRY(parse_gel(&st, x));
      break;
    case SELM_STRUCT_FILE: {
      char *p = NULL;
      NEED(&st, "path", selm_yaml_string(&st, "path", &p));
      x->path = resolve(s->file, p);
      free(p);
      if (!x->path) return selm_fail(SELM_ENOMEM, "out of memory");
      SELM_YAML_TRY(readable_file(&st, "path", x->path));
      break;
    }
    }
  }
  return SELM_OK;
}

/* The bound on a T > 0 fixed step's strain with structures (which needs the noise
 * scheme and the structures parsed). The step is split at the remaps inside it, so the
 * lattice strain stays within +-1/2 (integrators/sim.c fixed_step), but exp moves the
 * structures by W, the thermal velocity's integral over the step, with the rate and
 * the constraint frozen at their part's averages (integrators/splitting.c): the
 * sheared lattice turns the constraint within a part, and the structures diffuse a
 * little too slowly, more so the more strain a step. exp tracers at a_min h = 154
 * (test_tracer_diffusion) read D_y against kT <M_yy> -0.5 +- 0.5% at 0.47 a step,
 * -0.9 +- 0.5% at 0.97 and -2.1 +- 0.5% at 4; the mode-sum model of these formulas
 * (tests/studies/tracer_shear_model.py) puts them at -0.6%, -1.0% and -2.0%, of which
 * -0.24% is the step's finite a h, as without shear. 1/2 keeps the bias where 1/4 kept
 * it before the steps were split (-0.6%; then -4.5% at 0.97, -37% at 4: the step was
 * taken whole on its branch, up to a lattice strain of 1/2 + the strain a step, where
 * the stencils' mobility is lower). The fluid's noise alone holds its covariance to
 * the scene's general bound of 4 (test_noise_components: fdt and exp at 3.7). */
static int parse_noise_step_bounds(const selm_ynode *root, const selm_scene *s) {
  if (s->temperature == 0 || s->overdamped || !s->nstructures) return SELM_OK;
  return strain_per_step(root, s, 0.5,
                         "past it the structures diffuse too slowly, by about 0.6% at "
                         "1/2, 1% at 1 and 2% at 4: the noise that moves them freezes "
                         "the shear over a step");
}

static int parse_coupling(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"kernel_width", NULL};
  selm_ynode c;
  s->kernel_width = 1;
  int rc = section(root, "coupling", keys, &c);
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (rc) return rc;
  long w = 1;
  SELM_YAML_TRY(selm_yaml_long(&c, "kernel_width", 1, 4, &w));
  s->kernel_width = (int)w;
  /* a support wider than the box wraps onto itself: the periodic sum of the kernel
   * flattens towards a uniform force, which the held k = 0 mode cancels */
  int nmin = s->n[0];
  for (int j = 1; j < 3; j++)
    if (s->n[j] < nmin) nmin = s->n[j];
  if (4 * w > nmin)
    return selm_yaml_error(&c, "kernel_width",
                           "%ld spans %ld nodes, more than the grid's %d in its smallest "
                           "direction",
                           w, 4 * w, nmin);
  return SELM_OK;
}

static int parse_fft(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"planner", NULL};
  static const char *const planners[] = {"estimate", "measure", "patient", NULL};
  selm_ynode f;
  s->fft_planner = SELM_FFT_MEASURE;
  int rc = section(root, "fft", keys, &f);
  if (rc == SELM_YAML_ABSENT) return SELM_OK;
  if (rc) return rc;
  int p = SELM_FFT_MEASURE;
  SELM_YAML_TRY(selm_yaml_enum(&f, "planner", planners, &p));
  s->fft_planner = (selm_fft_planner)p;
  return SELM_OK;
}

/* sweep: the parameter must already be in the scene (its base value, which also
 * fixes where the value goes in the text), and the values are a list or a range. */
static int parse_sweep_values(const selm_ynode *sw, selm_scene *s) {
  static const char *const spacings[] = {"log", "linear", NULL};
  const bool list = selm_yaml_has(sw, "values");
  const bool range = selm_yaml_has(sw, "from") || selm_yaml_has(sw, "to") ||
                     selm_yaml_has(sw, "points") || selm_yaml_has(sw, "spacing");
  if (list == range)
    return selm_yaml_error(sw, "values",
                           list ? "a list (values) and a range (from, to, points, "
                                  "spacing) exclude each other: give one"
                                : "give either values (a list) or from, to and points");
  if (list) {
    selm_ynode seq;
    SELM_YAML_TRY(selm_yaml_child(sw, "values", YAML_SEQUENCE_NODE, &seq));
    const size_t n = selm_yaml_seq_len(&seq);
    if (n < 1 || n > 10000)
      return selm_yaml_error(sw, "values", "must hold 1 to 10000 numbers (got %zu)", n);
    if (!(s->sweep.values = malloc(n * sizeof(double))))
      return selm_fail(SELM_ENOMEM, "out of memory");
    s->sweep.nvalues = (int)n;
    for (size_t i = 0; i < n; i++) {
      selm_ynode it;
      selm_yaml_seq_item(&seq, i, &it);
      SELM_YAML_TRY(selm_yaml_item_double(&it, &s->sweep.values[i]));
    }
    return SELM_OK;
  }
  double from, to;
  long points;
  int spacing = 0;
  NEED(sw, "from", selm_yaml_double(sw, "from", &from));
  NEED(sw, "to", selm_yaml_double(sw, "to", &to));
  NEED(sw, "points", selm_yaml_long(sw, "points", 2, 10000, &points));
  SELM_YAML_TRY(selm_yaml_enum(sw, "spacing", spacings, &spacing));
  if (spacing == 0) {
    SELM_YAML_TRY(positive(sw, "from", from));
    SELM_YAML_TRY(positive(sw, "to", to));
  }
  if (!(s->sweep.values = malloc((size_t)points * sizeof(double))))
    return selm_fail(SELM_ENOMEM, "out of memory");
  s->sweep.nvalues = (int)points;
  for (long i = 0; i < points; i++) {
    const double u = (double)i / (double)(points - 1);
    s->sweep.values[i] = i == points - 1 ? to
                         : spacing == 0  ? from * pow(to / from, u)
                                         : from + u * (to - from);
  }
  return SELM_OK;
}

static int parse_sweep(const selm_ynode *root, selm_scene *s) {
  static const char *const keys[] = {"parameter", "from",      "to",
                                     "points",    "spacing",   "values",
                                     "directory", "transient", NULL};
  selm_ynode sw, at;
  s->sweep.transient = -1;
  int rc = section(root, "sweep", keys, &sw);
  if (rc) return rc;
  NEED(&sw, "parameter", selm_yaml_string(&sw, "parameter", &s->sweep.parameter));
  const char *p = s->sweep.parameter;
  if (!strncmp(p, "sweep", 5) && (p[5] == '.' || p[5] == '\0'))
    return selm_yaml_error(&sw, "parameter", "cannot sweep the sweep section itself");
  if (selm_yaml_locate(root, p, &at))
    return selm_yaml_error(&sw, "parameter",
                           "'%s' is not in the scene: give it its base value there", p);
  if (at.node->type != YAML_SCALAR_NODE ||
      at.node->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
    return selm_yaml_error(&sw, "parameter", "'%s' is not a number in the scene", p);
  double base;
  SELM_YAML_TRY(selm_yaml_item_double(&at, &base));
  selm_yaml_node_span(&at, &s->sweep.span[0], &s->sweep.span[1]);
  if (s->text[s->sweep.span[0]] == '&') /* each point rewrites the value's bytes */
    return selm_yaml_error(&sw, "parameter",
                           "'%s' carries an anchor (&): sweep a value without anchors "
                           "or aliases",
                           p);
  SELM_YAML_TRY(
      selm_yaml_pair_span(root, "sweep", &s->sweep.section[0], &s->sweep.section[1]));
  SELM_YAML_TRY(parse_sweep_values(&sw, s));
  SELM_YAML_TRY(selm_yaml_string(&sw, "directory", &s->sweep.directory));
  rc = selm_yaml_double(&sw, "transient", &s->sweep.transient);
  if (rc == SELM_OK && !(s->sweep.transient >= 0))
    return selm_yaml_error(&sw, "transient",
                           "must be >= 0 (a time), or left out to detect it");
  return rc == SELM_YAML_ABSENT ? SELM_OK : rc;
}

static int parse_document(selm_yaml *y, selm_scene *s) {
  static const char *const keys[] = {
      "name",       "units",      "regime",   "grid", "fluid",  "temperature",
      "shear",      "integrator", "noise",    "run",  "output", "initial",
      "checkpoint", "structures", "coupling", "fft",  "sweep",  NULL};
  selm_ynode root;
  SELM_YAML_TRY(selm_yaml_root(y, &root));
  SELM_YAML_TRY(selm_yaml_keys(&root, keys));
  SELM_YAML_TRY(selm_yaml_string(&root, "name", &s->name));
  enum { NAME_MAX_CHARS = 1000 }; /* an HDF5 attribute of every output */
  if (s->name && strlen(s->name) > NAME_MAX_CHARS)
    return selm_yaml_error(&root, "name", "is longer than %d characters", NAME_MAX_CHARS);
  SELM_YAML_TRY(parse_units(&root, s));
  SELM_YAML_TRY(parse_regime(&root, s));
  SELM_YAML_TRY(parse_grid(&root, s));
  SELM_YAML_TRY(parse_fluid(&root, s));
  SELM_YAML_TRY(parse_temperature(&root, s));
  SELM_YAML_TRY(parse_shear(&root, s));
  SELM_YAML_TRY(parse_integrator(&root, s));
  SELM_YAML_TRY(parse_noise(&root, s));
  SELM_YAML_TRY(parse_run(&root, s));
  SELM_YAML_TRY(parse_output(&root, s));
  SELM_YAML_TRY(parse_initial(&root, s));
  SELM_YAML_TRY(parse_checkpoint(&root, s));
  SELM_YAML_TRY(parse_structures(&root, s));
  SELM_YAML_TRY(parse_noise_step_bounds(&root, s));
  SELM_YAML_TRY(parse_coupling(&root, s));
  SELM_YAML_TRY(parse_fft(&root, s));
  SELM_YAML_TRY(parse_sweep(&root, s));
  return SELM_OK;
}

int selm_scene_parse(const char *label, const char *text, size_t len, selm_scene *s) {
  memset(s, 0, sizeof *s);
  /* A UTF-8 byte order mark is not part of the scene: libyaml skips it, and the
   * character offsets of its marks (the sweep points' rewriting, the tag check) would
   * count it. */
  if (len >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3)) {
    text += 3;
    len -= 3;
  }
  s->file = strdup(label);
  s->text = malloc(len + 1);
  if (!s->file || !s->text) {
    selm_scene_free(s);
    return selm_fail(SELM_ENOMEM, "out of memory");
  }
  memcpy(s->text, text, len);
  s->text[len] = '\0';
  const size_t nul = strlen(s->text);
  if (nul != len) {
    const int line = selm_yaml_line_at(s->text, len, nul);
    selm_scene_free(s);
    return selm_fail(SELM_EINVAL, "%s:%d: the scene contains a NUL byte", label, line);
  }
  selm_yaml y;
  int rc = selm_yaml_open(&y, s->file, s->text, len);
  if (!rc) rc = parse_document(&y, s);
  s->lines = y.lines;
  s->nlines = y.nlines;
  y.lines = NULL;
  selm_yaml_close(&y);
  if (rc) selm_scene_free(s);
  return rc;
}

int selm_scene_load(const char *path, selm_scene *s) {
  memset(s, 0, sizeof *s);
  char *text;
  size_t len;
  SELM_TRY(selm_file_read(path, "the scene file", &text, &len));
  const int rc = selm_scene_parse(path, text, len, s);
  free(text);
  return rc;
}

void selm_scene_free(selm_scene *s) {
  free(s->file);
  free(s->text);
  free(s->name);
  free(s->integrator.table);
  free(s->output.file);
  free(s->initial.modes);
  free(s->initial.file);
  free(s->checkpoint.file);
  for (int i = 0; i < s->nstructures; i++) {
    free(s->structures[i].positions);
    free(s->structures[i].path);
  }
  free(s->structures);
  free(s->sweep.parameter);
  free(s->sweep_point.parameter);
  free(s->sweep.values);
  free(s->sweep.directory);
  free(s->lines);
  memset(s, 0, sizeof *s);
}

int selm_scene_line(const selm_scene *s, const char *key) {
  char path[SELM_KEY_PATH];
  snprintf(path, sizeof path, "%s", key);
  for (;;) {
    const size_t n = strlen(path);
    for (int i = 0; i < s->nlines; i++)
      if (!strcmp(s->lines[i].path, path)) return s->lines[i].line;
    /* a list item's line is that of its first key */
    for (int i = 0; n && path[n - 1] == ']' && i < s->nlines; i++)
      if (!strncmp(s->lines[i].path, path, n) && s->lines[i].path[n] == '.')
        return s->lines[i].line;
    char *cut = strrchr(path, '.'), *item = strrchr(path, '[');
    if (item && (!cut || item > cut)) cut = item;
    if (!cut) return 0;
    *cut = '\0';
  }
}

int selm_scene_error(const selm_scene *s, const char *key, const char *fmt, ...) {
  char reason[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(reason, sizeof reason, fmt, ap);
  va_end(ap);
  return selm_fail(SELM_EINVAL, "%s:%d: %s: %s", s->file, selm_scene_line(s, key), key,
                   reason);
}

void selm_scene_format_number(double x, char *buf, size_t cap) {
  if (x == floor(x) && fabs(x) < 1e15) {
    snprintf(buf, cap, "%.0f", x);
    return;
  }
  for (int prec = 1; prec <= 17; prec++) {
    snprintf(buf, cap, "%.*g", prec, x);
    if (strtod(buf, NULL) == x) return;
  }
}

int selm_scene_sweep_point(const selm_scene *base, int i, selm_scene *point) {
  memset(point, 0, sizeof *point);
  if (!base->sweep.parameter || i < 0 || i >= base->sweep.nvalues)
    return selm_fail(SELM_EINVAL, "%s: no sweep point %d", base->file, i);
  char value[32];
  selm_scene_format_number(base->sweep.values[i], value, sizeof value);
  const size_t a = base->sweep.span[0], b = base->sweep.span[1], len = strlen(base->text);
  const size_t n = a + strlen(value) + (len - b);
  char *text = malloc(n + 1);
  if (!text) return selm_fail(SELM_ENOMEM, "out of memory");
  snprintf(text, n + 1, "%.*s%s%s", (int)a, base->text, value, base->text + b);
  /* blank the sweep section (which never holds the value: it cannot be swept) */
  const long shift = a < base->sweep.section[0] ? (long)n - (long)len : 0;
  for (size_t k = base->sweep.section[0]; k < base->sweep.section[1]; k++)
    if (text[k + shift] != '\n') text[k + shift] = ' ';
  int rc = selm_scene_parse(base->file, text, n, point);
  free(text);
  if (rc == SELM_EINVAL) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", selm_last_error());
    rc = selm_fail(SELM_EINVAL, "%s (sweep point %d: %s = %s)", msg, i,
                   base->sweep.parameter, value);
  }
  if (!rc) {
    point->sweep_point.index = i;
    point->sweep_point.value = base->sweep.values[i];
    if (!(point->sweep_point.parameter = strdup(base->sweep.parameter))) {
      selm_scene_free(point);
      rc = selm_fail(SELM_ENOMEM, "out of memory");
    }
  }
  return rc;
}
