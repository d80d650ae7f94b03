/* Sweeps: see sweep.h. */
#include "sweep.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"
#include "h5io.h"
#include "output_fit.h"
#include "run.h"
#include "selm_version.h"
#include "sim.h"

enum { PATH_CAP = 4096 };

typedef enum {
  POINT_NEW,
  POINT_KEEP,
  POINT_KEEP_FAILED,
  POINT_RESUME,
  POINT_RESTART
} point_action;

static const char *action_name[] = {"run", "kept (done earlier)", "kept (failed earlier)",
                                    "resumed", "restarted"};

/* <scene stem>_sweep in the current directory. */
static void default_directory(const char *scene_path, char *dir, size_t cap) {
  const char *base = strrchr(scene_path, '/');
  base = base ? base + 1 : scene_path;
  const char *dot = strrchr(base, '.');
  const int n = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
  snprintf(dir, cap, "%.*s_sweep", n, base);
}

/* A path that cannot be the sweep directory is the caller's mistake (exit code 2, as
 * selm run's unwritable output), like any other bad file name; at the scene's key
 * when the scene named it (selm check sees it too). A missing one is created. */
static int check_directory(const selm_scene *base, const char *dir) {
  struct stat st;
  if (stat(dir, &st) || S_ISDIR(st.st_mode)) return SELM_OK;
  return base->sweep.directory && !strcmp(dir, base->sweep.directory)
             ? selm_scene_error(base, "sweep.directory",
                                "%s exists and is not a directory", dir)
             : selm_fail(SELM_EINVAL, "%s: exists and is not a directory", dir);
}

static int make_directory(const selm_scene *base, const char *dir) {
  SELM_TRY(check_directory(base, dir));
  struct stat st;
  if (stat(dir, &st) == 0) return SELM_OK;
  if (mkdir(dir, 0777) && errno != EEXIST)
    return selm_fail(SELM_EINVAL, "%s: cannot create the sweep directory: %s", dir,
                     strerror(errno));
  return SELM_OK;
}

/* Every point parses and builds: a value the scene cannot take stops the sweep
 * before any work (the builders check what parsing cannot, such as stability). */
static int prepare_points(const selm_scene *base, selm_scene *pts) {
  for (int i = 0; i < base->sweep.nvalues; i++) {
    SELM_TRY(selm_scene_sweep_point(base, i, &pts[i]));
    const selm_fft_planner planner = pts[i].fft_planner;
    pts[i].fft_planner = SELM_FFT_ESTIMATE; /* plans are thrown away here */
    selm_sim sim;
    int rc = selm_sim_create(&pts[i], 0.0, &sim);
    if (rc) {
      char value[32];
      selm_scene_format_number(base->sweep.values[i], value, sizeof value);
      return selm_fail_context(rc, "sweep point %d (%s = %s): ", i, base->sweep.parameter,
                               value);
    }
    selm_sim_free(&sim);
    pts[i].fft_planner = planner;
    const selm_shear *sh = &pts[i].shear;
    if (sh->kind == SELM_SHEAR_OSCILLATORY &&
        pts[i].output.every > 2 * M_PI / sh->omega / 8 * (1 + 1e-12)) {
      char value[32];
      selm_scene_format_number(base->sweep.values[i], value, sizeof value);
      return selm_scene_error(
          &pts[i], "output.every",
          "%g gives fewer than the 8 rows per period the fit of G', G'' "
          "needs at omega = %g (sweep point %d, %s = %s)",
          pts[i].output.every, sh->omega, i, base->sweep.parameter, value);
    }
    if (base->sweep.transient >= pts[i].duration) {
      char value[32];
      selm_scene_format_number(base->sweep.values[i], value, sizeof value);
      return selm_scene_error(base, "sweep.transient",
                              "%g is not before the run's end, t = %g: nothing would be "
                              "left to fit (sweep point %d, %s = %s)",
                              base->sweep.transient, pts[i].duration, i,
                              base->sweep.parameter, value);
    }
    /* Each point checkpoints beside its output (selm_run's default). */
    free(pts[i].checkpoint.file);
    pts[i].checkpoint.file = NULL;
  }
  return SELM_OK;
}

