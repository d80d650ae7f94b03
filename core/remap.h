/* The Lees-Edwards remap as a permutation of a half spectrum (DESIGN.md §3).
 *
 * Node (i1, i2, i3) at strain s is the lab point of node (i1 + i3, i2, i3) at strain
 * s - 1, so moving from branch n to branch n + delta (s -> s - delta) relabels modes
 * m3 -> m3 - delta*m1 (mod N3). No interpolation: an exact permutation inside each
 * (m1, m2) pencil. It needs N1 = N3 (checked by the caller). */
#ifndef SELM_REMAP_H
#define SELM_REMAP_H

#include <complex.h>

#include "lattice.h"

/* Permute ncomp components of spec in place; work holds N3*(N2/2+1) values. */
void selm_remap_spectrum(const selm_lattice *lat, double complex *spec, int ncomp,
                         int delta, double complex *work);

#endif
