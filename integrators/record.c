#include "record.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "error.h"
#include "selm_version.h"
#include "stress.h"
#include "topology.h"

/* The bond graph of each gel and structure file as built (models/topology.h), as
 * attributes of /particles/networks/<k>, k the structure's index in the scene. */
static int write_networks(selm_h5 *h, const selm_sim *sim) {
  const selm_scene *sc = sim->scene;
  bool any = false;
  for (int k = 0; k < sc->nstructures; k++) {
    const selm_struct_type type = sc->structures[k].type;
    if (!selm_topology_describes(type)) continue;
    if (!any) SELM_TRY(selm_h5_group(h, "/particles/networks"));
    any = true;
    selm_topology t;
    SELM_TRY(selm_topology_compute(&sim->structures, &sim->fluid.lat, k,
                                   sim->structures.x0, &t));
    char g[64], axes[4] = "";
    snprintf(g, sizeof g, "/particles/networks/%d", k);
    for (int c = 0, n = 0; c < 3; c++)
      if (t.axes & 1 << c) axes[n++] = "xyz"[c];
    SELM_TRY(selm_h5_group(h, g));
    SELM_TRY(selm_h5_attr_long(h, g, "particles", t.particles));
    SELM_TRY(selm_h5_attr_long(h, g, "bonds", t.bonds));
    SELM_TRY(selm_h5_attr_long(h, g, "pieces", t.pieces));
    SELM_TRY(selm_h5_attr_long(h, g, "loops", t.cycle_rank));
    SELM_TRY(selm_h5_attr_long(h, g, "winding_rank", t.winding_rank));
    SELM_TRY(selm_h5_attr_string(h, g, "winds_along", axes));
  }
  return SELM_OK;
}

