/* Reproducibility of the fluctuating runs (DESIGN.md §5):
 *  - the same seed gives bit-identical output whatever the OpenMP thread count, also
 *    with enough particles for the parallel spreading and interpolation;
 *  - a run resumed from a checkpoint at step n writes output bit-identical to the
 *    uninterrupted run from step n on;
 *  - same-path refinement: the noise of a coarse step is the sum of the fine steps'
 *    increments it covers, so em converges strongly under refinement on one path;
 *  - a step split at the remaps inside it shares its increment among its parts;
 *  - temperature 0 draws no random numbers;
 *  - writing the noise (selm_thermal_set) equals adding it to zeros. */
#include <hdf5.h>
#include <math.h>
#include <omp.h>
#include <unistd.h>

#include "h5io.h"
#include "noise_common.h"
#include "rng.h"
#include "run.h"
#include "testing.h"

/* A whole dataset as doubles; *n gets its size. */
static double *read_all(const char *path, const char *dset, size_t *n) {
  hid_t f;
  if (selm_h5_open_read(path, &f)) return NULL;
  hid_t d = H5Dopen2(f, dset, H5P_DEFAULT);
  double *v = NULL;
  if (d >= 0) {
    hid_t sp = H5Dget_space(d);
    *n = (size_t)H5Sget_simple_extent_npoints(sp);
    v = malloc(sizeof *v * (*n ? *n : 1));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Sclose(sp);
    H5Dclose(d);
  }
  H5Fclose(f);
  return v;
}

static const char *const series[] = {"/timeseries/t",
                                     "/timeseries/kinetic_energy",
                                     "/timeseries/max_divergence",
                                     "/timeseries/strain_lattice",
                                     "/fields/velocity",
                                     NULL};

/* Parse and build a scene's simulation; on failure record it (CHECK) and return false. */
static bool open_sim(const char *name, const char *text, selm_scene *sc, selm_sim *sim) {
  if (selm_scene_parse(name, text, strlen(text), sc) || selm_sim_create(sc, 0, sim)) {
    CHECK(0, "%s", selm_last_error());
    return false;
  }
  return true;
}

/* The rows (and frames) of b equal those of a at the same steps, bit for bit. */
static int same_output(const char *a, const char *b) {
  size_t na, nb, fa, fb;
  double *sa = read_all(a, "/timeseries/step", &na),
         *sb = read_all(b, "/timeseries/step", &nb);
  double *qa = read_all(a, "/fields/step", &fa), *qb = read_all(b, "/fields/step", &fb);
  int bad = !sa || !sb || !qa || !qb || nb == 0;
  for (int k = 0; series[k] && !bad; k++) {
    const bool frames = !strncmp(series[k], "/fields", 7);
    size_t ma, mb;
    double *va = read_all(a, series[k], &ma), *vb = read_all(b, series[k], &mb);
    const size_t rows_a = frames ? fa : na, rows_b = frames ? fb : nb;
    const size_t w = rows_b ? mb / rows_b : 0;
    for (size_t j = 0; j < rows_b && !bad; j++) { /* find the row of a at b's step */
      const double step = (frames ? qb : sb)[j];
      size_t i = 0;
      while (i < rows_a && (frames ? qa : sa)[i] != step) i++;
      bad = i == rows_a || memcmp(va + i * w, vb + j * w, w * sizeof *va) != 0;
      if (bad) fprintf(stderr, "  %s differs at step %g\n", series[k], step);
    }
    free(va);
    free(vb);
  }
  free(sa);
  free(sb);
  free(qa);
  free(qb);
  return !bad;
}

static int run_to(const char *text, long steps, const char *out, const char *resume) {
  selm_scene sc;
  REQUIRE_OK(selm_scene_parse("repro", text, strlen(text), &sc));
  sc.steps = steps;
  sc.duration = steps * sc.integrator.step;
  selm_run_options opt = {.output = out, .force = true, .resume = resume};
  const int rc = selm_run(&sc, &opt, NULL);
  if (rc) fprintf(stderr, "run: %s\n", selm_last_error());
  selm_scene_free(&sc);
  return rc;
}

