#include "record.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "error.h"
#include "selm_version.h"

#define TRY(expr)                                                                        \
  do {                                                                                   \
    int rc_ = (expr);                                                                    \
    if (rc_) return rc_;                                                                 \
  } while (0)

static int write_metadata(selm_record *r, const selm_sim *sim) {
  const selm_scene *sc = sim->scene;
  const selm_fluid *f = &sim->fluid;
  const char *method = selm_sim_method(sim);
  selm_h5 *h = &r->h5;
  char now[64];
  const time_t t = time(NULL);
  strftime(now, sizeof now, "%Y-%m-%dT%H:%M:%SZ", gmtime(&t));
  TRY(selm_h5_attr_string(h, "/", "selm_version", SELM_VERSION));
  TRY(selm_h5_attr_string(h, "/", "selm_git", SELM_GIT_DESCRIBE));
  TRY(selm_h5_attr_string(h, "/", "created", now));
  TRY(selm_h5_attr_string(h, "/", "scene_file", sc->file));
  TRY(selm_h5_attr_string(h, "/", "name", sc->name ? sc->name : ""));
  TRY(selm_h5_attr_string(h, "/", "status", "running"));
  TRY(selm_h5_dataset_string(h, "/scene", sc->text));

  const selm_units *u = &sc->units;
  TRY(selm_h5_group(h, "/units"));
  TRY(selm_h5_attr_string(h, "/units", "system", u->name));
  TRY(selm_h5_attr_string(h, "/units", "length", u->length));
  TRY(selm_h5_attr_string(h, "/units", "time", u->time));
  TRY(selm_h5_attr_string(h, "/units", "mass", u->mass));
  TRY(selm_h5_attr_string(h, "/units", "temperature", u->temperature));
  TRY(selm_h5_attr_double(h, "/units", "k_B", u->kB));

  const selm_lattice *lat = &f->lat;
  TRY(selm_h5_group(h, "/grid"));
  TRY(selm_h5_attr_ints(h, "/grid", "N", lat->n, 3));
  TRY(selm_h5_attr_double(h, "/grid", "dx", lat->dx));
  TRY(selm_h5_attr_doubles(h, "/grid", "L", lat->len, 3));
  TRY(selm_h5_attr_double(h, "/grid", "zbar", f->zbar));
  TRY(selm_h5_attr_string(h, "/grid", "nodes",
                          "q = (i, j, k) dx on the sheared lattice; lab x = q1 + s q3"));

  TRY(selm_h5_group(h, "/fluid"));
  TRY(selm_h5_attr_double(h, "/fluid", "viscosity", f->mu));
  TRY(selm_h5_attr_double(h, "/fluid", "density", f->rho));
  TRY(selm_h5_attr_double(h, "/fluid", "temperature", sc->temperature));

  TRY(selm_h5_group(h, "/shear"));
  TRY(selm_h5_attr_string(h, "/shear", "protocol", selm_shear_kind_name(f->shear.kind)));
  TRY(selm_h5_attr_double(h, "/shear", "rate", f->shear.rate));
  TRY(selm_h5_attr_double(h, "/shear", "amplitude", f->shear.amplitude));
  TRY(selm_h5_attr_double(h, "/shear", "omega", f->shear.omega));
  TRY(selm_h5_attr_string(h, "/shear", "start", sc->start_at_rest ? "rest" : "sheared"));
  TRY(selm_h5_attr_string(h, "/shear", "background",
                          "U = shear_rate(t) (z - zbar) e_x; velocity = w + U"));

  if (sc->temperature > 0) {
    static const char *const schemes[] = {"fdt", "em", "exp"};
    TRY(selm_h5_group(h, "/noise"));
    TRY(selm_h5_attr_long(h, "/noise", "seed", (long)sc->noise.seed));
    if (sc->overdamped) {
      TRY(selm_h5_attr_string(h, "/noise", "scheme", "brownian"));
    } else {
      TRY(selm_h5_attr_string(h, "/noise", "scheme", schemes[sc->noise.scheme]));
      TRY(selm_h5_attr_double(h, "/noise", "base_step", sc->noise.base_step));
      TRY(selm_h5_attr_double(h, "/noise", "C0",
                              u->kB * sc->temperature / (f->rho * pow(f->lat.dx, 3))));
    }
  }
  TRY(selm_h5_group(h, "/integrator"));
  TRY(selm_h5_attr_string(h, "/integrator", "method", method));
  TRY(selm_h5_attr_double(h, "/integrator", "step", sc->integrator.step));
  TRY(selm_h5_attr_double(h, "/integrator", "rtol", sc->integrator.rtol));
  TRY(selm_h5_attr_double(h, "/integrator", "atol", sc->integrator.atol));
  if (sim->have_structures) {
    const selm_structures *st = &sim->structures;
    TRY(selm_h5_group(h, "/particles"));
    TRY(selm_h5_attr_long(h, "/particles", "count", (long)st->np));
    TRY(selm_h5_attr_long(h, "/particles", "kernel_width", sim->coupling.kernel.width));
    double *owner = malloc(sizeof *owner * st->np);
    if (!owner) return selm_fail(SELM_ENOMEM, "out of memory");
    for (size_t i = 0; i < st->np; i++) owner[i] = st->owner[i];
    const int rc = selm_h5_dataset_doubles(h, "/particles/structure", owner, st->np);
    free(owner);
    TRY(rc);
    for (int k = 0; k < SELM_IX_KINDS; k++) {
      char name[64];
      snprintf(name, sizeof name, "interactions_%s", selm_ix_name((selm_ix_kind)k));
      TRY(selm_h5_attr_long(h, "/particles", name, (long)st->ix[k].n));
    }
  }
  return SELM_OK;
}

