/* CVODE (BDF) and ERKStep agree with ARKStep IMEX within their tolerances on the same
 * scene; an explicit step beyond the stability limit is refused, or, when the scene
 * insists, stops with a diagnostic and no NaN in the output; fluid-only
 * deterministic scenes do no FFT per step (DESIGN.md §10, §11). */
#include <hdf5.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "error.h"
#include "reference.h"
#include "run.h"
#include "sim.h"
#include "testing.h"

static const char *const methods[3] = {"method: imex, table: ARK436L2SA", "method: cvode",
                                       "method: erk, table: DORMAND_PRINCE_7_4_5"};

/* Kelvin modes and start-up shear through two remaps (strain 2.25). */
static int scene_text(char *buf, size_t cap, const char *method, const char *steps) {
  return snprintf(buf, cap,
                  "grid: {N: 12, dx: 1.0}\n"
                  "fluid: {viscosity: 0.2, density: 1.0}\n"
                  "shear: {protocol: steady, rate: 0.3, start: rest}\n"
                  "integrator: {%s, %s}\n"
                  "run: {duration: 7.5}\n"
                  "initial:\n  type: modes\n  modes:\n"
                  "    - {m: [1, 0, 1], amplitude: [1.0, 0.0, -1.0]}\n"
                  "    - {m: [2, 1, -3], amplitude: [0.3, 0.5, 0.2], phase: 0.4}\n"
                  "    - {m: [6, 5, 6], amplitude: [0.2, 0.1, -0.3]}\n"
                  "fft: {planner: estimate}\n",
                  method, steps);
}

/* Integrate and compare the end state with the exact semi-discrete solution. */
static double method_error(const char *method, double rtol, double complex **final,
                           long *ffts_step) {
  char text[2048], tol[128];
  snprintf(tol, sizeof tol, "rtol: %g, atol: %g", rtol, rtol * 1e-3);
  scene_text(text, sizeof text, method, tol);
  selm_scene sc;
  selm_sim sim;
  if (selm_scene_parse("methods", text, strlen(text), &sc)) return NAN;
  if (selm_sim_create(&sc, 0, &sim)) {
    fprintf(stderr, "%s\n", selm_last_error());
    return NAN;
  }
  selm_fluid ref;
  selm_fluid_init(&ref, sc.n, sc.dx, sc.viscosity, sc.density, &sc.shear);
  const size_t len = 3 * ref.lat.nspec;
  double complex *w = malloc(sizeof *w * len);
  memcpy(w, selm_sim_fluid_state(&sim), sizeof *w * len);
  int rc = 0;
  double t_ref = 0;
  while (!rc && sim.t < sc.duration) {
    rc = selm_sim_step(&sim, sc.duration);
    if (sim.fluid.branch != ref.branch) { /* remapped at s = 1/2 exactly */
      ref_propagate_steady(&ref, w, t_ref, sim.t);
      t_ref = sim.t;
      selm_fluid_remap(&ref, sim.t, sim.fluid.branch, w, NULL);
    }
  }
  ref_propagate_steady(&ref, w, t_ref, sim.t);
  const double err = rc ? NAN : ref_rel_diff(&ref, selm_sim_fluid_state(&sim), w);
  *final = malloc(sizeof **final * len);
  memcpy(*final, selm_sim_fluid_state(&sim), sizeof **final * len);
  *ffts_step = sim.fft.count;
  printf("  %-42s rtol %.0e: %5ld steps, %ld remap(s), error vs exact %.2e\n", method,
         rtol, sim.step, sim.remaps, err);
  free(w);
  selm_fluid_free(&ref);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return err;
}

