/* A one-line progress report on a terminal: step, simulated time, steps per second
 * and the estimated time left. Silent unless enabled (the CLI enables it when stderr
 * is a terminal and -q is not given). */
#ifndef SELM_PROGRESS_H
#define SELM_PROGRESS_H

#include <stdbool.h>

typedef struct {
  bool enabled;
  double t0, t_end;  /* simulated time span */
  double wall_start; /* seconds */
  double wall_last;  /* last print */
  long step0;        /* step count at the start */
  const char *time_unit;
} selm_progress;

/* Monotonic wall-clock seconds. */
double selm_wall_seconds(void);

void selm_progress_start(selm_progress *p, bool enabled, double t0, double t_end,
                         long step0, const char *time_unit);
void selm_progress_update(selm_progress *p, long step, double t);
/* Clear the line. */
void selm_progress_finish(selm_progress *p);

#endif