static int write_metadata(selm_record *r, const selm_sim *sim) {
  const selm_scene *sc = sim->scene;
  const selm_fluid *f = &sim->fluid;
  const char *method = selm_sim_method(sim);
  selm_h5 *h = &r->h5;
  char now[64];
  const time_t t = time(NULL);
  strftime(now, sizeof now, "%Y-%m-%dT%H:%M:%SZ", gmtime(&t));
  SELM_TRY(selm_h5_attr_string(h, "/", "selm_version", SELM_VERSION));
  SELM_TRY(selm_h5_attr_string(h, "/", "selm_git", SELM_GIT_DESCRIBE));
  SELM_TRY(selm_h5_attr_string(h, "/", "created", now));
  SELM_TRY(selm_h5_attr_string(h, "/", "scene_file", sc->file));
  SELM_TRY(selm_h5_attr_string(h, "/", "name", sc->name ? sc->name : ""));
  SELM_TRY(selm_h5_attr_string(h, "/", "status", "running"));
  SELM_TRY(selm_h5_attr_string(h, "/", "run_id", sim->run_id));
  SELM_TRY(selm_h5_dataset_string(h, "/scene", sc->text));
  if (sc->sweep_point.parameter) { /* a point of selm sweep: which one */
    SELM_TRY(selm_h5_attr_string(h, "/", "sweep_parameter", sc->sweep_point.parameter));
    SELM_TRY(selm_h5_attr_long(h, "/", "sweep_index", sc->sweep_point.index));
    SELM_TRY(selm_h5_attr_double(h, "/", "sweep_value", sc->sweep_point.value));
  }

  const selm_units *u = &sc->units;
  SELM_TRY(selm_h5_group(h, "/units"));
  SELM_TRY(selm_h5_attr_string(h, "/units", "system", u->name));
  SELM_TRY(selm_h5_attr_string(h, "/units", "length", u->length));
  SELM_TRY(selm_h5_attr_string(h, "/units", "time", u->time));
  SELM_TRY(selm_h5_attr_string(h, "/units", "mass", u->mass));
  SELM_TRY(selm_h5_attr_string(h, "/units", "temperature", u->temperature));
  SELM_TRY(selm_h5_attr_double(h, "/units", "k_B", u->kB));

  const selm_lattice *lat = &f->lat;
  SELM_TRY(selm_h5_group(h, "/grid"));
  SELM_TRY(selm_h5_attr_ints(h, "/grid", "N", lat->n, 3));
  SELM_TRY(selm_h5_attr_double(h, "/grid", "dx", lat->dx));
  SELM_TRY(selm_h5_attr_doubles(h, "/grid", "L", lat->len, 3));
  /* the height where U vanishes (fluid.h), 0; earlier versions wrote
   * (N3 - 1) dx / 2, so readers that use it read either */
  SELM_TRY(selm_h5_attr_double(h, "/grid", "zbar", 0.0));
  SELM_TRY(selm_h5_attr_string(
      h, "/grid", "nodes", "q = (i, j, k) dx on the sheared lattice; lab x = q1 + s q3"));

  SELM_TRY(selm_h5_group(h, "/fluid"));
  SELM_TRY(selm_h5_attr_double(h, "/fluid", "viscosity", f->mu));
  SELM_TRY(selm_h5_attr_double(h, "/fluid", "density", f->rho));
  SELM_TRY(selm_h5_attr_double(h, "/fluid", "temperature", sc->temperature));

  SELM_TRY(selm_h5_group(h, "/shear"));
  SELM_TRY(
      selm_h5_attr_string(h, "/shear", "protocol", selm_shear_kind_name(f->shear.kind)));
  SELM_TRY(selm_h5_attr_double(h, "/shear", "rate", f->shear.rate));
  SELM_TRY(selm_h5_attr_double(h, "/shear", "amplitude", f->shear.amplitude));
  SELM_TRY(selm_h5_attr_double(h, "/shear", "omega", f->shear.omega));
  SELM_TRY(
      selm_h5_attr_string(h, "/shear", "start", sc->start_at_rest ? "rest" : "sheared"));
  SELM_TRY(selm_h5_attr_string(h, "/shear", "background",
                               "U = shear_rate(t) (z - zbar) e_x; velocity = w + U"));

  if (sc->temperature > 0) {
    static const char *const schemes[] = {"fdt", "em", "exp"};
    SELM_TRY(selm_h5_group(h, "/noise"));
    SELM_TRY(selm_h5_attr_long(h, "/noise", "seed", (long)sc->noise.seed));
    if (sc->overdamped) {
      SELM_TRY(selm_h5_attr_string(h, "/noise", "scheme", "brownian"));
    } else {
      SELM_TRY(selm_h5_attr_string(h, "/noise", "scheme", schemes[sc->noise.scheme]));
      SELM_TRY(selm_h5_attr_double(h, "/noise", "base_step", sc->noise.base_step));
      SELM_TRY(selm_h5_attr_double(
          h, "/noise", "C0", u->kB * sc->temperature / (f->rho * pow(f->lat.dx, 3))));
    }
  }
  SELM_TRY(selm_h5_group(h, "/integrator"));
  SELM_TRY(selm_h5_attr_string(h, "/integrator", "method", method));
  SELM_TRY(selm_h5_attr_double(h, "/integrator", "step", sc->integrator.step));
  SELM_TRY(selm_h5_attr_double(h, "/integrator", "rtol", sc->integrator.rtol));
  SELM_TRY(selm_h5_attr_double(h, "/integrator", "atol", sc->integrator.atol));
  if (sim->have_structures) {
    const selm_structures *st = &sim->structures;
    SELM_TRY(selm_h5_group(h, "/particles"));
    SELM_TRY(selm_h5_attr_long(h, "/particles", "count", (long)st->np));
    SELM_TRY(
        selm_h5_attr_long(h, "/particles", "kernel_width", sim->coupling.kernel.width));
    double *owner = malloc(sizeof *owner * st->np);
    if (!owner) return selm_fail(SELM_ENOMEM, "out of memory");
    for (size_t i = 0; i < st->np; i++) owner[i] = st->owner[i];
    const int rc = selm_h5_dataset_doubles(h, "/particles/structure", owner, st->np);
    free(owner);
    SELM_TRY(rc);
    for (int k = 0; k < SELM_IX_KINDS; k++) {
      char name[64];
      snprintf(name, sizeof name, "interactions_%s", selm_ix_name((selm_ix_kind)k));
      SELM_TRY(selm_h5_attr_long(h, "/particles", name, (long)st->ix[k].n));
    }
    SELM_TRY(write_networks(h, sim));
  }
  return SELM_OK;
}

enum { BASE_COLS = 8, MAX_COLS = BASE_COLS + SELM_IX_KINDS + 1 + 6 + 1 + 6 };

