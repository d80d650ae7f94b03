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

static int write_metadata(selm_record *r, const selm_scene *sc, const selm_fluid *f,
                          const char *method) {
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
    TRY(selm_h5_attr_string(h, "/noise", "scheme", schemes[sc->noise.scheme]));
    TRY(selm_h5_attr_long(h, "/noise", "seed", (long)sc->noise.seed));
    TRY(selm_h5_attr_double(h, "/noise", "base_step", sc->noise.base_step));
    TRY(selm_h5_attr_double(h, "/noise", "C0",
                            u->kB * sc->temperature / (f->rho * pow(f->lat.dx, 3))));
  }
  TRY(selm_h5_group(h, "/integrator"));
  TRY(selm_h5_attr_string(h, "/integrator", "method", method));
  TRY(selm_h5_attr_double(h, "/integrator", "step", sc->integrator.step));
  TRY(selm_h5_attr_double(h, "/integrator", "rtol", sc->integrator.rtol));
  TRY(selm_h5_attr_double(h, "/integrator", "atol", sc->integrator.atol));
  return SELM_OK;
}

int selm_record_open(selm_record *r, const char *path, bool force, const selm_scene *sc,
                     const selm_fluid *f, const char *method) {
  memset(r, 0, sizeof *r);
  const selm_units *u = &sc->units;
  snprintf(r->time_unit, sizeof r->time_unit, "%s", u->time);
  r->xyz = malloc(sizeof *r->xyz * 3 * f->lat.nreal);
  if (!r->xyz) return selm_fail(SELM_ENOMEM, "out of memory");
  TRY(selm_h5_create(&r->h5, path, force));
  int rc = write_metadata(r, sc, f, method);

  char energy[64], rate[32], vel[48];
  snprintf(energy, sizeof energy, "%s %s^2 %s^-2", u->mass, u->length, u->time);
  snprintf(rate, sizeof rate, "%s^-1", u->time);
  snprintf(vel, sizeof vel, "%s %s^-1", u->length, u->time);
  static const char *const cols[] = {"step",           "t",          "strain",
                                     "strain_lattice", "shear_rate", "kinetic_energy",
                                     "max_divergence"};
  const char *const units[] = {"1", u->time, "1", "1", rate, energy, rate};
  if (!rc) rc = selm_h5_series_open(&r->h5, "/timeseries", 7, cols, units, &r->series);
  static const char *const snap_cols[] = {"step", "t", "strain", "strain_lattice"};
  const char *const snap_units[] = {"1", u->time, "1", "1"};
  if (!rc)
    rc = selm_h5_series_open(&r->h5, "/fields", 4, snap_cols, snap_units, &r->snap_meta);
  const hsize_t dims[4] = {3, (hsize_t)f->lat.n[0], (hsize_t)f->lat.n[1],
                           (hsize_t)f->lat.n[2]};
  if (!rc) rc = selm_h5_frames_open(&r->h5, "/fields/velocity", 4, dims, &r->velocity);
  if (!rc) rc = selm_h5_attr_string(&r->h5, "/fields/velocity", "units", vel);
  if (!rc)
    rc = selm_h5_attr_string(&r->h5, "/fields/velocity", "layout",
                             "(snapshot, component, i, j, k): w = velocity - U at node "
                             "(i, j, k) of the sheared lattice");
  if (!rc) rc = selm_h5_flush(&r->h5);
  if (rc) {
    selm_record_close(r, NULL, NULL, false);
    return rc;
  }
  return SELM_OK;
}

int selm_record_row(selm_record *r, const selm_fluid *f, selm_fft *fft, long step,
                    double t, const double complex *w) {
  const long before = fft->count;
  const double s = selm_fluid_strain(f, t);
  const double row[7] = {(double)step,
                         t,
                         selm_shear_strain(&f->shear, t),
                         s,
                         selm_shear_rate(&f->shear, t),
                         selm_fluid_kinetic_energy(f, w),
                         selm_fluid_max_divergence(f, s, w, fft)};
  r->ffts += fft->count - before;
  TRY(selm_h5_series_append(&r->series, row));
  return selm_h5_flush(&r->h5);
}

int selm_record_snapshot(selm_record *r, const selm_fluid *f, selm_fft *fft, long step,
                         double t, const double complex *w) {
  selm_fft_backward(fft, w, 3);
  r->ffts += 3;
  selm_lattice_to_xyz(&f->lat, fft->real, r->xyz, 3);
  const double meta[4] = {(double)step, t, selm_shear_strain(&f->shear, t),
                          selm_fluid_strain(f, t)};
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
  TRY(selm_h5_attr_long(h, g, "remaps", st->remaps));
  TRY(selm_h5_attr_double(h, g, "remap_removed_energy_max", st->removed_energy_max));
  TRY(selm_h5_attr_double(h, g, "remap_removed_energy_mean", st->removed_energy_mean));
  TRY(selm_h5_attr_long(h, g, "normal_variates", st->variates));
  TRY(selm_h5_attr_long(h, g, "checkpoints", st->checkpoints));
  TRY(selm_h5_attr_long(h, g, "first_step", st->step0));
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
  selm_h5_frames_close(&r->velocity);
  const int rc2 = r->h5.path ? selm_h5_close(&r->h5, keep && !rc) : SELM_OK;
  free(r->xyz);
  r->xyz = NULL;
  return rc ? rc : rc2;
}
