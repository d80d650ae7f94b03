#include "checkpoint.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "h5io.h"
#include "selm_version.h"

#define TRY(expr)                                                                        \
  do {                                                                                   \
    int rc_ = (expr);                                                                    \
    if (rc_) return rc_;                                                                 \
  } while (0)

/* The scene parameters a continuation must share with the checkpoint. */
static void fingerprint(const selm_sim *sim, double fp[12]) {
  const selm_scene *sc = sim->scene;
  const double v[12] = {sc->n[0],
                        sc->n[1],
                        sc->n[2],
                        sc->dx,
                        sc->viscosity,
                        sc->density,
                        sc->temperature,
                        sc->shear.kind,
                        sc->shear.rate + sc->shear.amplitude + sc->shear.omega,
                        sc->integrator.step,
                        (double)sc->noise.scheme,
                        (double)sc->noise.seed + sc->noise.substeps};
  memcpy(fp, v, sizeof v);
}

static int write_all(const selm_sim *sim, selm_h5 *h) {
  const char *g = "/checkpoint";
  double fp[12];
  fingerprint(sim, fp);
  TRY(selm_h5_group(h, g));
  TRY(selm_h5_attr_string(h, "/", "selm_version", SELM_VERSION));
  TRY(selm_h5_dataset_string(h, "/scene", sim->scene->text));
  TRY(selm_h5_attr_double(h, g, "t", sim->t));
  TRY(selm_h5_attr_long(h, g, "step", sim->step));
  TRY(selm_h5_attr_long(h, g, "branch", sim->fluid.branch));
  TRY(selm_h5_attr_long(h, g, "remaps", sim->remaps));
  TRY(selm_h5_attr_double(h, g, "removed_energy_max", sim->removed_energy_max));
  TRY(selm_h5_attr_double(h, g, "removed_energy_sum", sim->removed_energy_sum));
  TRY(selm_h5_attr_long(h, g, "variates", sim->have_noise ? sim->noise.th.variates : 0));
  TRY(selm_h5_attr_doubles(h, g, "fingerprint", fp, 12));
  const size_t n = 2 * 3 * sim->fluid.lat.nspec;
  TRY(selm_h5_dataset_doubles(h, "/checkpoint/state",
                              (const double *)selm_state_fluid(sim->y), n));
  if (sim->have_noise && sim->noise.thermal)
    TRY(selm_h5_dataset_doubles(h, "/checkpoint/thermal",
                                (const double *)sim->noise.thermal, n));
  return SELM_OK;
}

int selm_checkpoint_write(const selm_sim *sim, const char *path) {
  selm_h5 h;
  TRY(selm_h5_create(&h, path, true));
  const int rc = write_all(sim, &h);
  const int rc2 = selm_h5_close(&h, rc == SELM_OK);
  return rc ? rc : rc2;
}

static int read_all(selm_sim *sim, hid_t f, const char *path) {
  const char *g = "/checkpoint";
  double fp[12], have[12];
  fingerprint(sim, fp);
  hid_t a = H5Aopen_by_name(f, g, "fingerprint", H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return selm_fail(SELM_EINVAL, "%s: not a selm checkpoint", path);
  const herr_t e = H5Aread(a, H5T_NATIVE_DOUBLE, have);
  H5Aclose(a);
  if (e < 0) return selm_fail(SELM_EINVAL, "%s: unreadable checkpoint", path);
  static const char *const what[12] = {
      "grid.N",          "grid.N",          "grid.N",       "grid.dx",
      "fluid.viscosity", "fluid.density",   "temperature",  "shear.protocol",
      "shear",           "integrator.step", "noise.scheme", "noise.seed"};
  for (int i = 0; i < 12; i++)
    if (fp[i] != have[i])
      return selm_scene_error(sim->scene, what[i],
                              "differs from the run that wrote the checkpoint %s", path);
  long step, branch, remaps, variates;
  TRY(selm_h5_read_attr_double(f, g, "t", &sim->t));
  TRY(selm_h5_read_attr_long(f, g, "step", &step));
  TRY(selm_h5_read_attr_long(f, g, "branch", &branch));
  TRY(selm_h5_read_attr_long(f, g, "remaps", &remaps));
  TRY(selm_h5_read_attr_long(f, g, "variates", &variates));
  TRY(selm_h5_read_attr_double(f, g, "removed_energy_max", &sim->removed_energy_max));
  TRY(selm_h5_read_attr_double(f, g, "removed_energy_sum", &sim->removed_energy_sum));
  sim->step = step;
  sim->fluid.branch = (int)branch;
  sim->remaps = remaps;
  const size_t n = 2 * 3 * sim->fluid.lat.nspec;
  TRY(selm_h5_read_doubles(f, "/checkpoint/state", (double *)selm_state_fluid(sim->y),
                           n));
  if (sim->have_noise) {
    sim->noise.th.variates = variates;
    if (sim->noise.thermal)
      TRY(selm_h5_read_doubles(f, "/checkpoint/thermal", (double *)sim->noise.thermal,
                               n));
  }
  return SELM_OK;
}

int selm_checkpoint_read(selm_sim *sim, const char *path) {
  hid_t f;
  TRY(selm_h5_open_read(path, &f));
  int rc = read_all(sim, f, path);
  H5Fclose(f);
  if (rc == SELM_EIO) return selm_fail_context(SELM_EINVAL, "%s: ", path);
  if (rc) return rc;
  return selm_sim_reset(sim);
}
