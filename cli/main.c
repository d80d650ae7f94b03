/* selm: the command line (its usage text below is the reference; README.md too).
 *
 *   selm run SCENE [-o OUT.h5] [--force] [-q] [--resume CHECKPOINT]
 *   selm check SCENE      validate and build a scene, run nothing
 *   selm sweep SCENE [-o DIR] [--force] [-q]   run every point of the scene's sweep
 *   selm rheology OUT.h5 [--transient T]        fit the rheology of an output
 *   selm demo [-o OUT.h5] [--force] [-q]   run the built-in demo scene
 *   selm --version | selm help | selm run --help
 *
 * Exit codes: 0 success, 1 runtime error, 2 invalid scene or usage, 3 numerical
 * failure (the output then ends with the last good state), 130 interrupted by a
 * signal (the state went to a checkpoint). */
#include <math.h>
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "demo_scene.h"
#include "error.h"
#include "output_fit.h"
#include "run.h"
#include "scene.h"
#include "sim.h"
#include "selm_version.h"
#include "sweep.h"
#include "topology.h"

enum { EXIT_RUNTIME = 1, EXIT_USAGE = 2, EXIT_NUMERIC = 3, EXIT_INTERRUPTED = 130 };

/* SIGINT and SIGTERM ask the run to stop cleanly after the current step. */
static volatile sig_atomic_t stop_requested = 0;

static void on_signal(int sig) {
  stop_requested = sig;
}

