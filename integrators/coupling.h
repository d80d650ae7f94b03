/* Fluid-structure coupling in the fluctuating regime (DESIGN.md §2, §4):
 *   dX/dt = Gamma w' + U(X),  rho dw'/dt += P Lambda F(X)
 * with the Peskin kernel in sheared coordinates. One explicit right-hand side costs
 * three inverse FFTs (w' to the nodes) and, when the structures exert forces, three
 * forward ones (the spread force density). */
#ifndef SELM_COUPLING_H
#define SELM_COUPLING_H

#include <complex.h>
#include <stdbool.h>

#include "fft.h"
#include "fluid.h"
#include "kernel.h"
#include "structures.h"

typedef struct {
  selm_structures *st;
  selm_kernel kernel;
  selm_fft *fft;
  bool forces_on;               /* interactions or external forces exist */
  double *forces;               /* 3 per particle, at the last evaluation */
  selm_kernel_stencil *stencil; /* per particle, at the last evaluation */
  int nslabs;                   /* x-slabs of the parallel spreading (1: serial) */
  int ahead; /* spreading and gathering prefetch the particle this far on (0: none) */
  size_t *slab_start;  /* nslabs + 1 offsets into slab_member */
  size_t *slab_member; /* the particles, slab by slab, each in index order */
  double energy[SELM_IX_KINDS];
  double virial[9];
  selm_ix_violation violation; /* the first interaction that could not be evaluated */
} selm_coupling;

int selm_coupling_init(selm_coupling *c, selm_structures *st, int kernel_width,
                       selm_fft *fft);
void selm_coupling_free(selm_coupling *c);

/* Xdot = Gamma w + U(X) and wdot += P Lambda F / rho at time t. Returns
 * SELM_ENUMERIC (with c->violation) where the forces cannot be evaluated. */
int selm_coupling_rhs(selm_coupling *c, const selm_fluid *f, double t,
                      const double complex *w, const double *X, double *Xdot,
                      double complex *wdot);

/* V = Gamma field at positions X (field a half spectrum of 3 components), at branch
 * strain s; no background flow. */
void selm_coupling_interpolate(selm_coupling *c, const selm_fluid *f, double s,
                               const double complex *field, const double *X, double *V);

/* c->stencil: the kernel stencils of the particles at X (branch strain s). */
void selm_coupling_stencils(selm_coupling *c, const selm_fluid *f, double s,
                            const double *X);

/* V = the node field c->fft->real interpolated at the stencils in c->stencil (the
 * positions of the last selm_coupling_stencils): no FFT, no stencil. */
void selm_coupling_gather(selm_coupling *c, const selm_fluid *f, double *V);

/* c->fft->real = 0 (3 components), for a spreading to accumulate into; in parallel
 * (one thread's stores do not fill a core's share of the memory bandwidth). */
void selm_coupling_clear(selm_coupling *c, const selm_fluid *f);

/* c->fft->real += Lambda (sign F) at the stencils in c->stencil, the force density on
 * the nodes. Particles share nodes, so the lattice is cut along x into an even number
 * of slabs at least a stencil wide (when it has room for 4): a particle belongs to the
 * slab of its stencil's first node and writes only there and in the next slab, so the
 * even slabs spread in parallel, then the odd ones. Each node's sum is taken in an
 * order set by the positions alone, the same for any number of threads. */
void selm_coupling_spread(selm_coupling *c, const selm_fluid *f, const double *F,
                          double sign);

/* Forces, energies and virial at X (branch strain s) without the fluid. */
int selm_coupling_forces(selm_coupling *c, const selm_fluid *f, double s,
                         const double *X);

#endif
