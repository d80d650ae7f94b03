/* The equilibrium covariance by component, resolved in the strain (DESIGN.md §5):
 * under shear each mode's covariance is C0 P(k, s(t)) at the strain of the step, on
 * the current remap branch. That is exact in the model, which has no (w'.grad)U term
 * (DESIGN §2): with the constraint's motion dP/dt w, Sigma = C0 P solves
 * dSigma/dt = -2a Sigma + P'P Sigma + Sigma P P' + 2a C0 P since P^2 = P. exp keeps it
 * exactly (the motion in closed form); fdt to the accuracy of its explicit stages on
 * P' w, within this test's SE (about 5e-4 C0) up to a strain of 3.7 a step, with the
 * steps split at the remaps inside them (sim.c fixed_step; taken whole, fdt read |z|
 * 5.3 at 2.3 a step and 10 at 3.7, up to a lattice strain of 1/2 + 3.7). The per-node
 * covariance tensor of the field,
 *   S_ij(t) = (1/N^3) sum_x w_i w_j = (1/N^3) sum_k Re(w_i(k) conj w_j(k)),
 * then has the mean C0 (1/N^3) sum_k P_ij(k, s(t)), which moves with the strain: at
 * s != 0 the x and z components correlate at a node (the lattice of modes is
 * sheared), by 0.042 C0 at |s| = 1/4 and 0.084 C0 at |s| = 1/2 on N = 8.
 * test_noise_equilibrium checks the trace alone, and test_noise_spectrum its
 * distribution over |k|; this test checks all six entries, in four bins of the branch
 * strain, so noise drawn with the wrong strain's projection, or variance restored
 * along the wrong direction at a remap (DESIGN §5), is seen even where the trace is
 * right. C0 = k_B T/(rho dx^3) is computed here from the scene's constants, not taken
 * from the code.
 *
 * P is written here from DESIGN §3's formulas alone (d = (s1, s2, s3 - s s1), s_j =
 * sin(k_j dx)/dx, zero at k_j dx = pi; P = I where d = 0), not from the code's
 * symbols. The modes m1 = m2 = 0 are left out of both sums: oscillatory shear drives
 * their x-component deterministically (the sawtooth of DESIGN §2), and the shear does
 * not move their d, so they carry nothing this test is for.
 *
 * Cases: oscillatory shear of amplitude 1 (through the remaps at |s| = 1/2) over 600
 * steps a period (a strain of at most 0.01 a step) at a_max h = 1 and 100, and over 20
 * (0.31 a step, where errors that grow with the strain per step show); steady shear
 * at 0.37 a step (a remap every 2.7 steps) and at 3.7 a step, under the bound of 4
 * (three or four remaps inside every step); N = 9 with dx, rho, k_B T != 1.
 *
 * Statistics: the run is cut into B = 50 batches of whole shear periods (the
 * oscillation's period is a whole number of steps; under steady shear a batch holds
 * 600 steps, a strain of 222, so every batch sees the same strains), each far longer than
 * the slowest mode's decorrelation time (1/(a_min h) = 20 steps at a_max h = 1). The
 * residual S_ij - mean is averaged per batch and bin; the standard error is the batches'
 * standard deviation over sqrt(B). With K = 24 statistics a case (6 entries, 4 bins),
 * each must lie within z* SE, z* the Student-t quantile (B - 1 degrees of freedom) at
 * which K tests have a family-wise false-alarm rate of 1e-3 (Bonferroni): z* = 4.50. And
 * the test must be able to fail: in the outer bins the expected x-z correlation itself
 * must be more than 10 SE from zero, so noise isotropic in the unsheared frame would be
 * caught. */
#include <gsl/gsl_cdf.h>
#include <math.h>

#include "noise_common.h"
#include "testing.h"

enum { BINS = 4, PAIRS = 6, BATCHES = 50 };

static const int pair_i[PAIRS] = {0, 1, 2, 0, 0, 1}, pair_j[PAIRS] = {0, 1, 2, 2, 1, 2};
static const char *const pair_name[PAIRS] = {"xx", "yy", "zz", "xz", "xy", "yz"};

typedef struct {
  const char *label, *shear;
  double ah;
  int n;
  long batch; /* steps per batch: whole periods of the oscillation */
  noise_units u;
} comp_case;

/* DESIGN §3's s_j for storage index m on n points. */
static double sine_symbol(int m, int n, double dx) {
  return 2 * m == n ? 0.0 : sin(2.0 * M_PI * m / n) / dx;
}

/* The node covariance tensor of the field (measured) and its mean at strain s
 * (expected, units C0 = 1), over the modes this test uses. */
static void node_covariance(selm_sim *sim, double s, double measured[PAIRS],
                            double expected[PAIRS]) {
  const selm_lattice *lat = &sim->fluid.lat;
  const double complex *w = selm_sim_fluid_field(sim);
  const size_t ns = lat->nspec;
  const double dx = sim->fluid.lat.dx, nodes = (double)lat->nreal;
  for (int p = 0; p < PAIRS; p++) measured[p] = expected[p] = 0;
  selm_mode_iter it;
  selm_mode md;
  for (selm_mode_iter_init(&it, &sim->fluid.sym, s); selm_mode_iter_next(&it, &md);) {
    if (md.zero || (md.m[0] == 0 && md.m[1] == 0)) continue;
    const double s1 = sine_symbol(md.m[0], lat->n[0], dx);
    const double d[3] = {s1, sine_symbol(md.m[1], lat->n[1], dx),
                         sine_symbol(md.m[2], lat->n[2], dx) - s * s1};
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double wt = selm_mode_weight(lat, md.m[1]) / nodes;
    for (int p = 0; p < PAIRS; p++) {
      const int i = pair_i[p], j = pair_j[p];
      const double P = (i == j ? 1.0 : 0.0) - (dd > 0 ? d[i] * d[j] / dd : 0.0);
      measured[p] += wt * creal(w[i * ns + md.idx] * conj(w[j * ns + md.idx]));
      expected[p] += wt * P;
    }
  }
}

