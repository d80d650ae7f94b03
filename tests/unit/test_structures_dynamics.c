/* Structures in the fluid (DESIGN.md §2, §4, §7):
 *  - FENE: no accepted step ever has r >= r0. An adaptive run pulled hard against r0
 *    has steps rejected and retried with smaller steps (and the test requires that it
 *    did); a fixed step that would cross r0 stops the run with a clear error.
 *  - At T = 0 under steady shear a free particle moves with U at its height, also
 *    while a force carries it across the Lees-Edwards boundary.
 *  - A blow-up of the explicit forces stops the run before it overflows. */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "sim.h"
#include "testing.h"

static int fene_scene(selm_scene *sc, const char *integrator, double duration) {
  char text[1024];
  snprintf(
      text, sizeof text,
      "units: reduced\ngrid: {N: 16, dx: 1.0}\nfluid: {viscosity: 1.0, density: 1.0}\n"
      "integrator: {%s}\nrun: {duration: %g}\n"
      "structures: [{type: file, path: fene_pulled.yaml}]\nfft: {planner: estimate}\n",
      integrator, duration);
  return selm_scene_parse(SELM_SOURCE_DIR "/tests/data/scene.yaml", text, strlen(text),
                          sc);
}

static double bond_length(selm_sim *sim) {
  const double *X = selm_sim_positions(sim);
  return sqrt(pow(X[3] - X[0], 2) + pow(X[4] - X[1], 2) + pow(X[5] - X[2], 2));
}

