#include "checkpoint.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "h5io.h"
#include "rng.h"
#include "selm_version.h"

/* What a continuation must share with the run that wrote the checkpoint: each value
 * is stored under its scene key and compared one by one. */
typedef struct {
  const char *key;
  double value;
} fp_entry;

/* The last FP_LATER entries were added later: compared where present (older
 * checkpoints lack them; those of required_later are required where they are 1). */
enum { FP_ENTRIES = 32, FP_LATER = 6 };

/* Later entries that mark a change of the dynamics: a checkpoint without one, where it
 * is 1 here, was written on the other path, which this version would not continue. */
static const struct {
  const char *key, *before;
} required_later[] = {
    {"noise.split_steps",
     "took a fluctuating sheared run's steps whole across the remaps; this one splits "
     "them there"},
    {"noise.exp_advects",
     "moved the structures of a sheared exp run by W alone, its noise at the step's end "
     "strain; this one advects that displacement within the step and projects W's "
     "noise at the step's mean strain"},
};

/* FNV-1a over n bytes, continuing from h. */
static uint64_t fnv1a(uint64_t h, const void *data, size_t n) {
  const unsigned char *b = data;
  for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 0x100000001b3ULL;
  return h;
}

/* The structures' make-up: interaction members and parameters of every kind, the
 * owners and the external forces, hashed to 52 bits (exact as a double), so that a
 * checkpoint is not continued with other structures of the same particle count. */
static double structures_hash(const selm_structures *st) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (int k = 0; k < SELM_IX_KINDS; k++) {
    const selm_ix_list *l = &st->ix[k];
    const size_t n = l->n;
    h = fnv1a(h, &n, sizeof n);
    if (n == 0) continue;
    h = fnv1a(h, l->idx, sizeof *l->idx * n * (size_t)selm_ix_arity(l->kind));
    h = fnv1a(h, l->par, sizeof *l->par * n * (size_t)selm_ix_nparams(l->kind));
  }
  if (st->np > 0) {
    h = fnv1a(h, st->owner, sizeof *st->owner * st->np);
    h = fnv1a(h, st->fext, sizeof *st->fext * 3 * st->np);
  }
  return (double)(h >> 12);
}

static void fingerprint(const selm_sim *sim, fp_entry fp[FP_ENTRIES]) {
  const selm_scene *sc = sim->scene;
  const fp_entry v[FP_ENTRIES] = {
      {"regime", sc->overdamped},
      {"units", sc->units.kB}, /* the unit system, by its k_B */
      {"grid.N1", sc->n[0]},
      {"grid.N2", sc->n[1]},
      {"grid.N3", sc->n[2]},
      {"grid.dx", sc->dx},
      {"fluid.viscosity", sc->viscosity},
      {"fluid.density", sc->overdamped ? 1.0 : sc->density}, /* unused there */
      {"temperature", sc->temperature},
      {"shear.protocol", sc->shear.kind},
      {"shear.rate", sc->shear.rate},
      {"shear.amplitude", sc->shear.amplitude},
      {"shear.omega", sc->shear.omega},
      {"shear.start", sc->start_at_rest},
      {"integrator.method", sc->integrator.method},
      {"integrator.step", sc->integrator.step},
      {"noise.scheme", sc->noise.scheme},
      {"noise.seed.low", (double)(sc->noise.seed & 0xffffffffu)},
      {"noise.seed.high", (double)(sc->noise.seed >> 32)},
      {"noise.base_step", sc->noise.base_step},
      {"noise.generator", SELM_RNG_GENERATOR}, /* other numbers from the same counters */
      {"structures", (double)sim->structures.np},
      {"structures.make_up", structures_hash(&sim->structures)},
      {"coupling.kernel_width", sc->kernel_width},
      {"fft.planner", sc->fft_planner}, /* another planner plans other transforms */
      /* the height where U vanishes (fluid.h): 0; mid-box in earlier versions, whose
       * checkpoints hold particles moved with another background */
      {"background.zero_height", 0.0},
      /* the integrator's settings that change its steps: a continuation at other
       * tolerances is another run (the output's /integrator would misreport it) */
      {"integrator.rtol", sc->integrator.rtol},
      {"integrator.atol", sc->integrator.atol},
      {"integrator.max_order",
       sc->integrator.method == SELM_METHOD_CVODE ? sc->integrator.max_order : 0},
      {"integrator.stage_solver",
       sc->integrator.method == SELM_METHOD_IMEX ? sc->integrator.stage_solver : 0},
      /* a T > 0 sheared run's steps are split at the remaps inside them (sim.c
       * fixed_step); earlier versions took them whole, another path */
      {"noise.split_steps", sim->have_noise && sc->shear.kind != SELM_SHEAR_NONE},
      /* a sheared exp run's structures move by Gamma W advected within the step, W's
       * noise at the step's mean strain (splitting.c exp_step); earlier versions moved
       * them by Gamma W alone, at the end strain */
      {"noise.exp_advects", sim->have_noise && sc->noise.scheme == SELM_NOISE_EXP &&
                                sc->shear.kind != SELM_SHEAR_NONE &&
                                sim->structures.np > 0},
  };
  memcpy(fp, v, sizeof v);
}

