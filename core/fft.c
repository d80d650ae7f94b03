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
   * halves the last one, y. */
  const int dims[3] = {lat->n[0], lat->n[2], lat->n[1]};
  const unsigned flags = planner_flags(planner);
  for (int c = 1; c <= 3; c++) {
    fft->forward[c - 1] = fftw_plan_many_dft_r2c(
        3, dims, c, fft->real, NULL, 1, (int)lat->nreal, (fftw_complex *)fft->spec, NULL,
        1, (int)lat->nspec, flags);
    fft->backward[c - 1] = fftw_plan_many_dft_c2r(3, dims, c, (fftw_complex *)fft->spec,
                                                  NULL, 1, (int)lat->nspec, fft->real,
                                                  NULL, 1, (int)lat->nreal, flags);
    if (!fft->forward[c - 1] || !fft->backward[c - 1]) {
      selm_fft_free(fft);
      return selm_fail(SELM_ESOLVER, "fft: FFTW could not plan a %d-component transform",
                       c);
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

void selm_fft_forward_unscaled(selm_fft *fft, int ncomp) {
  fftw_execute(fft->forward[ncomp - 1]);
  fft->count += ncomp;
}

void selm_fft_backward_unscaled(selm_fft *fft, int ncomp) {
  fftw_execute(fft->backward[ncomp - 1]);
  fft->count += ncomp;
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