/* Whether structure k of the scene is a set of dimers (into is_dimers[k]); any. */
static bool dimer_structures(const selm_scene *sc, unsigned char *is_dimers) {
  bool any = false;
  for (int k = 0; k < sc->nstructures; k++) {
    if (is_dimers) is_dimers[k] = sc->structures[k].type == SELM_STRUCT_DIMERS;
    any |= sc->structures[k].type == SELM_STRUCT_DIMERS;
  }
  return any;
}

/* The time-series columns and their units: the fluid's (with the solvent stress
 * mu shear_rate), then with structures the energy per kind, the polymer stress of
 * the cut-plane estimator, the count of broken bonds, and with dimers their
 * orientation tensor M = <z z^T>. */
typedef struct {
  const char *names[MAX_COLS], *units[MAX_COLS];
  int n;
  char energy[64], rate[32], stress[64], area[32];
  char kind[SELM_IX_KINDS][48];
} columns;

static void make_columns(const selm_sim *sim, columns *c) {
  const selm_units *u = &sim->scene->units;
  selm_units_text(u, 1, 2, -2, c->energy, sizeof c->energy);
  selm_units_text(u, 0, 0, -1, c->rate, sizeof c->rate);
  selm_units_text(u, 1, -1, -2, c->stress, sizeof c->stress);
  selm_units_text(u, 0, 2, 0, c->area, sizeof c->area);
  static const char *const base[BASE_COLS] = {"step",           "t",
                                              "strain",         "strain_lattice",
                                              "shear_rate",     "kinetic_energy",
                                              "max_divergence", "solvent_stress_xz"};
  const char *const bu[BASE_COLS] = {"1",     u->time,   "1",     "1",
                                     c->rate, c->energy, c->rate, c->stress};
  static const char *const orient[6] = {"orientation_xx", "orientation_yy",
                                        "orientation_zz", "orientation_xy",
                                        "orientation_xz", "orientation_yz"};
  static const char *const tau[6] = {"stress_xx", "stress_yy", "stress_zz",
                                     "stress_xy", "stress_xz", "stress_yz"};
  c->n = 0;
  for (int k = 0; k < BASE_COLS; k++) {
    c->names[c->n] = base[k];
    c->units[c->n++] = bu[k];
  }
  if (!sim->have_structures) return;
  for (int k = 0; k < SELM_IX_KINDS; k++) {
    snprintf(c->kind[k], sizeof c->kind[k], "energy_%s", selm_ix_name((selm_ix_kind)k));
    c->names[c->n] = c->kind[k];
    c->units[c->n++] = c->energy;
  }
  c->names[c->n] = "potential_energy";
  c->units[c->n++] = c->energy;
  for (int k = 0; k < 6; k++) {
    c->names[c->n] = tau[k];
    c->units[c->n++] = c->stress;
  }
  c->names[c->n] = "bond_breaks";
  c->units[c->n++] = "1";
  if (!dimer_structures(sim->scene, NULL)) return;
  for (int k = 0; k < 6; k++) {
    c->names[c->n] = orient[k];
    c->units[c->n++] = c->area;
  }
}

static const char *const snap_cols[] = {"step", "t", "strain", "strain_lattice"};
static const char *const break_cols[] = {"t", "step", "i", "j", "r"};

