/* Benchmark: the time of one step in each regime beside the time of the FFTs and
 * normal variates that step needs, both measured in the same process, so the ratio
 * says how much of a step is work other than FFTs and random numbers (ratios, not
 * absolute times, compare across machines).
 *
 * Cases: grid N in {27, 36, 64, 128} (or the sizes given as arguments) times the
 * regimes fluid (no structures), dimers (1000 particles as 500 FENE dimers in the
 * fluid) and overdamped (the same dimers, regime: overdamped), each at T = 0 and at
 * T = 300 K (paper units, noise scheme exp for the fluid regimes).
 *
 * One line per case, stable for comparison across commits:
 *   bench regimes N=<n> regime=<fluid|dimers|overdamped> T=<T> threads=<t>
 *     method=<integrator> steps=<timed steps> step_ms=<median step>
 *     ffts_per_step=<component transforms> variates_per_step=<normals>
 *     remaps_per_step=<strain remaps>
 *     fft_ms=<one component transform> fft_pair3_ms=<r2c + c2r of 3 components>
 *     variate_ns=<one normal> model_ms=<ffts*fft_ms + variates*variate_ns>
 *     ratio=<step_ms / model_ms, inf if the step does neither>
 *     state_B_per_pt=<state N_Vector> fft_B_per_pt=<FFT work arrays>
 *     heap_B_per_pt=<all heap selm_sim_create allocated>
 * fft_ms is a sixth of the 3-component pair (FFTW's execution alone) on the simulation's
 * own plans (the statistics count component transforms in either direction); variate_ns
 * is selm_rng_normals4 drawing the lattice's N1 N3 rows of N/2 + 1 modes, 4 normals
 * each, as the noise layer does, in one OpenMP loop like the layer's. Bytes are per grid
 * point (N^3): state is the integrator's state vector (the positions alone in the
 * overdamped regime), fft the plan's real and spectral arrays, heap everything malloc'ed
 * while building the simulation (state, the integrator's work vectors, noise layer,
 * coupling, FFTW plans). Times are medians of individually timed calls, robust to other
 * load on the machine, and the three are sampled in turn (four steps back to back, four
 * FFT pairs, a lattice of variates, again), so a change of load during the case (which
 * moved the step time here by up to 2x within minutes) weighs on both sides of the
 * ratio. (One step after each pair instead read 5% slower: its data were no longer in
 * cache, as they are in a run.) */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_common.h"
#include "progress.h"
#include "rng.h"

enum { REGIME_FLUID, REGIME_DIMERS, REGIME_OVERDAMPED };
static const char *const regime_names[3] = {"fluid", "dimers", "overdamped"};

enum { MAX_SAMPLES = 4096 };

/* Seconds of one r2c + c2r pair of 3 components on the simulation's plans: FFTW's
 * transforms alone, without selm's N^{-1/2} passes (the arrays are refilled outside
 * the timing: the step that follows uses them as scratch). */
static double fft_pair3_sample(selm_fft *fft) {
  bench_fft_fill(fft, 3);
  const double t0 = selm_wall_seconds();
  selm_fft_forward_unscaled(fft, 3);
  selm_fft_backward_unscaled(fft, 3);
  return selm_wall_seconds() - t0;
}

/* Seconds per normal variate of the project's generator, drawn as the noise layer
 * draws them: the lattice's `rows` rows of `row` modes (N/2 + 1), 4 normals each, in
 * one OpenMP loop over rows (as the layer's over slabs). A whole lattice per sample:
 * with fewer rows, waking the threads (passive waiting) weighed on the 2-thread
 * figure. */
static double variate_sample(int row, int rows, uint64_t k) {
  double acc = 0;
  const double t0 = selm_wall_seconds();
#pragma omp parallel for schedule(static) reduction(+ : acc)
  for (int i = 0; i < rows; i++) {
    double x[4 * row];
    selm_rng_normals4(1, SELM_STREAM_TEST, k, (uint64_t)(i * row), (size_t)row, x);
    acc += x[0] + x[4 * row - 1];
  }
  const double t = (selm_wall_seconds() - t0) / (4.0 * rows * row);
  if (acc == 1e300) puts(""); /* keep the loop */
  return t;
}

