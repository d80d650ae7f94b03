/* A particle pushed along y (the vorticity direction) under steady shear, in the
 * fluctuating regime at T = 0, moves with its own flow (models/fluid.h): the lattice
 * carries w' at U = rate z, and the particle moves at U + Gamma w'. Rotating by pi about
 * the y axis through the particle maps the problem onto itself, so its velocity minus
 * U(X) has no x or z part; and as rho -> 0 its y velocity is the overdamped regime's
 * mobility times the force, at the same positions and strains.
 *
 * N = 16, dx = mu = 1, rate 0.05, F = e_y at (8.3, 8.2, 7.5); velocities over t = 36 to
 * 60 (strains 1.8 to 3, across the remap at 2.5), after the fluid's slowest mode has
 * decayed by e^-5.5 (nu k_min^2 = 0.154). Measured: |v_x - U|, |v_z| = 9e-7 v_y; at rho =
 * 0.01, v_y 1.2e-4 from the overdamped one (transients and the ARK step); at rho = 1,
 * 0.77% below, the O(Re) effect of the shear advection on the particle's wake (Re = rho
 * rate a^2 / mu = 0.08). Earlier versions moved the particles at rate (z - zbar), zbar =
 * (N - 1) dx / 2, while the lattice carried their flow at rate z: every particle slipped
 * at rate zbar past its own flow (an Oseen drag at Re = rho rate zbar a / mu = 0.47), and
 * this test read |v_x - U| = 2.3e-3 v_y and v_y 9.9% below the overdamped one at rho = 1.
 * The bounds: 1e-5 v_y for the symmetry, 1e-3 at rho = 0.01, 2% at rho = 1 (between the
 * physical 0.77% and the defect's 9.9%). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "testing.h"

static const double RATE = 0.05, T0 = 36, T1 = 60;

/* The particle's mean velocity over [T0, T1], minus U at its mean height. */
static int velocity(const char *regime, double v[3]) {
  char text[1024];
  snprintf(text, sizeof text,
           "units: reduced\ngrid: {N: 16, dx: 1.0}\ntemperature: 0\n"
           "shear: {protocol: steady, rate: %g, start: sheared}\n%s\n"
           "run: {duration: %g}\n"
           "structures: [{type: particles, positions: [[8.3, 8.2, 7.5]], force: [0, "
           "1.0, 0]}]\nfft: {planner: estimate}\n",
           RATE, regime, T1);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse("sheared_mobility", text, strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  double X0[3] = {0};
  while (sim.step < sc.steps) {
    if (fabs(sim.t - T0) < 1e-9) memcpy(X0, selm_sim_positions(&sim), sizeof X0);
    REQUIRE_OK(selm_sim_step(&sim, T1));
  }
  const double *X = selm_sim_positions(&sim);
  for (int c = 0; c < 3; c++) v[c] = (X[c] - X0[c]) / (T1 - T0);
  v[0] -= RATE * 0.5 * (X[2] + X0[2]);
  printf("%s\n    v - U = (%.6e, %.6e, %.6e)\n", regime, v[0], v[1], v[2]);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(void) {
  const char *fluct = "fluid: {viscosity: 1.0, density: %s}\n"
                      "integrator: {method: imex, table: ARK324L2SA, step: 0.05}";
  char heavy[256], light[256];
  snprintf(heavy, sizeof heavy, fluct, "1.0");
  snprintf(light, sizeof light, fluct, "0.01");
  double vh[3], vl[3], vo[3];
  if (velocity(heavy, vh) || velocity(light, vl) ||
      velocity("regime: overdamped\nfluid: {viscosity: 1.0}\n"
               "integrator: {method: em, step: 0.5}",
               vo))
    return 1;
  const double cross = fmax(fabs(vh[0]), fabs(vh[2])) / vh[1];
  const double dl = vl[1] / vo[1] - 1, dh = vh[1] / vo[1] - 1;
  printf("rho = 1: cross-flow %.2e of v_y, v_y %+.3f%% from overdamped; rho = 0.01: "
         "%+.2e\n",
         cross, 100 * dh, dl);
  CHECK(cross < 1e-5, "the particle moves across its push relative to U: %.2e of v_y",
        cross);
  CHECK(fabs(dl) < 1e-3, "rho = 0.01: v_y %.2e from the overdamped mobility", dl);
  CHECK(fabs(dh) < 0.02, "rho = 1: v_y %.2f%% from the overdamped mobility", 100 * dh);
  TEST_END();
}