/* The next line of *p that is not blank, with its trailing blanks cut: its start,
 * length and line number (counted in *line); NULL at the end of the text. */
static const char *next_line(const char **p, int *line, size_t *len) {
  while (**p) {
    const char *start = *p, *end = strchr(start, '\n');
    if (!end) end = start + strlen(start);
    *p = *end ? end + 1 : end;
    ++*line;
    size_t n = (size_t)(end - start);
    while (n > 0 && isspace((unsigned char)start[n - 1])) n--;
    size_t lead = 0;
    while (lead < n && isspace((unsigned char)start[lead])) lead++;
    if (lead < n) {
      *len = n;
      return start;
    }
  }
  return NULL;
}

/* Whether two scene texts differ in more than blank lines and trailing blanks (the
 * sweep section is blanked in a point's text, so editing it changes nothing else);
 * at the first difference, *line is its line in b and what_a, what_b the two lines
 * ("the end of the file" past either's end). */
static bool texts_differ(const char *a, const char *b, int *line, char *what_a,
                         char *what_b, size_t cap) {
  int la = 0, lb = 0;
  for (;;) {
    size_t na = 0, nb = 0;
    const char *x = next_line(&a, &la, &na), *y = next_line(&b, &lb, &nb);
    if (!x && !y) return false;
    if (!x || !y || na != nb || memcmp(x, y, na)) {
      static const char end[] = "the end of the file";
      *line = lb;
      snprintf(what_a, cap, "%.*s", x ? (int)na : (int)strlen(end), x ? x : end);
      snprintf(what_b, cap, "%.*s", y ? (int)nb : (int)strlen(end), y ? y : end);
      return true;
    }
  }
}

/* What to do with point output `out` of scene `pt`, from what an earlier run of the
 * sweep left: the output's status and scene text, its .part and its checkpoint. */
static int classify(const selm_scene *pt, const char *out, bool force,
                    point_action *act) {
  char part[PATH_CAP + 8], ckpt[PATH_CAP + 8];
  snprintf(part, sizeof part, "%s.part", out);
  snprintf(ckpt, sizeof ckpt, "%s.ckpt", out);
  const bool have_out = access(out, F_OK) == 0, have_part = access(part, F_OK) == 0,
             have_ckpt = access(ckpt, F_OK) == 0;
  /* Only a checkpoint left (its output deleted): the point is run again over it. */
  *act = have_ckpt && !have_out && !have_part ? POINT_RESTART : POINT_NEW;
  if (!have_out && !have_part) return SELM_OK;
  if (force) {
    *act = POINT_RESTART;
    return SELM_OK;
  }
  /* killed while running: the .part holds the rows so far, continued from the
   * checkpoint if there is one, after the same comparison of scene texts */
  if (!have_out && !have_ckpt) {
    *act = POINT_RESTART;
    return SELM_OK;
  }
  const char *file = have_out ? out : part;
  hid_t f;
  SELM_TRY(selm_h5_open_read(file, &f));
  char *text = NULL, *status = NULL;
  int rc = selm_h5_read_string(f, "/scene", &text);
  if (!rc) rc = selm_h5_read_attr_string(f, "/", "status", &status);
  double zbar = 0; /* the height where U vanishes: 0 now, mid-box in earlier versions */
  if (!rc) rc = selm_h5_read_attr_double(f, "/grid", "zbar", &zbar);
  H5Fclose(f);
  if (!rc && zbar != 0)
    rc = selm_fail(SELM_EINVAL,
                   "%s was written by an earlier selm, whose particles moved with a "
                   "background zero mid-box (/grid/zbar = %g; docs/output-format.md): "
                   "use --force to run every point again, or another sweep directory",
                   file, zbar);
  int line;
  char was[160], now[160];
  if (!rc && texts_differ(text, pt->text, &line, was, now, sizeof was))
    rc = selm_fail(SELM_EINVAL,
                   "%s was written by a different scene: its /scene has \"%s\" where "
                   "%s:%d has \"%s\" (the point's value, or the scene outside the sweep "
                   "section, changed): use another sweep directory, or --force to run "
                   "every point again",
                   file, was, pt->file, line, now);
  if (!rc) {
    /* done: completed, or a numerical failure, which would fail again ("error: ..."
     * points, an I/O failure say, are continued) */
    if (have_out && !strcmp(status, "completed"))
      *act = POINT_KEEP;
    else if (have_out && !strncmp(status, "failed", 6))
      *act = POINT_KEEP_FAILED;
    else
      *act = have_ckpt ? POINT_RESUME : POINT_RESTART;
  }
  free(text);
  free(status);
  return rc;
}