/* The scene of a case as YAML text. */
static void scene_text(char *text, size_t size, int n, int regime, double T) {
  const bool od = regime == REGIME_OVERDAMPED, thermal = T > 0;
  char noise[64] = "", initial[256] = "", structures[256] = "";
  if (thermal)
    snprintf(noise, sizeof noise, "noise: {%sseed: 1}\n", od ? "" : "scheme: exp, ");
  if (!od)
    snprintf(initial, sizeof initial, "%s",
             thermal ? "initial: {type: zero, thermal: true}\n"
                     : "initial:\n  type: modes\n  modes:\n"
                       "    - {m: [1, 0, 1], amplitude: [0.1, 0.0, -0.1]}\n");
  /* scenes/dimers.yaml's dimers, with r0 = 100 nm below half the smallest box
   * (152 nm at N = 27). Overdamped, at h = 200, the shear rate is 0.0025, a strain of
   * 1/2 a step (0.05, as in the fluid regimes, was 10 a step: it stretched the dimers
   * without bound, and at N = 27 a particle passed 1e9 box lengths, a numerical
   * failure, at step 332), and the bond is a Hookean one of the same K (same
   * relaxation time, same work per step): even at 1/2 a step FENE bonds pass r0 by
   * the third step (the trapezoidal predictor stops there). The overdamped step's
   * cost does not depend on the rate: it has no fluid state to remap. */
  if (regime != REGIME_FLUID)
    snprintf(structures, sizeof structures,
             "structures: [{type: dimers, count: 500, seed: 2, bond: {type: %s, "
             "K: 8.9796e3%s}}]\n",
             od ? "harmonic" : "fene", od ? "" : ", r0: 100");
  snprintf(text, size,
           "units: paper\n%sgrid: {N: %d, dx: 11.25}\n"
           "fluid: {viscosity: 6.0221e5%s}\ntemperature: %g\n"
           "shear: {protocol: steady, rate: %g}\n"
           "integrator: {%s}\n%srun: {steps: 1000000}\n%s%sfft: {planner: measure}\n",
           od ? "regime: overdamped\n" : "", n, od ? "" : ", density: 6.0221e2", T,
           od ? 0.0025 : 0.05,
           od ? "method: trapezoidal, step: 200"
              : "method: imex, table: ARK324L2SA, step: 0.1",
           noise, structures, initial);
}