/* A fresh file: metadata and empty tables. */
static int create_tables(selm_record *r, selm_sim *sim, const columns *c) {
  const selm_units *u = &sim->scene->units;
  const selm_fluid *f = &sim->fluid;
  char vel[48], len[16];
  selm_units_text(u, 0, 1, -1, vel, sizeof vel);
  snprintf(len, sizeof len, "%s", u->length);
  SELM_TRY(write_metadata(r, sim));
  SELM_TRY(
      selm_h5_series_open(&r->h5, "/timeseries", c->n, c->names, c->units, &r->series));
  const char *const snap_units[] = {"1", u->time, "1", "1"};
  SELM_TRY(
      selm_h5_series_open(&r->h5, "/fields", 4, snap_cols, snap_units, &r->snap_meta));
  const hsize_t dims[4] = {3, (hsize_t)f->lat.n[0], (hsize_t)f->lat.n[1],
                           (hsize_t)f->lat.n[2]};
  SELM_TRY(selm_h5_frames_open(&r->h5, "/fields/velocity", 4, dims, &r->velocity));
  SELM_TRY(selm_h5_attr_string(&r->h5, "/fields/velocity", "units", vel));
  SELM_TRY(selm_h5_attr_string(&r->h5, "/fields/velocity", "layout",
                               "(snapshot, component, i, j, k): w = velocity - U at node "
                               "(i, j, k) of the sheared lattice"));
  if (!sim->have_structures) return SELM_OK;
  const hsize_t pd[2] = {sim->structures.np, 3};
  SELM_TRY(selm_h5_frames_open(&r->h5, "/particles/positions", 2, pd, &r->positions));
  SELM_TRY(selm_h5_attr_string(&r->h5, "/particles/positions", "units", len));
  SELM_TRY(selm_h5_attr_string(&r->h5, "/particles/positions", "layout",
                               "(row of /timeseries, particle, xyz): unwrapped lab "
                               "positions (continuous across Lees-Edwards boundaries)"));
  const char *const bunits[] = {u->time, "1", "1", "1", len};
  return selm_h5_series_open(&r->h5, "/events/bond_breaks", 5, break_cols, bunits,
                             &r->breaks);
}

/* How many leading entries of the 1-D dataset path are < limit (or <= if inclusive). */
static int count_before(hid_t file, const char *path, double limit, bool inclusive,
                        hsize_t *n, double *last) {
  hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return selm_fail(SELM_EIO, "the earlier output has no %s", path);
  hid_t sp = H5Dget_space(d);
  const hssize_t len = H5Sget_simple_extent_npoints(sp);
  double *v = malloc(sizeof *v * (size_t)(len > 0 ? len : 1));
  int rc = v ? SELM_OK : selm_fail(SELM_ENOMEM, "out of memory");
  if (!rc && len > 0 &&
      H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0)
    rc = selm_fail(SELM_EIO, "cannot read %s", path);
  hsize_t k = 0;
  while (!rc && (hssize_t)k < len && (inclusive ? v[k] <= limit : v[k] < limit)) k++;
  *n = k;
  if (last) *last = k > 0 ? v[k - 1] : -1;
  free(v);
  H5Sclose(sp);
  H5Dclose(d);
  return rc;
}

/* An earlier output continued at the simulation's step: everything recorded from
 * that step on is dropped, since the resumed run records it again. */
static int reopen_tables(selm_record *r, selm_sim *sim, const columns *c) {
  const hid_t f = r->h5.file;
  const double step = (double)sim->step;
  hsize_t rows, frames, breaks = 0;
  double last_row;
  SELM_TRY(count_before(f, "/timeseries/step", step, false, &rows, &last_row));
  SELM_TRY(count_before(f, "/fields/step", step, false, &frames, NULL));
  r->last_row_step = (long)last_row;
  SELM_TRY(
      selm_h5_series_reopen(&r->h5, "/timeseries", c->n, c->names, rows, &r->series));
  SELM_TRY(selm_h5_series_reopen(&r->h5, "/fields", 4, snap_cols, frames, &r->snap_meta));
  SELM_TRY(selm_h5_frames_reopen(&r->h5, "/fields/velocity", frames, &r->velocity));
  if (sim->have_structures) {
    SELM_TRY(count_before(f, "/events/bond_breaks/step", step, true, &breaks, NULL));
    SELM_TRY(selm_h5_frames_reopen(&r->h5, "/particles/positions", rows, &r->positions));
    SELM_TRY(selm_h5_series_reopen(&r->h5, "/events/bond_breaks", 5, break_cols, breaks,
                                   &r->breaks));
  }
  /* last: a reopening that failed leaves the earlier status */
  char note[128];
  snprintf(note, sizeof note, "running (resumed at step %ld)", sim->step);
  return selm_h5_attr_string(&r->h5, "/", "status", note);
}

/* /continuations/<k>: who continued the file in place, from which step, with which
 * scene (the file's /scene and root attributes stay the first process's). */