static void check_threads_and_resume(const char *dir, const char *scheme) {
  char text[1024], a[512], b[512], c[512], ck[512];
  snprintf(
      text, sizeof text,
      "units: reduced\ngrid: {N: 32, dx: 1.0}\nfluid: {viscosity: 0.05, density: 1.0}\n"
      "temperature: 1.0\nshear: {protocol: steady, rate: 0.7, start: rest}\n"
      "integrator: {method: imex, step: 0.1}\nnoise: {scheme: %s, seed: 42}\n"
      "run: {steps: 30}\noutput: {every: 0.2, snapshot_every: 1.0}\n"
      "checkpoint: {every: 1.0, file: %s/ck.h5}\n"
      "initial: {type: zero, thermal: true}\nfft: {planner: estimate}\n",
      scheme, dir);
  snprintf(a, sizeof a, "%s/a.h5", dir);
  snprintf(b, sizeof b, "%s/b.h5", dir);
  snprintf(c, sizeof c, "%s/c.h5", dir);
  snprintf(ck, sizeof ck, "%s/ck.h5", dir);
  omp_set_num_threads(1);
  CHECK(run_to(text, 30, a, NULL) == 0, "run with 1 thread");
  omp_set_num_threads(2);
  CHECK(run_to(text, 30, b, NULL) == 0, "run with 2 threads");
  const int threads_ok = same_output(a, b);
  printf("%s: output with 1 and 2 threads bit-identical: %s\n", scheme,
         threads_ok ? "yes" : "NO");
  CHECK(threads_ok, "%s: the thread count changed the output", scheme);
  /* interrupted at step 20 (its final checkpoint), then resumed; the step 0.1 is not
   * exact in binary, so the integrator's own running time must be restored too */
  CHECK(run_to(text, 20, b, NULL) == 0, "run to step 20");
  CHECK(run_to(text, 30, c, ck) == 0, "resume from step 20");
  const int resume_ok = same_output(a, c);
  printf("%s: resumed at step 20, output bit-identical from there: %s\n", scheme,
         resume_ok ? "yes" : "NO");
  CHECK(resume_ok, "%s: the resumed run differs from the uninterrupted one", scheme);
  unlink(a);
  unlink(b);
  unlink(c);
  unlink(ck);
}

/* A coarse step's noise (substeps 4) equals the fine steps' (substeps 2 each)
 * combined: (n1 + n2) / sqrt(2). */
static void check_same_path_noise(void) {
  const int n[3] = {8, 8, 8};
  const selm_shear none = {.kind = SELM_SHEAR_NONE};
  selm_fluid f;
  selm_fluid_init(&f, n, 1.0, 1.0, 1.0, &none);
  selm_thermal th = {.seed = 5, .C0 = 1.0};
  const size_t len = 3 * f.lat.nspec;
  double complex *coarse = calloc(len, sizeof *coarse), *f1 = calloc(len, sizeof *f1),
                 *f2 = calloc(len, sizeof *f2);
  selm_thermal_add(&th, &f, 0.0, SELM_STREAM_NOISE, 3, 4,
                   selm_thermal_equilibrium_amplitude, &th, coarse);
  selm_thermal_add(&th, &f, 0.0, SELM_STREAM_NOISE, 6, 2,
                   selm_thermal_equilibrium_amplitude, &th, f1);
  selm_thermal_add(&th, &f, 0.0, SELM_STREAM_NOISE, 7, 2,
                   selm_thermal_equilibrium_amplitude, &th, f2);
  double err = 0, mx = 0;
  for (size_t i = 0; i < len; i++) {
    err = fmax(err, cabs(coarse[i] - (f1[i] + f2[i]) * M_SQRT1_2));
    mx = fmax(mx, cabs(coarse[i]));
  }
  printf("coarse-step noise vs the sum of its two fine steps: max difference %.1e (of "
         "%.2f)\n",
         err, mx);
  CHECK(err < 1e-14 * mx, "the coarse increment is not the sum of the fine ones (%.3e)",
        err);
  free(coarse);
  free(f1);
  free(f2);
  selm_fluid_free(&f);
}

/* The amplitude sqrt(dt) for every mode: a part's Brownian increment, dt long. */
static void sqrt_dt_amplitude(const selm_mode_row *r, int len, void *ctx, double *a) {
  (void)r;
  for (int m2 = 0; m2 < len; m2++) a[m2] = sqrt(*(const double *)ctx);
}