static int check_fene_adaptive(void) {
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(fene_scene(&sc, "method: imex, rtol: 1.0e-2, atol: 1.0e-2", 5.0));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  double rmax = 0;
  while (sim.t < sc.duration) {
    REQUIRE_OK(selm_sim_step(&sim, sc.duration));
    rmax = fmax(rmax, bond_length(&sim));
  }
  printf("FENE pulled to r0 = 4, adaptive: %ld accepted steps, %ld retried for r >= r0, "
         "largest accepted r = %.6f\n",
         sim.step, sim.fene_retries, rmax);
  CHECK(sim.fene_retries > 0,
        "the run never produced a step past r0 (the case was not driven)");
  CHECK(rmax < 4.0, "an accepted step has r = %.6f >= r0", rmax);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

static int check_fene_fixed(void) {
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(fene_scene(&sc, "method: imex, step: 0.5", 5.0));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  int rc = 0;
  double rmax = 0;
  while (!rc && sim.step < sc.steps) {
    rc = selm_sim_step(&sim, sc.duration);
    rmax = fmax(rmax, bond_length(&sim));
  }
  printf("fixed step 0.5: %s\n", selm_last_error());
  CHECK(rc == SELM_ENUMERIC, "a fixed step past r0 did not stop the run (rc %d)", rc);
  CHECK(strstr(selm_last_error(), "FENE bond (0, 1)") &&
            strstr(selm_last_error(), "step"),
        "the message does not name the bond and the step");
  CHECK(rmax < 4.0, "the kept state has r = %.6f >= r0", rmax);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

/* A blow-up stops the run when a particle is 1e9 box lengths out, before the
 * integrator fails on it, with a diagnostic naming the step, the time and the
 * particle, and keeps the last good state, from which stepping on meets the same
 * failure. In the fluid: a stiff Hookean spring (tests/data/stiff_pair.yaml) at a
 * step past the explicit forces' stability limit, its separation flipping and growing
 * about twofold a step, 22 steps in (without the check it went on to x = 9e15, where
 * ARKODE failed in step 36 with "too much accuracy requested", naming no particle).
 * Overdamped, the same spring stays in the box (its force is the minimum image's,
 * bounded), so a particle is driven out by a huge force
 * (tests/data/driven_tracer.yaml) to reach the check. */
static int check_blowup(const char *regime, const char *integrator, const char *file) {
  char text[1024];
  snprintf(text, sizeof text,
           "units: reduced\n%sgrid: {N: 16, dx: 1.0}\nfluid: {viscosity: 1.0, "
           "density: 1.0}\nintegrator: {%s}\nrun: {duration: 50}\n"
           "structures: [{type: file, path: %s}]\n"
           "fft: {planner: estimate}\n",
           regime, integrator, file);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse(SELM_SOURCE_DIR "/tests/data/scene.yaml", text,
                              strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  int rc = 0;
  while (!rc && sim.step < sc.steps) rc = selm_sim_step(&sim, sc.duration);
  const char *msg = selm_last_error();
  const double *X = selm_sim_positions(&sim);
  printf("%s, %s: stopped after %ld steps (of %ld), particle 0 kept at x = %.4g: %s\n",
         file, integrator, sim.step, sc.steps, X[0], msg);
  CHECK(rc == SELM_ENUMERIC, "the blow-up did not stop the run (rc %d)", rc);
  CHECK(strstr(msg, "step") && strstr(msg, "t =") && strstr(msg, "particle") &&
            strstr(msg, "box lengths from the origin"),
        "the diagnostic does not name the step, the time and the particle: %s", msg);
  CHECK(sim.step < 40, "the blow-up took %ld steps to be seen", sim.step);
  for (int c = 0; c < 3 * (int)sim.structures.np; c++)
    CHECK(fabs(X[c]) <= 1e9 * 16, "the kept state has a particle at %g", X[c]);
  /* stepping on from the kept state meets the same failure, word for word: the
   * integrator was put back there too (a review found it stepping from the failed
   * state: x = 2.14439e7 instead of 2.07842e7) */
  char first[1024];
  snprintf(first, sizeof first, "%s", msg);
  const int again = selm_sim_step(&sim, sc.duration);
  CHECK(again == rc && strcmp(first, selm_last_error()) == 0,
        "stepping on after the failure gave (rc %d) %s", again, selm_last_error());
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

/* Advect particles at T = 0 under steady shear (fluid already in linear shear) and
 * return the final positions; zint gets int z dt of the last particle. The density is
 * small (Re = rho rate a^2 / mu = 8e-4) so that a pushed particle's own wake, carried by
 * the shear, does not move it in x (at rho = 1 it did, by 3.4e-3 of the shear
 * displacement: the physics of the O(Re) advection, not of the boundary crossing). */
static int advect(const char *particles, int np, double T, double *X0, double *X,
                  double *zint) {
  const double rate = 0.05, h = 0.05;
  char text[2048];
  snprintf(
      text, sizeof text,
      "units: reduced\ngrid: {N: 16, dx: 1.0}\nfluid: {viscosity: 1.0, density: 0.01}\n"
      "shear: {protocol: steady, rate: %g, start: sheared}\n"
      "integrator: {method: imex, table: ARK436L2SA, step: %g}\nrun: {duration: %g}\n"
      "structures:\n%sfft: {planner: estimate}\n",
      rate, h, T, particles);
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse("advection", text, strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  memcpy(X0, selm_sim_positions(&sim), sizeof *X0 * 3 * np);
  double zprev = X0[3 * np - 1];
  *zint = 0;
  while (sim.step < sc.steps) {
    REQUIRE_OK(selm_sim_step(&sim, T));
    const double z = selm_sim_positions(&sim)[3 * np - 1];
    *zint += 0.5 * (zprev + z) * h; /* trapezoidal rule */
    zprev = z;
  }
  memcpy(X, selm_sim_positions(&sim), sizeof *X * 3 * np);
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

/* Free particles at several heights (one straddling z = 0/L) move with U(z) exactly;
 * a particle pushed up across z = L by a constant force moves in x by int U(z(t)) dt. */
static int check_shear_advection(void) {
  const double rate = 0.05, T = 40.0, L = 16.0, shear_disp = rate * L * T;
  double X0[9], X[9], zint;
  if (advect("  - {type: particles, positions: [[3.3, 4.0, 0.2], [7.7, 8.2, 8.1], "
             "[11.0, 2.0, 15.8]]}\n",
             3, T, X0, X, &zint))
    return 1;
  double worst = 0, drift = 0;
  for (int p = 0; p < 3; p++) {
    worst = fmax(worst, fabs(X[3 * p] - (X0[3 * p] + rate * X0[3 * p + 2] * T)));
    drift = fmax(drift,
                 fabs(X[3 * p + 1] - X0[3 * p + 1]) + fabs(X[3 * p + 2] - X0[3 * p + 2]));
  }
  printf("free particles under shear: max |x - (x0 + U t)| = %.2e, cross-flow drift %.1e "
         "(shear displacement %.1f)\n",
         worst, drift, shear_disp);
  CHECK(worst < 1e-9 * shear_disp,
        "a free particle does not move with U at its height (%.3e)", worst);
  CHECK(drift < 1e-12, "a free particle drifted across the flow (%.3e)", drift);
  if (advect("  - {type: particles, positions: [[5.0, 5.0, 12.0]], force: [0.0, 0.0, "
             "4.0]}\n",
             1, T, X0, X, &zint))
    return 1;
  const double expect = X0[0] + rate * zint;
  printf("pushed particle rose from z = %.1f to %.2f (across z = L = %.0f); |x - int U "
         "dt| = "
         "%.2e = %.1e of the shear displacement\n",
         X0[2], X[2], L, fabs(X[0] - expect), fabs(X[0] - expect) / shear_disp);
  CHECK(X[2] > L, "the pushed particle did not cross z = L");
  CHECK(fabs(X[0] - expect) < 1e-3 * shear_disp,
        "crossing the boundary, x deviates from int U dt by %.3e", fabs(X[0] - expect));
  return 0;
}

/* A small gel sheared at T = 0 stretches its links past 3 sigma: they break
 * irreversibly, each taking its two angle terms, and every break is recorded. */
static int check_gel_breaks(void) {
  const char *text = "units: paper\ngrid: {N: 16, dx: 11.25}\nfluid: {viscosity: "
                     "6.0221e5, density: 6.0221e2}\n"
                     "shear: {protocol: steady, rate: 0.5, start: sheared}\n"
                     "integrator: {method: imex, step: 0.05}\nrun: {duration: 4}\n"
                     "structures:\n  - type: gel\n    chains: 8\n    seed: 3\n"
                     "    chain: {K: 2.9932e5, rest: 30, bend: 2.9932e8}\n"
                     "    link: {K: 2.9932e5, rest: 30, sigma: 5}\n"
                     "    angle: {K: 2.9932e8, theta0: 70}\nfft: {planner: estimate}\n";
  selm_scene sc;
  selm_sim sim;
  REQUIRE_OK(selm_scene_parse("gel", text, strlen(text), &sc));
  REQUIRE_OK(selm_sim_create(&sc, 0, &sim));
  while (sim.step < sc.steps) REQUIRE_OK(selm_sim_step(&sim, INFINITY));
  size_t links = 0, angles = 0;
  const selm_ix_list *w = &sim.structures.ix[SELM_IX_WELL],
                     *a = &sim.structures.ix[SELM_IX_ANGLE];
  for (size_t n = 0; n < w->n; n++) links += w->alive[n];
  for (size_t n = 0; n < a->n; n++) angles += a->alive[n];
  bool beyond = sim.nbreaks > 0;
  for (size_t b = 0; b < sim.nbreaks; b++) beyond &= fabs(sim.breaks[b].r - 30) > 15;
  printf("gel under shear (strain 2): %ld of %zu links broke (%zu recorded, all beyond 3 "
         "sigma: %s); angle terms left %zu of %zu\n",
         sim.breaks_total, w->n, sim.nbreaks, beyond ? "yes" : "no", angles, a->n);
  CHECK(sim.breaks_total > 0, "no link broke");
  CHECK((size_t)sim.breaks_total == sim.nbreaks && beyond,
        "breaks are not recorded right");
  CHECK(links == w->n - (size_t)sim.breaks_total &&
            angles == a->n - 2 * (size_t)sim.breaks_total,
        "broken links did not take exactly their two angle terms");
  selm_sim_free(&sim);
  selm_scene_free(&sc);
  return 0;
}

int main(void) {
  if (check_fene_adaptive() || check_fene_fixed() || check_shear_advection() ||
      check_gel_breaks() ||
      check_blowup("", "method: imex, step: 0.5", "stiff_pair.yaml") ||
      check_blowup("regime: overdamped\n", "method: em, step: 1", "driven_tracer.yaml"))
    return 1;
  TEST_END();
}