/* The run's clocks and counters that a checkpoint carries as /checkpoint attributes
 * (besides t, branch and variates), one list for writing and reading: each a long
 * (l) or a double (d). */
typedef struct {
  const char *name;
  long *l;
  double *d;
} counter;
enum { COUNTERS = 10 };

static void counters(selm_sim *sim, counter c[COUNTERS]) {
  const counter v[COUNTERS] = {
      {"t_integrator", NULL, &sim->t_integrator},
      {"step", &sim->step, NULL},
      {"remaps", &sim->remaps, NULL},
      {"bond_breaks", &sim->breaks_total, NULL},
      {"removed_energy_max", NULL, &sim->removed_energy_max},
      {"removed_energy_sum", NULL, &sim->removed_energy_sum},
      {"fene_retries", &sim->fene_retries, NULL},
      {"bond_reach", NULL, &sim->bond_tally.reach},
      {"bonds_near", &sim->bond_tally.near, NULL},
      {"bonds_seen", &sim->bond_tally.seen, NULL},
  };
  memcpy(c, v, sizeof v);
}

/* The intact flags of the breakable interactions, as doubles. */
static int write_alive(selm_h5 *h, const selm_ix_list *l) {
  if (l->n == 0) return SELM_OK;
  double *a = malloc(sizeof *a * l->n);
  if (!a) return selm_fail(SELM_ENOMEM, "out of memory");
  for (size_t i = 0; i < l->n; i++) a[i] = l->alive[i];
  char path[96];
  snprintf(path, sizeof path, "/checkpoint/alive/%s", selm_ix_name(l->kind));
  const int rc = selm_h5_dataset_doubles(h, path, a, l->n);
  free(a);
  return rc;
}

/* The adaptive integrator's step-size controller goes on from where it was
 * (stepper.h, exact_restart): /checkpoint/step_control holds selm_step_control's h
 * and errors. */
enum { STEP_CONTROL = 3 };
static bool adaptive(const selm_sim *sim) {
  return !sim->overdamped && sim->stepper->exact_restart;
}

static int write_all(const selm_sim *sim, selm_h5 *h) {
  const char *g = "/checkpoint";
  fp_entry fp[FP_ENTRIES];
  fingerprint(sim, fp);
  SELM_TRY(selm_h5_group(h, g));
  SELM_TRY(selm_h5_group(h, "/checkpoint/fingerprint"));
  for (int i = 0; i < FP_ENTRIES; i++)
    SELM_TRY(selm_h5_attr_double(h, "/checkpoint/fingerprint", fp[i].key, fp[i].value));
  SELM_TRY(selm_h5_attr_string(h, "/checkpoint/fingerprint", "integrator.table",
                               sim->scene->integrator.table ? sim->scene->integrator.table
                                                            : ""));
  SELM_TRY(selm_h5_attr_string(h, "/", "selm_version", SELM_VERSION));
  SELM_TRY(selm_h5_dataset_string(h, "/scene", sim->scene->text));
  SELM_TRY(selm_h5_attr_double(h, g, "t", sim->t));
  SELM_TRY(selm_h5_attr_long(h, g, "branch", sim->fluid.branch));
  SELM_TRY(selm_h5_attr_string(h, g, "run_id", sim->run_id));
  SELM_TRY(selm_h5_attr_long(h, g, "output_row_step", sim->output_row_step));
  counter c[COUNTERS];
  counters((selm_sim *)sim, c);
  for (int i = 0; i < COUNTERS; i++)
    SELM_TRY(c[i].l ? selm_h5_attr_long(h, g, c[i].name, *c[i].l)
                    : selm_h5_attr_double(h, g, c[i].name, *c[i].d));
  const long *variates = selm_sim_variates((selm_sim *)sim);
  SELM_TRY(selm_h5_attr_long(h, g, "variates", variates ? *variates : 0));
  if (sim->have_fft) { /* the plans, so a resumed run takes the same transforms */
    char *wisdom = selm_fft_wisdom_export();
    const int rc = wisdom ? selm_h5_dataset_string(h, "/checkpoint/fftw_wisdom", wisdom)
                          : selm_fail(SELM_ESOLVER, "FFTW could not export its wisdom");
    free(wisdom);
    SELM_TRY(rc);
  }
  const size_t n = 2 * 3 * sim->fluid.lat.nspec;
  if (!sim->overdamped)
    SELM_TRY(selm_h5_dataset_doubles(h, "/checkpoint/state",
                                     (const double *)selm_state_fluid(sim->y), n));
  if (adaptive(sim)) {
    selm_step_control ctl;
    SELM_TRY(selm_stepper_control(sim->stepper, &ctl));
    const double v[STEP_CONTROL] = {ctl.h, ctl.errors[0], ctl.errors[1]};
    SELM_TRY(selm_h5_dataset_doubles(h, "/checkpoint/step_control", v, STEP_CONTROL));
  }
  if (sim->have_noise && sim->noise.thermal)
    SELM_TRY(selm_h5_dataset_doubles(h, "/checkpoint/thermal",
                                     (const double *)sim->noise.thermal, n));
  if (sim->have_structures) {
    SELM_TRY(selm_h5_dataset_doubles(h, "/checkpoint/positions",
                                     selm_sim_positions((selm_sim *)sim),
                                     3 * sim->structures.np));
    SELM_TRY(write_alive(h, &sim->structures.ix[SELM_IX_WELL]));
    SELM_TRY(write_alive(h, &sim->structures.ix[SELM_IX_ANGLE]));
  }
  return SELM_OK;
}

