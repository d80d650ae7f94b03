/* Reference solutions for the deterministic tests (DESIGN.md §11): the exact
 * solution of the semi-discrete sheared Stokes equations, mode by mode.
 *
 * On one remap branch a divergence-free mode evolves as w(t) = exp(nu int l(s) dt) v(t),
 * where v is the exact (norm-preserving) motion of the constraint
 * (selm_fluid_rotate); the decay exponent is selm_fluid_decay_exponent. The tests
 * compare ARKODE's integration with these closed forms, which checks both. */
#ifndef SELM_TEST_REFERENCE_H
#define SELM_TEST_REFERENCE_H

#include <complex.h>

#include "fluid.h"

/* Advance w (divergence-free at t0 on the fluid's current branch) exactly from t0
 * to t1 under the fluid's shear, unforced (steady shear, or fields without the
 * sawtooth modes), without remapping (|s| may exceed 1/2). */
void ref_propagate_steady(const selm_fluid *f, double complex *w, double t0, double t1);

/* Advance w from t0 to t1 under oscillatory shear for fields that live on the modes
 * (0, 0, m3) only (x-component): dw/dt = -a w - rate'(t) sawtooth, a = -nu l, with
 * rate'(t) = -g0 w^2 sin(w t), in closed form. */
void ref_propagate_sawtooth(const selm_fluid *f, double complex *w, double t0, double t1);

/* Relative max-norm difference max|a - b| / max|b| over 3 components. */
double ref_rel_diff(const selm_fluid *f, const double complex *a,
                    const double complex *b);

#endif
