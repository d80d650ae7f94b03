#include "rng.h"

#include "philox16.h"

#include <Random123/philox.h>
#include <math.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

/* Counter layout (128 bits): word 0 the index's low 32 bits; word 1 its next 16 bits,
 * the stream (8 bits) and the draw (8 bits); words 2-3 the step. Draws 0-1 carry the
 * normals, 16-127 the ziggurat's extra attempts, 128-131 the uniforms. */
enum { DRAW_RETRY = 16, DRAW_UNIFORM = 128, RETRIES = (DRAW_UNIFORM - DRAW_RETRY) / 8 };

static inline philox4x32_ctr_t counter(uint32_t stream, uint64_t step, uint64_t index,
                                       unsigned draw) {
  const philox4x32_ctr_t c = {{(uint32_t)index,
                               (uint32_t)((index >> 32) & 0xffffu) |
                                   (stream & 0xffu) << 16 |
                                   (uint32_t)(draw & 0xffu) << 24,
                               (uint32_t)step, (uint32_t)(step >> 32)}};
  return c;
}

static inline philox4x32_key_t key_of(uint64_t seed) {
  const philox4x32_key_t k = {{(uint32_t)seed, (uint32_t)(seed >> 32)}};
  return k;
}

/* A uniform in (0, 1) from 64 bits: 53 bits plus half an ulp, never 0 or 1. */
static inline double uniform(uint32_t hi, uint32_t lo) {
  const uint64_t x = ((uint64_t)hi << 32 | lo) >> 11;
  return ((double)x + 0.5) * 0x1.0p-53;
}

/* ---- The ziggurat (Marsaglia & Tsang, J. Stat. Softw. 5(8), 2000), 256 layers.
 * One 32-bit word gives one normal: bits 0-7 the layer, bit 8 the sign, bits 9-31 a
 * 23-bit magnitude. Layer, sign and magnitude use disjoint bits (the original reuses
 * the layer bits in the magnitude, a known correlation). The fast path, about 98.5% of
 * draws, is one table comparison and one multiplication, exact in IEEE arithmetic, so
 * vector and scalar code give the same bits. Resolution: 2^-23 of the layer's width. */
#define ZIG_R 3.6541528853610088 /* start of the tail */
#define ZIG_V 0.00492867323399   /* area of each layer */
#define ZIG_M 8388608.0          /* 2^23 */

typedef struct {
  uint32_t k[256]; /* a magnitude below k[i] lies under the curve */
  double w[256];   /* x = magnitude * w[i] */
  double f[256];   /* f[i] = exp(-x_i^2 / 2) at the layer's outer edge */
  double sw[512];  /* sw[b & 511] = w[i] with the sign of bit 8: no separate sign step */
  bool philox16;   /* blocks use the AVX-512 Philox kernel (philox16.h) */
} zig_tables;

static zig_tables zig;
static pthread_once_t zig_once = PTHREAD_ONCE_INIT;

static void zig_init(void) {
  double dn = ZIG_R, tn = dn;
  const double q = ZIG_V / exp(-0.5 * dn * dn);
  zig.k[0] = (uint32_t)(dn / q * ZIG_M);
  zig.k[1] = 0;
  zig.w[0] = q / ZIG_M;
  zig.w[255] = dn / ZIG_M;
  zig.f[0] = 1.0;
  zig.f[255] = exp(-0.5 * dn * dn);
  for (int i = 254; i >= 1; i--) {
    dn = sqrt(-2.0 * log(ZIG_V / dn + exp(-0.5 * dn * dn)));
    zig.k[i + 1] = (uint32_t)(dn / tn * ZIG_M);
    tn = dn;
    zig.f[i] = exp(-0.5 * dn * dn);
    zig.w[i] = dn / ZIG_M;
  }
  for (int i = 0; i < 256; i++) {
    zig.sw[i] = zig.w[i];
    zig.sw[256 + i] = -zig.w[i];
  }
  /* SELM_RNG_AVX512=0 takes the portable block path (tests compare the two) */
  const char *simd = getenv("SELM_RNG_AVX512");
  zig.philox16 = selm_philox16_available() && !(simd && simd[0] == '0');
}

static inline const zig_tables *zig_get(void) {
  pthread_once(&zig_once, zig_init);
  return &zig;
}

/* x with the sign of bit 8 of b, without a branch (it would mispredict half the time). */
static inline double with_sign(double x, uint32_t b) {
  uint64_t u;
  memcpy(&u, &x, sizeof u);
  u ^= (uint64_t)(b & 256u) << 55;
  memcpy(&x, &u, sizeof x);
  return x;
}

/* The fast path: true, with the normal in *x, if word b lies in its layer's rectangle
 * under the curve. */
static inline bool zig_fast(const zig_tables *z, uint32_t b, double *x) {
  const uint32_t u = b >> 9;
  *x = (double)u * z->sw[b & 511u];
  return u < z->k[b & 255u];
}

/* The rare draws: a wedge or the tail. Attempt a of word `lane` in draw d takes its
 * bits from draw DRAW_RETRY + 8a + 4d + lane of the same index, so the variate stays a
 * function of the counter alone. After RETRIES attempts (probability < 1e-25) the last
 * candidate is returned as it is. */
