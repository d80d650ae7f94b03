/* The interaction library (DESIGN.md §7): energies, forces and virials of the
 * microstructures' bonded interactions, with sheared minimum images.
 *
 *   harmonic       E = K/2 (r - l)^2                        (6.4, 6.9; l = 0: Hookean)
 *   fene           E = -K r0^2/2 log(1 - (r/r0)^2)          (6.1, physical sign)
 *   bending        E = K/2 |t_ij - t_jk|^2, t_ij = (X_i - X_j)/r_ij       (6.5, 6.10)
 *   gaussian_well  E = -sigma^2 K exp(-(r - r0)^2/2 sigma^2)  (6.11, with its minus;
 *                  breaks irreversibly when r - r0 > break_at)
 *   angle          E = -K cos(theta - theta0), theta at the middle particle     (6.12)
 *
 * The virial of an interaction is W = sum_m (x_m - x_ref) (x) f_m over its members with
 * image-consistent positions; the polymer stress is -W/V (tension positive; §8). */
#ifndef SELM_INTERACTIONS_H
#define SELM_INTERACTIONS_H

#include <stdbool.h>
#include <stddef.h>

#include "lattice.h"

typedef enum {
  SELM_IX_HARMONIC,
  SELM_IX_FENE,
  SELM_IX_BENDING,
  SELM_IX_WELL,
  SELM_IX_ANGLE,
  SELM_IX_KINDS
} selm_ix_kind;

/* Names ("harmonic", "fene", "bending", "gaussian_well", "angle"), arity (particles
 * per interaction) and number of parameters of each kind. */
const char *selm_ix_name(selm_ix_kind kind);
int selm_ix_arity(selm_ix_kind kind);
int selm_ix_nparams(selm_ix_kind kind);

/* One kind's interactions: member indices, parameters, for breakable bonds whether
 * each is still intact, and whether each wraps around the box. Parameters: harmonic
 * (K, l), fene (K, r0), bending (K), gaussian_well (K, r0, sigma, break_at), angle
 * (K, theta0). */
typedef struct {
  selm_ix_kind kind;
  size_t n, cap;
  int *idx;
  double *par;
  unsigned char *alive;
  /* 1 where the members were not contiguous as built (a network bonded across the
   * box's faces: a structure file's, or a gel's closure links): such an interaction
   * takes the sheared minimum images of its members. 0 (every other builder's
   * interactions, and a file's that could be made contiguous): the
   * members' own (unwrapped, continuous) positions, so a bond stretched by the shear
   * past half the box is not taken by another image (selm_ix_mark_wrapping). */
  unsigned char *wraps;
} selm_ix_list;

void selm_ix_list_init(selm_ix_list *l, selm_ix_kind kind);
void selm_ix_list_free(selm_ix_list *l);
int selm_ix_list_add(selm_ix_list *l, const int *members, const double *params);
/* Set l->wraps of interactions from, from + 1, ... from the positions as built X
 * (strain 0): an interaction wraps if a member's displacement from the reference
 * member is not its own minimum image. For structure files, after reassembly. */
void selm_ix_mark_wrapping(selm_ix_list *l, const selm_lattice *lat, const double *X,
                           size_t from);

/* Where an interaction cannot be evaluated (a FENE bond at r >= r0). */
typedef struct {
  bool hit;
  int i, j;
  double r, r0;
} selm_ix_violation;

/* Add the forces of l on positions X (3 per particle, lab frame) to F, its energy to
 * *energy and its virial to W[9] (row-major, x-index first). Returns SELM_ENUMERIC and
 * fills viol for a FENE bond stretched to r >= r0. */
int selm_ix_forces(const selm_ix_list *l, const selm_lattice *lat, double s,
                   const double *X, double *F, double *energy, double W[9],
                   selm_ix_violation *viol);

/* The positions x (3 per member) of interaction n of l at strain s: the members' own
 * positions, or for an interaction that wraps the sheared minimum images of the
 * members relative to the first member of a pair or the middle member of a triple,
 * which keeps its lab position. */
void selm_ix_members(const selm_ix_list *l, size_t n, const selm_lattice *lat, double s,
                     const double *X, double *x);

/* One interaction of the kind with parameters p on its members at image-consistent
 * positions x: forces f (3 per member, summing to zero) and *energy. False where it
 * is not defined (a FENE bond at r >= r0). */
bool selm_ix_eval(selm_ix_kind kind, const double *p, const double *x, double *f,
                  double *energy);

/* Break the gaussian_well bonds of l stretched beyond break_at; calls on_break for
 * each and returns how many broke. */
int selm_ix_break(selm_ix_list *l, const selm_lattice *lat, double s, const double *X,
                  void (*on_break)(int i, int j, double r, void *ctx), void *ctx);

#endif
