#include "sim.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sys/random.h>
#include <time.h>
#include <unistd.h>

#include "error.h"
#include "initial.h"

void selm_sim_free(selm_sim *o) {
  if (o->overdamped) selm_overdamped_free(&o->od);
  selm_stepper_destroy(o->stepper);
  selm_state_destroy(o->y);
  if (o->good) N_VDestroy(o->good);
  if (o->have_noise) selm_splitting_free(&o->noise);
  if (o->have_structures) {
    selm_coupling_free(&o->coupling);
    selm_structures_free(&o->structures);
  }
  free(o->breaks);
  free(o->total);
  if (o->have_fft) selm_fft_free(&o->fft);
  if (o->have_fluid) selm_fluid_free(&o->fluid);
  if (o->ctx) SUNContext_Free(&o->ctx);
  memset(o, 0, sizeof *o);
}

/* The first particle of X (np of them) with a coordinate more than range box lengths
 * from the origin, or -1. */
static long particle_beyond(const double *X, size_t np, const selm_lattice *lat,
                            double range) {
  for (size_t j = 0; j < np; j++)
    for (int c = 0; c < 3; c++)
      if (!(fabs(X[3 * j + c]) <= range * lat->len[c])) return (long)j;
  return -1;
}

/* Positions within 1e6 box lengths of the box: beyond, the position in the box (the
 * kernel's weights) keeps fewer than 10 of a double's digits, and at 1e300 none (the
 * run failed later with "too much accuracy requested"). */
static int check_positions(const selm_scene *sc, const selm_structures *st,
                           const selm_lattice *lat) {
  const long j = particle_beyond(st->x0, st->np, lat, 1e6);
  if (j < 0) return SELM_OK;
  const double *x = st->x0 + 3 * j;
  return selm_scene_error(sc, sc->structures[st->owner[j]].key,
                          "particle %ld starts at (%g, %g, %g), more than 1e6 box "
                          "lengths from the box: its place in the box would be lost "
                          "to rounding",
                          j, x[0], x[1], x[2]);
}

/* A FENE bond may reach r0, and a gaussian_well bond r0 + its break distance: past
 * half the box a dumbbell meets its own images, and in a structure that wraps around
 * the box (selm_ix_mark_wrapping) its minimum image would jump to the other side (a
 * well would then never break), so those lengths must stay below half the shortest
 * side (with |strain| <= 1/2 the shortest image vector is the shortest side). The gel
 * builder checks its links the same way, with the gel's own keys. */
static int check_bond_reach(const selm_scene *sc, const selm_structures *st,
                            const selm_lattice *lat) {
  const double *L = lat->len, half = 0.5 * fmin(L[0], fmin(L[1], L[2]));
  const selm_ix_list *fene = &st->ix[SELM_IX_FENE], *well = &st->ix[SELM_IX_WELL];
  const selm_ix_list *lists[2] = {fene, well};
  for (int k = 0; k < 2; k++) {
    const selm_ix_list *l = lists[k];
    const int np = selm_ix_nparams(l->kind);
    for (size_t n = 0; n < l->n; n++) {
      const double *p = l->par + (size_t)np * n;
      const double reach = l == fene ? p[1] : p[1] + p[3];
      if (reach >= half)
        return selm_scene_error(
            sc, sc->structures[st->owner[l->idx[2 * n]]].key,
            "%s %g is not below half the box (%g): a bond stretched past half the box "
            "would meet its own periodic images, or in a structure bonded across the "
            "box's faces be taken by another image (enlarge grid.N or grid.dx)",
            l == fene ? "FENE r0 =" : "a gaussian_well's break length r0 + break sigma =",
            reach, half);
    }
  }
  return SELM_OK;
}