/* The bin of branch strain s (in [-1/2, 1/2]: the steps are split at the remaps). */
static int strain_bin(double s) {
  return (int)fmax(0, fmin(BINS - 1, floor((s + 0.5) * BINS)));
}

static int run_case(const char *scheme, const comp_case *k, unsigned seed) {
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(noise_scene_units(&sc, k->u, k->n, k->ah, k->shear, scheme,
                               k->batch * BATCHES, seed));
  REQUIRE_OK(selm_sim_create(&sc, 0.0, &sim));
  const double C0 = k->u.kT / (k->u.rho * k->u.dx * k->u.dx * k->u.dx);
  /* per batch and bin: sums of the residual and of the expected value, and counts */
  static double res[BATCHES][BINS][PAIRS], ex[BATCHES][BINS][PAIRS];
  static long cnt[BATCHES][BINS];
  memset(res, 0, sizeof res);
  memset(ex, 0, sizeof ex);
  memset(cnt, 0, sizeof cnt);
  for (long t = 0; t < k->batch * BATCHES; t++) {
    REQUIRE_OK(selm_sim_step(&sim, INFINITY));
    const double s = selm_fluid_strain(&sim.fluid, sim.t);
    double m[PAIRS], e[PAIRS];
    node_covariance(&sim, s, m, e);
    const long b = t / k->batch;
    const int q = strain_bin(s);
    for (int p = 0; p < PAIRS; p++) {
      res[b][q][p] += m[p] / C0 - e[p];
      ex[b][q][p] += e[p];
    }
    cnt[b][q]++;
  }
  const int K = BINS * PAIRS;
  const double zmax = gsl_cdf_tdist_Qinv(1e-3 / (2.0 * K), BATCHES - 1);
  printf("%s, %s (a_max h = %g, N = %d, %ld remaps): residual / C0 by strain bin, "
         "its SE, z (bound %.2f)\n",
         scheme, k->label, k->ah, k->n, sim.remaps, zmax);
  for (int q = 0; q < BINS; q++) {
    printf("  s in [%+.2f, %+.2f):", -0.5 + (double)q / BINS, -0.5 + (q + 1.0) / BINS);
    for (int p = 0; p < PAIRS; p++) {
      double sum = 0, sum2 = 0, esum = 0;
      long total = 0;
      for (int b = 0; b < BATCHES; b++) {
        if (cnt[b][q] == 0) {
          fprintf(stderr, "FAIL %s, %s: batch %d has no step in strain bin %d\n", scheme,
                  k->label, b, q);
          return 1;
        }
        const double r = res[b][q][p] / (double)cnt[b][q];
        sum += r;
        sum2 += r * r;
        esum += ex[b][q][p];
        total += cnt[b][q];
      }
      const double mean = sum / BATCHES, expect = esum / (double)total;
      const double se = sqrt((sum2 / BATCHES - mean * mean) / (BATCHES - 1));
      const double z = mean / se;
      printf(" %s %+.5f (exp %+.4f, SE %.5f, z %+.2f)", pair_name[p], mean, expect, se,
             z);
      CHECK(fabs(z) <= zmax, "%s, %s: S_%s in strain bin %d is %.2f SE from C0 P(s)",
            scheme, k->label, pair_name[p], q, z);
      /* the outer bins' x-z correlation must be resolved, or the test cannot fail */
      if (p == 3 && (q == 0 || q == BINS - 1))
        CHECK(fabs(expect) > 10 * se, "%s, %s: x-z correlation %.5f is only %.1f SE",
              scheme, k->label, expect, fabs(expect) / se);
    }
    printf("\n");
  }
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(int argc, char **argv) {
  const char *scheme = argc > 1 ? argv[1] : "fdt";
  const noise_units one = {1.0, 1.0, 1.0}, other = {0.7, 2.3, 1.9};
  /* omega = 2 pi / 600 and 2 pi / 20: periods of 600 and 20 steps; amplitude 1
   * crosses the remap at 1/2 */
  const char *osc =
      "{protocol: oscillatory, amplitude: 1.0, omega: 0.010471975511965976}";
  const char *fast = "{protocol: oscillatory, amplitude: 1.0, omega: 0.3141592653589793}";
  const char *steady = "{protocol: steady, rate: 0.37}";
  /* near the largest strain a step scenes allow, 4 (scene-format.md) */
  const char *widest = "{protocol: steady, rate: 3.7}";
  const comp_case cases[] = {
      {"oscillatory", osc, 1, 8, 1200, one},
      {"oscillatory", osc, 100, 8, 600, one},
      {"oscillatory, 20 steps a period", fast, 1, 8, 600, one},
      {"steady, remap/2.7 steps", steady, 1, 8, 600, one},
      {"steady, 3.7 a step", widest, 1, 8, 600, one},
      {"oscillatory, N = 9, units", osc, 1, 9, 1200, other},
  };
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++)
    if (run_case(scheme, &cases[c], 71 + (unsigned)c)) return 1;
  TEST_END();
}
