/* Tracer diffusion: the fluctuating regime's exp noise layer at a_max h >= 10^4 against
 * the overdamped regime (DESIGN.md §5, §6). Eight free particles diffuse in the same
 * periodic box at zero shear in both regimes. At a_min h = 154 every fluid mode relaxes
 * within a fluctuating step, and the fluctuating D approaches the overdamped one as
 * 1/h: a mode-sum model of the exp scheme (and 10 seeds of 30000 steps, to 0.1%) puts
 * the fluctuating MSD/(6 lag) at lag 5 below kT <M> by 1.6% at h = 100 (a_min h = 15;
 * a fifth of it the modes' relaxation within the lag, the rest the particles' move of
 * 2.6 dx a step, which decorrelates the next step's velocity) and by 0.24% at
 * h = 1000, far below this test's 1% standard error (at h = 100 the default seed
 * passed, seed 10 was 3.6 SE off). The overdamped reference steps at h = 1 (a
 * displacement of 0.26 dx per step): its random finite difference adds a variance O(h^2)
 * per step, which at the fluctuating run's step (2.6 dx per step at h = 100) would raise
 * the MSD by 10%. D = MSD(lag)/(6 lag) at a lag of 5 steps, averaged over particles and
 * all time origins; its standard error comes from the integrated autocorrelation time
 * (Geyer) of the per-origin estimates, which accounts for the overlap of the windows and
 * for the particles' hydrodynamic correlation within an origin. The two must agree within
 * 3 combined standard errors (the bound). Each must also agree within 3 of its
 * standard errors with Stokes-Einstein, kT <M>, where <M> is the discrete self-mobility
 * Gamma (-mu P L)^-1 Lambda of a particle (the diagonal of H, independent of the other
 * particles), averaged over the 8 starting positions and 3 directions (it varies with the
 * position relative to the lattice by 0.9% from least to most, printed, so the mean of
 * 24 samples stands for the average over positions to a few 0.1%, within 1 SE); the
 * Hasimoto law with a = 1.2522 dx (test_mobility) is printed beside. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "stats.h"
#include "testing.h"

enum { NP = 8, LAG = 5 };

static const char *const positions =
    "[[2.1, 3.3, 4.0], [10.2, 2.7, 5.1], [6.5, 9.8, 1.2], [13.4, 12.1, 3.3], "
    "[1.7, 11.2, 10.6], [9.3, 6.6, 12.8], [5.2, 1.4, 14.9], [14.6, 8.1, 9.7]]";

/* The self-mobility H_ii averaged over the particles at their positions and the three
 * directions (y_only: y), at lattice strain 0 or (sheared), as steady shear sweeps
 * them, over the strains in [-1/2, 1/2) by the midpoint rule on 16 points (M_yy there
 * is 4% lower at s = -1/2 than at 0: the kernel is sheared with the lattice); and its
 * relative spread (max - min over mean). */
static double self_mobility(selm_sim *sim, bool y_only, bool sheared, double *spread) {
  const double *X = selm_sim_positions(sim);
  double F[3 * NP], V[3 * NP], sum = 0, lo = INFINITY, hi = 0;
  const int first = y_only, stride = y_only ? 3 : 1, strains = sheared ? 16 : 1;
  int count = 0;
  for (int q = 0; q < strains; q++)
    for (int k = first; k < 3 * NP; k += stride, count++) {
      memset(F, 0, sizeof F);
      F[k] = 1;
      selm_overdamped_mobility(&sim->od, sheared ? (q + 0.5) / strains - 0.5 : 0, X, F,
                               V);
      sum += V[k];
      lo = fmin(lo, V[k]);
      hi = fmax(hi, V[k]);
    }
  *spread = (hi - lo) / (sum / count);
  return sum / count;
}

