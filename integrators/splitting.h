/* The stochastic splitting layer (DESIGN.md §5): SUNDIALS advances the deterministic
 * part over a fixed step h and this layer adds the thermal noise between steps, so
 * that the equilibrium covariance C0 P_k of every mode is right at any a_k h.
 *
 *   fdt  the step maps a mode by R (the stability function of the table, with the
 *        mode's rate at each stage time under shear); inject variance C0 (1 - R^2).
 *        Stationary covariance exactly C0 P for every h; L-stable tables resample
 *        unresolved modes from equilibrium.
 *   em   Euler-Maruyama: inject 2 a h C0 after the step (the paper's baseline);
 *        right only for a h << 1: the stationary variance is C0 2ah / (1 - R^2).
 *   exp  the thermal part of w' is kept apart from the integrator's state and moved
 *        exactly: decay exp(-int a dt), the exact constraint motion, and noise of
 *        variance C0 (1 - exp(-2 int a dt)) in the new constraint plane.
 *
 * A step that a remap falls inside is taken in parts that end at the remaps, each of
 * them one integrator step on one lattice branch; the layer completes each part, with
 * its share of the step's Brownian increment (the bridge of models/thermal.h).
 *
 * fdt and em inject in the integrator's post-process step function, so the injected
 * noise is part of the integrator's state and costs no extra RHS evaluation (with the
 * Lagrange interpolant). At a remap the layer restores the variance the re-projection
 * removed (selm_thermal_restore_remap). */
#ifndef SELM_SPLITTING_H
#define SELM_SPLITTING_H

#include <complex.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <arkode/arkode_butcher.h>

#include "scene.h"
#include "system.h"
#include "thermal.h"

typedef struct selm_splitting {
  selm_thermal th;
  selm_noise_scheme scheme;
  int substeps;             /* fine Brownian increments per step */
  ARKodeButcherTable table; /* for fdt (not owned) */
  double complex *thermal;  /* exp: the thermal part of w' (3 components); else NULL */
  double complex *thermal_good; /* exp: the thermal part before the current step */
  double complex *W;            /* exp with particles: its time integral over the step */
  double *displacement;         /* exp with particles: Gamma W, 3 per particle */
  /* the step being completed, or its part (th.part), which begins at t0 and lasts dt
   * (set by the simulation before each; a step at T > 0 is split at the remaps inside
   * it, integrators/sim.c) */
  uint64_t step;
  double t0, dt;
  /* per-step data for the amplitude functions */
  const selm_fluid *fluid;
  double stage_strain[32];
  double m1, m2; /* exp: branch-strain moments over the step */
} selm_splitting;

/* Set up the scene's noise layer; the integrator's table is attached later with
 * selm_splitting_attach (the stepper is built after the initial state). */
int selm_splitting_init(selm_splitting *sp, const selm_scene *sc, const selm_fluid *f,
                        size_t particles);
int selm_splitting_attach(selm_splitting *sp, const selm_scene *sc,
                          ARKodeButcherTable table);
void selm_splitting_free(selm_splitting *sp);

/* At the end of a step or part (the integrator's post-process function, at its time
 * t): fdt and em inject into the fluid state, in the projection at t; exp advances
 * its thermal part exactly over [sp->t0, sp->t0 + sp->dt] and moves the particles by
 * Gamma W, W the thermal velocity's integral over it (jointly Gaussian with it; rates
 * and constraint frozen at their averages for W). */
void selm_splitting_after_step(selm_splitting *sp, selm_system *sys, double t,
                               N_Vector y);

/* exp: keep the thermal part before a step, put it back after a failed one; and is
 * it finite? (All trivially true for fdt and em, whose noise is in the state.) */
void selm_splitting_save(selm_splitting *sp, size_t nspec);
void selm_splitting_restore(selm_splitting *sp, size_t nspec);
bool selm_splitting_finite(const selm_splitting *sp, size_t nspec);

/* The field that carries the noise: the thermal part (exp) or the state. */
static inline double complex *selm_splitting_field(selm_splitting *sp,
                                                   double complex *state) {
  return sp->thermal ? sp->thermal : state;
}

/* The exp scheme's amplitudes for a mode of decay exponent A over a step h
 * (splitting.c has the derivation): the velocity gains out[0] dB/sqrt(h) + out[1] e and
 * its integral out[2] dB/sqrt(h) + out[3] e, dB/sqrt(h) and e independent unit normals.
 */
void selm_splitting_exp_pair(double A, double h, double C0, double out[4]);

/* An equilibrium sample added to the noise-carrying field at strain s. */
void selm_splitting_equilibrium(selm_splitting *sp, const selm_fluid *f, double s,
                                double complex *state);

#endif