static int run_point(const selm_sweep_options *opt, const selm_scene *pt, const char *out,
                     point_action act, selm_run_stats *stats) {
  char ckpt[PATH_CAP + 8];
  snprintf(ckpt, sizeof ckpt, "%s.ckpt", out);
  selm_run_options ro = {.output = out,
                         .force = act == POINT_RESTART,
                         .progress = opt->progress,
                         .print_stats = false,
                         .resume = act == POINT_RESUME ? ckpt : NULL,
                         .stop = opt->stop};
  return selm_run(pt, &ro, stats);
}

/* The summary's columns for the protocol, parameter first, then the fits; kinds[c]
 * says each one's unit: '-' the parameter's own, '1' none, 'S' stress, 'V'
 * viscosity, 'P' Psi_1, 'A' area, 'T' time. */
static int summary_columns(selm_shear_kind kind, const char *const **names,
                           const char **kinds) {
  static const char *const none[] = {"value", "completed"};
  static const char *const osc[] = {
      "value",      "completed",     "G1",          "G1_se",
      "G2",         "G2_se",         "G1_solvent",  "G1_solvent_se",
      "G2_solvent", "G2_solvent_se", "t_transient", "periods",
      "blocks"};
  static const char *const steady[] = {
      "value", "completed", "eta_p",       "eta_p_se", "psi1",   "psi1_se",
      "M13",   "M13_se",    "trM",         "trM_se",   "tau_xz", "tau_xz_se",
      "N1",    "N1_se",     "t_transient", "samples",  "blocks"};
  if (kind == SELM_SHEAR_OSCILLATORY) {
    *names = osc;
    *kinds = "-1SSSSSSSST11";
    return (int)(sizeof osc / sizeof *osc);
  }
  if (kind == SELM_SHEAR_STEADY) {
    *names = steady;
    *kinds = "-1VVPPAAAASSSST11";
    return (int)(sizeof steady / sizeof *steady);
  }
  *names = none;
  *kinds = "-1";
  return 2;
}

/* The unit text of kind k in units u (buf holds it). */
static const char *unit_of(char k, const selm_units *u, char *buf, size_t cap) {
  switch (k) {
  case 'S':
    return selm_units_text(u, 1, -1, -2, buf, cap);
  case 'V':
    return selm_units_text(u, 1, -1, -1, buf, cap);
  case 'P':
    return selm_units_text(u, 1, -1, 0, buf, cap);
  case 'A':
    return selm_units_text(u, 0, 2, 0, buf, cap);
  case 'T':
    return selm_units_text(u, 0, 0, 1, buf, cap);
  case '1':
    return "1";
  default:
    return "the unit of the swept key (docs/scene-format.md)";
  }
}

/* The unit of the swept scalar where the key fixes it (else unit_of's note). */
static const char *value_unit(const selm_scene *sc, char *buf, size_t cap) {
  static const struct {
    const char *key;
    int m, l, t;
  } dims[] = {{"shear.omega", 0, 0, -1},      {"shear.rate", 0, 0, -1},
              {"shear.amplitude", 0, 0, 0},   {"grid.dx", 0, 1, 0},
              {"fluid.viscosity", 1, -1, -1}, {"fluid.density", 1, -3, 0},
              {"integrator.step", 0, 0, 1},   {"run.duration", 0, 0, 1}};
  const char *p = sc->sweep.parameter;
  for (size_t i = 0; i < sizeof dims / sizeof dims[0]; i++)
    if (!strcmp(p, dims[i].key))
      return selm_units_text(&sc->units, dims[i].m, dims[i].l, dims[i].t, buf, cap);
  if (!strcmp(p, "temperature")) return sc->units.temperature;
  return unit_of('-', &sc->units, buf, cap);
}