static int build(const selm_scene *sc, double t0, selm_sim *o) {
  int rc;
  if (SUNContext_Create(NULL, &o->ctx))
    return selm_fail(SELM_ESOLVER, "SUNContext_Create failed");
  if ((rc = selm_fluid_init(&o->fluid, sc->n, sc->dx, sc->viscosity, sc->density,
                            &sc->shear)))
    return rc;
  o->have_fluid = true;
  o->fluid.branch = selm_shear_branch(&sc->shear, t0);
  if ((rc = selm_fft_init(&o->fft, &o->fluid.lat, sc->fft_planner))) return rc;
  o->have_fft = true;
  o->sys.fluid = &o->fluid;
  if (sc->nstructures > 0) { /* no structures: no coupling, no particle state */
    selm_structures_init(&o->structures);
    o->have_structures = true;
    const double kT = sc->units.kB * sc->temperature;
    if ((rc = selm_build_structures(sc, &o->fluid.lat, kT, &o->structures))) return rc;
    if ((rc = check_positions(sc, &o->structures, &o->fluid.lat)) ||
        (rc = check_bond_reach(sc, &o->structures, &o->fluid.lat)))
      return rc;
    /* A FENE bond at r >= r0 has no force: such a start is the scene's error. */
    selm_ix_violation v = {0};
    if (selm_structures_check(&o->structures, &o->fluid.lat,
                              selm_fluid_strain(&o->fluid, t0), o->structures.x0, &v))
      return selm_scene_error(
          sc, sc->structures[o->structures.owner[v.i]].key,
          "the initial configuration has FENE bond (%d, %d) at r = %.6g >= r0 = %.6g",
          v.i, v.j, v.r, v.r0);
    if ((rc =
             selm_coupling_init(&o->coupling, &o->structures, sc->kernel_width, &o->fft)))
      return rc;
    o->sys.coupling = &o->coupling;
  }
  if (sc->overdamped) { /* no fluid state, no SUNDIALS integrator */
    o->overdamped = true;
    return selm_overdamped_init(&o->od, sc, &o->fluid, &o->coupling);
  }
  if ((rc = selm_state_create(o->ctx, &o->sys, &o->y))) return rc;
  if (!(o->good = N_VClone(o->y))) return selm_fail(SELM_ENOMEM, "out of memory");
  double complex *w = selm_state_fluid(o->y);
  if ((rc = selm_initial_fluid(sc, &o->fluid, &o->fft, t0, w))) return rc;
  if (sc->temperature > 0) { /* T = 0 builds no noise layer and draws no numbers */
    if ((rc = selm_splitting_init(&o->noise, sc, &o->fluid, o->structures.np))) return rc;
    o->have_noise = true;
    if (o->noise.thermal &&
        !(o->total = malloc(sizeof *o->total * 3 * o->fluid.lat.nspec)))
      return selm_fail(SELM_ENOMEM, "out of memory");
    if (sc->initial.thermal)
      selm_splitting_equilibrium(&o->noise, &o->fluid, selm_fluid_strain(&o->fluid, t0),
                                 w);
  }
  if ((rc = selm_stepper_create(sc, &o->sys, o->ctx, t0, o->y, &o->stepper))) return rc;
  if (o->have_noise) {
    if ((rc = selm_splitting_attach(&o->noise, sc, o->stepper->table))) return rc;
    o->sys.noise = &o->noise;
  }
  return SELM_OK;
}

const char *selm_sim_method(const selm_sim *sim) {
  if (!sim->overdamped) return sim->stepper->method;
  return sim->od.scheme == SELM_METHOD_TRAPEZOIDAL ? "overdamped trapezoidal"
                                                   : "overdamped em";
}

double complex *selm_sim_fluid_field(selm_sim *sim) {
  if (sim->overdamped) return NULL;
  double complex *w = selm_state_fluid(sim->y);
  if (!sim->total) return w;
  const double complex *th = sim->noise.thermal;
  for (size_t i = 0; i < 3 * sim->fluid.lat.nspec; i++) sim->total[i] = w[i] + th[i];
  return sim->total;
}

/* A new run's identity: 64 random bits (the clock and the process if the kernel has
 * none to give), in hex. */
