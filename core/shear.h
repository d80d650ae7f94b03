/* Strain protocols of the Lees-Edwards cell (DESIGN.md §2).
 *
 * The unwrapped strain S(t) = int_0^t rate; the lattice uses the branch strain
 * s = S - n with the integer branch n chosen by the remap so that s stays in
 * [-1/2, 1/2] at step ends (DESIGN §3). Oscillatory shear uses the standard
 * convention S = g0 sin(w t), rate = g0 w cos(w t). */
#ifndef SELM_SHEAR_H
#define SELM_SHEAR_H

typedef enum {
  SELM_SHEAR_NONE,
  SELM_SHEAR_STEADY,
  SELM_SHEAR_OSCILLATORY
} selm_shear_kind;

typedef struct {
  selm_shear_kind kind;
  double rate;      /* steady: shear rate */
  double amplitude; /* oscillatory: strain amplitude g0 */
  double omega;     /* oscillatory: angular frequency w */
} selm_shear;

const char *selm_shear_kind_name(selm_shear_kind kind);

/* Unwrapped strain S(t). */
double selm_shear_strain(const selm_shear *sh, double t);
/* Shear rate dS/dt. */
double selm_shear_rate(const selm_shear *sh, double t);
/* Its time derivative (drives the sawtooth term of DESIGN §2). */
double selm_shear_rate_derivative(const selm_shear *sh, double t);
/* Largest |rate| over all time (for step-size and stability estimates). */
double selm_shear_max_rate(const selm_shear *sh);
/* The branch n = nearest integer to S(t): s = S - n lies in [-1/2, 1/2]. */
int selm_shear_branch(const selm_shear *sh, double t);

/* The branch after time t for a run on branch n: n while |S(t) - n| <= 1/2 (so a
 * strain that only touches 1/2, as with amplitude 1/2, never remaps), else the
 * nearest integer to S(t). */
int selm_shear_branch_update(const selm_shear *sh, double t, int n);

/* The first time after t at which S(t) crosses n + 1/2 or n - 1/2 (INFINITY if
 * never); *next gets the branch beyond the crossing. Adaptive runs stop there, so
 * they remap exactly at s = +-1/2 whatever their step sizes. */
double selm_shear_next_remap(const selm_shear *sh, double t, int n, int *next);

/* Moments of the branch strain s = S - n over [t0, t1]: *m1 = int s dt and
 * *m2 = int s^2 dt (closed forms; they give the exact decay of a mode over a step). */
void selm_shear_branch_moments(const selm_shear *sh, double t0, double t1, int n,
                               double *m1, double *m2);

#endif
