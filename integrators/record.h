/* What a run writes to its HDF5 output (docs/output-format.md): metadata at the
 * start, a time-series row at the output cadence, field snapshots, and the run
 * statistics and status at the end. FFTs done here are counted as output FFTs. */
#ifndef SELM_RECORD_H
#define SELM_RECORD_H

#include <complex.h>

#include "fluid.h"
#include "h5io.h"
#include "run.h"
#include "scene.h"

typedef struct {
  selm_h5 h5;
  selm_h5_series series;    /* /timeseries */
  selm_h5_series snap_meta; /* /fields: t, strain, ... per snapshot */
  selm_h5_frames velocity;  /* /fields/velocity */
  double *xyz;              /* one snapshot in output layout */
  char time_unit[16];
  long ffts; /* FFTs spent on output */
} selm_record;

int selm_record_open(selm_record *r, const char *path, bool force, const selm_scene *sc,
                     const selm_fluid *f, const char *method);
int selm_record_row(selm_record *r, const selm_fluid *f, selm_fft *fft, long step,
                    double t, const double complex *w);
int selm_record_snapshot(selm_record *r, const selm_fluid *f, selm_fft *fft, long step,
                         double t, const double complex *w);
/* Write statistics and status ("completed" or the failure), close; keep the file
 * unless keep is false (then it is deleted). */
int selm_record_close(selm_record *r, const selm_run_stats *st, const char *status,
                      bool keep);

#endif
