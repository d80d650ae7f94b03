/* Benchmark: time per step against the number of particles at N = 36 (dimers with
 * FENE bonds in water at 300 K, exp scheme, fixed step), beside the time of one
 * FFTW r2c + c2r pair of three components measured in the same process.
 *
 * One line per case, stable for comparison across commits:
 *   bench structures N=<n> particles=<p> threads=<t> step_ms=<t> fft_pair3_ms=<t>
 *     ratio_step_to_pair3=<r> ffts_per_step=<k> variates_per_step=<k> */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_common.h"
#include "progress.h"

static double best_of(selm_sim *sim, int trials, double seconds, long *steps_out) {
  double best = INFINITY;
  long steps = 0;
  for (int k = 0; k < trials; k++) {
    const long s0 = sim->step;
    const double t0 = selm_wall_seconds();
    double el;
    do {
      if (selm_sim_step(sim, INFINITY)) return NAN;
    } while ((el = selm_wall_seconds() - t0) < seconds);
    best = fmin(best, el / (sim->step - s0));
    steps += sim->step - s0;
  }
  *steps_out = steps;
  return best;
}

static double fft_pair(selm_fft *fft) {
  double best = INFINITY;
  for (int k = 0; k < 5; k++) {
    long n = 0;
    const double t0 = selm_wall_seconds();
    double el;
    do {
      selm_fft_forward(fft, 3);
      selm_fft_backward(fft, fft->spec, 3);
      n++;
    } while ((el = selm_wall_seconds() - t0) < 0.2);
    best = fmin(best, el / n);
  }
  return best;
}

int main(void) {
  const int counts[4] = {0, 100, 1000, 10000};
  for (int c = 0; c < 4; c++) {
    char text[2048], structures[256] = "";
    if (counts[c] > 0)
      snprintf(structures, sizeof structures,
               "structures: [{type: dimers, count: %d, bond: {type: fene, K: 8.9796e3, "
               "r0: 200}}]\n",
               counts[c] / 2);
    snprintf(text, sizeof text,
             "units: paper\ngrid: {N: 36, dx: 11.25}\n"
             "fluid: {viscosity: 6.0221e5, density: 6.0221e2}\ntemperature: 300\n"
             "shear: {protocol: steady, rate: 0.01}\n"
             "integrator: {method: imex, table: ARK324L2SA, step: 0.1}\n"
             "noise: {scheme: exp}\nrun: {steps: 1000000}\n%s"
             "initial: {type: zero, thermal: true}\nfft: {planner: measure}\n",
             structures);
    selm_scene sc;
    selm_sim sim;
    if (bench_sim_open(text, &sc, &sim, NULL)) return 1;
    for (int i = 0; i < 3; i++) selm_sim_step(&sim, INFINITY);
    const long f0 = sim.fft.count, v0 = sim.noise.th.variates;
    long steps = 1;
    const double step = best_of(&sim, 3, 1.0, &steps);
    const double ffts = (double)(sim.fft.count - f0) / steps;
    const double vars = (double)(sim.noise.th.variates - v0) / steps;
    const double pair = fft_pair(&sim.fft);
    printf("bench structures N=36 particles=%d threads=%d step_ms=%.3f fft_pair3_ms=%.3f "
           "ratio_step_to_pair3=%.2f ffts_per_step=%.1f variates_per_step=%.0f\n",
           counts[c], omp_get_max_threads(), 1e3 * step, 1e3 * pair, step / pair, ffts,
           vars);
    bench_sim_close(&sim, &sc);
  }
  return 0;
}