enum { BASE_COLS = 7, MAX_COLS = BASE_COLS + SELM_IX_KINDS + 1 + 6 + 1 };

/* The time-series columns and their units: the fluid's, then with structures the
 * energy per kind, the polymer stress -W/V and the count of broken bonds. */
typedef struct {
  const char *names[MAX_COLS], *units[MAX_COLS];
  int n;
  char energy[64], rate[32], stress[64];
  char kind[SELM_IX_KINDS][48];
} columns;

static void make_columns(const selm_sim *sim, columns *c) {
  const selm_units *u = &sim->scene->units;
  snprintf(c->energy, sizeof c->energy, "%s %s^2 %s^-2", u->mass, u->length, u->time);
  snprintf(c->rate, sizeof c->rate, "%s^-1", u->time);
  snprintf(c->stress, sizeof c->stress, "%s %s^-1 %s^-2", u->mass, u->length, u->time);
  static const char *const base[BASE_COLS] = {
      "step",          "t", "strain", "strain_lattice", "shear_rate", "kinetic_energy",
      "max_divergence"};
  const char *const bu[BASE_COLS] = {"1", u->time, "1", "1", c->rate, c->energy, c->rate};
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
}

static const char *const snap_cols[] = {"step", "t", "strain", "strain_lattice"};
static const char *const break_cols[] = {"t", "step", "i", "j", "r"};