/* The shear's dispersion at a lag of `lag` steps of h from the origin at step o (time
 * t0 = o h): with S the strain, dx' = dx - (S(t1) - S(t0)) z0 the x displacement less
 * the start height's advection, and z Brownian (D_zz), the continuous process has
 *   <dx' dz> = int_t0^t1 rate(u) <dz(u) dz(t1)> du = 2 D_zz int rate(u) (u - t0) du
 *            = kappa <dz^2>,  kappa = (1/t) int rate(u) (u - t0) du = S(t1) - mean S,
 * the particle's z excursion advected as it grows; under steady shear kappa = g t/2
 * (the lattice mobility's M_xz(s) is odd in the strain and averages out over the
 * origins, which sweep it). Each origin's kappa is known, so kappa (dx' dz - kappa
 * dz^2) has mean 0 too, and does not cancel where kappa changes sign (oscillatory
 * shear). Prints the ratio <kappa dx' dz> / <kappa^2 dz^2> and returns the mean of
 * kappa (dx' dz - kappa dz^2) (the particles' average per origin) in its standard
 * errors (Geyer's, over the overlapping origins). */
static double shear_dispersion(const double *X, long steps, const selm_shear *sh,
                               double h, int lag) {
  const size_t origins = (size_t)(steps + 1 - lag);
  const double t = lag * h;
  double *est = malloc(sizeof *est * origins), cross = 0, kzz = 0;
  if (!est) return NAN;
  for (size_t o = 0; o < origins; o++) {
    const double t0 = (double)o * h, S0 = selm_shear_strain(sh, t0),
                 S1 = selm_shear_strain(sh, t0 + t);
    double intS, unused;
    selm_shear_branch_moments(sh, t0, t0 + t, 0, &intS, &unused);
    const double kappa = S1 - intS / t;
    double e = 0;
    for (int p = 0; p < NP; p++) {
      const double *a = X + 3 * NP * o + 3 * p,
                   *b = X + 3 * NP * (o + (size_t)lag) + 3 * p;
      const double dz = b[2] - a[2], dx = b[0] - a[0] - (S1 - S0) * a[2];
      e += kappa * (dx * dz - kappa * dz * dz);
      cross += kappa * dx * dz;
      kzz += kappa * kappa * dz * dz;
    }
    est[o] = e / NP;
  }
  selm_stats_summary st;
  const double z = selm_stats_summarize(est, origins, &st) ? NAN : st.mean / st.se;
  printf("    lag %d: <kappa dx' dz> / <kappa^2 dz^2> = %.4f, %+.2f SE from 1\n", lag,
         cross / kzz, z);
  free(est);
  return z;
}

/* D and its standard error from a run of `steps` steps of the scene's regime, from the
 * displacements along y only if y_only; *M is the mean self-mobility (the same
 * components) when the regime is overdamped (untouched otherwise). With zc (the scene
 * shears) zc gets shear_dispersion's statistic at lags 1 and LAG. */
