/* FFTW plans and work arrays for fields on the lattice (DESIGN.md §3, §10).
 *
 * Plans are made once per run (selm_fft_init) and executed many times. Transforms
 * are unitary: spec = N^{-1/2} sum_q f(q) e^{-i k.q} and its inverse, so Parseval
 * holds without factors and the noise of DESIGN §5 has unit variance per mode.
 * The work arrays belong to the plan: fill fft->real (or pass a spectrum) and read
 * the result from the other array. Every component transform is counted, so run
 * statistics can show which scenes do FFTs per step. The components of a call
 * transform in parallel (OpenMP), each by its own plan, with the same bits for any
 * thread count. */
#ifndef SELM_FFT_H
#define SELM_FFT_H

#include <complex.h>
#include <fftw3.h>

#include "lattice.h"

/* re + i im, without the arithmetic of I: glibc's CMPLX needs GCC (clang has none). */
static inline double complex selm_cmplx(double re, double im) {
  double complex z;
  ((double *)&z)[0] = re; /* a complex is an array of its two parts (C17 6.2.5) */
  ((double *)&z)[1] = im;
  return z;
}

/* FFTW planner effort. SELM_FFT_WISDOM plans only from FFTW's wisdom, as the measure
 * planner would, and fails where the wisdom has no plan (no scene names it: it shows
 * whether imported wisdom holds a run's plans). */
typedef enum {
  SELM_FFT_ESTIMATE,
  SELM_FFT_MEASURE,
  SELM_FFT_PATIENT,
  SELM_FFT_WISDOM
} selm_fft_planner;

typedef struct {
  const selm_lattice *lat;
  double *real;          /* 3 components, [c][i1][i3][i2] */
  double complex *spec;  /* 3 components, [c][m1][m3][m2] */
  fftw_plan forward[3];  /* forward[c]: component c, real -> spec */
  fftw_plan backward[3]; /* backward[c]: component c, spec -> real */
  double norm;           /* N^{-1/2} */
  long count;            /* component transforms executed (either direction) */
} selm_fft;

int selm_fft_init(selm_fft *fft, const selm_lattice *lat, selm_fft_planner planner);

/* FFTW's wisdom: the plans this process has made, as text (malloc'ed, free() it;
 * NULL if FFTW cannot export it). The measure and patient planners time candidate
 * algorithms, so two runs of one scene may plan differently and round differently;
 * a run planned from the wisdom of another (selm_fft_wisdom_import, before
 * selm_fft_init) gets that run's plans, the same algorithms, the same bits. FFTW
 * keeps wisdom per process: importing replaces what it had. */
char *selm_fft_wisdom_export(void);
int selm_fft_wisdom_import(const char *text);
void selm_fft_free(selm_fft *fft);

/* fft->real[0 .. ncomp*nreal) -> fft->spec (unitary). */
void selm_fft_forward(selm_fft *fft, int ncomp);

/* spec (ncomp components, not modified; may be fft->spec) -> fft->real (unitary).
 * The half spectrum is read as that of a real field. */
void selm_fft_backward(selm_fft *fft, const double complex *spec, int ncomp);

/* The same transforms without the factor N^{-1/2}, for a caller that folds it into
 * a per-mode pass of its own (a pass over the spectrum fewer each): fft->real ->
 * fft->spec, and fft->spec -> fft->real, which destroys fft->spec. */
void selm_fft_forward_unscaled(selm_fft *fft, int ncomp);
void selm_fft_backward_unscaled(selm_fft *fft, int ncomp);

#endif