static void new_run_id(char id[SELM_RUN_ID_LEN + 1]) {
  uint64_t x;
  if (getrandom(&x, sizeof x, 0) != (ssize_t)sizeof x) {
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    x = ((uint64_t)ts.tv_sec * 1000000007u) ^ (uint64_t)ts.tv_nsec ^
        ((uint64_t)getpid() << 40);
  }
  snprintf(id, SELM_RUN_ID_LEN + 1, "%016llx", (unsigned long long)x);
}

int selm_sim_create(const selm_scene *sc, double t0, selm_sim *sim) {
  memset(sim, 0, sizeof *sim);
  sim->scene = sc;
  sim->t = sim->t_integrator = t0;
  new_run_id(sim->run_id);
  const int rc = build(sc, t0, sim);
  if (rc) selm_sim_free(sim);
  return rc;
}

/* Where a step starts: what a failed step goes back to. */
typedef struct {
  double t, t_integrator, removed_max, removed_sum;
  long step, remaps;
  int branch;
} step_start;

static step_start start_of_step(const selm_sim *sim) {
  return (step_start){
      sim->t,    sim->t_integrator, sim->removed_energy_max, sim->removed_energy_sum,
      sim->step, sim->remaps,       sim->fluid.branch};
}

/* Go back to the state before the failed step (sim->good); returns code. */
static int restore(selm_sim *sim, const step_start *s0, int code) {
  N_VScale(1.0, sim->good, sim->y);
  if (sim->have_noise) selm_splitting_restore(&sim->noise, sim->fluid.lat.nspec);
  sim->t = s0->t;
  sim->t_integrator = s0->t_integrator;
  sim->step = s0->step;
  sim->remaps = s0->remaps;
  sim->removed_energy_max = s0->removed_max;
  sim->removed_energy_sum = s0->removed_sum;
  sim->fluid.branch = s0->branch;
  return code;
}

int selm_sim_reset(selm_sim *sim) {
  if (sim->overdamped) return SELM_OK;
  if (!sim->stepper->exact_restart)
    return selm_stepper_reset(sim->stepper, sim->t_integrator, sim->y);
  /* with the step-size controller's state, as a checkpoint's continuation restarts
   * (controller.h) */
  selm_step_control ctl;
  SELM_TRY(selm_stepper_control(sim->stepper, &ctl));
  sim->unsettled = 0;
  return selm_stepper_restart(sim->stepper, sim->t_integrator, sim->y, &ctl);
}

bool selm_sim_settled(const selm_sim *sim) {
  return sim->overdamped || !sim->stepper->exact_restart || sim->stepper->settled;
}

int selm_sim_settle(selm_sim *sim) {
  return selm_sim_settled(sim) ? SELM_OK : selm_sim_reset(sim);
}

static void record_break(int i, int j, double r, void *ctx) {
  selm_sim *sim = ctx;
  if (sim->nbreaks == sim->cap_breaks) {
    const size_t cap = sim->cap_breaks ? 2 * sim->cap_breaks : 16;
    selm_break_event *b = realloc(sim->breaks, sizeof *b * cap);
    if (!b) { /* the step fails: every break is listed in the output */
      sim->breaks_lost = true;
      return;
    }
    sim->breaks = b;
    sim->cap_breaks = cap;
  }
  sim->breaks[sim->nbreaks++] = (selm_break_event){sim->t, sim->step, i, j, r};
}

static int fene_message(selm_sim *sim, const selm_ix_violation *v, const char *where) {
  sim->fene_failed = true;
  return selm_fail(
      SELM_ENUMERIC,
      "FENE bond (%d, %d) stretched to r = %.6g >= r0 = %.6g %s in step %ld at "
      "t = %.9g; the last good state is kept (use a smaller integrator.step)",
      v->i, v->j, v->r, v->r0, where, sim->step, sim->t);
}

