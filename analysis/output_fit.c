/* Rheology of one output file: see output_fit.h. */
#include "output_fit.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "h5io.h"

enum { COL_T, COL_XZ, COL_XX, COL_ZZ, COL_SOLVENT, COL_M0, NCOL = COL_M0 + 6 };

static const char *const column_names[NCOL] = {"t",
                                               "stress_xz",
                                               "stress_xx",
                                               "stress_zz",
                                               "solvent_stress_xz",
                                               "orientation_xx",
                                               "orientation_yy",
                                               "orientation_zz",
                                               "orientation_xy",
                                               "orientation_xz",
                                               "orientation_yz"};

static int read_shear(hid_t f, selm_shear *sh) {
  char *name = NULL;
  SELM_TRY(selm_h5_read_attr_string(f, "/shear", "protocol", &name));
  sh->kind = SELM_SHEAR_NONE;
  for (int k = SELM_SHEAR_NONE; k <= SELM_SHEAR_OSCILLATORY; k++)
    if (!strcmp(name, selm_shear_kind_name((selm_shear_kind)k)))
      sh->kind = (selm_shear_kind)k;
  free(name);
  SELM_TRY(selm_h5_read_attr_double(f, "/shear", "rate", &sh->rate));
  SELM_TRY(selm_h5_read_attr_double(f, "/shear", "amplitude", &sh->amplitude));
  return selm_h5_read_attr_double(f, "/shear", "omega", &sh->omega);
}

/* The penetration depth of the oscillatory shear against the box height; none in the
 * overdamped regime (no fluid inertia; /integrator/method "overdamped ..."). */
static int read_penetration(hid_t f, selm_rheo_output *r) {
  char *method = NULL;
  double mu, rho, L[3];
  SELM_TRY(selm_h5_read_attr_string(f, "/integrator", "method", &method));
  const bool overdamped = !strncmp(method, "overdamped", 10);
  free(method);
  if (overdamped) return SELM_OK;
  SELM_TRY(selm_h5_read_attr_double(f, "/fluid", "viscosity", &mu));
  SELM_TRY(selm_h5_read_attr_double(f, "/fluid", "density", &rho));
  SELM_TRY(selm_h5_read_attr_doubles(f, "/grid", "L", L, 3));
  r->penetration = sqrt(2 * mu / (rho * r->shear.omega));
  r->height = L[2];
  return SELM_OK;
}

/* The fits the protocol allows, on columns col (absent ones NULL) of n rows. */
static int fit(selm_rheo_output *r, double *const col[NCOL], size_t n, double transient) {
  const selm_shear *sh = &r->shear;
  if (sh->kind == SELM_SHEAR_NONE)
    return selm_fail(SELM_EINVAL, "no shear: there is nothing to fit (for the linear "
                                  "response of an equilibrium run, Green-Kubo: "
                                  "selmio.relaxation_modulus, docs/output-format.md)");
  if (sh->kind == SELM_SHEAR_STEADY) {
    if (!r->has_polymer)
      return selm_fail(SELM_EINVAL, "no structures: no polymer stress");
    const double *const *M = col[COL_M0] ? (const double *const *)&col[COL_M0] : NULL;
    return selm_rheo_steady_fit(col[COL_T], n, col[COL_XZ], col[COL_XX], col[COL_ZZ], M,
                                sh->rate, transient, &r->steady);
  }
  double t_solvent = transient < 0 ? 0 : transient;
  if (r->has_polymer) {
    SELM_TRY(selm_rheo_oscillatory_fit(col[COL_T], n, col[COL_XZ], sh->omega,
                                       sh->amplitude, transient, &r->polymer));
    t_solvent = r->polymer.t_transient; /* the same periods for both parts */
  }
  return selm_rheo_oscillatory_fit(col[COL_T], n, col[COL_SOLVENT], sh->omega,
                                   sh->amplitude, t_solvent, &r->solvent);
}