/* w = sqrt(dt) P zeta for part `index` of step `step` (r substeps) cut at ends[]. */
static void draw_part(selm_thermal *th, const selm_fluid *f, uint64_t step, int r,
                      const double *ends, int index, double dt, double complex *w) {
  memset(&th->part, 0, sizeof th->part);
  for (int m = 0; m <= index; m++) th->part.end[m] = ends[m];
  th->part.index = index;
  selm_thermal_add(th, f, 0.0, SELM_STREAM_NOISE, step, r, sqrt_dt_amplitude, &dt, w);
  memset(&th->part, 0, sizeof th->part);
}

/* The largest difference between the parts of step `step` (h = 1, r substeps) cut at
 * ends[0 .. parts - 1] (the last 1) and the same intervals drawn by the run at
 * base_step, whose step j is substep j of this one, cut where these cuts fall inside
 * it (whole where none does): each coarse part must be the sum of the fine pieces it
 * covers. *scale: the coarse parts' largest amplitude. */
static double fine_mismatch(selm_thermal *th, const selm_fluid *f, uint64_t step, int r,
                            const double *ends, int parts, double *scale) {
  const size_t len = 3 * f->lat.nspec;
  double complex *diff = calloc(len * (size_t)parts, sizeof *diff),
                 *w = calloc(len, sizeof *w);
  double worst = 0, start = 0;
  *scale = 0;
  for (int k = 0; k < parts; k++) { /* the coarse parts */
    draw_part(th, f, step, r, ends, k, ends[k] - start, diff + k * len);
    start = ends[k];
  }
  for (size_t i = 0; i < len * (size_t)parts; i++) *scale = fmax(*scale, cabs(diff[i]));
  for (int j = 0; j < r; j++) { /* minus the fine run's pieces */
    double cut[SELM_STEP_PARTS] = {0};
    int nf = 0, owner[SELM_STEP_PARTS], k = 0;
    for (int m = 0; m < parts; m++) {
      const double x = ends[m] * r - j;
      if (x > 1e-9 && x < 1 - 1e-9) { /* a cut inside fine step j (past its t_tol) */
        owner[nf] = m;
        cut[nf++] = x;
      }
    }
    while (k < parts && ends[k] * r - j < 1 - 1e-9)
      k++; /* the part fine step j ends in */
    owner[nf] = k;
    cut[nf] = nf ? 1.0 : 0.0; /* uncut: drawn whole, as that run draws it */
    double a = 0;
    for (int q = 0; q <= nf; q++) {
      memset(w, 0, sizeof *w * len);
      draw_part(th, f, step * (uint64_t)r + (uint64_t)j, 1, cut, q,
                (nf ? cut[q] - a : 1.0) / r, w);
      a = cut[q];
      for (size_t i = 0; i < len; i++) diff[owner[q] * len + i] -= w[i];
    }
  }
  for (size_t i = 0; i < len * (size_t)parts; i++) worst = fmax(worst, cabs(diff[i]));
  free(diff);
  free(w);
  return worst;
}

/* A step split into parts (at the remaps inside it, integrators/sim.c) shares its
 * Brownian increment among them by the bridge of models/thermal.h: the parts'
 * increments add up to the whole step's, bit for bit up to rounding, and are
 * independent, each of variance its length. And the path is the same at the finer
 * step base_step: the fine run cuts its own steps at the same times, and its parts
 * add up to the coarse parts. Shares 0.3, 0.5, 0.2 of h = 1 in 2 substeps (cuts at
 * 0.6 of each, so every part has a piece of a cut substep), on N = 16;
 * the statistics run over the M = 16 x 16 x 7 modes with 0 < m2 < N/2 (no stored
 * partners; P has rank 2 there, so E |w|^2 = 2 dt per mode): the variance ratio has
 * SE sqrt(1/(2M)) = 0.017, a correlation coefficient between parts about
 * 1/sqrt(4M) = 0.012 (4M real degrees of freedom); each must lie within 4 SE. */
