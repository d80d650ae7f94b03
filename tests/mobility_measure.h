/* The fluctuating regime's constant-force mobility of one particle, measured
 * (test_mobility fits the kernel's hydrodynamic radius to it; test_overdamped compares
 * the overdamped regime's self-mobility with it). */
#ifndef SELM_TEST_MOBILITY_MEASURE_H
#define SELM_TEST_MOBILITY_MEASURE_H

/* Velocity per unit force of a lone particle at X pushed along x in an N^3 box
 * (reduced units, viscosity and density 1, dx = 1) at T = 0: 12 L-stable steps of
 * h = 2e4 take the fluid to its steady state, and the displacement over the last 6
 * gives the velocity. NAN if the scene cannot be built or stepped. */
double ref_fluctuating_mobility(int n, const double X[3]);

#endif