int selm_checkpoint_write(const selm_sim *sim, const char *path) {
  selm_h5 h;
  SELM_TRY(selm_h5_create(&h, path, true));
  const int rc = write_all(sim, &h);
  const int rc2 = selm_h5_close(&h, rc == SELM_OK ? SELM_H5_RENAME : SELM_H5_DELETE);
  return rc ? rc : rc2;
}

static int read_alive(hid_t f, selm_ix_list *l) {
  if (l->n == 0) return SELM_OK;
  double *a = malloc(sizeof *a * l->n);
  if (!a) return selm_fail(SELM_ENOMEM, "out of memory");
  char path[96];
  snprintf(path, sizeof path, "/checkpoint/alive/%s", selm_ix_name(l->kind));
  const int rc = selm_h5_read_doubles(f, path, a, l->n);
  for (size_t i = 0; i < l->n && !rc; i++) l->alive[i] = a[i] != 0;
  free(a);
  return rc;
}

static int read_all(selm_sim *sim, hid_t f, const char *path) {
  const char *g = "/checkpoint";
  fp_entry fp[FP_ENTRIES];
  fingerprint(sim, fp);
  if (!selm_h5_exists(f, "/checkpoint") && selm_h5_exists(f, "/timeseries"))
    return selm_fail(SELM_EINVAL,
                     "%s: is a run's output, not a checkpoint: resume from the run's "
                     "checkpoint (%s.ckpt unless checkpoint.file named another)",
                     path, path);
  for (int i = 0; i < FP_ENTRIES; i++) {
    double have;
    const bool absent = i >= FP_ENTRIES - FP_LATER &&
                        !selm_h5_attr_exists(f, "/checkpoint/fingerprint", fp[i].key);
    for (size_t r = 0; absent && fp[i].value != 0 &&
                       r < sizeof required_later / sizeof required_later[0];
         r++)
      if (!strcmp(fp[i].key, required_later[r].key))
        return selm_fail(SELM_EINVAL,
                         "%s: was written by a selm version that %s, so it would not "
                         "continue the same run (start it again, or resume with the "
                         "version that wrote it)",
                         path, required_later[r].before);
    if (absent) continue;
    if (selm_h5_read_attr_double(f, "/checkpoint/fingerprint", fp[i].key, &have))
      return selm_fail(
          SELM_EINVAL,
          "%s: not a checkpoint of this selm version (no %s in its fingerprint)", path,
          fp[i].key);
    if (have != fp[i].value && !strcmp(fp[i].key, "structures.make_up"))
      return selm_scene_error(sim->scene, "structures",
                              "differ from those of the run that wrote the checkpoint %s "
                              "(their interactions, parameters or external forces)",
                              path);
    if (have != fp[i].value && !strncmp(fp[i].key, "noise.seed.", 11))
      return selm_scene_error(sim->scene, "noise.seed",
                              "differs from the run that wrote the checkpoint %s (its "
                              "%s 32-bit half is %.17g here, %.17g there)",
                              path, fp[i].key + 11, fp[i].value, have);
    if (have != fp[i].value) {
      char here[32], there[32]; /* "0.06", not "0.059999999999999998" */
      selm_scene_format_number(fp[i].value, here, sizeof here);
      selm_scene_format_number(have, there, sizeof there);
      return selm_scene_error(sim->scene, fp[i].key,
                              "is %s here but %s in the run that wrote the checkpoint %s",
                              here, there, path);
    }
  }
  char *table = NULL;
  SELM_TRY(
      selm_h5_read_attr_string(f, "/checkpoint/fingerprint", "integrator.table", &table));
  const char *mine = sim->scene->integrator.table ? sim->scene->integrator.table : "";
  const int same = !strcmp(table, mine);
  free(table);
  if (!same)
    return selm_scene_error(sim->scene, "integrator.table",
                            "differs from the run that wrote the checkpoint %s", path);
  long branch, variates;
  double t;
  SELM_TRY(selm_h5_read_attr_double(f, g, "t", &t));
  if (t > sim->scene->duration * (1 + 1e-12))
    return selm_scene_error(
        sim->scene, "run", "the checkpoint %s is at t = %.9g, beyond this run's end %.9g",
        path, t, sim->scene->duration);
  sim->t = t;
  SELM_TRY(selm_h5_read_attr_long(f, g, "branch", &branch));
  char *id = NULL;
  SELM_TRY(selm_h5_read_attr_string(f, g, "run_id", &id));
  snprintf(sim->run_id, sizeof sim->run_id, "%s", id); /* the run goes on */
  free(id);
  SELM_TRY(selm_h5_read_attr_long(f, g, "variates", &variates));
  counter c[COUNTERS];
  counters(sim, c);
  for (int i = 0; i < COUNTERS; i++)
    SELM_TRY(c[i].l ? selm_h5_read_attr_long(f, g, c[i].name, c[i].l)
                    : selm_h5_read_attr_double(f, g, c[i].name, c[i].d));
  sim->fluid.branch = (int)branch;
  const size_t n = 2 * 3 * sim->fluid.lat.nspec;
  if (!sim->overdamped)
    SELM_TRY(selm_h5_read_doubles(f, "/checkpoint/state",
                                  (double *)selm_state_fluid(sim->y), n));
  long *count = selm_sim_variates(sim);
  if (count) *count = variates;
  if (sim->have_noise) {
    if (sim->noise.thermal)
      SELM_TRY(selm_h5_read_doubles(f, "/checkpoint/thermal",
                                    (double *)sim->noise.thermal, n));
  }
  if (sim->have_structures) {
    SELM_TRY(selm_h5_read_doubles(f, "/checkpoint/positions", selm_sim_positions(sim),
                                  3 * sim->structures.np));
    SELM_TRY(read_alive(f, &sim->structures.ix[SELM_IX_WELL]));
    SELM_TRY(read_alive(f, &sim->structures.ix[SELM_IX_ANGLE]));
  }
  return SELM_OK;
}