static void check_agreement(void) {
  const double rtols[2] = {1e-6, 1e-8};
  double err[2][3];
  double complex *fin[2][3];
  printf("the same scene with three integrators:\n");
  for (int r = 0; r < 2; r++)
    for (int m = 0; m < 3; m++) {
      long ffts;
      err[r][m] = method_error(methods[m], rtols[r], &fin[r][m], &ffts);
      /* global error within a modest multiple of the requested tolerance */
      CHECK(err[r][m] < 50 * rtols[r], "%s at rtol %g: error %.3e", methods[m], rtols[r],
            err[r][m]);
      CHECK(ffts == 0, "%s: %ld FFTs in a fluid-only deterministic run", methods[m],
            ffts);
    }
  const size_t len = 3 * 12 * 12 * 7;
  for (int r = 0; r < 2; r++)
    for (int m = 1; m < 3; m++) {
      double d = 0, s = 0;
      for (size_t i = 0; i < len; i++) {
        d = fmax(d, cabs(fin[r][m][i] - fin[r][0][i]));
        s = fmax(s, cabs(fin[r][0][i]));
      }
      printf("  |%s - ARKStep| / max = %.2e at rtol %.0e\n", m == 1 ? "CVODE" : "ERK",
             d / s, rtols[r]);
      CHECK(d / s < 100 * rtols[r], "method %d differs from ARKStep by %.3e at rtol %g",
            m, d / s, rtols[r]);
    }
  for (int m = 0; m < 3; m++)
    CHECK(err[1][m] < err[0][m] / 10,
          "%s: tightening rtol 100x reduced the error only from %.3e "
          "to %.3e",
          methods[m], err[0][m], err[1][m]);
  for (int r = 0; r < 2; r++)
    for (int m = 0; m < 3; m++) free(fin[r][m]);
}

/* Every value of every dataset in the file is finite. */
static herr_t check_finite(hid_t loc, const char *name, const H5O_info_t *info,
                           void *bad) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
  hid_t type = H5Dget_type(d);
  if (H5Tget_class(type) == H5T_FLOAT) {
    hid_t sp = H5Dget_space(d);
    const hssize_t n = H5Sget_simple_extent_npoints(sp);
    double *v = malloc(sizeof *v * (size_t)(n > 0 ? n : 1));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    for (hssize_t i = 0; i < n; i++)
      if (!isfinite(v[i])) {
        ++*(int *)bad;
        break;
      }
    free(v);
    H5Sclose(sp);
  }
  H5Tclose(type);
  H5Dclose(d);
  return 0;
}

static void check_erk_instability(const char *dir) {
  char text[2048], path[512];
  const char *unstable = "method: erk, table: ARK324L2SA_ERK_4_2_3, step: 2.5";
  snprintf(path, sizeof path, "%s/erk.h5", dir);
  /* refused before any work */
  scene_text(text, sizeof text, unstable, "stability_check: true");
  selm_scene sc;
  if (selm_scene_parse("erk-unstable.yaml", text, strlen(text), &sc)) {
    CHECK(0, "scene rejected by the parser: %s", selm_last_error());
    return;
  }
  selm_run_options opt = {.output = path, .force = true};
  int rc = selm_run(&sc, &opt, NULL);
  printf("ERK beyond its stability limit: %s\n", selm_last_error());
  CHECK(rc == SELM_EINVAL, "an unstable explicit step was not refused (rc %d)", rc);
  CHECK(strstr(selm_last_error(), "integrator.step") != NULL,
        "message does not name the key");
  CHECK(access(path, F_OK) != 0, "a refused scene left an output file");
  selm_scene_free(&sc);
  /* run anyway: the blow-up stops with a diagnostic, the output has no NaN. At a
   * tenth of the shear rate: at 0.3 a remap comes every 1.3 steps, and each one
   * relabels the modes (m1 -> m1 -+ m3), so no mode stays at the largest rate long
   * enough to grow. */
  scene_text(text, sizeof text, unstable, "stability_check: false");
  char *rate = strstr(text, "rate: 0.3,");
  memcpy(rate, "rate: .03,", 10);
  selm_scene_parse("erk-unstable.yaml", text, strlen(text), &sc);
  sc.steps = 2000; /* long enough to overflow */
  sc.duration = sc.steps * sc.integrator.step;
  sc.output.every = 10 * sc.integrator.step;
  rc = selm_run(&sc, &opt, NULL);
  const char *msg = selm_last_error();
  printf("forced to run: %s\n", msg);
  CHECK(rc == SELM_ENUMERIC,
        "the blow-up was not reported as a numerical failure (rc %d)", rc);
  CHECK(strstr(msg, "step") && strstr(msg, "t =") && strstr(msg, "not finite") &&
            strstr(msg, "fluid velocity's largest mode m = ("),
        "the diagnostic does not name the step, the time and the quantity (the mode)");
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  CHECK(f >= 0, "no output file after a numerical failure");
  if (f >= 0) {
    int bad = 0;
    H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_NATIVE, check_finite, &bad, H5O_INFO_BASIC);
    CHECK(bad == 0, "%d dataset(s) of the failed run contain NaN or Inf", bad);
    char status[16] = "";
    hid_t a = H5Aopen(f, "status", H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    char *full = malloc(H5Tget_size(t) + 1);
    H5Aread(a, t, full);
    snprintf(status, sizeof status, "%s", full);
    free(full);
    H5Tclose(t);
    H5Aclose(a);
    CHECK(!strncmp(status, "failed: ", 8), "status of the failed run is '%s'", status);
    H5Fclose(f);
  }
  selm_scene_free(&sc);
  unlink(path);
}

