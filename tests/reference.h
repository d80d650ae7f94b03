/* Reference solutions for the deterministic tests (DESIGN.md §11): the exact
 * solution of the semi-discrete sheared Stokes equations, mode by mode.
 *
 * Under steady shear on one remap branch, with s(t) = rate t - branch, a divergence-
 * free mode evolves as w(t) = exp(nu int l(s) dt) v(t), where v is the exact
 * (norm-preserving) motion of the constraint: with d = (s1, s2, D3), D3 = s3 - s s1,
 * c = s1^2 + s2^2,
 *   v3(t) = v3(0) |d(0)| / |d(t)|,
 *   v_j(t) = v_j(0) - s_j v3(0) |d(0)| (D3(t)/|d(t)| - D3(0)/|d(0)|) / c,  j = 1, 2.
 * Modes with c = 0 do not rotate. */
#ifndef SELM_TEST_REFERENCE_H
#define SELM_TEST_REFERENCE_H

#include <complex.h>

#include "fluid.h"

/* Advance w (divergence-free at t0 on the fluid's current branch) exactly from t0
 * to t1 under the fluid's steady shear, without remapping (|s| may exceed 1/2). */
void ref_propagate_steady(const selm_fluid *f, double complex *w, double t0, double t1);

/* Advance w from t0 to t1 under oscillatory shear for fields that live on the modes
 * (0, 0, m3) only (x-component): dw/dt = -a w - rate'(t) sawtooth, a = -nu l, with
 * rate'(t) = -g0 w^2 sin(w t), in closed form. */
void ref_propagate_sawtooth(const selm_fluid *f, double complex *w, double t0, double t1);

/* Relative max-norm difference max|a - b| / max|b| over 3 components. */
double ref_rel_diff(const selm_fluid *f, const double complex *a,
                    const double complex *b);

#endif