int selm_checkpoint_import_plans(const char *path) {
  hid_t f;
  SELM_TRY(selm_h5_open_read(path, &f));
  char *wisdom = NULL;
  int rc = SELM_OK;
  if (selm_h5_exists(f, "/checkpoint/fftw_wisdom")) {
    rc = selm_h5_read_string(f, "/checkpoint/fftw_wisdom", &wisdom);
    if (!rc) rc = selm_fft_wisdom_import(wisdom);
  }
  H5Fclose(f);
  free(wisdom);
  return rc ? selm_fail_context(SELM_EINVAL, "%s: ", path) : SELM_OK;
}

/* The controller's state, if the checkpoint has one (older ones have not: the
 * integrator then restarts as after a remap). */
static int read_control(hid_t f, selm_step_control *ctl, bool *have) {
  double v[STEP_CONTROL];
  *have = selm_h5_exists(f, "/checkpoint/step_control");
  if (!*have) return SELM_OK;
  SELM_TRY(selm_h5_read_doubles(f, "/checkpoint/step_control", v, STEP_CONTROL));
  *ctl = (selm_step_control){v[0], {v[1], v[2]}};
  return SELM_OK;
}

int selm_checkpoint_read(selm_sim *sim, const char *path) {
  hid_t f;
  SELM_TRY(selm_h5_open_read(path, &f));
  selm_step_control ctl;
  bool have_control = false;
  int rc = read_all(sim, f, path);
  if (!rc && adaptive(sim)) rc = read_control(f, &ctl, &have_control);
  H5Fclose(f);
  if (rc == SELM_EIO) return selm_fail_context(SELM_EINVAL, "%s: ", path);
  if (rc) return rc;
  return have_control
             ? selm_stepper_restart(sim->stepper, sim->t_integrator, sim->y, &ctl)
             : selm_sim_reset(sim);
}
