#include "mobility_measure.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim.h"

double ref_fluctuating_mobility(ref_fluid p, int n, const double X[3]) {
  /* h in the fluid's viscous time rho dx^2 / mu; F such that the particle moves the
   * same distance in dx during the run, 5e-6 dx: the mobility varies with the position
   * in the cell, by 1.5%, so at F = 1e-6 (a move of 5e-3 dx) the measurement was 1e-4
   * off the mobility at X (test_mobility's lattice Green's function) */
  const double h = 2e4 * p.rho * p.dx * p.dx / p.mu, F = 1e-9 * p.mu * p.mu / p.rho;
  char text[1024];
  snprintf(text, sizeof text,
           "units: reduced\ngrid: {N: %d, dx: %.17g}\n"
           "fluid: {viscosity: %.17g, density: %.17g}\n"
           "integrator: {method: imex, table: ARK324L2SA, step: %.17g}\n"
           "run: {steps: 12}\n"
           "structures: [{type: particles, positions: [[%.17g, %.17g, %.17g]], "
           "force: [%.17g, 0, 0]}]\nfft: {planner: estimate}\n",
           n, p.dx, p.mu, p.rho, h, X[0], X[1], X[2], F);
  selm_scene sc;
  selm_sim sim;
  if (selm_scene_parse("mobility", text, strlen(text), &sc)) return NAN;
  if (selm_sim_create(&sc, 0, &sim)) {
    selm_scene_free(&sc);
    return NAN;
  }
  double x0 = 0, v = NAN;
  int s = 0;
  for (; s < 12; s++) {
    if (selm_sim_step(&sim, INFINITY)) break;
    if (s == 5) x0 = selm_sim_positions(&sim)[0];
  }
  if (s == 12) v = (selm_sim_positions(&sim)[0] - x0) / (6 * h);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return v / F;
}
