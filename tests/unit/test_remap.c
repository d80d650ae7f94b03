/* The Lees-Edwards remap (DESIGN.md §3): an exact permutation of the half spectrum
 * that relabels each lattice point to the node at the same lab position; its
 * re-projection removes O((k dx)^4) of a smooth mode's energy; and a Kelvin mode
 * integrated through several remaps follows the semi-discrete exact solution. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "reference.h"
#include "remap.h"
#include "sim.h"
#include "testing.h"

static int cmp_double(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static int check_permutation(int n) {
  const int dims[3] = {n, n - 1, n};
  selm_lattice lat;
  REQUIRE_OK(selm_lattice_init(&lat, dims, 1.0));
  const size_t ns = lat.nspec;
  double complex *a = malloc(sizeof *a * 3 * ns), *b = malloc(sizeof *b * 3 * ns);
  double complex *work = malloc(sizeof *work * (size_t)n * lat.n2h);
  double *vals = malloc(sizeof *vals * 3 * ns);
  for (size_t i = 0; i < 3 * ns; i++) a[i] = (double)i + I * (double)(3 * ns - i);
  memcpy(b, a, sizeof *a * 3 * ns);
  /* a bijection: the relabelled values are exactly the original ones */
  selm_remap_spectrum(&lat, b, 3, 1, work);
  for (size_t i = 0; i < 3 * ns; i++) vals[i] = creal(b[i]);
  qsort(vals, 3 * ns, sizeof *vals, cmp_double);
  size_t bad = 0;
  for (size_t i = 0; i < 3 * ns; i++) bad += vals[i] != (double)i;
  CHECK(bad == 0, "N=%d: remap is not a permutation (%zu entries)", n, bad);
  /* +1 then -1 is the identity, bit for bit */
  selm_remap_spectrum(&lat, b, 3, -1, work);
  CHECK(!memcmp(a, b, sizeof *a * 3 * ns),
        "N=%d: remap(+1) then remap(-1) is not identity", n);
  /* +2 equals +1 twice */
  memcpy(b, a, sizeof *a * 3 * ns);
  selm_remap_spectrum(&lat, b, 3, 2, work);
  selm_remap_spectrum(&lat, b, 3, -1, work);
  selm_remap_spectrum(&lat, b, 3, -1, work);
  CHECK(!memcmp(a, b, sizeof *a * 3 * ns), "N=%d: remap(+2) != remap(+1)^2", n);
  free(a);
  free(b);
  free(work);
  free(vals);
  return 0;
}

/* Node (i1, i2, i3) at strain s is the lab point of node (i1 + i3, i2, i3) at s - 1. */
static int check_real_space(int n) {
  const int dims[3] = {n, 5, n};
  selm_lattice lat;
  selm_fft fft;
  REQUIRE_OK(selm_lattice_init(&lat, dims, 1.0));
  REQUIRE_OK(selm_fft_init(&fft, &lat, SELM_FFT_ESTIMATE));
  const size_t nr = lat.nreal, ns = lat.nspec;
  double *old = malloc(sizeof *old * nr);
  double complex *spec = malloc(sizeof *spec * ns),
                 *work = malloc(sizeof *work * n * lat.n2h);
  srand(7);
  for (size_t i = 0; i < nr; i++) old[i] = fft.real[i] = 2.0 * rand() / RAND_MAX - 1;
  selm_fft_forward(&fft, 1);
  memcpy(spec, fft.spec, sizeof *spec * ns);
  selm_remap_spectrum(&lat, spec, 1, 1, work);
  selm_fft_backward(&fft, spec, 1);
  double err = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < 5; j++)
      for (int k = 0; k < n; k++)
        err = fmax(err, fabs(fft.real[selm_lattice_real_index(&lat, (i + k) % n, j, k)] -
                             old[selm_lattice_real_index(&lat, i, j, k)]));
  printf("N=%d: remapped field vs shifted nodes: max error %.2e\n", n, err);
  CHECK(err < 1e-14, "N=%d: remap does not shift z-layers by their index (%.3e)", n, err);
  free(old);
  free(spec);
  free(work);
  selm_fft_free(&fft);
  return 0;
}

/* Energy fraction a remap's re-projection removes from one smooth divergence-free
 * mode of fixed physical wavevector m (box size fixed, dx = L/N). */
