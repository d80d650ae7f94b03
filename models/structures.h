/* Immersed microstructures: particles and their interaction lists (DESIGN.md §7).
 *
 * Particles are numbered globally across all structures of a scene; owner[i] says
 * which structure (in scene order) particle i belongs to. Positions live in the
 * integrator's state as unwrapped lab coordinates (continuous in time, so a particle
 * that crosses z = L keeps moving continuously with its image's velocity); the
 * kernel and the minimum image handle the Lees-Edwards cell. A particle may carry a
 * constant external force (tracers). */
#ifndef SELM_STRUCTURES_H
#define SELM_STRUCTURES_H

#include <stddef.h>

#include "interactions.h"
#include "kernel.h"

typedef struct {
  size_t np, cap;
  double *x0;   /* initial positions, 3 per particle */
  double *fext; /* constant external force, 3 per particle */
  int *owner;   /* structure of each particle */
  int nstruct;
  selm_ix_list ix[SELM_IX_KINDS];
} selm_structures;

void selm_structures_init(selm_structures *s);
void selm_structures_free(selm_structures *s);

/* Append a particle at x owned by structure owner; returns its index or -1. */
long selm_structures_add(selm_structures *s, const double x[3], int owner);

/* Total interactions (intact ones) over all kinds. */
size_t selm_structures_interactions(const selm_structures *s);

/* F = forces on positions X (external plus all interactions), energy[k] per kind,
 * W[9] the total virial. SELM_ENUMERIC with viol filled if an interaction cannot be
 * evaluated (FENE past r0). */
int selm_structures_forces(const selm_structures *s, const selm_lattice *lat,
                           double strain, const double *X, double *F,
                           double energy[SELM_IX_KINDS], double W[9],
                           selm_ix_violation *viol);

/* The largest |eigenvalue| of the interactions' energy Hessian at X (a stiffness,
 * M T^-2), by power iteration on central differences of the forces: 2K for a harmonic
 * bond, K (1 + x^2)/(1 - x^2)^2 times 2 for a FENE bond at x = r/r0. With the
 * self-mobility M, 1/(lambda M) is the fastest relaxation an explicit step must
 * resolve. 0 without interactions. */
int selm_structures_stiffness(const selm_structures *s, const selm_lattice *lat,
                              double strain, const double *X, double *lambda);

/* Check the FENE bonds at X: SELM_ENUMERIC with viol filled if one has r >= r0. */
int selm_structures_check(const selm_structures *s, const selm_lattice *lat,
                          double strain, const double *X, selm_ix_violation *viol);

/* The bonds' reach at X: the largest |r_c| / (L_c / 2) over the minimum-image vectors
 * r of the harmonic and Gaussian-well bonds (a FENE bond's r0 is below half the box).
 * It is at most 1; near 1 a bond may be longer than half the box and taken by its
 * other image (a harmonic bond has no maximum length). 0 without such bonds. Adds the
 * number of these bonds to *bonds and of those whose reach exceeds near to *beyond. */
double selm_structures_bond_reach(const selm_structures *s, const selm_lattice *lat,
                                  double strain, const double *X, double near,
                                  long *beyond, long *bonds);

/* Break the gaussian_well bonds stretched beyond their break distance, and with each
 * the angle terms that span it; on_break is called for each. Returns the count. */
int selm_structures_break(selm_structures *s, const selm_lattice *lat, double strain,
                          const double *X,
                          void (*on_break)(int i, int j, double r, void *ctx), void *ctx);

#endif