/* The demo scene through the whole run path: no FFT per step, only for output. */
static void check_demo_ffts(const char *dir) {
  selm_scene sc;
  char path[512];
  snprintf(path, sizeof path, "%s/demo.h5", dir);
  if (selm_scene_load(SELM_SOURCE_DIR "/scenes/demo.yaml", &sc)) {
    CHECK(0, "demo scene: %s", selm_last_error());
    return;
  }
  selm_run_options opt = {.output = path, .force = true};
  selm_run_stats st;
  const int rc = selm_run(&sc, &opt, &st);
  CHECK(rc == SELM_OK, "demo run failed: %s", selm_last_error());
  printf("demo scene: %ld steps, %ld FFTs in steps, %ld for output\n", st.steps,
         st.ffts_step, st.ffts_output);
  CHECK(st.ffts_step == 0, "the fluid-only demo did %ld FFTs in its steps", st.ffts_step);
  CHECK(st.ffts_output > 0, "the output FFTs were not counted");
  selm_scene_free(&sc);
  unlink(path);
}

/* One NaN into the last frame of an output's /fields/velocity (frames x 3 x N^3). */
static int poison_last_frame(const char *path) {
  hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return -1;
  hid_t d = H5Dopen2(f, "/fields/velocity", H5P_DEFAULT), sp = H5Dget_space(d);
  hsize_t dims[5], at[5] = {0, 1, 2, 3, 4}, one[5] = {1, 1, 1, 1, 1};
  int rc = H5Sget_simple_extent_ndims(sp) == 5 ? 0 : -1;
  H5Sget_simple_extent_dims(sp, dims, NULL);
  at[0] = dims[0] - 1;
  const double nan = NAN;
  hid_t mem = H5Screate_simple(5, one, NULL);
  if (!rc) rc = H5Sselect_hyperslab(sp, H5S_SELECT_SET, at, NULL, one, NULL);
  if (!rc) rc = H5Dwrite(d, H5T_NATIVE_DOUBLE, mem, sp, H5P_DEFAULT, &nan) < 0 ? -1 : 0;
  H5Sclose(mem);
  H5Sclose(sp);
  H5Dclose(d);
  H5Fclose(f);
  return rc;
}

/* A run seeded from the last snapshot of an earlier run starts from that state. The
 * earlier run ends at strain 1 (lattice strain 0 after one remap). */