static void check_split_path_noise(void) {
  const int n[3] = {16, 16, 16}, parts = 3;
  const double share[3] = {0.3, 0.5, 0.2};
  const selm_shear none = {.kind = SELM_SHEAR_NONE};
  selm_fluid f;
  selm_fluid_init(&f, n, 1.0, 1.0, 1.0, &none);
  selm_thermal th = {.seed = 5, .C0 = 1.0};
  const size_t len = 3 * f.lat.nspec;
  double complex *whole = calloc(len, sizeof *whole), *w[3];
  double one = 1.0;
  const double ends[3] = {0.3, 0.8, 1.0};
  selm_thermal_add(&th, &f, 0.0, SELM_STREAM_NOISE, 11, 2, sqrt_dt_amplitude, &one,
                   whole);
  for (int k = 0; k < parts; k++) {
    w[k] = calloc(len, sizeof *w[k]);
    draw_part(&th, &f, 11, 2, ends, k, share[k], w[k]);
  }
  /* the fine run: r = 2 as above; and r = 3 with cuts at 0.2, 0.42, 0.8 (at 0.6,
   * 1.26, 2.4 substeps: awkward in binary, where a part compared by position could
   * take its start for its end), r = 4 with a cut on a substep's end (0.5) and two in
   * one substep, and r = 10 with a cut 4e-16 past a substep's start (0.1 + 0.2, as
   * the run computes its cuts), which the run at base_step takes at its step's start,
   * and another in that substep (0.35) */
  const double ends3[4] = {0.2, 0.42, 0.8, 1.0},
               ends4[5] = {0.1, 0.1249999, 0.5, 0.74, 1.0};
  volatile double tenth = 0.1; /* 0.1 + 0.2 = 0.30000000000000004 */
  const double ends10[4] = {tenth + 0.2, 0.35, 0.73, 1.0};
  double scale[4], path[4] = {fine_mismatch(&th, &f, 11, 2, ends, 3, &scale[0]),
                              fine_mismatch(&th, &f, 7, 3, ends3, 4, &scale[1]),
                              fine_mismatch(&th, &f, 5, 4, ends4, 5, &scale[2]),
                              fine_mismatch(&th, &f, 3, 10, ends10, 4, &scale[3])};
  double err = 0, mx = 0;
  for (size_t i = 0; i < len; i++) {
    err = fmax(err, cabs(whole[i] - (w[0][i] + w[1][i] + w[2][i])));
    mx = fmax(mx, cabs(whole[i]));
  }
  double sq[3] = {0, 0, 0}, cross[3] = {0, 0, 0}; /* cross: 01, 12, 02 */
  long modes = 0;
  for (int m1 = 0; m1 < n[0]; m1++)
    for (int m3 = 0; m3 < n[2]; m3++)
      for (int m2 = 1; 2 * m2 < n[1]; m2++, modes++)
        for (int c = 0; c < 3; c++) {
          const size_t i = c * f.lat.nspec + selm_lattice_spec_index(&f.lat, m1, m2, m3);
          for (int k = 0; k < parts; k++) sq[k] += creal(w[k][i] * conj(w[k][i]));
          for (int k = 0; k < parts; k++)
            cross[k] += creal(w[k][i] * conj(w[(k + 1) % parts][i]));
        }
  printf("a step cut by remaps vs the run at base_step: the fine pieces vs the coarse "
         "parts, 2 substeps %.1e, 3 substeps %.1e, 4 substeps %.1e, 10 substeps "
         "%.1e\n",
         path[0], path[1], path[2], path[3]);
  for (int c = 0; c < 4; c++)
    CHECK(path[c] < 1e-14 * scale[c],
          "the fine run's path differs from the coarse one's (case %d: %.3e of %.3e)", c,
          path[c], scale[c]);
  printf("a step's increment split 0.3/0.5/0.2 by the bridge: sum of the parts vs the "
         "whole %.1e (of %.2f);\n  variance / (2 dt) per mode",
         err, mx);
  CHECK(err < 1e-14 * mx, "the parts do not add up to the step (%.3e)", err);

  const double se_var = sqrt(1.0 / (2.0 * modes)), se_rho = 1 / sqrt(4.0 * modes);
  for (int k = 0; k < parts; k++) {
    const double ratio = sq[k] / (2 * share[k] * modes);
    printf(" %.4f", ratio);
    CHECK(fabs(ratio - 1) < 4 * se_var, "part %d's variance is %.4f of its length", k,
          ratio);
  }
  printf(" (SE %.4f); correlations", se_var);
  for (int k = 0; k < parts; k++) {
    const double rho = cross[k] / sqrt(sq[k] * sq[(k + 1) % parts]);
    printf(" %+.4f", rho);
    CHECK(fabs(rho) < 4 * se_rho, "parts %d and %d correlate by %.4f", k, (k + 1) % parts,
          rho);
  }
  printf(" (SE %.4f)\n", se_rho);
  for (int k = 0; k < parts; k++) free(w[k]);
  free(whole);
  selm_fluid_free(&f);
}