/* A blow-up caught before the integrator fails on it: a particle 1e9 box lengths
 * from the origin keeps only about 6 digits of its place in the box, and an explicit
 * force past its stability limit, growing geometrically, gets there in a few tens of
 * steps (a stiff spring in the fluid: 22, where without this check ARKODE failed in
 * step 36, at x = 9e15, with "too much accuracy requested", naming nothing). Not
 * sooner: the shear carries a particle's unwrapped x along, by the strain times its
 * height, so a sound run gets to 1e6 box lengths after a strain of 1e6 (a review's
 * fast tracer did); 1e9 takes a strain of 1e9. Nor by a jump of half the box in a
 * step: free tracers at huge exact steps make it (test_tracer_diffusion, 8 dx a step
 * at h = 1000). */
static const double escape_range = 1e9; /* box lengths */

static int check_escape(const selm_sim *sim, const double *X, double t_good) {
  const long j = particle_beyond(X, sim->structures.np, &sim->fluid.lat, escape_range);
  if (j < 0) return SELM_OK;
  const double *x = X + 3 * j;
  return selm_fail(SELM_ENUMERIC,
                   "numerical failure in step %ld at t = %.9g: particle %ld is at (%.6g, "
                   "%.6g, %.6g), more than %g box lengths from the origin, where its "
                   "place in the box is lost to rounding: a blow-up (the explicit forces "
                   "past their stability limit?); the last good state is at t = %.9g "
                   "(use a smaller integrator.step, or adaptive steps)",
                   sim->step, sim->t, j, x[0], x[1], x[2], escape_range, t_good);
}

/* The first entry of a 3-component half spectrum w that is not finite, as "the NAME's
 * mode m = (m1, m2, m3), component c, is V", at buf + *used; else its largest entry,
 * if the sum of squares overflows (each entry finite); else nothing. */
static void describe_field(const selm_lattice *lat, const double complex *w,
                           const char *name, char *buf, size_t size, size_t *used) {
  const size_t n = 3 * lat->nspec;
  size_t at = 0;
  double sum = 0, big = -1;
  for (size_t i = 0; i < n; i++) {
    const double a = cabs(w[i]);
    sum += a * a;
    if (!isfinite(a) || a > big) big = a, at = i;
    if (!isfinite(a)) break;
  }
  if (isfinite(sum) || *used >= size) return;
  const size_t c = at / lat->nspec, r = at % lat->nspec;
  const int m2 = (int)(r % (size_t)lat->n2h), m13 = (int)(r / (size_t)lat->n2h);
  *used += (size_t)snprintf(
      buf + *used, size - *used,
      "%sthe %s's %s mode m = (%d, %d, %d), component %c, %s %g%+gi", *used ? "; " : "",
      name, isfinite(big) ? "largest" : "first non-finite",
      selm_lattice_signed(m13 / lat->n[2], lat->n[0]), m2,
      selm_lattice_signed(m13 % lat->n[2], lat->n[2]), "xyz"[c],
      isfinite(big) ? "at" : "is", creal(w[at]), cimag(w[at]));
}

/* What in the state is not finite, into buf: the fluid state's, the exp scheme's
 * thermal part's and the positions' first entry that is NaN or Inf (or the largest,
 * where the squares overflowed), so a diagnostic names the quantity. */
static void describe_not_finite(selm_sim *sim, char *buf, size_t size) {
  size_t used = 0;
  buf[0] = '\0';
  if (!sim->overdamped)
    describe_field(&sim->fluid.lat, selm_sim_fluid_state(sim), "fluid velocity", buf,
                   size, &used);
  if (sim->have_noise && sim->noise.thermal)
    describe_field(&sim->fluid.lat, sim->noise.thermal, "thermal velocity (exp scheme)",
                   buf, size, &used);
  const double *X = sim->have_structures ? selm_sim_positions(sim) : NULL;
  for (size_t j = 0; X && j < sim->structures.np && used < size; j++)
    if (!isfinite(X[3 * j] * X[3 * j] + X[3 * j + 1] * X[3 * j + 1] +
                  X[3 * j + 2] * X[3 * j + 2])) {
      used += (size_t)snprintf(buf + used, size - used, "%sparticle %zu at (%g, %g, %g)",
                               used ? "; " : "", j, X[3 * j], X[3 * j + 1], X[3 * j + 2]);
      break;
    }
  if (!used) snprintf(buf, size, "no entry found (the sum of their squares overflowed)");
}

