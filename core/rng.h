/* Counter-based normal variates (DESIGN.md §5).
 *
 * A variate is a pure function of (seed, stream, step, index, draw): Philox4x32-10
 * (Random123) maps the counter to 128 random bits, four 32-bit words, and a 256-layer
 * ziggurat turns each word into a normal (rng.c has the bit layout; its rare rejected
 * draws take further counters of the same index). So a run is reproducible bit for bit
 * whatever the order of drawing, the thread count or a restart, and a coarse step can
 * sum the variates of the fine steps it covers. Streams separate uses (noise, remap
 * restoration, initial sample, ...). */
#ifndef SELM_RNG_H
#define SELM_RNG_H

#include <stddef.h>
#include <stdint.h>

/* The generator's revision: it changes whenever the numbers drawn for a counter do
 * (1: Box-Muller, 2: the ziggurat), so a checkpoint of another revision is refused
 * rather than resumed onto another path. */
enum { SELM_RNG_GENERATOR = 2 };

enum {
  SELM_STREAM_NOISE = 1,   /* per-step noise (the Brownian path) */
  SELM_STREAM_EXP = 2,     /* exp scheme: part of the OU integral beyond the path */
  SELM_STREAM_REMAP = 3,   /* variance restoration at remaps */
  SELM_STREAM_INITIAL = 4, /* equilibrium initial sample */
  SELM_STREAM_BUILD = 5,   /* structure construction (placements, bond lengths) */
  SELM_STREAM_RFD = 6,     /* random finite differences of the thermal drift */
  SELM_STREAM_BRIDGE = 7,  /* the bridge that shares a substep's increment among parts */
  SELM_STREAM_TEST = 255
};

/* The counter of part `part` of step `step`, for draws made once per part (a step
 * split at the remaps inside it: exp's extra normals; the bridge's, per substep;
 * models/thermal.h): part 0 keeps the step's own counter, so a step that is not split
 * draws what it always drew; the others lie above every step count (2^56 steps). */
static inline uint64_t selm_rng_part_key(uint64_t step, int part) {
  return step + ((uint64_t)part << 56);
}

/* out[0..n), n <= 8: standard normals for (seed, stream, step, index). */
void selm_rng_normals(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                      int n, double *out);

/* out[4k..4k+4), k < count: the first 4 normals of index index0 + k, bit-identical to
 * selm_rng_normals(seed, stream, step, index0 + k, 4, ...) but vectorized across the
 * indices (DESIGN.md §5: the generator, not the FFTs, bounds a fluctuating step). */
void selm_rng_normals4(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index0,
                       size_t count, double *out);

/* The Philox path selm_rng_normals4 takes: "avx512" (16 counters per instruction,
 * where the processor has AVX-512F) or "portable". The environment variable
 * SELM_RNG_AVX512=0 forces "portable"; the numbers are the same either way. */
const char *selm_rng_block_path(void);

/* out[0..n), n even and <= 8: uniforms in (0, 1) for (seed, stream, step, index). */
void selm_rng_uniforms(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                       int n, double *out);

#endif