static int bench(int n, int regime, double T) {
  char text[2048];
  scene_text(text, sizeof text, n, regime, T);
  selm_scene sc;
  selm_sim sim;
  double heap;
  if (bench_sim_open(text, &sc, &sim, &heap)) return 1;
  /* N = 128: a few steps only; smaller grids: at least 5 steps and 1 s */
  const int warm = n >= 128 ? 1 : 2, min_steps = n >= 128 ? 3 : 5;
  const double budget = n >= 128 ? 0.0 : 1.0;
  int rc = 0;
  for (int i = 0; i < warm && !rc; i++) rc = selm_sim_step(&sim, INFINITY);
  /* rounds of ROUND steps back to back (as a run takes them), then as many FFT pairs
   * and one lattice of variates, so the three medians see the same load on a shared
   * machine */
  enum { ROUND = 4 };
  static double t[MAX_SAMPLES], tp[MAX_SAMPLES], tq[MAX_SAMPLES / ROUND];
  const long *vp = selm_sim_variates(&sim);
  const int row = (int)sim.fluid.lat.n2h, rows = sim.fluid.lat.n[0] * sim.fluid.lat.n[2];
  long fsteps = 0, vsteps = 0;
  const long r0 = sim.remaps;
  int steps = 0, rounds = 0;
  const double start = selm_wall_seconds();
  while (!rc && steps + ROUND <= MAX_SAMPLES &&
         (steps < min_steps || selm_wall_seconds() - start < budget)) {
    const long f0 = sim.fft.count, v0 = vp ? *vp : 0;
    for (int k = 0; k < ROUND && !rc; k++) {
      const double t0 = selm_wall_seconds();
      rc = selm_sim_step(&sim, INFINITY);
      t[steps + k] = selm_wall_seconds() - t0;
    }
    fsteps += sim.fft.count - f0; /* the steps' transforms, not the pairs' */
    vsteps += (vp ? *vp : 0) - v0;
    for (int k = 0; k < ROUND; k++) tp[steps + k] = fft_pair3_sample(&sim.fft);
    tq[rounds] = variate_sample(row, rows, (uint64_t)rounds);
    steps += ROUND;
    rounds++;
  }
  if (rc) {
    fprintf(stderr, "bench: N=%d regime=%s T=%g: %s\n", n, regime_names[regime], T,
            selm_last_error());
    bench_sim_close(&sim, &sc);
    return 1;
  }
  const double ffts = (double)fsteps / steps, vars = (double)vsteps / steps;
  const double remaps = (double)(sim.remaps - r0) / steps;
  const double step = bench_median(t, steps), pair = bench_median(tp, steps);
  const double tf = pair / 6, tv = bench_median(tq, rounds);
  const double model = ffts * tf + vars * tv;
  const double pts = (double)sim.fluid.lat.nreal;
  const double state = sim.overdamped ? sizeof(double) * 3.0 * sim.structures.np
                                      : sizeof(double) * (double)N_VGetLength(sim.y);
  const double fftb = sizeof(double) * 3.0 * sim.fluid.lat.nreal +
                      sizeof(double complex) * 3.0 * sim.fluid.lat.nspec;
  char method[96];
  snprintf(method, sizeof method, "%s", selm_sim_method(&sim));
  for (char *p = method; *p; p++)
    if (*p == ' ') *p = '-';
  char ratio[32];
  if (model > 0)
    snprintf(ratio, sizeof ratio, "%.3f", step / model);
  else
    snprintf(ratio, sizeof ratio, "inf");
  printf("bench regimes N=%d regime=%s T=%g threads=%d method=%s steps=%d step_ms=%.4f "
         "ffts_per_step=%.1f variates_per_step=%.0f remaps_per_step=%.3f fft_ms=%.5f "
         "fft_pair3_ms=%.4f "
         "variate_ns=%.2f model_ms=%.4f ratio=%s state_B_per_pt=%.3g fft_B_per_pt=%.3g "
         "heap_B_per_pt=%.3g\n",
         n, regime_names[regime], T, omp_get_max_threads(), method, steps, 1e3 * step,
         ffts, vars, remaps, 1e3 * tf, 1e3 * pair, 1e9 * tv, 1e3 * model, ratio,
         state / pts, fftb / pts, heap / pts);
  fflush(stdout);
  bench_sim_close(&sim, &sc);
  return 0;
}

int main(int argc, char **argv) {
  /* arguments (optional, any order): grid sizes, regime names, T=<temperature> */
  int sizes[8] = {27, 36, 64, 128}, nsizes = 0, regimes[3], nregimes = 0;
  double temps[2] = {0, 300};
  int ntemps = 0;
  for (int i = 1; i < argc; i++) {
    int r = 0;
    while (r < 3 && strcmp(argv[i], regime_names[r])) r++;
    if (r < 3 && nregimes < 3)
      regimes[nregimes++] = r;
    else if (!strncmp(argv[i], "T=", 2) && ntemps < 2)
      temps[ntemps++] = atof(argv[i] + 2);
    else if (atoi(argv[i]) > 0 && nsizes < 8)
      sizes[nsizes++] = atoi(argv[i]);
    else {
      fprintf(stderr, "usage: bench_regimes [N ...] [fluid|dimers|overdamped ...] "
                      "[T=<temperature> ...]\n");
      return 2;
    }
  }
  if (!nsizes) nsizes = 4;
  if (!nregimes)
    for (; nregimes < 3; nregimes++) regimes[nregimes] = nregimes;
  if (!ntemps) ntemps = 2;
  for (int i = 0; i < nsizes; i++)
    for (int r = 0; r < nregimes; r++)
      for (int k = 0; k < ntemps; k++)
        if (bench(sizes[i], regimes[r], temps[k])) return 1;
  return 0;
}
