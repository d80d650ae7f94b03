/* The fluctuating regime's constant-force mobility of one particle, measured
 * (test_mobility fits the kernel's hydrodynamic radius to it; test_overdamped compares
 * the overdamped regime's self-mobility with it). */
#ifndef SELM_TEST_MOBILITY_MEASURE_H
#define SELM_TEST_MOBILITY_MEASURE_H

/* The fluid of a measurement (reduced units). */
typedef struct {
  double mu, rho, dx; /* viscosity, density, lattice spacing */
} ref_fluid;

/* The unit fluid: viscosity, density and dx 1. */
#define REF_UNIT_FLUID ((ref_fluid){1.0, 1.0, 1.0})

/* Velocity per unit force of a lone particle at X (lab units) pushed along x in an
 * N^3 box of fluid p at T = 0: 12 L-stable steps of h = 2e4 rho dx^2 / mu take the
 * fluid to its steady state, and the displacement over the last 6 gives the velocity
 * (the same displacement in dx whatever the fluid: the problem scales exactly).
 * NAN if the scene cannot be built or stepped. */
double ref_fluctuating_mobility(ref_fluid p, int n, const double X[3]);

#endif
