/* The initial fluid state a scene asks for (docs/scene-format.md, "initial"). */
#ifndef SELM_INITIAL_H
#define SELM_INITIAL_H

#include <complex.h>

#include "fft.h"
#include "fluid.h"
#include "scene.h"

/* w = the scene's initial w' at t0: zero, a sum of Fourier modes, or the last field
 * snapshot of an earlier output; minus U(t0) (but its mean) if the fluid starts at rest;
 * then projected. Problems with the snapshot are reported against the scene. */
int selm_initial_fluid(const selm_scene *sc, selm_fluid *f, selm_fft *fft, double t0,
                       double complex *w);

#endif
