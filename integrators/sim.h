/* A simulation: everything one scene needs to be integrated, and one step of it.
 *
 * selm_sim_create() builds only what the scene names (DESIGN.md §10) and checks it;
 * selm_sim_step() takes one integrator step, checks that the state is finite, and
 * remaps when the strain leaves [-1/2, 1/2] (DESIGN §3). The run driver (run.c) and
 * the tests both drive the same object, so tests exercise the production path. */
#ifndef SELM_SIM_H
#define SELM_SIM_H

#include <complex.h>

#include "fft.h"
#include "fluid.h"
#include "builders.h"
#include "coupling.h"
#include "overdamped.h"
#include "scene.h"
#include "splitting.h"
#include "structures.h"
#include "stepper.h"
#include "system.h"

/* Bond samples (bonds x rows) of an output: the largest reach
 * (selm_structures_bond_reach), how many were beyond SELM_BOND_REACH_NEAR, and how many
 * there were. */
typedef struct {
  double reach;
  long near, seen;
} selm_bond_tally;

enum { SELM_RUN_ID_LEN = 16 }; /* hex digits of a run's identity */

/* A bond that broke (gaussian_well past its break distance). */
typedef struct {
  double t;
  long step;
  int i, j;
  double r;
} selm_break_event;

typedef struct {
  const selm_scene *scene;
  SUNContext ctx;
  selm_fluid fluid;
  selm_fft fft;
  selm_system sys;
  N_Vector y;    /* the state */
  N_Vector good; /* the state before the current step */
  selm_stepper stepper;
  double t;
  long step;
  long remaps;
  double removed_energy_max;  /* largest fraction a remap's re-projection removed */
  double removed_energy_sum;  /* summed over the remaps */
  selm_splitting noise;       /* T > 0 only (sys.noise points to it) */
  double complex *total;      /* exp: state + thermal part, for output */
  selm_structures structures; /* scenes with structures only (sys.coupling) */
  selm_coupling coupling;
  selm_break_event *breaks; /* bond breaks not yet written out */
  size_t nbreaks, cap_breaks;
  long breaks_total;
  bool breaks_lost;  /* a break could not be listed (out of memory): the run fails */
  long fene_retries; /* adaptive steps retried for a FENE bond past r0 */
  int unsettled;     /* step boundaries in a row that were not settled (selm_sim_step) */
  bool fene_failed;  /* the last failed attempt left a FENE bond past r0 (only such a
                        failure is retried: a NaN is not) */
  /* The output's bond reach (selm_record keeps it) over the rows before the step of
   * the checkpoint written or resumed: a checkpoint carries it, as it carries the
   * counters above, so a resumed run's /run_statistics cover the whole run. */
  selm_bond_tally bond_tally;
  double t_integrator; /* the integrator's own time (fixed steps: its running sum) */
  /* The run's identity, random at its start and carried by its checkpoints, so that
   * the outputs of a run and of its continuations share it (docs/output-format.md:
   * an output is continued only by a checkpoint of its own run). */
  char run_id[SELM_RUN_ID_LEN + 1];
  long output_row_step; /* the output's last row before the step of a checkpoint */
  selm_overdamped od;   /* regime: overdamped only (no fluid state, no stepper) */
  bool overdamped;
  bool have_fluid, have_fft, have_noise, have_structures;
} selm_sim;

/* The particle positions (unwrapped lab coordinates), NULL without structures. */
static inline double *selm_sim_positions(selm_sim *sim) {
  return sim->overdamped ? sim->od.X : selm_state_particles(sim->y);
}

/* The count of normal variates drawn so far (NULL at zero temperature). */
static inline long *selm_sim_variates(selm_sim *sim) {
  if (sim->overdamped) return &sim->od.th.variates;
  return sim->have_noise ? &sim->noise.th.variates : NULL;
}

/* What integrates the scene, e.g. "ARKStep IMEX ARK324L2SA", "overdamped em". */
const char *selm_sim_method(const selm_sim *sim);

/* The warning for a fixed step too long for the structures' stiffest mode into buf,
 * or "" and false: h lambda M > 2, lambda the largest eigenvalue of the energy
 * Hessian at the current positions (selm_structures_stiffness) and M = 1/(6 pi mu a)
 * the self-mobility (a = SELM_KERNEL_RADIUS dx kernel_width), the limit of explicit Euler
 * on the overdamped relaxation. The explicit forces may then go unstable, or be wrong
 * without blowing up; nothing else checks them. */
bool selm_sim_stiffness_warning(selm_sim *sim, char *buf, size_t size);

/* Build the scene's simulation at t0 with its initial state. */
int selm_sim_create(const selm_scene *sc, double t0, selm_sim *sim);
void selm_sim_free(selm_sim *sim);

/* The fluid part of the integrator's state (NULL in the overdamped regime). */
static inline double complex *selm_sim_fluid_state(selm_sim *sim) {
  return sim->overdamped ? NULL : selm_state_fluid(sim->y);
}

/* The whole fluid field w': the state, plus the thermal part of the exp scheme. */
double complex *selm_sim_fluid_field(selm_sim *sim);

/* Restart the integrator from the current state (after the caller changed it). */
int selm_sim_reset(selm_sim *sim);

/* Whether a continuation from this step boundary (a checkpoint's) goes on as the run
 * does, bit for bit (stepper.h, settled): always but at some boundaries of adaptive
 * runs. selm_sim_settle restarts the integrator where it does not, so that it does. */
bool selm_sim_settled(const selm_sim *sim);
int selm_sim_settle(selm_sim *sim);

/* An adaptive run settles by itself after this many unsettled boundaries in a row
 * (rows as close as the steps), so a signal waits for at most as many steps. */
enum { SELM_SETTLE_AFTER = 8 };

/* One step, never past tstop for adaptive integrators. On failure (SELM_ENUMERIC
 * for a non-finite state, a FENE bond at r0 or a particle 1e9 box lengths from the
 * origin, SELM_ESOLVER for an integrator failure) the message names the step, the
 * time and the quantity, and the simulation is back at the last good state (its
 * time, step count and integrator too: at fixed steps stepping on meets the same
 * failure; adaptive steps restart there as a continuation would). */
int selm_sim_step(selm_sim *sim, double tstop);

#endif