/* A step of the overdamped regime: positions only; a failed step is undone. */
static int overdamped_step(selm_sim *sim) {
  selm_overdamped *od = &sim->od;
  const size_t m = 3 * sim->structures.np;
  const double t_good = sim->t;
  sim->coupling.violation.hit = false;
  int rc = selm_overdamped_step(od, sim->t, (uint64_t)sim->step);
  sim->step++;
  sim->t = sim->t_integrator = sim->step * sim->scene->integrator.step;
  double norm = 0;
  for (size_t i = 0; i < m; i++) norm += od->X[i] * od->X[i];
  selm_ix_violation v = {0};
  if (rc == SELM_ENUMERIC && sim->coupling.violation.hit)
    rc = fene_message(sim, &sim->coupling.violation,
                      od->scheme == SELM_METHOD_TRAPEZOIDAL
                          ? "where the forces were evaluated (start or predictor)"
                          : "at the start of the step");
  else if (!rc && !isfinite(norm)) {
    char what[400];
    describe_not_finite(sim, what, sizeof what);
    rc =
        selm_fail(SELM_ENUMERIC,
                  "numerical failure in step %ld at t = %.9g: the particle positions are "
                  "not finite (NaN or Inf, or their squares overflow): %s; the last good "
                  "state is at t = %.9g",
                  sim->step, sim->t, what, t_good);
  } else if (!rc &&
             selm_structures_check(&sim->structures, &sim->fluid.lat,
                                   selm_fluid_strain(&sim->fluid, sim->t), od->X, &v))
    rc = fene_message(sim, &v, "at the end of the step");
  else if (!rc)
    rc = check_escape(sim, od->X, t_good);
  if (rc) {
    memcpy(od->X, od->keep, sizeof *od->X * m);
    sim->step--;
    sim->t = sim->t_integrator = t_good;
  }
  return rc;
}

/* Break the gaussian_well bonds past their break distance; *broken gets how many. */
static int take_breaks(selm_sim *sim, int *broken) {
  *broken = 0;
  if (!sim->have_structures || sim->structures.ix[SELM_IX_WELL].n == 0) return SELM_OK;
  *broken = selm_structures_break(&sim->structures, &sim->fluid.lat,
                                  selm_fluid_strain(&sim->fluid, sim->t),
                                  selm_sim_positions(sim), record_break, sim);
  sim->breaks_total += *broken;
  return sim->breaks_lost
             ? selm_fail(SELM_ENOMEM, "out of memory listing the bond breaks of step %ld",
                         sim->step)
             : SELM_OK;
}

/* One integrator step (or the part of a fixed step) from the current state, never
 * past tstop; a fixed step's part ends at t_end (NAN: the integrator's own time). The
 * step count advances with the first part only. On failure the state before the step,
 * s0, is restored. */