/* A selm file that is not a run's output gets a message saying what it is (the caller
 * prefixes the path). */
static int check_kind(hid_t f) {
  if (selm_h5_exists(f, "/shear") && selm_h5_exists(f, "/timeseries")) return SELM_OK;
  if (selm_h5_exists(f, "/checkpoint"))
    return selm_fail(SELM_EINVAL,
                     "a selm checkpoint, not a run's output: fit the output it belongs "
                     "to (or continue the run with selm run SCENE --resume this file)");
  if (selm_h5_exists(f, "/summary"))
    return selm_fail(SELM_EINVAL,
                     "a sweep summary, which holds the fits already (and summary.csv "
                     "beside it): fit one point with selm rheology point_<i>.h5");
  return selm_fail(SELM_EINVAL, "not a selm run output (no /shear and /timeseries)");
}

int selm_rheo_output_fit(const char *path, double transient, selm_rheo_output *r) {
  memset(r, 0, sizeof *r);
  hid_t f;
  SELM_TRY(selm_h5_open_read(path, &f));
  double *col[NCOL] = {0};
  size_t n = 0;
  char *status = NULL;
  int rc = check_kind(f);
  if (!rc) rc = read_shear(f, &r->shear);
  if (!rc && !(rc = selm_h5_read_attr_string(f, "/", "status", &status)))
    snprintf(r->status, sizeof r->status, "%s", status);
  if (!rc && r->shear.kind == SELM_SHEAR_OSCILLATORY) rc = read_penetration(f, r);
  char *system = NULL;
  if (!rc && !(rc = selm_h5_read_attr_string(f, "/units", "system", &system)) &&
      selm_units_lookup(system, &r->units))
    rc = selm_fail(SELM_EIO, "unknown unit system \"%s\" in /units", system);
  free(system);
  /* absent in a killed run's .part and in outputs of versions before the bond reach */
  if (!rc && selm_h5_attr_exists(f, "/run_statistics", "bond_reach_max"))
    rc = selm_h5_read_attr_double(f, "/run_statistics", "bond_reach_max", &r->bond_reach);
  if (!rc && selm_h5_attr_exists(f, "/run_statistics", "bond_reach_near_fraction"))
    rc = selm_h5_read_attr_double(f, "/run_statistics", "bond_reach_near_fraction",
                                  &r->bond_near_fraction);
  for (int c = 0; c < NCOL && !rc; c++) {
    char name[64];
    size_t m;
    snprintf(name, sizeof name, "/timeseries/%s", column_names[c]);
    const bool optional = c == COL_XZ || c == COL_XX || c == COL_ZZ || c >= COL_M0;
    if (optional && !selm_h5_exists(f, name)) continue; /* no structures, no dimers */
    if ((rc = selm_h5_read_column(f, name, &col[c], &m))) break;
    if (c == COL_T)
      n = m;
    else if (m != n)
      rc = selm_fail(SELM_EIO, "%s: column %s has %zu rows, t has %zu", path, name, m, n);
  }
  H5Fclose(f);
  free(status);
  if (rc) {
    for (int c = 0; c < NCOL; c++) free(col[c]);
    return selm_fail_context(rc, "%s: ", path);
  }
  bool all_m = true;
  for (int c = COL_M0; c < NCOL; c++) all_m = all_m && col[c];
  if (!all_m)
    for (int c = COL_M0; c < NCOL; c++) {
      free(col[c]);
      col[c] = NULL;
    }
  r->has_polymer = col[COL_XZ] && col[COL_XX] && col[COL_ZZ];
  r->fit_rc = fit(r, col, n, transient);
  if (r->fit_rc) snprintf(r->fit_error, sizeof r->fit_error, "%s", selm_last_error());
  for (int c = 0; c < NCOL; c++) free(col[c]);
  return SELM_OK;
}

/* A line of the report: name, value +- standard error, and the unit
 * mass^m length^l time^t of the output's system (none in reduced units). */