static int log_continuation(selm_record *r, const selm_sim *sim) {
  selm_h5 *h = &r->h5;
  SELM_TRY(selm_h5_group(h, "/continuations"));
  H5G_info_t info;
  const hid_t g = H5Gopen2(h->file, "/continuations", H5P_DEFAULT);
  const herr_t e = g < 0 ? -1 : H5Gget_info(g, &info);
  if (g >= 0) H5Gclose(g);
  if (e < 0) return selm_fail(SELM_EIO, "%s: cannot read /continuations", h->part);
  char path[64], now[64];
  snprintf(path, sizeof path, "/continuations/%llu", (unsigned long long)info.nlinks);
  const time_t t = time(NULL);
  strftime(now, sizeof now, "%Y-%m-%dT%H:%M:%SZ", gmtime(&t));
  char scene[80];
  snprintf(scene, sizeof scene, "%s/scene", path);
  SELM_TRY(selm_h5_dataset_string(h, scene, sim->scene->text));
  SELM_TRY(selm_h5_attr_long(h, path, "first_step", sim->step));
  SELM_TRY(selm_h5_attr_string(h, path, "created", now));
  SELM_TRY(selm_h5_attr_string(h, path, "selm_version", SELM_VERSION));
  SELM_TRY(selm_h5_attr_string(h, path, "selm_git", SELM_GIT_DESCRIBE));
  return selm_h5_attr_string(h, path, "scene_file", sim->scene->file);
}

int selm_record_check_continuation(const char *path, const char *checkpoint) {
  char part[4096];
  snprintf(part, sizeof part, "%s.part", path);
  const bool have_out = access(path, F_OK) == 0, have_part = access(part, F_OK) == 0;
  if (have_out && have_part)
    return selm_fail(SELM_EINVAL,
                     "both %s and %s exist (a run started over the output with --force "
                     "and killed?): which one to continue is not clear; move the other "
                     "away, or write the continuation to another file with -o",
                     path, part);
  const char *file = have_out ? path : part;
  hid_t f, c;
  if (selm_h5_open_read(file, &f))
    return selm_fail(
        SELM_EIO,
        "%s: the earlier output cannot be opened to continue it (another "
        "program has it open, or a kill while writing damaged it); write the "
        "continuation to another file with -o",
        file);
  if (selm_h5_open_read(checkpoint, &c)) {
    H5Fclose(f);
    return SELM_EIO;
  }
  char *mine = NULL, *theirs = NULL;
  long rows_then = -1;
  hsize_t rows;
  double last_row = -1;
  int rc = selm_h5_read_attr_string(c, "/checkpoint", "run_id", &theirs);
  if (!rc && selm_h5_read_attr_string(f, "/", "run_id", &mine))
    rc = selm_fail(SELM_EINVAL,
                   "%s has no run_id: it was not written by this selm version, and "
                   "cannot be continued; write the continuation to another file with -o",
                   file);
  if (!rc) rc = selm_h5_read_attr_long(c, "/checkpoint", "output_row_step", &rows_then);
  if (!rc) rc = count_before(f, "/timeseries/step", INFINITY, false, &rows, &last_row);
  if (!rc && strcmp(mine, theirs))
    rc = selm_fail(SELM_EINVAL,
                   "%s was not written by the run of the checkpoint %s (run_id %s there, "
                   "%s here): continuing it would join two runs; write the continuation "
                   "to another file with -o",
                   file, checkpoint, theirs, mine);
  else if (!rc && last_row < rows_then)
    rc = selm_fail(
        SELM_EINVAL,
        "%s ends at step %.0f, but the checkpoint %s was written when its run's "
        "output had rows up to step %ld: continuing it would leave out the steps "
        "between; write the continuation to another file with -o",
        file, last_row, checkpoint, rows_then);
  free(mine);
  free(theirs);
  H5Fclose(c);
  H5Fclose(f);
  return rc;
}

int selm_record_open(selm_record *r, const char *path, bool force, bool append,
                     selm_sim *sim) {
  memset(r, 0, sizeof *r);
  r->last_row_step = r->row_before_step = -1;
  r->xyz = malloc(sizeof *r->xyz * 3 * sim->fluid.lat.nreal);
  if (!r->xyz) return selm_fail(SELM_ENOMEM, "out of memory");
  if (dimer_structures(sim->scene, NULL)) {
    if (!(r->is_dimers = malloc((size_t)sim->scene->nstructures))) {
      free(r->xyz);
      return selm_fail(SELM_ENOMEM, "out of memory");
    }
    dimer_structures(sim->scene, r->is_dimers);
  }
  columns c;
  make_columns(sim, &c);
  r->ncol = c.n;
  r->append = append;
  if (append) r->bonds = r->bonds_before = sim->bond_tally; /* the rows kept */
  int rc =
      append ? selm_h5_open_append(&r->h5, path) : selm_h5_create(&r->h5, path, force);
  if (rc) {
    free(r->xyz);
    free(r->is_dimers);
    r->xyz = NULL;
    r->is_dimers = NULL;
    return rc;
  }
  rc = append ? reopen_tables(r, sim, &c) : create_tables(r, sim, &c);
  if (!rc && append) rc = log_continuation(r, sim);
  if (!rc) rc = selm_h5_flush(&r->h5);
  if (rc) {
    /* a fresh file goes; an earlier output is put back as it was */
    selm_record_close(r, NULL, NULL, append);
    return rc;
  }
  return SELM_OK;
}

