/* Counter-based normal variates (DESIGN.md §5).
 *
 * A variate is a pure function of (seed, stream, step, index, draw): Philox4x32-10
 * (Random123) maps the counter to 128 random bits, which give two 53-bit uniforms
 * and, by Box-Muller, two normals. So a run is reproducible bit for bit whatever
 * the order of drawing, the thread count or a restart, and a coarse step can sum the
 * variates of the fine steps it covers. Streams separate uses (noise, remap
 * restoration, initial sample, ...). */
#ifndef SELM_RNG_H
#define SELM_RNG_H

#include <stdint.h>

enum {
  SELM_STREAM_NOISE = 1,   /* per-step noise (the Brownian path) */
  SELM_STREAM_EXP = 2,     /* exp scheme: part of the OU integral beyond the path */
  SELM_STREAM_REMAP = 3,   /* variance restoration at remaps */
  SELM_STREAM_INITIAL = 4, /* equilibrium initial sample */
  SELM_STREAM_BUILD = 5,   /* structure construction (placements, bond lengths) */
  SELM_STREAM_RFD = 6,     /* random finite differences of the thermal drift */
  SELM_STREAM_TEST = 255
};

/* out[0..n), n even and <= 8: standard normals for (seed, stream, step, index). */
void selm_rng_normals(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                      int n, double *out);

/* out[0..n), n even and <= 8: uniforms in (0, 1) for (seed, stream, step, index). */
void selm_rng_uniforms(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                       int n, double *out);

#endif