static void install_signal_handlers(void) {
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

static const char usage_text[] =
    "usage: selm <command> [options]\n"
    "\n"
    "commands:\n"
    "  run SCENE.yaml [-o OUT.h5] [--force] [-q] [--resume CHECKPOINT]\n"
    "                 integrate the scene; writes OUT.h5 (default: the scene's\n"
    "                 output.file, else SCENE.h5 in the current directory)\n"
    "  check SCENE.yaml\n"
    "                 parse and validate the scene (and its sweep points), run nothing\n"
    "  sweep SCENE.yaml [-o DIR] [--force] [-q]\n"
    "                 run the scene at every value of its sweep section, each point\n"
    "                 to DIR/point_<i>.h5 (default DIR: sweep.directory, else\n"
    "                 SCENE_sweep), then DIR/summary.h5 and DIR/summary.csv; run again,\n"
    "                 it completes only the points not yet done (--force: all)\n"
    "  rheology OUT.h5 [--transient T]\n"
    "                 fit an output: steady eta_p, Psi_1, M; oscillatory G', G''\n"
    "                 (transient: averaging starts at time T; default detected)\n"
    "  demo [-o OUT.h5] [--force] [-q]\n"
    "                 run the built-in demo scene (scenes/demo.yaml) to demo.h5\n"
    "  help           this text\n"
    "\n"
    "options:\n"
    "  -o, --output FILE  output file (sweep: the directory)\n"
    "  --force            overwrite an existing output file\n"
    "  --resume FILE      continue from a checkpoint (scene key checkpoint)\n"
    "  -q, --quiet        no progress line and no statistics\n"
    "  --version          print the version\n"
    "\n"
    "exit codes: 0 ok, 1 runtime error, 2 invalid scene or usage, 3 numerical failure,\n"
    "            130 interrupted by SIGINT or SIGTERM (a checkpoint was written)\n";

static int usage(FILE *to, int code) {
  fputs(usage_text, to);
  return code;
}

static int exit_code(int rc) {
  switch (rc) {
  case SELM_OK:
    return 0;
  case SELM_EINVAL:
    return EXIT_USAGE;
  case SELM_ENUMERIC:
    return EXIT_NUMERIC;
  case SELM_EINTR:
    return EXIT_INTERRUPTED;
  default:
    return EXIT_RUNTIME;
  }
}

static void print_stats(const selm_run_stats *s) {
  const long n = s->steps - s->step0; /* steps taken by this process */
  const double per = n > 0 ? 1.0 / (double)n : 0.0;
  /* the variates (like steps and remaps) count the whole run, also after --resume */
  const double per_run = s->steps > 0 ? 1.0 / (double)s->steps : 0.0;
  fprintf(stderr,
          "selm: run statistics\n"
          "  method               %s\n"
          "  steps                %ld (attempts %ld, error test failures %ld)\n",
          s->method, s->steps, s->integrator.attempts, s->integrator.error_fails);
  if (s->mobility_solves > 0) /* the overdamped regime: no fluid state */
    fprintf(stderr, "  mobility solves      %ld (%.2f per step)\n", s->mobility_solves,
            s->mobility_solves * per);
  else
    fprintf(stderr,
            "  RHS evaluations      explicit %ld, implicit %ld (%.2f + %.2f per step)\n"
            "  nonlinear iterations %ld, linear solves %ld\n",
            s->rhs_explicit, s->rhs_implicit, s->rhs_explicit * per,
            s->rhs_implicit * per, s->integrator.nonlin_iters, s->linear_solves);
  fprintf(stderr,
          "  remaps               %ld (largest energy fraction removed %.3g)\n"
          "  FFTs                 %ld in steps (%.2f per step), %ld for output\n"
          "  normal variates      %ld (%.1f per step)\n"
          "  last step size       %.6g\n"
          "  wall time            %.3f s (%.1f steps/s)\n",
          s->remaps, s->removed_energy_max, s->ffts_step, s->ffts_step * per,
          s->ffts_output, s->variates, s->variates * per_run, s->integrator.last_step,
          s->wall_seconds, s->wall_seconds > 0 ? n / s->wall_seconds : 0.0);
  if (s->bond_reach > 0) /* harmonic or Gaussian-well bonds */
    fprintf(stderr,
            "  bond reach           %.3g of half the box at most, %.3g%% of samples "
            "beyond 0.9\n",
            s->bond_reach, 100 * s->bond_near_fraction);
}

typedef struct {
  const char *scene;
  const char *output;
  const char *resume;
  double transient; /* rheology: < 0 detect */
  bool force, quiet, help;
} cli_args;

/* want_scene: one positional argument, what it is for messages. */
static int parse_args(int argc, char **argv, bool want_scene, const char *what,
                      cli_args *a) {
  memset(a, 0, sizeof *a);
  a->transient = -1;
  for (int i = 0; i < argc; i++) {
    const char *s = argv[i];
    if (!strcmp(s, "--transient")) {
      char *end = NULL;
      if (++i < argc) a->transient = strtod(argv[i], &end);
      if (i >= argc || end == argv[i] || *end ||
          !(a->transient >= 0 && isfinite(a->transient))) {
        fprintf(stderr, "selm: --transient needs a finite time >= 0\n");
        return EXIT_USAGE;
      }
      continue;
    }
    if (!strcmp(s, "-o") || !strcmp(s, "--output")) {
      if (++i >= argc) {
        fprintf(stderr, "selm: %s needs a file name\n", s);
        return EXIT_USAGE;
      }
      a->output = argv[i];
    } else if (!strcmp(s, "--resume")) {
      if (++i >= argc) {
        fprintf(stderr, "selm: --resume needs a checkpoint file\n");
        return EXIT_USAGE;
      }
      a->resume = argv[i];
    } else if (!strcmp(s, "--force")) {
      a->force = true;
    } else if (!strcmp(s, "-q") || !strcmp(s, "--quiet")) {
      a->quiet = true;
    } else if (!strcmp(s, "-h") || !strcmp(s, "--help")) {
      a->help = true;
    } else if (s[0] == '-' && s[1]) {
      fprintf(stderr, "selm: unknown option %s\n", s);
      return EXIT_USAGE;
    } else if (want_scene && !a->scene) {
      a->scene = s;
    } else {
      fprintf(stderr, "selm: unexpected argument %s\n", s);
      return EXIT_USAGE;
    }
  }
  if (want_scene && !a->scene && !a->help) {
    fprintf(stderr, "selm: missing the %s\n", what);
    return EXIT_USAGE;
  }
  return 0;
}

static int run_scene(const selm_scene *sc, const cli_args *a) {
  selm_run_options opt = {.output = a->output,
                          .force = a->force,
                          .progress = !a->quiet && isatty(fileno(stderr)),
                          .print_stats = !a->quiet,
                          .resume = a->resume,
                          .stop = &stop_requested};
  selm_run_stats stats;
  memset(&stats, 0, sizeof stats);
  const int rc = selm_run(sc, &opt, &stats);
  if (rc) fprintf(stderr, "selm: %s\n", selm_last_error());
  const char *out = a->output ? a->output : sc->output.file;
  if ((rc == SELM_OK || rc == SELM_ENUMERIC || rc == SELM_EINTR) && opt.print_stats) {
    print_stats(&stats);
    if (access(out, F_OK) == 0) fprintf(stderr, "selm: wrote %s\n", out);
  }
  /* shown also with -q: it says whether the stress can be trusted. After a numerical
   * failure the tally holds the rows that led up to it, where bonds that grew without
   * bound are the failure's symptom: the box warning's advice would mislead there. */
  char warning[512];
  if (rc == SELM_ENUMERIC && stats.bond_near_fraction > 0)
    fprintf(stderr,
            "selm: note: up to the failure the bonds reached %.3g half boxes (%.3g%% of "
            "the bond samples within 10%% of half the box or beyond); see the failure "
            "above before enlarging the box\n",
            stats.bond_reach, 100 * stats.bond_near_fraction);
  else if (selm_run_bond_warning(stats.bond_near_fraction, stats.bond_reach, warning,
                                 sizeof warning))
    fprintf(stderr, "selm: warning: %s\n", warning);
  return exit_code(rc);
}

/* The bond graph of each gel and structure file (whether it can hold a shear). */
static int print_networks(const selm_scene *sc, const selm_sim *sim) {
  for (int i = 0; i < sc->nstructures; i++) {
    const selm_struct_type type = sc->structures[i].type;
    if (!selm_topology_describes(type)) continue;
    selm_topology t;
    SELM_TRY(selm_topology_compute(&sim->structures, &sim->fluid.lat, i,
                                   sim->structures.x0, &t));
    char line[512];
    selm_topology_describe(&t, line, sizeof line);
    printf("  %s (%s): %s\n", sc->structures[i].key,
           type == SELM_STRUCT_GEL ? "gel" : "file", line);
  }
  return SELM_OK;
}

/* Build everything the scene names, as a run would, without integrating: this also
 * catches what only a built model can check (tables, stability, snapshots). */
static int check_scene(selm_scene *sc, const char *path) {
  sc->fft_planner = SELM_FFT_ESTIMATE; /* planning quality is irrelevant here */
  /* the files a run would write (an existing output is no error here) */
  int rc = selm_run_check_scene_files(sc);
  if (rc) {
    fprintf(stderr, "selm: %s\n", selm_last_error());
    return exit_code(rc);
  }
  selm_sim sim;
  rc = selm_sim_create(sc, 0.0, &sim);
  if (rc) {
    fprintf(stderr, "selm: %s\n", selm_last_error());
    return exit_code(rc);
  }
  if (sc->sweep.parameter) {
    const int rc_sweep = selm_sweep_check(sc);
    if (rc_sweep) {
      fprintf(stderr, "selm: %s\n", selm_last_error());
      selm_sim_free(&sim);
      return exit_code(rc_sweep);
    }
  }
  char unit[64]; /* "8000 1" reads as a typo */
  snprintf(unit, sizeof unit, strcmp(sc->units.time, "1") ? "%s" : "(reduced units)",
           sc->units.time);
  printf("%s: ok (%s, %d x %d x %d, duration %.6g %s)\n", path, selm_sim_method(&sim),
         sc->n[0], sc->n[1], sc->n[2], sc->duration, unit);
  rc = print_networks(sc, &sim);
  char stiff[512];
  if (!rc && selm_sim_stiffness_warning(&sim, stiff, sizeof stiff))
    fprintf(stderr, "selm: warning: %s\n", stiff);
  if (!rc && selm_run_bond_warning_now(&sim, stiff, sizeof stiff))
    fprintf(stderr, "selm: warning: at the start, %s\n", stiff);
  /* an earlier run's files: no error for check, but `selm run` would refuse them */
  if (!rc && !sc->sweep.parameter && selm_run_check_files(sc, NULL, false, NULL, false))
    fprintf(stderr, "selm: note: `selm run` would refuse this scene as it stands: %s\n",
            selm_last_error());
  selm_sim_free(&sim);
  if (rc) {
    fprintf(stderr, "selm: %s\n", selm_last_error());
    return exit_code(rc);
  }
  if (sc->sweep.parameter)
    printf("%s: its %d sweep points (%s) are ok too\n", path, sc->sweep.nvalues,
           sc->sweep.parameter);
  return 0;
}

static int sweep_scene(const selm_scene *sc, const cli_args *a) {
  selm_sweep_options opt = {.directory = a->output,
                            .force = a->force,
                            .quiet = a->quiet,
                            .progress = !a->quiet && isatty(fileno(stderr)),
                            .stop = &stop_requested};
  const int rc = selm_sweep_run(sc, &opt, NULL);
  if (rc) fprintf(stderr, "selm: %s\n", selm_last_error());
  return exit_code(rc);
}

static int rheology(const cli_args *a) {
  selm_rheo_output r;
  const int rc = selm_rheo_output_fit(a->scene, a->transient, &r);
  if (rc) {
    fprintf(stderr, "selm: %s\n", selm_last_error());
    return exit_code(rc);
  }
  printf("%s:\n", a->scene);
  selm_rheo_output_print(&r, stdout);
  char warning[512];
  if (selm_run_bond_warning(r.bond_near_fraction, r.bond_reach, warning, sizeof warning))
    fprintf(stderr, "selm: warning: %s: %s\n", a->scene, warning);
  return r.fit_rc ? EXIT_RUNTIME : 0;
}

int main(int argc, char **argv) {
  if (argc < 2) return usage(stderr, EXIT_USAGE);
  const char *cmd = argv[1];
  if (!strcmp(cmd, "--version") || !strcmp(cmd, "version")) {
    printf("selm %s (%s)\n", SELM_VERSION, SELM_GIT_DESCRIBE);
    return 0;
  }
  if (!strcmp(cmd, "help") || !strcmp(cmd, "--help") || !strcmp(cmd, "-h"))
    return usage(stdout, 0);
  const bool is_run = !strcmp(cmd, "run"), is_check = !strcmp(cmd, "check"),
             is_demo = !strcmp(cmd, "demo"), is_sweep = !strcmp(cmd, "sweep"),
             is_rheology = !strcmp(cmd, "rheology");
  if (!is_run && !is_check && !is_demo && !is_sweep && !is_rheology) {
    fprintf(stderr, "selm: unknown command '%s'\n", cmd);
    return usage(stderr, EXIT_USAGE);
  }
  /* From the start, so that a signal while the scene is read and the run built still
   * stops it with a checkpoint and exit code 130 (the loop checks the flag). */
  if (is_run || is_demo || is_sweep) install_signal_handlers();
  cli_args a;
  int code = parse_args(argc - 2, argv + 2, !is_demo,
                        is_rheology ? "output file (OUT.h5)" : "scene file", &a);
  if (code) return code;
  if (a.help) return usage(stdout, 0);
  if (a.transient >= 0 && !is_rheology) {
    fprintf(stderr, "selm: --transient is an option of selm rheology\n");
    return EXIT_USAGE;
  }
  if (is_rheology && (a.output || a.force || a.quiet || a.resume)) {
    fprintf(stderr, "selm: rheology takes only OUT.h5 and --transient\n");
    return EXIT_USAGE;
  }
  if (is_rheology) return rheology(&a);
  if (is_check && (a.output || a.force)) {
    fprintf(stderr, "selm: check takes only SCENE.yaml (-q is accepted and changes "
                    "nothing); it writes nothing\n");
    return EXIT_USAGE;
  }
  selm_scene sc;
  const int rc = is_demo ? selm_scene_parse("demo.yaml (built in)", selm_demo_scene,
                                            strlen(selm_demo_scene), &sc)
                         : selm_scene_load(a.scene, &sc);
  if (rc) {
    fprintf(stderr, "selm: %s\n", selm_last_error());
    return exit_code(rc);
  }
  if ((is_check || is_sweep) && a.resume) {
    fprintf(stderr, "selm: %s takes no --resume (a sweep resumes its points itself)\n",
            cmd);
    code = EXIT_USAGE;
  } else if (is_sweep) {
    code = sweep_scene(&sc, &a);
  } else if (is_check) {
    code = check_scene(&sc, a.scene);
  } else {
    if (is_demo && !a.output) a.output = "demo.h5";
    code = run_scene(&sc, &a);
  }
  selm_scene_free(&sc);
  return code;
}
