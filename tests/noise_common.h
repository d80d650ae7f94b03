/* Shared pieces of the noise tests: a small thermal scene in reduced units (C0 = 1)
 * and the per-node variance time series it produces. */
#ifndef SELM_TEST_NOISE_COMMON_H
#define SELM_TEST_NOISE_COMMON_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "stats.h"

/* A scene at k_B T = rho = dx = 1 (C0 = 1) on an N^3 lattice with a_max h = ah at
 * s = 0 (a_max = 12 nu for dx = 1), step 1, and the given shear and scheme. */
static inline int noise_scene(selm_scene *sc, int n, double ah, const char *shear,
                              const char *scheme, long steps, unsigned seed) {
  char text[2048];
  snprintf(text, sizeof text,
           "units: reduced\n"
           "grid: {N: %d, dx: 1.0}\n"
           "fluid: {viscosity: %.17g, density: 1.0}\n"
           "temperature: 1.0\n"
           "shear: %s\n"
           "integrator: {method: imex, table: ARK324L2SA, step: 1.0}\n"
           "noise: {scheme: %s, seed: %u}\n"
           "run: {steps: %ld}\n"
           "initial: {type: zero, thermal: true}\n"
           "fft: {planner: estimate}\n",
           n, ah / 12.0, shear, scheme, seed, steps);
  return selm_scene_parse("noise-test", text, strlen(text), sc);
}

/* Per-node variance (mean square per node and component) of the whole field. */
static inline double node_variance(selm_sim *sim) {
  const double nodes = 3.0 * (double)sim->fluid.lat.nreal;
  return 2.0 * selm_fluid_kinetic_energy(&sim->fluid, selm_sim_fluid_field(sim)) /
         (sim->fluid.rho * nodes);
}

#endif