/* A fresh file: metadata and empty tables. */
static int create_tables(selm_record *r, selm_sim *sim, const columns *c) {
  const selm_units *u = &sim->scene->units;
  const selm_fluid *f = &sim->fluid;
  char vel[48], len[16];
  snprintf(vel, sizeof vel, "%s %s^-1", u->length, u->time);
  snprintf(len, sizeof len, "%s", u->length);
  TRY(write_metadata(r, sim));
  TRY(selm_h5_series_open(&r->h5, "/timeseries", c->n, c->names, c->units, &r->series));
  const char *const snap_units[] = {"1", u->time, "1", "1"};
  TRY(selm_h5_series_open(&r->h5, "/fields", 4, snap_cols, snap_units, &r->snap_meta));
  const hsize_t dims[4] = {3, (hsize_t)f->lat.n[0], (hsize_t)f->lat.n[1],
                           (hsize_t)f->lat.n[2]};
  TRY(selm_h5_frames_open(&r->h5, "/fields/velocity", 4, dims, &r->velocity));
  TRY(selm_h5_attr_string(&r->h5, "/fields/velocity", "units", vel));
  TRY(selm_h5_attr_string(&r->h5, "/fields/velocity", "layout",
                          "(snapshot, component, i, j, k): w = velocity - U at node "
                          "(i, j, k) of the sheared lattice"));
  if (!sim->have_structures) return SELM_OK;
  const hsize_t pd[2] = {sim->structures.np, 3};
  TRY(selm_h5_frames_open(&r->h5, "/particles/positions", 2, pd, &r->positions));
  TRY(selm_h5_attr_string(&r->h5, "/particles/positions", "units", len));
  TRY(selm_h5_attr_string(&r->h5, "/particles/positions", "layout",
                          "(row of /timeseries, particle, xyz): unwrapped lab "
                          "positions (continuous across Lees-Edwards boundaries)"));
  const char *const bunits[] = {u->time, "1", "1", "1", len};
  return selm_h5_series_open(&r->h5, "/events/bond_breaks", 5, break_cols, bunits,
                             &r->breaks);
}

/* How many leading entries of the 1-D dataset path are < limit (or <= if inclusive). */
static int count_before(hid_t file, const char *path, double limit, bool inclusive,
                        hsize_t *n) {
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
  TRY(count_before(f, "/timeseries/step", step, false, &rows));
  TRY(count_before(f, "/fields/step", step, false, &frames));
  TRY(selm_h5_series_reopen(&r->h5, "/timeseries", c->n, c->names, rows, &r->series));
  TRY(selm_h5_series_reopen(&r->h5, "/fields", 4, snap_cols, frames, &r->snap_meta));
  TRY(selm_h5_frames_reopen(&r->h5, "/fields/velocity", frames, &r->velocity));
  if (!sim->have_structures) return SELM_OK;
  TRY(count_before(f, "/events/bond_breaks/step", step, true, &breaks));
  TRY(selm_h5_frames_reopen(&r->h5, "/particles/positions", rows, &r->positions));
  TRY(selm_h5_series_reopen(&r->h5, "/events/bond_breaks", 5, break_cols, breaks,
                            &r->breaks));
  char note[128];
  snprintf(note, sizeof note, "running (resumed at step %ld)", sim->step);
  return selm_h5_attr_string(&r->h5, "/", "status", note);
}

