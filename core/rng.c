#include "rng.h"

#include <Random123/philox.h>
#include <math.h>

/* A uniform in (0, 1) from 64 bits: 53 bits plus half an ulp, never 0 or 1. */
static inline double uniform(uint32_t hi, uint32_t lo) {
  const uint64_t x = ((uint64_t)hi << 32 | lo) >> 11;
  return ((double)x + 0.5) * 0x1.0p-53;
}

void selm_rng_normals(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                      int n, double *out) {
  const philox4x32_key_t key = {{(uint32_t)seed, (uint32_t)(seed >> 32)}};
  for (int d = 0; 2 * d < n; d++) {
    const philox4x32_ctr_t ctr = {{(uint32_t)index,
                                   (uint32_t)((index >> 32) & 0xffffu) |
                                       (stream & 0xffu) << 16 |
                                       (uint32_t)(d & 0xff) << 24,
                                   (uint32_t)step, (uint32_t)(step >> 32)}};
    const philox4x32_ctr_t r = philox4x32(ctr, key);
    const double u1 = uniform(r.v[0], r.v[1]), u2 = uniform(r.v[2], r.v[3]);
    const double rad = sqrt(-2.0 * log(u1)), th = 2.0 * M_PI * u2;
    out[2 * d] = rad * cos(th);
    out[2 * d + 1] = rad * sin(th);
  }
}

void selm_rng_uniforms(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                       int n, double *out) {
  const philox4x32_key_t key = {{(uint32_t)seed, (uint32_t)(seed >> 32)}};
  for (int d = 0; 2 * d < n; d++) {
    /* draws 128 + d keep uniforms apart from the normals of the same counter */
    const philox4x32_ctr_t ctr = {{(uint32_t)index,
                                   (uint32_t)((index >> 32) & 0xffffu) |
                                       (stream & 0xffu) << 16 |
                                       (uint32_t)((128 + d) & 0xff) << 24,
                                   (uint32_t)step, (uint32_t)(step >> 32)}};
    const philox4x32_ctr_t r = philox4x32(ctr, key);
    out[2 * d] = uniform(r.v[0], r.v[1]);
    out[2 * d + 1] = uniform(r.v[2], r.v[3]);
  }
}