static void line(FILE *to, const selm_units *u, const char *name, selm_estimate e, int m,
                 int l, int t) {
  char unit[64];
  selm_units_text(u, m, l, t, unit, sizeof unit);
  fprintf(to, "  %-22s %.6g +- %.2g%s%s\n", name, e.value, e.se,
          strcmp(unit, "1") ? " " : "", strcmp(unit, "1") ? unit : "");
}

void selm_rheo_output_print(const selm_rheo_output *r, FILE *to) {
  const selm_units *u = &r->units;
  char rate[64], time[64], length[64];
  selm_units_text(u, 0, 0, -1, rate, sizeof rate);
  selm_units_text(u, 0, 0, 1, time, sizeof time);
  selm_units_text(u, 0, 1, 0, length, sizeof length);
  if (u->kind == SELM_UNITS_REDUCED) rate[0] = time[0] = length[0] = '\0';
  fprintf(to, "  run status             %s\n", r->status);
  if (r->fit_rc) {
    fprintf(to, "  no fit: %s\n", r->fit_error);
    return;
  }
  if (r->shear.kind == SELM_SHEAR_STEADY) {
    const selm_rheo_steady *s = &r->steady;
    char how[64] = "given";
    if (s->detected) snprintf(how, sizeof how, "detected: %zu rows cut", s->cut);
    fprintf(to,
            "  steady shear, rate %g%s%s; averaged from t = %g%s%s (%s), %zu rows, %d "
            "independent\n",
            r->shear.rate, *rate ? " " : "", rate, s->t_transient, *time ? " " : "", time,
            how, s->samples, s->blocks);
    line(to, u, "eta_p", s->eta_p, 1, -1, -1);
    line(to, u, "Psi_1", s->psi1, 1, -1, 0);
    line(to, u, "tau_xz", s->tau_xz, 1, -1, -2);
    line(to, u, "N_1", s->n1, 1, -1, -2);
    if (s->have_M) {
      static const char *const m[6] = {"M_xx", "M_yy", "M_zz", "M_xy", "M_xz", "M_yz"};
      for (int k = 0; k < 6; k++) line(to, u, m[k], s->M[k], 0, 2, 0);
      line(to, u, "tr M", s->trM, 0, 2, 0);
    }
    return;
  }
  fprintf(to, "  oscillatory shear, amplitude %g, omega %g%s%s\n", r->shear.amplitude,
          r->shear.omega, *rate ? " " : "", rate);
  if (r->penetration > 0 && r->penetration < r->height)
    fprintf(
        to,
        "  warning: the viscous penetration depth sqrt(2 mu / (rho omega)) = %.3g%s%s "
        "is below the box height %.3g%s%s: the fluid's inertia makes the shear across "
        "the box non-uniform and out of phase, so G' and G'' below are responses to "
        "the imposed strain, not material moduli\n",
        r->penetration, *length ? " " : "", length, r->height, *length ? " " : "",
        length);
  if (r->has_polymer) {
    const selm_rheo_oscillatory *p = &r->polymer;
    char how[80] = "given";
    if (p->too_short)
      snprintf(how, sizeof how,
               "too few periods to detect a transient; give --transient");
    else if (p->detected)
      snprintf(how, sizeof how, "detected: %d period%s cut", p->cut,
               p->cut == 1 ? "" : "s");
    fprintf(to, "  polymer: from t = %g%s%s (%s), %d periods, %d independent\n",
            p->t_transient, *time ? " " : "", time, how, p->periods, p->blocks);
    line(to, u, "G'", p->G1, 1, -1, -2);
    line(to, u, "G''", p->G2, 1, -1, -2);
  }
  fprintf(to, "  solvent: %d periods\n", r->solvent.periods);
  line(to, u, "G'_solvent", r->solvent.G1, 1, -1, -2);
  line(to, u, "G''_solvent", r->solvent.G2, 1, -1, -2);
}