static int append_events(selm_record *r, selm_sim *sim) {
  for (size_t b = 0; b < sim->nbreaks; b++) {
    const selm_break_event *e = &sim->breaks[b];
    const double ev[5] = {e->t, (double)e->step, e->i, e->j, e->r};
    SELM_TRY(selm_h5_series_append(&r->breaks, ev));
  }
  sim->nbreaks = 0;
  return SELM_OK;
}

int selm_record_row(selm_record *r, selm_sim *sim) {
  const selm_fluid *f = &sim->fluid;
  const long before = sim->fft.count;
  const double t = sim->t, s = selm_fluid_strain(f, t);
  const double complex *w = selm_sim_fluid_field(sim); /* NULL: overdamped, no fluid */
  double row[MAX_COLS] = {(double)sim->step,
                          t,
                          selm_shear_strain(&f->shear, t),
                          s,
                          selm_shear_rate(&f->shear, t),
                          w ? selm_fluid_kinetic_energy(f, w) : 0.0,
                          w ? selm_fluid_max_divergence(f, s, w, &sim->fft) : 0.0,
                          f->mu * selm_shear_rate(&f->shear, t)};
  r->ffts += sim->fft.count - before;
  static const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  if (sim->have_structures) {
    const double *X = selm_sim_positions(sim);
    selm_coupling *c = &sim->coupling;
    SELM_TRY(selm_coupling_forces(c, f, s, X)); /* energies at this state */
    int k = BASE_COLS;
    double total = 0;
    for (int q = 0; q < SELM_IX_KINDS; q++) total += (row[k++] = c->energy[q]);
    row[k++] = total;
    double tau[9];
    SELM_TRY(selm_stress_cutplane(&sim->structures, &f->lat, s, X, tau));
    for (int q = 0; q < 6; q++) /* symmetric for central and rotation-invariant forces */
      row[k++] = 0.5 * (tau[3 * ij[q][0] + ij[q][1]] + tau[3 * ij[q][1] + ij[q][0]]);
    row[k++] = (double)sim->breaks_total;
    if (r->is_dimers) {
      double M[9];
      long count;
      selm_stress_orientation(&sim->structures, X, r->is_dimers, M, &count);
      for (int q = 0; q < 6; q++) row[k++] = M[3 * ij[q][0] + ij[q][1]];
    }
    r->bonds_before = r->bonds;
    r->bonds.reach =
        fmax(r->bonds.reach, selm_structures_bond_reach(&sim->structures, &f->lat, s, X,
                                                        SELM_BOND_REACH_NEAR,
                                                        &r->bonds.near, &r->bonds.seen));
    SELM_TRY(selm_h5_frames_append(&r->positions, X));
    SELM_TRY(append_events(r, sim));
  }
  SELM_TRY(selm_h5_series_append(&r->series, row));
  r->row_before_step = r->last_row_step;
  r->last_row_step = sim->step;
  return selm_h5_flush(&r->h5);
}

int selm_record_events(selm_record *r, selm_sim *sim) {
  if (!sim->have_structures || sim->nbreaks == 0) return SELM_OK;
  SELM_TRY(append_events(r, sim));
  return selm_h5_flush(&r->h5);
}