/* A step split at the remaps inside it draws the whole step's increment, shared among
 * the parts by their lengths (sim.c fixed_step sets the shares, thermal.c draws the
 * bridge). Seen on the modes the shear does not touch, m1 = 0: their d, rate and
 * label do not depend on the strain, and a remap's restoration adds nothing to them.
 * One fdt step of h = 1 at rate 1.6 (remaps at t = 0.3125 and 0.9375: three parts)
 * must inject there what the unsheared, whole step injects, from zero, up to the
 * parts' decay acting on each other's noise, O(a h) = 1e-5 relatively at
 * a_max h = 1.2e-5. Shares that are not the parts' lengths leave each part a unit
 * normal (no covariance test sees it) but break the sum: an O(1) difference. */
static void check_split_step_path(void) {
  const char *base =
      "units: reduced\ngrid: {N: 8, dx: 1.0}\nfluid: {viscosity: 1e-6, density: 1.0}\n"
      "temperature: 1.0\nintegrator: {method: imex, step: 1.0}\n"
      "noise: {scheme: fdt, seed: 21}\ninitial: {type: zero, thermal: false}\n"
      "run: {steps: 1}\nfft: {planner: estimate}\n";
  char sheared[512];
  snprintf(sheared, sizeof sheared, "%sshear: {protocol: steady, rate: 1.6}\n", base);
  selm_scene sa, sb;
  selm_sim a, b;
  if (!open_sim("split", sheared, &sa, &a)) return;
  if (!open_sim("whole", base, &sb, &b)) return;
  CHECK(selm_sim_step(&a, INFINITY) == 0 && selm_sim_step(&b, INFINITY) == 0, "%s",
        selm_last_error());
  CHECK(a.remaps == 2, "the sheared step took %ld remaps, not 2", a.remaps);
  const selm_lattice *lat = &a.fluid.lat;
  const double complex *wa = selm_sim_fluid_field(&a), *wb = selm_sim_fluid_field(&b);
  double err = 0, mx = 0;
  for (int c = 0; c < 3; c++)
    for (int m3 = 0; m3 < lat->n[2]; m3++)
      for (int m2 = 0; m2 < (int)lat->n2h; m2++) {
        const size_t i = c * lat->nspec + selm_lattice_spec_index(lat, 0, m2, m3);
        err = fmax(err, cabs(wa[i] - wb[i]));
        mx = fmax(mx, cabs(wb[i]));
      }
  printf("a step split in three at two remaps vs the whole unsheared step, modes "
         "m1 = 0: max difference %.2e of %.2e\n",
         err, mx);
  CHECK(mx > 0 && err < 1e-4 * mx,
        "the split step's noise differs from the whole step's by %.3e of %.3e", err, mx);
  selm_sim_free(&a);
  selm_sim_free(&b);
  selm_scene_free(&sa);
  selm_scene_free(&sb);
}

/* em at h, h/2, h/4 on one Brownian path (base_step h/4): differences shrink with h
 * (strong convergence); a different seed gives an O(1) difference. Under shear
 * (rate 0.9: remaps at t = 0.56, 1.67, 2.78, 3.89, inside a step at every h) the path
 * is the same through the remaps, which split the steps at the same times at every h:
 * the bridge is drawn per substep, the restoration keyed by the remap's count. */
