/* The bond graph of a structure: is it a tree, a network with loops, a periodic solid?
 *
 * Particles are the vertices and the bonds as built (harmonic, FENE and Gaussian-well:
 * the two-body interactions; a broken well still counts, so that a continuation
 * from a checkpoint describes the same structure) the edges. A loop of bonds that closes
 * through the periodic box's faces winds around it: following its bonds (each the
 * displacement the forces take, the minimum image for a wrapping bond) from a particle
 * back to the same particle ends a whole box vector n away (n_c box lengths along c).
 * Only a structure with loops winding along z can hold a shear strain in x-z at zero
 * frequency: a tree, or a network whose loops close inside the box, relaxes any affine
 * strain away. The winding is necessary, not sufficient: a network too sparsely bonded to
 * be rigid (below Maxwell's count) is floppy at T = 0, and any modulus it has is
 * entropic. */
#ifndef SELM_TOPOLOGY_H
#define SELM_TOPOLOGY_H

#include <stdbool.h>

#include "scene.h"
#include "structures.h"

typedef struct {
  long particles, bonds; /* of the structure; two-body bonds, broken ones too */
  long pieces;           /* connected pieces (a lone particle is one) */
  long cycle_rank;       /* independent loops: bonds - particles + pieces */
  int winding_rank;      /* dimension of the span of the loops' windings n, 0..3 */
  int axes;              /* bit c set: some loop winds around the box along axis c */
} selm_topology;

/* The topology of structure `owner` of s (-1: all particles) at positions X (3 per
 * particle, unwrapped, strain 0). */
int selm_topology_compute(const selm_structures *s, const selm_lattice *lat, int owner,
                          const double *X, selm_topology *t);

/* Whether selm check and the outputs describe structures of this type: the networks,
 * gels and structure files (dimers, vesicles and particles have a known graph). */
static inline bool selm_topology_describes(selm_struct_type type) {
  return type == SELM_STRUCT_GEL || type == SELM_STRUCT_FILE;
}

/* One line on t: its pieces, loops and windings, and what they mean for a modulus. */
void selm_topology_describe(const selm_topology *t, char *buf, size_t size);

#endif