static int attempt(selm_sim *sim, double tstop, double t_end, const step_start *s0) {
  const double t_part = sim->t;
  sim->fene_failed = false;
  if (sim->step == s0->step) {
    if (sim->have_noise) selm_splitting_save(&sim->noise, sim->fluid.lat.nspec);
    sim->step++;
  }
  if (sim->have_structures) sim->coupling.violation.hit = false;
  double t;
  if (selm_stepper_step(sim->stepper, tstop, sim->y, &t)) {
    if (sim->have_structures && sim->coupling.violation.hit)
      return restore(sim, s0, fene_message(sim, &sim->coupling.violation, "at a stage"));
    return restore(sim, s0,
                   selm_fail_context(SELM_ESOLVER,
                                     "the integrator failed in step %ld after t = %.9g: ",
                                     sim->step, t_part));
  }
  sim->t_integrator = t;
  /* The step count is exact; ARKODE's running sum of fixed steps drifts. */
  sim->t = isnan(t_end) ? t : t_end;
  if (!isfinite(N_VDotProd(sim->y, sim->y)) ||
      (sim->have_noise && !selm_splitting_finite(&sim->noise, sim->fluid.lat.nspec))) {
    char what[400];
    describe_not_finite(sim, what, sizeof what);
    return restore(
        sim, s0,
        selm_fail(SELM_ENUMERIC,
                  "numerical failure in step %ld at t = %.9g: the state is not "
                  "finite (NaN or Inf, or its squares overflow): %s; the last good state "
                  "is at t = %.9g",
                  sim->step, sim->t, what, s0->t));
  }
  if (sim->have_structures) {
    selm_ix_violation v = {0};
    if (selm_structures_check(&sim->structures, &sim->fluid.lat,
                              selm_fluid_strain(&sim->fluid, sim->t),
                              selm_sim_positions(sim), &v))
      return restore(sim, s0, fene_message(sim, &v, "at the end of the step"));
    const int rc = check_escape(sim, selm_sim_positions(sim), s0->t);
    if (rc) return restore(sim, s0, rc);
  }
  return SELM_OK;
}

/* Remap the fluid state to the lattice branch `branch` at the current time; the noise
 * that restores the variance is keyed by the run's count of remaps so far, which is
 * the same at every step size (each remap is where the strain reaches +-1/2). */
static void remap(selm_sim *sim, int branch) {
  const int delta = branch - sim->fluid.branch;
  double removed;
  double complex *w = selm_sim_fluid_state(sim);
  selm_fluid_remap(&sim->fluid, sim->t, branch, w, &removed);
  if (sim->have_noise) {
    /* the field that carries the noise loses about a fifth of its variance to the
     * re-projection; the layer puts it back (DESIGN §3) */
    double complex *noisy = selm_splitting_field(&sim->noise, w);
    if (noisy != w) removed = selm_fluid_remap_field(&sim->fluid, sim->t, delta, noisy);
    selm_thermal_restore_remap(&sim->noise.th, &sim->fluid,
                               selm_fluid_strain(&sim->fluid, sim->t), delta,
                               (uint64_t)sim->remaps, noisy);
  }
  sim->remaps += abs(delta); /* a jump of two branches is two remaps at a finer step */
  sim->removed_energy_max = fmax(sim->removed_energy_max, removed);
  sim->removed_energy_sum += removed;
}

/* The noise layer completes part `part` of the step from s0, dt long from now. */
static void noise_part(selm_sim *sim, const step_start *s0, const selm_step_part *part,
                       double dt) {
  if (!sim->have_noise) return;
  sim->noise.step = (uint64_t)s0->step;
  sim->noise.t0 = sim->t;
  sim->noise.dt = dt;
  sim->noise.th.part = *part;
}

/* A fixed step, taken in parts that end at the remaps strictly inside it, where the
 * lattice remaps at s = +-1/2 exactly, as adaptive runs do. Remapping at the end of
 * the step that crossed would integrate up to a step on the old branch: at T = 0 its
 * discrete operators differ from the new branch's by their truncation error, first
 * order in h (ARK436 read order 1.00 through a remap; test_order's remap case); at
 * T > 0 the noise of the lattice strains past 1/2 is wrong (the equilibrium covariance
 * drifted by 10 SE at 3.7 strain a step under fdt, tracers diffused 4.5% too slowly at
 * 1 a step: test_noise_components, test_tracer_diffusion). At T > 0 the parts share
 * the Brownian increments of the step's substeps by a bridge (models/thermal.h), so a
 * step draws the same path however it is split, and a run at another step with the
 * same base_step the same path through the remaps. t_tol: a remap this close to the
 * step's ends is taken at the end (selm_sim_step). */