static void check_same_path_convergence(const char *shear) {
  const double h0 = 0.4;
  double complex *w[4];
  size_t len = 0;
  for (int k = 0; k < 4; k++) {
    const double h = k < 3 ? h0 / (1 << k) : h0 / 4;
    char text[1024];
    snprintf(
        text, sizeof text,
        "units: reduced\ngrid: {N: 8, dx: 1.0}\nfluid: {viscosity: 0.05, density: 1.0}\n"
        "temperature: 1.0\nintegrator: {method: imex, step: %.17g}\n"
        "noise: {scheme: em, seed: %d, base_step: %.17g}\nrun: {duration: 4.0}\n"
        "fft: {planner: estimate}\n%s",
        h, k < 3 ? 8 : 9, h0 / 4, shear);
    selm_scene sc;
    selm_sim sim;
    if (!open_sim("path", text, &sc, &sim)) return;
    while (sim.step < sc.steps) selm_sim_step(&sim, INFINITY);
    if (*shear) CHECK(sim.remaps == 4, "%ld remaps at h = %g, not 4", sim.remaps, h);
    len = 3 * sim.fluid.lat.nspec;
    w[k] = malloc(sizeof *w[k] * len);
    memcpy(w[k], selm_sim_fluid_field(&sim), sizeof *w[k] * len);
    selm_sim_free(&sim);
    selm_scene_free(&sc);
  }
  double d[3] = {0, 0, 0}, scale = 0;
  for (size_t i = 0; i < len; i++) {
    d[0] = fmax(d[0], cabs(w[0][i] - w[2][i]));
    d[1] = fmax(d[1], cabs(w[1][i] - w[2][i]));
    d[2] = fmax(d[2], cabs(w[3][i] - w[2][i]));
    scale = fmax(scale, cabs(w[2][i]));
  }
  printf("em on one path%s, |w(h) - w(h/4)| = %.3e, |w(h/2) - w(h/4)| = %.3e (ratio "
         "%.2f, strong order 1 predicts 3); another seed: %.3e (field max %.2f)\n",
         *shear ? " through 4 remaps" : "", d[0], d[1], d[0] / d[1], d[2], scale);
  CHECK(d[0] / d[1] > 2, "no strong convergence on one path%s: ratio %.2f",
        *shear ? " under shear" : "", d[0] / d[1]);
  CHECK(d[2] > 10 * d[0], "a different seed is as close as the refined path");
  for (int k = 0; k < 4; k++) free(w[k]);
}

/* The end positions of a run with 300 particles (enough for the parallel spreading
 * over x-slabs and the parallel interpolation) on 32^3 nodes (enough for the
 * components' transforms in parallel) at the given thread count. */
static double *particle_run(const char *scene, int threads, size_t *n) {
  omp_set_num_threads(threads);
  selm_scene sc;
  selm_sim sim;
  if (!open_sim("particles", scene, &sc, &sim)) return NULL;
  int rc = 0;
  while (!rc && sim.step < sc.steps) rc = selm_sim_step(&sim, INFINITY);
  CHECK(rc == 0, "%s", selm_last_error());
  *n = 3 * sim.structures.np;
  double *X = malloc(sizeof *X * *n);
  memcpy(X, selm_sim_positions(&sim), sizeof *X * *n);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return X;
}

static void check_threads_with_particles(void) {
  static const char *const regimes[2] = {
      "integrator: {method: imex, step: 0.1}\nnoise: {scheme: exp, seed: 7}\n"
      "fluid: {viscosity: 0.05, density: 1.0}\n"
      "structures: [{type: dimers, count: 150, seed: 3, bond: {type: harmonic, K: 0.5}}]",
      "regime: overdamped\nintegrator: {method: trapezoidal, step: 0.1}\n"
      "noise: {seed: 7}\nfluid: {viscosity: 0.05}\n"
      "structures: [{type: dimers, count: 150, seed: 3, bond: {type: harmonic, K: "
      "0.5}}]"};
  for (int r = 0; r < 2; r++) {
    char text[1024];
    snprintf(text, sizeof text,
             "units: reduced\ngrid: {N: 32, dx: 1.0}\ntemperature: 1.0\n"
             "shear: {protocol: steady, rate: 0.2}\nrun: {steps: 20}\n%s\n"
             "fft: {planner: estimate}\n",
             regimes[r]);
    size_t n1 = 0, n2 = 0;
    double *a = particle_run(text, 1, &n1), *b = particle_run(text, 2, &n2);
    const bool same = a && b && n1 == n2 && !memcmp(a, b, sizeof *a * n1);
    printf("%s, 300 particles: positions with 1 and 2 threads bit-identical: %s\n",
           r ? "overdamped" : "fluctuating (exp)", same ? "yes" : "NO");
    CHECK(same, "the thread count changed the particles' path (%s)",
          r ? "overdamped" : "fluctuating");
    free(a);
    free(b);
  }
}