int selm_record_snapshot(selm_record *r, selm_sim *sim) {
  const selm_fluid *f = &sim->fluid;
  if (sim->overdamped) return SELM_OK; /* no fluid field */
  selm_fft_backward(&sim->fft, selm_sim_fluid_field(sim), 3);
  r->ffts += 3;
  selm_lattice_to_xyz(&f->lat, sim->fft.real, r->xyz, 3);
  const double meta[4] = {(double)sim->step, sim->t, selm_shear_strain(&f->shear, sim->t),
                          selm_fluid_strain(f, sim->t)};
  SELM_TRY(selm_h5_frames_append(&r->velocity, r->xyz));
  SELM_TRY(selm_h5_series_append(&r->snap_meta, meta));
  return selm_h5_flush(&r->h5);
}

static int write_stats(selm_record *r, const selm_run_stats *st) {
  selm_h5 *h = &r->h5;
  const char *g = "/run_statistics";
  SELM_TRY(selm_h5_group(h, g));
  SELM_TRY(selm_h5_attr_long(h, g, "steps", st->steps));
  SELM_TRY(selm_h5_attr_long(h, g, "step_attempts", st->integrator.attempts));
  SELM_TRY(selm_h5_attr_long(h, g, "error_test_failures", st->integrator.error_fails));
  SELM_TRY(selm_h5_attr_long(h, g, "nonlinear_iterations", st->integrator.nonlin_iters));
  SELM_TRY(selm_h5_attr_long(h, g, "nonlinear_convergence_failures",
                             st->integrator.nonlin_fails));
  SELM_TRY(selm_h5_attr_long(h, g, "rhs_explicit", st->rhs_explicit));
  SELM_TRY(selm_h5_attr_long(h, g, "rhs_implicit", st->rhs_implicit));
  SELM_TRY(selm_h5_attr_long(h, g, "linear_solves", st->linear_solves));
  SELM_TRY(selm_h5_attr_long(h, g, "mobility_solves", st->mobility_solves));
  SELM_TRY(selm_h5_attr_long(h, g, "remaps", st->remaps));
  SELM_TRY(selm_h5_attr_double(h, g, "remap_removed_energy_max", st->removed_energy_max));
  SELM_TRY(
      selm_h5_attr_double(h, g, "remap_removed_energy_mean", st->removed_energy_mean));
  SELM_TRY(selm_h5_attr_long(h, g, "normal_variates", st->variates));
  SELM_TRY(selm_h5_attr_long(h, g, "checkpoints", st->checkpoints));
  SELM_TRY(selm_h5_attr_long(h, g, "first_step", st->step0));
  SELM_TRY(selm_h5_attr_long(h, g, "particles", st->particles));
  SELM_TRY(selm_h5_attr_long(h, g, "bond_breaks", st->bond_breaks));
  SELM_TRY(selm_h5_attr_long(h, g, "fene_retries", st->fene_retries));
  SELM_TRY(selm_h5_attr_double(h, g, "bond_reach_max", st->bond_reach));
  SELM_TRY(selm_h5_attr_double(h, g, "bond_reach_near_fraction", st->bond_near_fraction));
  SELM_TRY(selm_h5_attr_long(h, g, "ffts_step", st->ffts_step));
  SELM_TRY(selm_h5_attr_long(h, g, "ffts_output", st->ffts_output));
  SELM_TRY(selm_h5_attr_double(h, g, "wall_seconds", st->wall_seconds));
  SELM_TRY(selm_h5_attr_double(h, g, "last_step_size", st->integrator.last_step));
  return SELM_OK;
}

int selm_record_close(selm_record *r, const selm_run_stats *st, const char *status,
                      bool keep) {
  int rc = SELM_OK;
  if (keep && st) rc = write_stats(r, st);
  if (keep && status && !rc) rc = selm_h5_attr_string(&r->h5, "/", "status", status);
  selm_h5_series_close(&r->series);
  selm_h5_series_close(&r->snap_meta);
  selm_h5_series_close(&r->breaks);
  selm_h5_frames_close(&r->velocity);
  selm_h5_frames_close(&r->positions);
  /* an earlier output that was being continued is kept whatever happened; a kept file
   * whose statistics or status could not be written stays a .part */
  const selm_h5_end end = !(r->append || keep) ? SELM_H5_DELETE
                          : rc                 ? SELM_H5_LEAVE
                                               : SELM_H5_RENAME;
  const int rc2 = r->h5.path ? selm_h5_close(&r->h5, end) : SELM_OK;
  free(r->xyz);
  free(r->is_dimers);
  r->xyz = NULL;
  r->is_dimers = NULL;
  return rc ? rc : rc2;
}