static void check_snapshot_restart(const char *dir) {
  char text[2048], path[512];
  snprintf(path, sizeof path, "%s/first.h5", dir);
  /* fixed steps, so the re-integration below takes exactly the same steps */
  snprintf(text, sizeof text,
           "grid: {N: 12, dx: 1.0}\n"
           "fluid: {viscosity: 0.2, density: 1.0}\n"
           "shear: {protocol: steady, rate: 0.5, start: rest}\n"
           "integrator: {method: imex, step: 0.05}\n"
           "run: {duration: 2.0}\n"
           "initial:\n  type: modes\n  modes:\n"
           "    - {m: [2, 1, -3], amplitude: [0.3, 0.5, 0.2], phase: 0.4}\n"
           "fft: {planner: estimate}\n");
  selm_scene a, b;
  selm_scene_parse("first.yaml", text, strlen(text), &a);
  selm_run_options opt = {.output = path, .force = true};
  CHECK(selm_run(&a, &opt, NULL) == SELM_OK, "first run: %s", selm_last_error());
  char second[2048];
  snprintf(second, sizeof second,
           "grid: {N: 12, dx: 1.0}\n"
           "fluid: {viscosity: 0.2, density: 1.0}\n"
           "shear: {protocol: steady, rate: 0.5}\n"
           "integrator: {method: imex, rtol: 1e-8, atol: 1e-11}\n"
           "run: {duration: 1.0}\n"
           "initial: {type: snapshot, file: %s}\n"
           "fft: {planner: estimate}\n",
           path);
  if (selm_scene_parse("second.yaml", second, strlen(second), &b)) {
    CHECK(0, "second scene: %s", selm_last_error());
    selm_scene_free(&a);
    return;
  }
  /* the first run's final state, integrated again to compare */
  selm_sim sa, sb;
  selm_sim_create(&a, 0.0, &sa);
  while (sa.step < a.steps) selm_sim_step(&sa, a.duration);
  CHECK(selm_sim_create(&b, 0.0, &sb) == SELM_OK, "seeding from a snapshot: %s",
        selm_last_error());
  const double d =
      ref_rel_diff(&sa.fluid, selm_sim_fluid_state(&sb), selm_sim_fluid_state(&sa));
  printf("restart from a snapshot at strain 1: |initial - earlier final| / max = %.2e\n",
         d);
  CHECK(d < 1e-13, "the seeded state differs from the snapshot by %.3e", d);
  selm_sim_free(&sa);
  selm_sim_free(&sb);
  /* a snapshot holding a NaN is refused at initial.file when the run is built */
  CHECK(poison_last_frame(path) == 0, "could not write a NaN into %s", path);
  const int rc = selm_sim_create(&b, 0.0, &sb);
  printf("a snapshot holding a NaN: %s\n", selm_last_error());
  CHECK(rc == SELM_EINVAL && strstr(selm_last_error(), "second.yaml:6: initial.file: ") &&
            strstr(selm_last_error(), "kinetic energy is nan: not finite"),
        "a NaN snapshot was not refused at initial.file");
  if (!rc) selm_sim_free(&sb);
  selm_scene_free(&a);
  selm_scene_free(&b);
  unlink(path);
}

/* A step from a state holding a NaN fails, and the diagnostic names where: the fluid
 * mode (signed wave indices, on a grid with N1 != N2 != N3 so that a swapped or
 * miscounted index shows) or the particle. The fluid alone keeps a NaN in its mode
 * (the viscous step and the projection act per mode), spread over its components
 * by the projection, so the first component named is x. */
static void check_nonfinite_named(void) {
  static const char *const cases[2] = {"", "structures: [{type: particles, positions: "
                                           "[[1, 2, 3], [4, 5, 6]]}]\n"};
  for (int k = 0; k < 2; k++) {
    char text[1024];
    snprintf(text, sizeof text,
             "grid: {N: [8, 6, 10], dx: 1.0}\nfluid: {viscosity: 1, density: 1}\n"
             "integrator: {method: imex, step: 0.1}\nrun: {steps: 2}\n%s"
             "fft: {planner: estimate}\n",
             cases[k]);
    selm_scene sc;
    selm_sim sim;
    if (selm_scene_parse("nan.yaml", text, strlen(text), &sc) ||
        selm_sim_create(&sc, 0, &sim)) {
      CHECK(0, "scene: %s", selm_last_error());
      return;
    }
    const selm_lattice *lat = &sim.fluid.lat;
    const char *want;
    if (k == 0) { /* mode (3, 2, -2), component y: storage (3, 2, 10 - 2) */
      selm_sim_fluid_state(&sim)[lat->nspec + selm_lattice_spec_index(lat, 3, 2, 8)] =
          NAN;
      want = "the fluid velocity's first non-finite mode m = (3, 2, -2), component x, is "
             "nan";
    } else {
      selm_sim_positions(&sim)[3 * 1 + 2] = NAN;
      want = "state is not finite (NaN or Inf, or its squares overflow): particle 1 at "
             "(nan, nan, nan);"; /* its velocity, interpolated there, is NaN */
    }
    /* the integrator starts from the state as it is now */
    const int rc = selm_sim_reset(&sim) ? -1 : selm_sim_step(&sim, INFINITY);
    const char *msg = selm_last_error();
    printf("a NaN in the state (%s): %s\n", k ? "a particle" : "the fluid", msg);
    CHECK(rc == SELM_ENUMERIC && strstr(msg, want), "the diagnostic does not say '%s'",
          want);
    selm_sim_free(&sim);
    selm_scene_free(&sc);
  }
}

int main(void) {
  char dir[] = "/tmp/selm-test-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  check_agreement();
  check_erk_instability(dir);
  check_demo_ffts(dir);
  check_snapshot_restart(dir);
  check_nonfinite_named();
  rmdir(dir);
  TEST_END();
}
