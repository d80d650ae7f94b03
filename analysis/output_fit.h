/* Rheology of one selm output file (DESIGN.md §8; docs/output-format.md).
 *
 * Reads the protocol from /shear and the stress columns of /timeseries and fits what
 * the protocol allows with the estimators of rheology.h: under steady shear eta_p,
 * Psi_1 and, for dimers, the orientation tensor M; under oscillatory shear G' and G''
 * of the polymer stress (stress_xz) and, separately, of the solvent stress
 * (solvent_stress_xz, for which G'_s = 0 and G''_s = mu w). Used by selm rheology and
 * by the sweep summary. */
#ifndef SELM_OUTPUT_FIT_H
#define SELM_OUTPUT_FIT_H

#include <stdbool.h>
#include <stdio.h>

#include "error.h"
#include "rheology.h"
#include "shear.h"
#include "units.h"

typedef struct {
  selm_shear shear; /* from /shear */
  /* The viscous penetration depth sqrt(2 mu / (rho omega)) of oscillatory shear in the
   * fluctuating regime (0 otherwise) and the box height L3 it is compared with. */
  double penetration, height;
  char status[SELM_STATUS_LEN]; /* the run's status attribute */
  selm_units units;             /* the output's unit system (/units/system) */
  bool has_polymer;             /* the output has a polymer stress (structures) */
  int fit_rc;                   /* SELM_OK, or why there is no fit (fit_error says) */
  char fit_error[256];
  /* /run_statistics' bond_reach_max and bond_reach_near_fraction (0 if absent) */
  double bond_reach, bond_near_fraction;
  selm_rheo_steady steady;                /* steady shear, polymer */
  selm_rheo_oscillatory polymer, solvent; /* oscillatory shear */
} selm_rheo_output;

/* Fit the output at path; transient < 0: detect (MSER-5). Returns an error only when
 * the file cannot be read; a series too short to fit sets fit_rc instead. */
int selm_rheo_output_fit(const char *path, double transient, selm_rheo_output *out);

/* A readable report of the fit. */
void selm_rheo_output_print(const selm_rheo_output *r, FILE *to);

#endif