static void check_zero_temperature(void) {
  const char *text =
      "units: reduced\ngrid: {N: 8, dx: 1.0}\nfluid: {viscosity: 0.05, density: 1.0}\n"
      "integrator: {method: imex, step: 1.0}\nrun: {steps: 5}\n"
      "initial: {type: modes, modes: [{m: [1, 0, 0], amplitude: [0, 1, 0]}]}\n"
      "fft: {planner: estimate}\n";
  selm_scene sc;
  selm_sim sim;
  selm_scene_parse("cold", text, strlen(text), &sc);
  selm_sim_create(&sc, 0, &sim);
  while (sim.step < sc.steps) selm_sim_step(&sim, INFINITY);
  printf("temperature 0: noise layer built: %s\n", sim.have_noise ? "yes" : "no");
  CHECK(!sim.have_noise && sim.sys.noise == NULL,
        "a zero-temperature run built the noise layer");
  selm_sim_free(&sim);
  selm_scene_free(&sc);
}

/* selm_thermal_set writes what selm_thermal_add adds to a field of zeros (the same
 * values; a zero's sign may differ), whatever the field held (NaN here): every stored
 * entry is written once, k = 0 too; on an even and an odd N2 (with and without the m2 =
 * N2/2 plane) and at a strain. */
static void check_set_equals_add(void) {
  const char *grids[2] = {"8", "[6, 7, 6]"};
  for (int g = 0; g < 2; g++) {
    char text[512];
    snprintf(text, sizeof text,
             "units: reduced\ngrid: {N: %s, dx: 1.0}\n"
             "fluid: {viscosity: 0.05, density: 1.0}\n"
             "integrator: {method: imex, step: 1.0}\nrun: {steps: 5}\n"
             "fft: {planner: estimate}\n",
             grids[g]);
    selm_scene sc;
    selm_sim sim;
    if (!open_sim("set", text, &sc, &sim)) return;
    const size_t n = 3 * sim.fluid.lat.nspec;
    double complex *a = malloc(sizeof *a * n), *b = calloc(n, sizeof *b);
    for (size_t i = 0; i < n; i++) a[i] = selm_cmplx(NAN, NAN);
    selm_thermal ta = {.seed = 5, .C0 = 2.0}, tb = ta;
    selm_thermal_set(&ta, &sim.fluid, 0.3, SELM_STREAM_NOISE, 9, 2,
                     selm_thermal_equilibrium_amplitude, &ta, a);
    selm_thermal_add(&tb, &sim.fluid, 0.3, SELM_STREAM_NOISE, 9, 2,
                     selm_thermal_equilibrium_amplitude, &tb, b);
    size_t differ = 0; /* by value: a signed zero may differ, a NaN left over not */
    for (size_t i = 0; i < n; i++) differ += a[i] != b[i];
    const bool same = differ == 0 && ta.variates == tb.variates;
    printf("grid %s: entries where set differs from adding to zeros: %zu of %zu\n",
           grids[g], differ, n);
    CHECK(same, "selm_thermal_set differs from adding to zeros on grid %s", grids[g]);
    free(a);
    free(b);
    selm_sim_free(&sim);
    selm_scene_free(&sc);
  }
}

int main(void) {
  char dir[] = "/tmp/selm-repro-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  check_threads_and_resume(dir, "fdt");
  check_threads_and_resume(dir, "exp");
  check_threads_with_particles();
  check_same_path_noise();
  check_split_path_noise();
  check_split_step_path();
  check_same_path_convergence("");
  check_same_path_convergence("shear: {protocol: steady, rate: 0.9}\n");
  check_zero_temperature();
  check_set_equals_add();
  rmdir(dir);
  TEST_END();
}