int selm_record_open(selm_record *r, const char *path, bool force, bool append,
                     selm_sim *sim) {
  memset(r, 0, sizeof *r);
  r->xyz = malloc(sizeof *r->xyz * 3 * sim->fluid.lat.nreal);
  if (!r->xyz) return selm_fail(SELM_ENOMEM, "out of memory");
  columns c;
  make_columns(sim, &c);
  r->ncol = c.n;
  r->append = append;
  int rc =
      append ? selm_h5_open_append(&r->h5, path) : selm_h5_create(&r->h5, path, force);
  if (rc) {
    free(r->xyz);
    r->xyz = NULL;
    return rc;
  }
  rc = append ? reopen_tables(r, sim, &c) : create_tables(r, sim, &c);
  if (!rc) rc = selm_h5_flush(&r->h5);
  if (rc) {
    /* a fresh file goes; an earlier output is put back as it was */
    selm_record_close(r, NULL, NULL, append);
    return rc;
  }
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
                          w ? selm_fluid_max_divergence(f, s, w, &sim->fft) : 0.0};
  r->ffts += sim->fft.count - before;
  if (sim->have_structures) {
    const double *X = selm_sim_positions(sim);
    selm_coupling *c = &sim->coupling;
    selm_coupling_forces(c, f, s, X); /* energies and virial at this state */
    int k = BASE_COLS;
    double total = 0;
    for (int q = 0; q < SELM_IX_KINDS; q++) total += (row[k++] = c->energy[q]);
    row[k++] = total;
    const double V = f->lat.len[0] * f->lat.len[1] * f->lat.len[2];
    static const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    for (int q = 0; q < 6; q++) /* tension positive: -W/V, symmetrised */
      row[k++] =
          -0.5 *
          (c->virial[3 * ij[q][0] + ij[q][1]] + c->virial[3 * ij[q][1] + ij[q][0]]) / V;
    row[k++] = (double)sim->breaks_total;
    TRY(selm_h5_frames_append(&r->positions, X));
    for (size_t b = 0; b < sim->nbreaks; b++) {
      const selm_break_event *e = &sim->breaks[b];
      const double ev[5] = {e->t, (double)e->step, e->i, e->j, e->r};
      TRY(selm_h5_series_append(&r->breaks, ev));
    }
    sim->nbreaks = 0;
  }
  TRY(selm_h5_series_append(&r->series, row));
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
  TRY(selm_h5_frames_append(&r->velocity, r->xyz));
  TRY(selm_h5_series_append(&r->snap_meta, meta));
  return selm_h5_flush(&r->h5);
}

static int write_stats(selm_record *r, const selm_run_stats *st) {
  selm_h5 *h = &r->h5;
  const char *g = "/run_statistics";
  TRY(selm_h5_group(h, g));
  TRY(selm_h5_attr_long(h, g, "steps", st->steps));
  TRY(selm_h5_attr_long(h, g, "step_attempts", st->integrator.attempts));
  TRY(selm_h5_attr_long(h, g, "error_test_failures", st->integrator.error_fails));
  TRY(selm_h5_attr_long(h, g, "nonlinear_iterations", st->integrator.nonlin_iters));
  TRY(selm_h5_attr_long(h, g, "rhs_explicit", st->rhs_explicit));
  TRY(selm_h5_attr_long(h, g, "rhs_implicit", st->rhs_implicit));
  TRY(selm_h5_attr_long(h, g, "linear_solves", st->linear_solves));
  TRY(selm_h5_attr_long(h, g, "mobility_solves", st->mobility_solves));
  TRY(selm_h5_attr_long(h, g, "remaps", st->remaps));
  TRY(selm_h5_attr_double(h, g, "remap_removed_energy_max", st->removed_energy_max));
  TRY(selm_h5_attr_double(h, g, "remap_removed_energy_mean", st->removed_energy_mean));
  TRY(selm_h5_attr_long(h, g, "normal_variates", st->variates));
  TRY(selm_h5_attr_long(h, g, "checkpoints", st->checkpoints));
  TRY(selm_h5_attr_long(h, g, "first_step", st->step0));
  TRY(selm_h5_attr_long(h, g, "particles", st->particles));
  TRY(selm_h5_attr_long(h, g, "bond_breaks", st->bond_breaks));
  TRY(selm_h5_attr_long(h, g, "fene_retries", st->fene_retries));
  TRY(selm_h5_attr_long(h, g, "ffts_step", st->ffts_step));
  TRY(selm_h5_attr_long(h, g, "ffts_output", st->ffts_output));
  TRY(selm_h5_attr_double(h, g, "wall_seconds", st->wall_seconds));
  TRY(selm_h5_attr_double(h, g, "last_step_size", st->integrator.last_step));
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
  /* an earlier output that was being continued is kept whatever happened */
  const int rc2 =
      r->h5.path ? selm_h5_close(&r->h5, r->append || (keep && !rc)) : SELM_OK;
  free(r->xyz);
  r->xyz = NULL;
  return rc ? rc : rc2;
}
