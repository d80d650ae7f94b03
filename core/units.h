/* Unit systems (DESIGN.md §9). A scene's numbers are in one of these systems; the
 * output records which, so a notebook can label its axes. */
#ifndef SELM_UNITS_H
#define SELM_UNITS_H

#include <stddef.h>

typedef enum { SELM_UNITS_PAPER, SELM_UNITS_SI, SELM_UNITS_REDUCED } selm_units_kind;

typedef struct {
  selm_units_kind kind;
  const char *name;
  const char *length, *time, *mass, *temperature;
  double kB; /* Boltzmann's constant in these units */
} selm_units;

/* Look up a system by name ("paper", "si", "reduced"); returns 0 on success. */
int selm_units_lookup(const char *name, selm_units *units);

/* The text of the unit mass^m length^l time^t in u, e.g. (1, -1, -2) "amu nm^-1
 * ns^-2" (a stress), (0, 0, 0) "1". Written into buf, which is returned. */
const char *selm_units_text(const selm_units *u, int m, int l, int t, char *buf,
                            size_t cap);

#endif