static double removed_fraction(int n, const int m[3]) {
  const int dims[3] = {n, n, n};
  const selm_shear sh = {.kind = SELM_SHEAR_STEADY, .rate = 1.0};
  selm_fluid f;
  if (selm_fluid_init(&f, dims, 1.0 / n, 1.0, 1.0, &sh)) return NAN;
  double complex *w = calloc(3 * f.lat.nspec, sizeof *w);
  const double complex a[3] = {1.0, 0.3, -0.7};
  selm_fluid_add_mode(&f, w, m, a);
  const double t = 0.5; /* s = 1/2 on branch 0, about to remap */
  selm_fluid_project(&f, selm_fluid_strain(&f, t), w);
  double removed;
  selm_fluid_remap(&f, t, 1, w, &removed);
  free(w);
  selm_fluid_free(&f);
  return removed;
}

static void check_smooth_removal(void) {
  const int m[3] = {2, 1, 5};
  double prev = NAN;
  for (int n = 32; n <= 128; n *= 2) {
    const double r = removed_fraction(n, m);
    printf("mode (2,1,5), N=%d: energy fraction removed by the remap = %.3e", n, r);
    /* O(dx^4): the ratio tends to 16; the last pair must be within 10% of it. */
    if (n > 32) printf("  (ratio to N/2: %.2f, O(dx^4) predicts 16)", prev / r);
    if (n == 128)
      CHECK(fabs(prev / r - 16) < 1.6, "removal does not scale as dx^4: ratio %.2f",
            prev / r);
    printf("\n");
    CHECK(r >= 0 && r < 0.02, "removed fraction %.3e out of range", r);
    prev = r;
  }
}

static const char kelvin_scene[] =
    "grid: {N: 12, dx: 1.0}\n"
    "fluid: {viscosity: 0.05, density: 1.0}\n"
    "shear: {protocol: steady, rate: 0.4}\n"
    "integrator: {method: imex, table: ARK548L2SA, step: 0.01}\n"
    "run: {duration: 8.0}\n"
    "initial:\n"
    "  type: modes\n"
    "  modes:\n"
    "    - {m: [1, 0, 1], amplitude: [1.0, 0.0, -1.0]}\n"
    "    - {m: [2, 1, -3], amplitude: [0.3, 0.5, 0.2], phase: 0.4}\n"
    "    - {m: [-1, 2, 2], amplitude: [0.0, 0.4, 0.4], phase: 1.1}\n"
    "fft: {planner: estimate}\n";

/* Integrate through remaps at s = 1/2, 3/2, 5/2 and compare every step with the exact
 * semi-discrete solution remapped at the same instants. */
static int check_kelvin_through_remaps(void) {
  selm_scene sc;
  REQUIRE_OK(selm_scene_parse("kelvin", kelvin_scene, sizeof kelvin_scene - 1, &sc));
  selm_sim sim;
  REQUIRE_OK(selm_sim_create(&sc, 0.0, &sim));
  selm_fluid ref;
  REQUIRE_OK(selm_fluid_init(&ref, sc.n, sc.dx, sc.viscosity, sc.density, &sc.shear));
  const size_t len = 3 * ref.lat.nspec;
  double complex *w = malloc(sizeof *w * len);
  memcpy(w, selm_sim_fluid_state(&sim), sizeof *w * len);
  double worst = 0;
  while (sim.step < sc.steps) {
    const double t0 = sim.t;
    REQUIRE_OK(selm_sim_step(&sim, sc.duration));
    ref_propagate_steady(&ref, w, t0, sim.t);
    if (sim.fluid.branch != ref.branch) {
      double removed;
      selm_fluid_remap(&ref, sim.t, sim.fluid.branch, w, &removed);
      printf("remap at t = %.2f (strain %.2f): energy fraction removed %.2e\n", sim.t,
             selm_shear_strain(&sc.shear, sim.t), removed);
    }
    worst = fmax(worst, ref_rel_diff(&ref, selm_sim_fluid_state(&sim), w));
  }
  printf(
      "Kelvin modes through %ld remaps: max relative error vs the semi-discrete solution "
      "= %.2e\n",
      sim.remaps, worst);
  CHECK(sim.remaps == 3, "expected 3 remaps, got %ld", sim.remaps);
  CHECK(worst < 1e-9, "integrated Kelvin modes deviate from the exact solution by %.3e",
        worst);
  free(w);
  selm_fluid_free(&ref);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(void) {
  for (int n = 5; n <= 12; n++)
    if (check_permutation(n)) return 1;
  if (check_real_space(8) || check_real_space(9)) return 1;
  check_smooth_removal();
  if (check_kelvin_through_remaps()) return 1;
  TEST_END();
}