static void summary_row(const selm_rheo_output *r, bool have, double value, int ncol,
                        double *row) {
  for (int c = 0; c < ncol; c++) row[c] = NAN;
  row[0] = value;
  row[1] = have && !strcmp(r->status, "completed");
  /* a failed or interrupted point's partial fit is not a result (its note says so) */
  if (!row[1] || r->fit_rc) return;
  if (r->shear.kind == SELM_SHEAR_OSCILLATORY) {
    /* without structures only the solvent is fitted: its periods and blocks */
    const bool P = r->has_polymer;
    const selm_rheo_oscillatory *p = &r->polymer, *s = &r->solvent, *used = P ? p : s;
    const double v[] = {P ? p->G1.value : NAN, P ? p->G1.se : NAN, P ? p->G2.value : NAN,
                        P ? p->G2.se : NAN,    s->G1.value,        s->G1.se,
                        s->G2.value,           s->G2.se,           used->t_transient,
                        used->periods,         used->blocks};
    memcpy(row + 2, v, sizeof v);
  } else if (r->shear.kind == SELM_SHEAR_STEADY) {
    const selm_rheo_steady *s = &r->steady;
    const double m = s->have_M ? 1.0 : NAN; /* NaN without dimers */
    const double v[] = {s->eta_p.value,   s->eta_p.se,        s->psi1.value,
                        s->psi1.se,       m * s->M[4].value,  m * s->M[4].se,
                        m * s->trM.value, m * s->trM.se,      s->tau_xz.value,
                        s->tau_xz.se,     s->n1.value,        s->n1.se,
                        s->t_transient,   (double)s->samples, s->blocks};
    memcpy(row + 2, v, sizeof v);
  }
}

