/* Benchmark: the time of one integrator step of the fluid-only deterministic scene
 * beside the time of the FFTs a step would need if it went to real space, measured in
 * the same process (ratios, not absolute times, are what to compare across
 * machines). The fluid-only step itself does no FFT (DESIGN.md §3).
 *
 * Output, one line per configuration, stable for comparison across commits:
 *   bench fluid N=<n> method=<table> h=<h> step_ms=<t> fft_pair3_ms=<t> fft_pair1_ms=<t>
 *     ratio_step_to_pair3=<r> ffts_per_step=<k> */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_common.h"
#include "progress.h"

/* Seconds per call of a forward + backward transform of ncomp components. */
static double time_fft_pair(selm_fft *fft, int ncomp) {
  bench_fft_fill(fft, ncomp);
  long reps = 0;
  const double t0 = selm_wall_seconds();
  double el;
  do {
    selm_fft_forward(fft, ncomp);
    selm_fft_backward(fft, fft->spec, ncomp);
    reps++;
  } while ((el = selm_wall_seconds() - t0) < 0.5);
  return el / reps;
}

static int bench(int n, const char *table) {
  char text[1024];
  snprintf(text, sizeof text,
           "grid: {N: %d, dx: 11.25}\n"
           "fluid: {viscosity: 6.0221e5, density: 6.0221e2}\n"
           "shear: {protocol: steady, rate: 0.1, start: rest}\n"
           "integrator: {method: imex, table: %s, step: 0.1}\n"
           "run: {steps: 1000000}\n"
           "initial:\n  type: modes\n  modes:\n"
           "    - {m: [1, 0, 1], amplitude: [0.1, 0.0, -0.1]}\n"
           "fft: {planner: measure}\n",
           n, table);
  selm_scene sc;
  selm_sim sim;
  if (bench_sim_open(text, &sc, &sim, NULL)) return 1;
  for (int i = 0; i < 3; i++) selm_sim_step(&sim, INFINITY); /* warm up */
  const long ffts0 = sim.fft.count, s0 = sim.step;
  const double t0 = selm_wall_seconds();
  double el;
  do {
    if (selm_sim_step(&sim, INFINITY)) {
      fprintf(stderr, "bench: %s\n", selm_last_error());
      return 1;
    }
  } while ((el = selm_wall_seconds() - t0) < 2.0);
  const long steps = sim.step - s0;
  const double step = el / steps, ffts = (double)(sim.fft.count - ffts0) / steps;
  const double pair3 = time_fft_pair(&sim.fft, 3), pair1 = time_fft_pair(&sim.fft, 1);
  printf(
      "bench fluid N=%d method=%s h=%g step_ms=%.4f fft_pair3_ms=%.4f fft_pair1_ms=%.4f "
      "ratio_step_to_pair3=%.3f ffts_per_step=%.2f\n",
      n, table, sc.integrator.step, 1e3 * step, 1e3 * pair3, 1e3 * pair1, step / pair3,
      ffts);
  bench_sim_close(&sim, &sc);
  return 0;
}

int main(int argc, char **argv) {
  int sizes[8] = {36, 64}, nsizes = 2;
  if (argc > 1) {
    nsizes = 0;
    for (int i = 1; i < argc && nsizes < 8; i++) sizes[nsizes++] = atoi(argv[i]);
  }
  const char *tables[3] = {"ARK324L2SA", "ARK436L2SA", "ARK548L2SA"};
  for (int i = 0; i < nsizes; i++)
    for (int k = 0; k < 3; k++)
      if (bench(sizes[i], tables[k])) return 1;
  return 0;
}
