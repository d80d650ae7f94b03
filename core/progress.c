#include "progress.h"

#include <stdio.h>
#include <time.h>

double selm_wall_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void selm_progress_start(selm_progress *p, bool enabled, double t0, double t_end,
                         long step0, const char *time_unit) {
  p->step0 = step0;
  p->enabled = enabled;
  p->t0 = t0;
  p->t_end = t_end;
  p->wall_start = p->wall_last = selm_wall_seconds();
  p->time_unit = time_unit;
}

void selm_progress_update(selm_progress *p, long step, double t) {
  if (!p->enabled) return;
  const double now = selm_wall_seconds();
  if (now - p->wall_last < 0.25) return;
  p->wall_last = now;
  const double el = now - p->wall_start;
  const double frac = (t - p->t0) / (p->t_end - p->t0);
  const double eta = frac > 0 ? el * (1 - frac) / frac : 0;
  fprintf(stderr,
          "\r  step %ld  t = %.4g / %.4g %s  %.0f steps/s  ETA %d:%02d:%02d \033[K", step,
          t, p->t_end, p->time_unit, el > 0 ? (step - p->step0) / el : 0.0,
          (int)(eta / 3600), (int)(eta / 60) % 60, (int)eta % 60);
  fflush(stderr);
}

void selm_progress_finish(selm_progress *p) {
  if (p->enabled) fprintf(stderr, "\r\033[K");
}