/* A CSV field in quotes, inner quotes doubled (RFC 4180). */
static void csv_quoted(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

static int write_summary(const selm_scene *base, const char *dir,
                         const char *const *outs) {
  const int n = base->sweep.nvalues;
  const char *const *names;
  const char *kinds;
  const int ncol = summary_columns(base->shear.kind, &names, &kinds);
  char unit_text[32][64];
  const char *units[32];
  for (int c = 0; c < ncol; c++)
    units[c] = c == 0
                   ? value_unit(base, unit_text[c], sizeof unit_text[c])
                   : unit_of(kinds[c], &base->units, unit_text[c], sizeof unit_text[c]);
  char h5path[PATH_CAP + 16], csv[PATH_CAP + 16], csv_part[PATH_CAP + 24];
  snprintf(h5path, sizeof h5path, "%s/summary.h5", dir);
  snprintf(csv, sizeof csv, "%s/summary.csv", dir);
  snprintf(csv_part, sizeof csv_part, "%s.part", csv);
  selm_h5 h;
  SELM_TRY(selm_h5_create(&h, h5path, true));
  FILE *fc = fopen(csv_part, "w");
  selm_h5_series series = {0};
  int rc = fc ? SELM_OK : selm_fail(SELM_EIO, "%s: cannot write", csv_part);
  if (!rc) rc = selm_h5_attr_string(&h, "/", "selm_version", SELM_VERSION);
  if (!rc) rc = selm_h5_attr_string(&h, "/", "selm_git", SELM_GIT_DESCRIBE);
  if (!rc) rc = selm_h5_attr_double(&h, "/", "transient", base->sweep.transient);
  if (!rc) rc = selm_h5_attr_string(&h, "/", "scene_file", base->file);
  if (!rc) rc = selm_h5_attr_string(&h, "/", "parameter", base->sweep.parameter);
  if (!rc)
    rc = selm_h5_attr_string(&h, "/", "protocol", selm_shear_kind_name(base->shear.kind));
  if (!rc)
    rc =
        selm_h5_attr_string(&h, "/", "points", "point_<i>.h5 in this directory, i = row");
  if (!rc) rc = selm_h5_dataset_string(&h, "/scene", base->text);
  if (!rc) rc = selm_h5_series_open(&h, "/summary", ncol, names, units, &series);
  if (!rc) {
    fprintf(fc, "point,%s", base->sweep.parameter);
    for (int c = 1; c < ncol; c++) fprintf(fc, ",%s", names[c]);
    fprintf(fc, ",status,file,note\n");
  }
  /* each point's status and note, for summary.h5 as for the CSV */
  char **text = calloc(2 * (size_t)n, sizeof *text);
  if (!text && !rc) rc = selm_fail(SELM_ENOMEM, "out of memory");
  for (int i = 0; i < n && !rc; i++) {
    selm_rheo_output r;
    const bool have = access(outs[i], F_OK) == 0;
    if (have && (rc = selm_rheo_output_fit(outs[i], base->sweep.transient, &r))) break;
    double row[32];
    summary_row(&r, have, base->sweep.values[i], ncol, row);
    rc = selm_h5_series_append(&series, row);
    fprintf(fc, "%d", i);
    for (int c = 0; c < ncol; c++) fprintf(fc, ",%.10g", row[c]);
    const char *base_name = strrchr(outs[i], '/');
    fprintf(fc, ",");
    csv_quoted(fc, have ? r.status : "not run");
    fprintf(fc, ",%s,", base_name ? base_name + 1 : outs[i]);
    char note[1024], warning[512];
    const bool warn = have && selm_run_bond_warning(r.bond_near_fraction, r.bond_reach,
                                                    warning, sizeof warning);
    const char *why =
        !have ? ""
        : strcmp(r.status, "completed")
            ? "not completed, so not fitted (selm rheology fits the rows it has)"
            : r.fit_error;
    snprintf(note, sizeof note, "%s%s%s%s", why, why[0] && warn ? "; " : "",
             warn ? "warning: " : "", warn ? warning : "");
    csv_quoted(fc, note);
    fputc('\n', fc);
    if (!(text[i] = strdup(have ? r.status : "not run")) || !(text[n + i] = strdup(note)))
      rc = selm_fail(SELM_ENOMEM, "out of memory");
  }
  selm_h5_series_close(&series);
  if (!rc)
    rc = selm_h5_dataset_strings(&h, "/status", (const char *const *)text, (size_t)n);
  if (!rc)
    rc = selm_h5_dataset_strings(&h, "/note", (const char *const *)(text + n), (size_t)n);
  for (int i = 0; text && i < 2 * n; i++) free(text[i]);
  free(text);
  if (fc && fclose(fc) && !rc) rc = selm_fail(SELM_EIO, "%s: write error", csv_part);
  const int rc_close = selm_h5_close(&h, rc ? SELM_H5_DELETE : SELM_H5_RENAME);
  if (!rc && rename(csv_part, csv))
    rc = selm_fail(SELM_EIO, "%s: cannot rename to %s", csv_part, csv);
  if (rc) remove(csv_part);
  return rc ? rc : rc_close;
}

int selm_sweep_check(const selm_scene *base) {
  const int n = base->sweep.nvalues;
  selm_scene *pts = calloc((size_t)n, sizeof *pts);
  if (!pts) return selm_fail(SELM_ENOMEM, "out of memory");
  int rc = prepare_points(base, pts);
  if (!rc && base->sweep.directory) rc = check_directory(base, base->sweep.directory);
  for (int i = 0; i < n; i++) selm_scene_free(&pts[i]);
  free(pts);
  return rc;
}

int selm_sweep_run(const selm_scene *base, const selm_sweep_options *opt,
                   selm_sweep_stats *stats) {
  if (!base->sweep.parameter)
    return selm_fail(SELM_EINVAL, "%s: the scene has no sweep section", base->file);
  const int n = base->sweep.nvalues;
  char dir[PATH_CAP];
  if (opt->directory)
    snprintf(dir, sizeof dir, "%s", opt->directory);
  else if (base->sweep.directory)
    snprintf(dir, sizeof dir, "%s", base->sweep.directory);
  else
    default_directory(base->file, dir, sizeof dir);
  selm_sweep_stats st = {.points = n};
  int stopped = 0; /* the point a signal interrupted */
  selm_scene *pts = calloc((size_t)n, sizeof *pts);
  char **outs = calloc((size_t)n, sizeof *outs);
  point_action *acts = calloc((size_t)n, sizeof *acts);
  int rc = pts && outs && acts ? SELM_OK : selm_fail(SELM_ENOMEM, "out of memory");
  for (int i = 0; i < n && !rc; i++) {
    if (!(outs[i] = malloc(PATH_CAP)))
      rc = selm_fail(SELM_ENOMEM, "out of memory");
    else
      snprintf(outs[i], PATH_CAP, "%s/point_%03d.h5", dir, i);
  }
  if (!rc) rc = prepare_points(base, pts);
  if (!rc) rc = make_directory(base, dir);
  for (int i = 0; i < n && !rc; i++)
    rc = classify(&pts[i], outs[i], opt->force, &acts[i]);
  for (int i = 0; i < n && !rc; i++) {
    char value[32];
    selm_scene_format_number(base->sweep.values[i], value, sizeof value);
    if (!opt->quiet)
      fprintf(stderr, "selm sweep: point %d/%d, %s = %s: %s\n", i + 1, n,
              base->sweep.parameter, value, action_name[acts[i]]);
    if (acts[i] == POINT_KEEP || acts[i] == POINT_KEEP_FAILED) {
      /* the closing line's counts add up to the points: a kept failed point is failed */
      acts[i] == POINT_KEEP ? st.kept++ : st.failed++;
      continue;
    }
    selm_run_stats run;
    memset(&run, 0, sizeof run);
    rc = run_point(opt, &pts[i], outs[i], acts[i], &run);
    if (rc == SELM_EINTR) stopped = i;
    char warning[512]; /* shown also with -q, as by selm run */
    if (selm_run_bond_warning(run.bond_near_fraction, run.bond_reach, warning,
                              sizeof warning))
      fprintf(stderr, "selm sweep: point %d/%d (%s): warning: %s\n", i + 1, n, outs[i],
              warning);
    if (rc == SELM_ENUMERIC) { /* the point's output says why; the sweep goes on */
      fprintf(stderr, "selm sweep: point %d/%d: %s\n", i + 1, n, selm_last_error());
      st.failed++;
      rc = SELM_OK;
    } else if (!rc) {
      acts[i] == POINT_RESUME ? st.resumed++ : st.ran++;
    }
  }
  /* The summary covers what is done, also after an interruption. */
  if (!rc || rc == SELM_EINTR) {
    const int rc_sum = write_summary(base, dir, (const char *const *)outs);
    if (rc_sum)
      rc = rc_sum;
    else if (rc) /* the sweep, not selm run --resume, continues the point */
      selm_fail(rc,
                "interrupted in point %d/%d (%s, checkpointed); run selm sweep %s -o %s "
                "again to continue it and the points after it",
                stopped + 1, n, outs[stopped], base->file, dir);
  }
  if ((!rc || rc == SELM_EINTR) && !opt->quiet) {
    /* the counts add up to the points: after an interruption, the rest are waiting */
    char rest[64] = "";
    if (rc)
      snprintf(rest, sizeof rest, ", 1 interrupted, %d not reached", n - stopped - 1);
    fprintf(stderr,
            "selm sweep: %d points (%d kept, %d resumed, %d run, %d failed%s); "
            "summary in %s/summary.h5 and %s/summary.csv\n",
            n, st.kept, st.resumed, st.ran, st.failed, rest, dir, dir);
  }
  /* the sweep went on past its failed points, but did not succeed */
  if (!rc && st.failed)
    rc = selm_fail(SELM_ENUMERIC,
                   "%d of %d sweep points failed (their outputs say why: /status); the "
                   "summary has NaN for them",
                   st.failed, n);
  for (int i = 0; i < n; i++) {
    if (pts) selm_scene_free(&pts[i]);
    if (outs) free(outs[i]);
  }
  free(pts);
  free(outs);
  free(acts);
  if (stats) *stats = st;
  return rc;
}