__attribute__((noinline)) static double zig_slow(const zig_tables *z,
                                                 philox4x32_key_t key, uint32_t stream,
                                                 uint64_t step, uint64_t index,
                                                 unsigned d, unsigned lane, uint32_t b) {
  bool tail = false;
  double x = 0;
  for (unsigned a = 0; a < RETRIES; a++) {
    const uint32_t i = b & 255u, u = b >> 9;
    const philox4x32_ctr_t r =
        philox4x32(counter(stream, step, index, DRAW_RETRY + 8 * a + 4 * d + lane), key);
    if (i == 0 || tail) { /* beyond ZIG_R: Marsaglia's exponential-rejection tail */
      tail = true;
      x = -log(uniform(r.v[0], r.v[1])) / ZIG_R;
      const double y = -log(uniform(r.v[2], r.v[3]));
      if (y + y >= x * x) return with_sign(ZIG_R + x, b);
      continue;
    }
    x = (double)u * z->w[i];
    if (z->f[i] + uniform(r.v[1], r.v[2]) * (z->f[i - 1] - z->f[i]) < exp(-0.5 * x * x))
      return with_sign(x, b);
    b = r.v[0]; /* rejected in the wedge: a fresh candidate, tried on the fast path */
    double xf;
    if (zig_fast(z, b, &xf)) return xf;
  }
  return with_sign(x, b);
}

/* The normal of word `lane` (bits b) of draw d. */
static inline double zig_normal(const zig_tables *z, philox4x32_key_t key,
                                uint32_t stream, uint64_t step, uint64_t index,
                                unsigned d, unsigned lane, uint32_t b) {
  double x;
  if (__builtin_expect(zig_fast(z, b, &x), 1)) return x;
  return zig_slow(z, key, stream, step, index, d, lane, b);
}

void selm_rng_normals(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                      int n, double *out) {
  const zig_tables *z = zig_get();
  const philox4x32_key_t key = key_of(seed);
  for (int d = 0; 4 * d < n; d++) {
    const philox4x32_ctr_t r = philox4x32(counter(stream, step, index, (unsigned)d), key);
    for (int lane = 0; lane < 4 && 4 * d + lane < n; lane++)
      out[4 * d + lane] =
          zig_normal(z, key, stream, step, index, (unsigned)d, (unsigned)lane, r.v[lane]);
  }
}

/* ---- Blocks: the Philox calls of consecutive indices are independent, so they run
 * 16 at a time in AVX-512 (philox16.c) where the processor has it. The portable path
 * calls Random123 per index in a loop GCC vectorizes for AVX2 (core/CMakeLists.txt
 * compiles this file with the vectorizer's full cost model); target_clones picks the
 * clone at load time. The integer results are the same on every path. */
enum { CHUNK = 64 };

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx2", "default")))
#endif
static void
philox_indices(philox4x32_key_t key, uint32_t stream, uint64_t step, uint64_t index0,
               int from, int n, uint32_t bits[4][CHUNK]) {
  for (int l = from; l < n; l++) { /* word-major: contiguous vector stores */
    const philox4x32_ctr_t r =
        philox4x32(counter(stream, step, index0 + (uint64_t)l, 0), key);
    bits[0][l] = r.v[0];
    bits[1][l] = r.v[1];
    bits[2][l] = r.v[2];
    bits[3][l] = r.v[3];
  }
}

/* bits[w][l], l < n <= CHUNK: the words of draw 0 of index index0 + l. */
static void philox_chunk(const zig_tables *z, philox4x32_key_t key, uint32_t stream,
                         uint64_t step, uint64_t index0, int n, uint32_t bits[4][CHUNK]) {
  int from = 0;
  /* the kernel steps counter word 0 alone: not across a 2^32 boundary of the index */
  if (z->philox16 && (index0 >> 32) == ((index0 + (uint64_t)n - 1) >> 32)) {
    const int rest = n % SELM_PHILOX16_LANES; /* up to 2 left over: cheaper one by one */
    from = rest > 2 ? n : n - rest;
    if (from > 0)
      selm_philox16(key.v, counter(stream, step, index0, 0).v, from, CHUNK, &bits[0][0]);
  }
  philox_indices(key, stream, step, index0, from, n, bits);
}

void selm_rng_normals4(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index0,
                       size_t count, double *out) {
  const zig_tables *z = zig_get();
  const philox4x32_key_t key = key_of(seed);
  for (size_t k = 0; k < count; k += CHUNK) {
    const int n = count - k < CHUNK ? (int)(count - k) : CHUNK;
    uint32_t bits[4][CHUNK];
    philox_chunk(z, key, stream, step, index0 + k, n, bits);
    for (int l = 0; l < n; l++)
#pragma GCC unroll 4
      for (int w = 0; w < 4; w++)
        out[4 * (k + (size_t)l) + (size_t)w] = zig_normal(
            z, key, stream, step, index0 + k + (size_t)l, 0, (unsigned)w, bits[w][l]);
  }
}

const char *selm_rng_block_path(void) {
  return zig_get()->philox16 ? "avx512" : "portable";
}

void selm_rng_uniforms(uint64_t seed, uint32_t stream, uint64_t step, uint64_t index,
                       int n, double *out) {
  const philox4x32_key_t key = key_of(seed);
  for (int d = 0; 2 * d < n; d++) {
    const philox4x32_ctr_t r =
        philox4x32(counter(stream, step, index, DRAW_UNIFORM + (unsigned)d), key);
    out[2 * d] = uniform(r.v[0], r.v[1]);
    out[2 * d + 1] = uniform(r.v[2], r.v[3]);
  }
}
