#include "fft.h"

#include <math.h>
#include <string.h>

#include "error.h"

static unsigned planner_flags(selm_fft_planner p) {
  switch (p) {
  case SELM_FFT_ESTIMATE:
    return FFTW_ESTIMATE;
  case SELM_FFT_MEASURE:
    return FFTW_MEASURE;
  case SELM_FFT_PATIENT:
    return FFTW_PATIENT;
  case SELM_FFT_WISDOM:
    return FFTW_MEASURE | FFTW_WISDOM_ONLY;
  }
  return FFTW_ESTIMATE;
}

int selm_fft_init(selm_fft *fft, const selm_lattice *lat, selm_fft_planner planner) {
  memset(fft, 0, sizeof *fft);
  fft->lat = lat;
  fft->real = fftw_alloc_real(3 * lat->nreal);
  fft->spec = (double complex *)fftw_alloc_complex(3 * lat->nspec);
  if (!fft->real || !fft->spec) {
    selm_fft_free(fft);
    return selm_fail(SELM_ENOMEM, "fft: out of memory for %zu-point work arrays",
                     lat->nreal);
  }
  /* Real layout [i1][i3][i2]: the transform dimensions are (N1, N3, N2), so FFTW
   * halves the last one, y. One plan per component (not one of howmany 3): the
   * components then transform in parallel, each always by its own serial plan, so the
   * bits do not depend on the thread count (and one thread is as fast: 4.74 ms for
   * the three at N = 64 either way). With N1 N2 N3 odd, component 1's arrays are only
   * 8-byte aligned and FFTW may plan it differently from 0 and 2 (as fast at 33^3). */
  const int dims[3] = {lat->n[0], lat->n[2], lat->n[1]};
  const unsigned flags = planner_flags(planner);
  for (int c = 0; c < 3; c++) {
    double *re = fft->real + (size_t)c * lat->nreal;
    fftw_complex *sp = (fftw_complex *)(fft->spec + (size_t)c * lat->nspec);
    fft->forward[c] = fftw_plan_dft_r2c(3, dims, re, sp, flags);
    fft->backward[c] = fftw_plan_dft_c2r(3, dims, sp, re, flags);
    if (!fft->forward[c] || !fft->backward[c]) {
      selm_fft_free(fft);
      return selm_fail(SELM_ESOLVER,
                       "fft: FFTW could not plan the transforms of component %d", c);
    }
  }
  fft->norm = 1.0 / sqrt((double)lat->nreal);
  return SELM_OK;
}

char *selm_fft_wisdom_export(void) {
  return fftw_export_wisdom_to_string();
}

int selm_fft_wisdom_import(const char *text) {
  return fftw_import_wisdom_from_string(text)
             ? SELM_OK
             : selm_fail(SELM_EINVAL, "fft: FFTW could not read the stored wisdom");
}

void selm_fft_free(selm_fft *fft) {
  for (int c = 0; c < 3; c++) {
    if (fft->forward[c]) fftw_destroy_plan(fft->forward[c]);
    if (fft->backward[c]) fftw_destroy_plan(fft->backward[c]);
    fft->forward[c] = fft->backward[c] = NULL;
  }
  fftw_free(fft->real);
  fftw_free(fft->spec);
  fft->real = NULL;
  fft->spec = NULL;
}

/* The first ncomp plans of one direction, a component per thread (FFTW's execute is
 * thread-safe; on small grids waking the threads would cost more than it saves). Two
 * threads share three components 2:1, so they gain at most 1.5x. */
static void execute(selm_fft *fft, fftw_plan *plans, int ncomp) {
  enum { PARALLEL_POINTS = 32 * 32 * 32 };
#pragma omp parallel for schedule(static, 1) if (ncomp > 1 &&                            \
                                                 fft->lat->nreal >= PARALLEL_POINTS)
  for (int c = 0; c < ncomp; c++) fftw_execute(plans[c]);
  fft->count += ncomp;
}

void selm_fft_forward_unscaled(selm_fft *fft, int ncomp) {
  execute(fft, fft->forward, ncomp);
}

void selm_fft_backward_unscaled(selm_fft *fft, int ncomp) {
  execute(fft, fft->backward, ncomp);
}

void selm_fft_forward(selm_fft *fft, int ncomp) {
  selm_fft_forward_unscaled(fft, ncomp);
  const size_t n = (size_t)ncomp * fft->lat->nspec;
  for (size_t i = 0; i < n; i++) fft->spec[i] *= fft->norm;
}

void selm_fft_backward(selm_fft *fft, const double complex *spec, int ncomp) {
  /* c2r destroys its input, so it always runs on the plan's own array; scaling
   * on the way in costs the copy we need anyway. */
  const size_t n = (size_t)ncomp * fft->lat->nspec;
  for (size_t i = 0; i < n; i++) fft->spec[i] = fft->norm * spec[i];
  selm_fft_backward_unscaled(fft, ncomp);
}
