/* Shared pieces of the noise tests: a small thermal scene in reduced units (C0 = 1,
 * or given constants) and the per-node variance time series it produces. */
#ifndef SELM_TEST_NOISE_COMMON_H
#define SELM_TEST_NOISE_COMMON_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "stats.h"

/* The physical constants of a noise scene (reduced units, k_B = 1). */
typedef struct {
  double dx, rho, kT;
} noise_units;

/* A thermal scene with constants u on an N^3 lattice with a_max h = ah at s = 0
 * (a_max = 12 nu / dx^2), step 1, and the given shear and scheme. */
static inline int noise_scene_units(selm_scene *sc, noise_units u, int n, double ah,
                                    const char *shear, const char *scheme, long steps,
                                    unsigned seed) {
  char text[2048];
  snprintf(text, sizeof text,
           "units: reduced\n"
           "grid: {N: %d, dx: %.17g}\n"
           "fluid: {viscosity: %.17g, density: %.17g}\n"
           "temperature: %.17g\n"
           "shear: %s\n"
           "integrator: {method: imex, table: ARK324L2SA, step: 1.0}\n"
           "noise: {scheme: %s, seed: %u}\n"
           "run: {steps: %ld}\n"
           "initial: {type: zero, thermal: true}\n"
           "fft: {planner: estimate}\n",
           n, u.dx, u.rho * ah * u.dx * u.dx / 12.0, u.rho, u.kT, shear, scheme, seed,
           steps);
  return selm_scene_parse("noise-test", text, strlen(text), sc);
}

/* The same at k_B T = rho = dx = 1 (C0 = 1). */
static inline int noise_scene(selm_scene *sc, int n, double ah, const char *shear,
                              const char *scheme, long steps, unsigned seed) {
  const noise_units one = {1.0, 1.0, 1.0};
  return noise_scene_units(sc, one, n, ah, shear, scheme, steps, seed);
}

/* Per-node variance (mean square per node and component) of the whole field. */
static inline double node_variance(selm_sim *sim) {
  const double nodes = 3.0 * (double)sim->fluid.lat.nreal;
  return 2.0 * selm_fluid_kinetic_energy(&sim->fluid, selm_sim_fluid_field(sim)) /
         (sim->fluid.rho * nodes);
}

#endif