static int fixed_step(selm_sim *sim, double tstop, double t_tol, const step_start *s0) {
  const selm_shear *sh = &sim->scene->shear;
  const double h = sim->scene->integrator.step, t_end = (s0->step + 1) * h;
  selm_step_part part = {0};
  int rc = SELM_OK, next;
  double tr;
  while (!rc &&
         (tr = selm_shear_next_remap(sh, sim->t, sim->fluid.branch, &next)) >
             sim->t + t_tol &&
         tr < t_end - t_tol) {
    if (part.index == SELM_STEP_PARTS - 1) { /* the scene check allows 4 remaps a step */
      rc = selm_fail(SELM_ESOLVER, "step %ld has more than %d remaps inside it",
                     s0->step + 1, SELM_STEP_PARTS - 1);
      break;
    }
    part.end[part.index] = (tr - s0->t) / h;
    noise_part(sim, s0, &part, tr - sim->t);
    if ((rc = selm_stepper_set_fixed_step(sim->stepper, tr - sim->t))) break;
    if ((rc = attempt(sim, INFINITY, tr, s0))) break; /* attempt restores on failure */
    remap(sim, next);
    part.index++;
    rc = selm_sim_reset(sim);
  }
  const bool split = part.index > 0;
  if (!rc && split) rc = selm_stepper_set_fixed_step(sim->stepper, t_end - sim->t);
  if (!rc) {
    if (split) part.end[part.index] = 1;
    noise_part(sim, s0, &part, split ? t_end - sim->t : h);
    rc = attempt(sim, tstop, t_end, s0);
  } else if (sim->step != s0->step) {
    restore(sim, s0, rc); /* a remap was taken, then a set-up call failed */
  }
  /* the next step is whole again (also after a failure, for whoever goes on) */
  const int rc_h = split ? selm_stepper_set_fixed_step(sim->stepper, h) : SELM_OK;
  return rc ? rc : rc_h;
}

/* After a failed step the state is the last good one (restore); the integrator goes
 * back there too, so that whoever steps on (a library caller, a notebook) steps from
 * the last good state: at fixed steps it meets the same failure, word for word; at
 * adaptive steps it restarts as a continuation would (ARKStep and ERKStep from the
 * control they had at the step's start, CVODE without its BDF history). Returns code
 * with its message; a failed restart is added to the message. */
static int rewind_stepper(selm_sim *sim, const selm_step_control *ctl, int code) {
  char why[SELM_ERROR_LEN];
  snprintf(why, sizeof why, "%s", selm_last_error());
  selm_stepper st = sim->stepper;
  const int rc = st->exact_restart
                     ? selm_stepper_restart(st, sim->t_integrator, sim->y, ctl)
                     : selm_stepper_reset(st, sim->t_integrator, sim->y);
  return rc ? selm_fail(code, "%s; then the integrator could not be restarted there: %s",
                        why, selm_last_error())
            : code;
}

