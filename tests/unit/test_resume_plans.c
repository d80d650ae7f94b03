/* A resumed run takes the FFTW plans of the run that wrote its checkpoint (core/fft.h,
 * integrators/checkpoint.h): with the measure planner (the default) FFTW times
 * candidate algorithms, so two processes may plan the same transforms differently and
 * their results differ in the last bits, which would break "--resume continues bit for
 * bit". The checkpoint carries FFTW's wisdom:
 *  - a process without wisdom cannot make the scene's plans from wisdom alone (so the
 *    next check can fail);
 *  - after importing the checkpoint's wisdom it can, all six of them;
 *  - a run resumed from the checkpoint (measure planner, exp noise, dimers) writes the
 *    uninterrupted run's output bit for bit. */
#include <fftw3.h>
#include <hdf5.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "checkpoint.h"
#include "error.h"
#include "h5io.h"
#include "run.h"
#include "testing.h"

static int run_to(const char *text, long steps, const char *out, const char *resume) {
  selm_scene sc;
  REQUIRE_OK(selm_scene_parse("plans", text, strlen(text), &sc));
  sc.steps = steps;
  sc.duration = steps * sc.integrator.step;
  /* a resumed run continues its output file (without --force) */
  selm_run_options opt = {.output = out, .force = !resume, .resume = resume};
  const int rc = selm_run(&sc, &opt, NULL);
  if (rc) fprintf(stderr, "run: %s\n", selm_last_error());
  selm_scene_free(&sc);
  return rc;
}

static double *velocity(const char *path, size_t *n) {
  hid_t f;
  if (selm_h5_open_read(path, &f)) return NULL;
  hid_t d = H5Dopen2(f, "/fields/velocity", H5P_DEFAULT), sp = H5Dget_space(d);
  *n = (size_t)H5Sget_simple_extent_npoints(sp);
  double *v = malloc(sizeof *v * *n);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  H5Sclose(sp);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

/* Whether this process can make the scene's plans from FFTW's wisdom alone. */
static bool plans_from_wisdom(void) {
  const int n[3] = {20, 20, 20};
  selm_lattice lat;
  selm_lattice_init(&lat, n, 1.0);
  selm_fft fft;
  const bool ok = selm_fft_init(&fft, &lat, SELM_FFT_WISDOM) == SELM_OK;
  if (ok) selm_fft_free(&fft);
  return ok;
}

int main(void) {
  char dir[] = "/tmp/selm-plans-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char text[2048], a[512], b[512], ck[512];
  snprintf(a, sizeof a, "%s/a.h5", dir);
  snprintf(b, sizeof b, "%s/b.h5", dir);
  snprintf(ck, sizeof ck, "%s/ck.h5", dir);
  snprintf(
      text, sizeof text,
      "units: reduced\ngrid: {N: 20, dx: 1.0}\nfluid: {viscosity: 0.05, density: 1.0}\n"
      "temperature: 1.0\nshear: {protocol: steady, rate: 0.3}\n"
      "integrator: {method: imex, step: 0.1}\nnoise: {scheme: exp, seed: 9}\n"
      "run: {steps: 20}\noutput: {every: 0.5, snapshot_every: 0.5}\n"
      "checkpoint: {every: 1.0, file: %s}\n"
      "structures: [{type: dimers, count: 20, seed: 3, "
      "bond: {type: harmonic, K: 0.5}}]\nfft: {planner: measure}\n",
      ck);

  CHECK(run_to(text, 20, a, NULL) == 0, "uninterrupted run");
  CHECK(run_to(text, 10, b, NULL) == 0, "run to step 10");
  fftw_forget_wisdom();
  const bool before = plans_from_wisdom();
  CHECK(selm_checkpoint_import_plans(ck) == SELM_OK, "%s", selm_last_error());
  const bool after = plans_from_wisdom();
  printf("plans from wisdom alone: without the checkpoint's %s, with it %s\n",
         before ? "yes" : "no", after ? "yes" : "no");
  CHECK(!before, "a process without wisdom made the plans from wisdom alone");
  CHECK(after, "the checkpoint's wisdom does not hold the run's plans");

  fftw_forget_wisdom();
  CHECK(run_to(text, 20, b, ck) == 0, "resumed run");
  size_t na = 0, nb = 0;
  double *va = velocity(a, &na), *vb = velocity(b, &nb);
  const bool same = va && vb && na == nb && !memcmp(va, vb, sizeof *va * na);
  printf("resumed at step 10 with the measure planner: velocity snapshots (%zu values) "
         "bit-identical: %s\n",
         na, same ? "yes" : "NO");
  CHECK(same, "the resumed run differs from the uninterrupted one");
  free(va);
  free(vb);
  unlink(a);
  unlink(b);
  unlink(ck);
  rmdir(dir);
  TEST_END();
}