static int diffusion(const char *regime, long steps, bool y_only, double *D, double *se,
                     double *M, double zc[2]) {
  char text[2048];
  snprintf(text, sizeof text,
           "units: reduced\ngrid: {N: 16, dx: 1.0}\ntemperature: 1.0\n%s\n"
           "run: {steps: %ld}\nstructures: [{type: particles, positions: %s}]\n"
           "fft: {planner: estimate}\n",
           regime, steps, positions);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse("tracers", text, strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  if (sim.overdamped) {
    double spread;
    *M = self_mobility(&sim, y_only, sc.shear.kind != SELM_SHEAR_NONE, &spread);
    printf("self-mobility <H_ii> = %.5e (spread over positions %.2e)\n", *M, spread);
  }
  double *X = malloc(sizeof *X * 3 * NP * (steps + 1));
  memcpy(X, selm_sim_positions(&sim), sizeof *X * 3 * NP);
  for (long n = 1; n <= steps; n++) {
    REQUIRE_OK(selm_sim_step(&sim, INFINITY));
    memcpy(X + 3 * NP * n, selm_sim_positions(&sim), sizeof *X * 3 * NP);
  }
  const size_t origins = (size_t)(steps + 1 - LAG);
  double *est = malloc(sizeof *est * origins);
  for (size_t o = 0; o < origins; o++) {
    double msd = 0;
    for (int i = y_only; i < 3 * NP; i += y_only ? 3 : 1)
      msd += pow(X[3 * NP * (o + LAG) + i] - X[3 * NP * o + i], 2);
    est[o] = msd / NP / ((y_only ? 2 : 6) * LAG * sc.integrator.step);
  }
  selm_stats_summary st;
  REQUIRE_OK(selm_stats_summarize(est, origins, &st));
  *D = st.mean;
  *se = st.se;
  printf("%s\n    D = %.5e +- %.2e (tau %.1f origins)\n", regime, *D, *se, st.tau);
  if (zc) {
    zc[0] = shear_dispersion(X, steps, &sc.shear, sc.integrator.step, 1);
    zc[1] = shear_dispersion(X, steps, &sc.shear, sc.integrator.step, LAG);
  }
  free(est);
  free(X);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(void) {
  /* mu = rho = dx = 1: a_max = 12 (the 7-point Laplacian's largest symbol), a_min =
   * (2 pi/16)^2; h = 1000 gives a_max h = 12000 and a_min h = 154 */
  const double h = 1000;
  const long steps = 3000;
  char fluct[512], over[512];
  snprintf(fluct, sizeof fluct,
           "fluid: {viscosity: 1.0, density: 1.0}\n"
           "integrator: {method: imex, table: ARK324L2SA, step: %g}\n"
           "noise: {scheme: exp, seed: 3}\ninitial: {type: zero, thermal: true}",
           h);
  snprintf(over, sizeof over,
           "regime: overdamped\nfluid: {viscosity: 1.0}\n"
           "integrator: {method: em, step: 1}\nnoise: {seed: 3}");
  double Df, sf, Do, so, M = NAN;
  if (diffusion(fluct, steps, false, &Df, &sf, &M, NULL) ||
      diffusion(over, steps, false, &Do, &so, &M, NULL))
    return 1;
  const double kT = 1, zf = (Df - kT * M) / sf, zo = (Do - kT * M) / so;
  const double a = 1.2522, L = 16, x = a / L;
  const double se_law = (1 - 2.837297 * x + 4 * M_PI / 3 * x * x * x) / (6 * M_PI * a);
  const double z = fabs(Df - Do) / sqrt(sf * sf + so * so);
  printf("fluctuating (exp, a_max h = %.0f) against overdamped: %.2f combined SE; "
         "kT <M> = %.5e (fluctuating %+.2f SE, overdamped %+.2f SE); Hasimoto kT mu(L) = "
         "%.5e\n",
         12 * h, z, kT * M, zf, zo, se_law);
  CHECK(z < 3, "the tracer diffusion coefficients differ by %.2f standard errors", z);
  CHECK(fabs(zf) < 3 && fabs(zo) < 3,
        "Stokes-Einstein: D - kT <M> is %.2f SE (fluctuating), %.2f SE (overdamped)", zf,
        zo);
  /* Under steady shear the diffusion along y (the vorticity direction) is unchanged:
   * trapezoidal steps h = 1 at rate 1/16 advect a particle at height z by z/16 dx a
   * step, up to 0.93 dx at the top. The corrector samples the step's Brownian field at
   * the predicted point on the lattice moved on with the flow; sampled at the start's
   * strain (earlier versions) the field was z/16 dx off there, its two samples less
   * correlated, and D_y came out 6% low (-3.5 SE; now -0.6 SE). */
  double Ds, ss, Ms = NAN, zct[2];
  if (diffusion("regime: overdamped\nfluid: {viscosity: 1.0}\n"
                "shear: {protocol: steady, rate: 0.0625}\n"
                "integrator: {method: trapezoidal, step: 1}\nnoise: {seed: 4}",
                steps, true, &Ds, &ss, &Ms, zct))
    return 1;
  const double zs = (Ds - kT * Ms) / ss;
  printf("sheared (trapezoidal): D_y - kT <M_yy> = %+.2f SE\n", zs);
  CHECK(fabs(zs) < 3, "under shear D_y - kT <M_yy> is %.2f SE", zs);
  /* The shear's dispersion, <dx' dz> = kappa <dz^2> (shear_dispersion): the
   * corrector's advection at the predicted point carries the step's own z excursion
   * (em, without it, reads 0 a step and n - 1 of n at n steps). At 1/16 strain a step
   * the signal is small: this is the control for the exp case below. */
  for (int k = 0; k < 2; k++)
    CHECK(fabs(zct[k]) < 3, "under shear (trapezoidal) <dx' dz> is %.2f SE off at lag %d",
          zct[k], k ? LAG : 1);
  /* The fluctuating regime (exp) under steady shear at 0.47 strain a step, under the
   * bound of 1/2 for scenes with structures (scene-format.md), incommensurate with the
   * remaps, so the step ends sweep the strains and most steps are split at a remap.
   * The structures move by the thermal velocity's integral over a part, with the rate
   * and the constraint frozen (splitting.c), which biases D_y by more than its SE: a
   * mode-sum model of the code's formulas (tests/studies/tracer_shear_model.py) puts
   * it at B = -0.75%, so D_y is compared with kT <M_yy> (1 + B) (B is the model's:
   * rerun it if exp_step changes). With W's noise in the end strain's projection
   * (before stop 24) the model said -0.59% and the run read -0.49%, then +0.35% with
   * the advection below; now it reads -1.29% (-1.0 SE from the model, -2.4 from
   * kT <M_yy>). Before the steps were split a T > 0 step was taken whole on its
   * branch, up to a lattice strain of 1/2 + the strain a step, where the mobility is
   * lower: D_y read -4.5% (-8.6 SE) at 0.97 a step and -37% at 4 (then -0.9% and
   * -2.1%, as the model said). */
  const double model_bias = -0.0075;
  double Dx, sx, unused = NAN, zce[2];
  char sheared[640];
  snprintf(sheared, sizeof sheared, "%s\nshear: {protocol: steady, rate: %g}", fluct,
           0.47 / h);
  if (diffusion(sheared, 10 * steps, true, &Dx, &sx, &unused, zce)) return 1;
  const double zx = (Dx - kT * Ms * (1 + model_bias)) / sx;
  printf("sheared (exp, 0.47 a step): D_y / kT <M_yy> - 1 = %+.2f%% (%+.2f SE), against "
         "the model's %+.2f%%: %+.2f SE\n",
         100 * (Dx / (kT * Ms) - 1), (Dx - kT * Ms) / sx, 100 * model_bias, zx);
  CHECK(fabs(zx) < 3, "under shear (exp) D_y - kT <M_yy> (1 + B) is %.2f SE", zx);
  /* The shear's dispersion under exp (splitting.c: exp_step): the thermal displacement
   * is added after the part, so the flow's advection of it within the part is added
   * with it (kappa D_z), and W's noise is projected at the part's mean strain. Planted
   * in this test: without either, <dx' dz> read 0.41 of (g t/2) <dz^2> at lag 1 and
   * 0.88 at lag 5 (-63 and -35 SE); with the advection alone, W's noise at the end
   * strain, 1.25 and 1.05 (+27 and +15 SE); with both 1.003 and 0.999 (+0.3 and -0.3
   * SE). */
  for (int k = 0; k < 2; k++)
    CHECK(fabs(zce[k]) < 3, "under shear (exp) <dx' dz> is %.2f SE off at lag %d", zce[k],
          k ? LAG : 1);
  /* The same under oscillatory shear (exp): strain amplitude 1.5 (remaps on both
   * sides), a period of 20 steps and 0.47 strain a step at most, so kappa = S(t1) -
   * mean S varies from origin to origin and changes sign, and exp_step's kappa takes
   * the branch moments of the part. Reads 1.03 and 0.998 (+1.5, -0.3 SE); planted
   * kappa = 0 in exp_step, 0.13 and 0.83 (-38, -21 SE; steady above: -91, -50). */
  double Do_, so_, zco[2];
  char osc[640];
  snprintf(osc, sizeof osc,
           "%s\nshear: {protocol: oscillatory, amplitude: 1.5, omega: %.17g}", fluct,
           0.47 / (1.5 * h));
  if (diffusion(osc, 4 * steps, true, &Do_, &so_, &unused, zco)) return 1;
  for (int k = 0; k < 2; k++)
    CHECK(fabs(zco[k]) < 3,
          "under oscillatory shear (exp) <dx' dz> is %.2f SE off at lag %d", zco[k],
          k ? LAG : 1);
  TEST_END();
}