int selm_sim_step(selm_sim *sim, double tstop) {
  const selm_scene *sc = sim->scene;
  if (sim->overdamped) {
    int broken, rc = overdamped_step(sim);
    if (rc || (rc = take_breaks(sim, &broken))) return rc;
    /* nothing to permute: the positions are lab ones */
    const int branch = selm_shear_branch_update(&sc->shear, sim->t, sim->fluid.branch);
    if (branch != sim->fluid.branch) sim->remaps++;
    sim->fluid.branch = branch;
    return SELM_OK;
  }
  N_VScale(1.0, sim->y, sim->good);
  const step_start s0 = start_of_step(sim);
  selm_step_control ctl0 = {0}; /* adaptive steps: the control the step starts from */
  /* Adaptive runs stop at the remap, so they remap exactly at s = +-1/2; fixed steps
   * are split at the remaps inside them (fixed_step). */
  const bool fixed = sc->integrator.step > 0;
  /* of the finest step, the Brownian path's (noise.base_step; the step at T = 0), so
   * that a run at another step with the same path cuts its steps at the same remaps
   * (thermal.c: cut_in_substep) */
  const double t_tol = fixed ? 1e-9 * sc->noise.base_step : 0.0;
  int next_branch, rc;
  double t_remap = INFINITY;
  if (fixed) {
    rc = fixed_step(sim, tstop, t_tol, &s0);
  } else {
    t_remap = selm_shear_next_remap(&sc->shear, sim->t, sim->fluid.branch, &next_branch);
    if (t_remap < tstop + 1e-12 * fabs(tstop)) tstop = t_remap;
    SELM_TRY(selm_stepper_control(sim->stepper, &ctl0));
    selm_step_control ctl = ctl0;
    rc = attempt(sim, tstop, NAN, &s0);
    /* An adaptive step that stretched a FENE bond past r0 is rejected and retried
     * with a smaller step (the integrator retries by itself when a stage does): a
     * quarter of the planned one each time (before any step, a thousandth of what is
     * left), 40 times, 1e-24 of it, past which the bond breaks at any step. */
    double hr = fmin(ctl.h, tstop - sim->t);
    if (!(hr > 0)) hr = 1e-3 * fmax(tstop - sim->t, 1e-300);
    for (int retry = 0; rc == SELM_ENUMERIC && sim->fene_failed && retry < 40; retry++) {
      hr *= 0.25;
      ctl.h = hr;
      if (selm_stepper_restart(sim->stepper, sim->t_integrator, sim->y, &ctl)) break;
      sim->fene_retries++;
      rc = attempt(sim, tstop, NAN, &s0);
    }
  }
  if (rc) return rewind_stepper(sim, &ctl0, rc);
  int broken;
  if ((rc = take_breaks(sim, &broken))) return rc;
  bool reset = broken > 0; /* the forces changed discontinuously */
  /* The remap at the end of the step: the one the adaptive step stopped at, one within
   * t_tol of a fixed step's end (either side), else the nearest branch once
   * |S - n| > 1/2. */
  if (fixed)
    t_remap = selm_shear_next_remap(&sc->shear, sim->t - 2 * t_tol, sim->fluid.branch,
                                    &next_branch);
  const int branch =
      sim->t >= t_remap - t_tol
          ? next_branch
          : selm_shear_branch_update(&sc->shear, sim->t, sim->fluid.branch);
  if (branch != sim->fluid.branch) {
    remap(sim, branch);
    reset = true;
  }
  if (reset) return selm_sim_reset(sim);
  /* Rows as close as the steps leave no boundary settled: settle every
   * SELM_SETTLE_AFTER steps (the same boundaries in a continuation, which starts
   * settled, as the count does) */
  if (selm_sim_settled(sim)) {
    sim->unsettled = 0;
    return SELM_OK;
  }
  return ++sim->unsettled >= SELM_SETTLE_AFTER ? selm_sim_reset(sim) : SELM_OK;
}

bool selm_sim_stiffness_warning(selm_sim *sim, char *buf, size_t size) {
  const selm_scene *sc = sim->scene;
  const double h = sc->integrator.step;
  double lambda = 0;
  if (size) buf[0] = 0;
  if (!(h > 0) || !sim->have_structures ||
      selm_structures_stiffness(&sim->structures, &sim->fluid.lat,
                                selm_fluid_strain(&sim->fluid, sim->t),
                                selm_sim_positions(sim), &lambda) ||
      !(lambda > 0))
    return false;
  const double a = SELM_KERNEL_RADIUS * sc->dx * sc->kernel_width,
               M = 1 / (6 * M_PI * sc->viscosity * a);
  if (h * lambda * M <= 2) return false;
  snprintf(buf, size,
           "the structures' stiffest mode relaxes in 1/(lambda M) = %.3g, under half the "
           "step %g (h lambda M = %.3g, from the energy's Hessian at the start and the "
           "self-mobility M = 1/(6 pi mu a)): the explicit forces may go unstable, or be "
           "wrong without blowing up; check against a halved step%s "
           "(docs/structures.md)",
           1 / (lambda * M), h, h * lambda * M,
           sim->overdamped ? "" : " or adaptive steps"); /* overdamped: fixed only */
  return true;
}
