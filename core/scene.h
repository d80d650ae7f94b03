/* Scenes: the YAML description of one run (docs/scene-format.md).
 *
 * selm_scene_load() parses and validates a scene completely before any work: every
 * key is known, every value has the right type and range, and combinations are
 * consistent. A failure is reported as "FILE:LINE: key.path: reason" through
 * selm_fail(SELM_EINVAL, ...). Checks that need a built model (e.g. the explicit
 * stability limit) are made by the builders with selm_scene_error(), which formats
 * the same way using the line recorded for the key. */
#ifndef SELM_SCENE_H
#define SELM_SCENE_H

#include <stdbool.h>
#include <stddef.h>

#include "fft.h"
#include "shear.h"
#include "units.h"

/* imex, cvode, erk integrate the fluctuating regime (fluid and structures);
 * em and trapezoidal the overdamped regime (structures only, DESIGN.md §6). */
typedef enum {
  SELM_METHOD_IMEX,
  SELM_METHOD_CVODE,
  SELM_METHOD_ERK,
  SELM_METHOD_EM,
  SELM_METHOD_TRAPEZOIDAL
} selm_method;
/* How ARKStep solves its implicit stages (method imex): the exact modal inverse once
 * (integrators/nls_linear.h), or SUNDIALS' Newton iteration with the modal
 * SUNLinearSolver, which computes the same stages with more passes over the state. */
typedef enum { SELM_STAGE_LINEAR, SELM_STAGE_NEWTON } selm_stage_solver;
typedef enum { SELM_INIT_ZERO, SELM_INIT_MODES, SELM_INIT_SNAPSHOT } selm_init_kind;
/* The stochastic splitting schemes of DESIGN.md §5. */
typedef enum { SELM_NOISE_FDT, SELM_NOISE_EM, SELM_NOISE_EXP } selm_noise_scheme;

typedef struct {
  int m[3];            /* signed wave indices */
  double amplitude[3]; /* velocity amplitude vector */
  double phase;        /* radians: w' += amplitude cos(k.q + phase), then projected */
} selm_scene_mode;

/* Structures a scene places in the fluid (docs/scene-format.md, "structures"). */
typedef enum {
  SELM_STRUCT_PARTICLES, /* free particles (tracers), optionally with a constant force */
  SELM_STRUCT_DIMERS,
  SELM_STRUCT_VESICLE,
  SELM_STRUCT_GEL,
  SELM_STRUCT_FILE
} selm_struct_type;

typedef struct {
  int fene; /* 1: FENE (K, r0); 0: harmonic (K, rest) */
  double K, rest, r0;
} selm_scene_bond;

typedef struct {
  selm_struct_type type;
  char key[32];            /* "structures[i]", for messages */
  unsigned long long seed; /* for random placements (default 1) */
  /* particles */
  double *positions;
  int npositions;
  double force[3];
  /* dimers */
  int count;
  selm_scene_bond bond;
  double length; /* < 0: drawn from the equilibrium bond distribution */
  /* vesicle */
  double center[3];
  bool has_center;
  double diameter;
  int level;
  double K_stretch, K_bend;
  /* gel */
  int chains, points, links_per_site;
  double chain_K, chain_rest, chain_bend, link_K, link_rest, link_sigma, link_break,
      angle_K, angle_theta0; /* theta0 in radians */
  bool closure;              /* link free sites near each other after the tree */
  double closure_tolerance;  /* |r - link.rest| at most this many link.sigma */
  /* file */
  char *path;
} selm_scene_structure;

/* A key's dotted path ("structures[0].bond.K"), as long as a message may show. */
enum { SELM_KEY_PATH = 160 };

typedef struct {
  char path[SELM_KEY_PATH];
  int line;
} selm_scene_keyline;

typedef struct {
  char *file; /* the scene's path, for messages */
  char *text; /* the scene text, stored in every output */
  char *name;

  selm_units units;
  bool overdamped; /* regime: overdamped (the fluid eliminated, DESIGN §6) */
  int n[3];
  double dx;
  double viscosity, density, temperature;

  selm_shear shear;
  bool start_at_rest; /* fluid at rest at t = 0 (w' = -(U - <U>)) */

  struct {
    selm_method method;
    char *table; /* ARKODE table name (imex: pair prefix; erk: ERK table) */
    double step; /* > 0: fixed step; 0: adaptive */
    double rtol, atol;
    int max_order; /* cvode */
    bool stability_check;
    selm_stage_solver stage_solver; /* imex */
  } integrator;

  double duration; /* simulated time */
  long steps;      /* fixed-step runs may give steps instead; duration = steps*step */

  struct {
    char *file;
    bool file_given;       /* named by the scene (else the default) */
    double every;          /* time-series cadence */
    double snapshot_every; /* field snapshots; 0: only the final state */
  } output;

  struct {
    selm_init_kind kind;
    selm_scene_mode *modes;
    int nmodes;
    char *file;   /* snapshot source */
    bool thermal; /* add an equilibrium sample at the scene's temperature */
  } initial;

  struct {
    selm_noise_scheme scheme;
    unsigned long long seed;
    double base_step; /* the Brownian path's finest step (same-path refinement) */
    int substeps;     /* integrator.step / base_step */
  } noise;

  struct {
    double every; /* 0: none */
    char *file;
  } checkpoint;

  selm_scene_structure *structures;
  int nstructures;
  int kernel_width; /* the Peskin kernel's width a = kernel_width dx */

  selm_fft_planner fft_planner;

  /* sweep: one scalar of the scene varied over a list of values (selm sweep;
   * docs/scene-format.md). selm run ignores it and runs the scene as written. */
  struct {
    char *parameter; /* dotted path of the swept scalar; NULL: not a sweep */
    double *values;
    int nvalues;
    size_t span[2];    /* the scalar's bytes [start, end) in text */
    size_t section[2]; /* the sweep section's bytes (key to end of value) */
    char *directory;   /* NULL: <scene stem>_sweep in the current directory */
    double transient;  /* for the summary's fits; < 0: detected */
  } sweep;

  /* Set on a sweep point (selm_scene_sweep_point) only, so that its output says which
   * point it is: the base scene's parameter (NULL otherwise), the index, the value. */
  struct {
    char *parameter;
    int index;
    double value;
  } sweep_point;

  selm_scene_keyline *lines;
  int nlines;
} selm_scene;

/* Parse and validate the scene file at path. */
int selm_scene_load(const char *path, selm_scene *scene);

/* The same for scene text held in memory; label names it in messages. */
int selm_scene_parse(const char *label, const char *text, size_t len, selm_scene *scene);

void selm_scene_free(selm_scene *scene);

/* Point i of a sweep: the scene text with the swept scalar replaced by value i and
 * the sweep section blanked (spaces, its newlines kept, so lines keep their numbers
 * and the point is a plain scene), parsed and validated like any scene (a failure
 * names the point and the value). */
int selm_scene_sweep_point(const selm_scene *base, int i, selm_scene *point);

/* x as text that reads back as x: an integer below 1e15 without exponent (so that
 * integer keys take it), else the shortest %g form. */
void selm_scene_format_number(double x, char *buf, size_t cap);

/* The line of key (dotted path), or of its nearest recorded parent; 0 if none. */
int selm_scene_line(const selm_scene *scene, const char *key);

/* Report a problem with key as "FILE:LINE: key: reason"; returns SELM_EINVAL. */
int selm_scene_error(const selm_scene *scene, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
