#include "philox16.h"

#include <Random123/philox.h>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>

bool selm_philox16_available(void) {
  return __builtin_cpu_supports("avx512f");
}

/* hi and lo words of a * m in each 32-bit lane: vpmuludq multiplies the even lanes,
 * so the odd ones are shifted down, multiplied, and the halves blended back. */
__attribute__((target("avx512f"))) static inline __m512i mulhilo(__m512i a, __m512i m,
                                                                 __m512i *lo) {
  const __m512i even = _mm512_mul_epu32(a, m);
  const __m512i odd = _mm512_mul_epu32(_mm512_srli_epi64(a, 32), m);
  *lo = _mm512_mask_blend_epi32(0xAAAA, even, _mm512_slli_epi64(odd, 32));
  return _mm512_mask_blend_epi32(0xAAAA, _mm512_srli_epi64(even, 32), odd);
}

__attribute__((target("avx512f"))) void selm_philox16(const uint32_t key[2],
                                                      const uint32_t ctr[4], int n,
                                                      int row_stride, uint32_t *bits) {
  const __m512i m0 = _mm512_set1_epi32((int)PHILOX_M4x32_0);
  const __m512i m1 = _mm512_set1_epi32((int)PHILOX_M4x32_1);
  const __m512i lane =
      _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  for (int l = 0; l < n; l += SELM_PHILOX16_LANES) {
    __m512i c0 = _mm512_add_epi32(_mm512_set1_epi32((int)(ctr[0] + (uint32_t)l)), lane);
    __m512i c1 = _mm512_set1_epi32((int)ctr[1]), c2 = _mm512_set1_epi32((int)ctr[2]);
    __m512i c3 = _mm512_set1_epi32((int)ctr[3]);
    uint32_t k0 = key[0], k1 = key[1];
    for (int r = 0; r < 10; r++) { /* Random123's philox4x32round, then its key bump */
      __m512i lo0, lo1;
      const __m512i hi0 = mulhilo(c0, m0, &lo0), hi1 = mulhilo(c2, m1, &lo1);
      c0 = _mm512_ternarylogic_epi32(hi1, c1, _mm512_set1_epi32((int)k0), 0x96); /* xor */
      c1 = lo1;
      c2 = _mm512_ternarylogic_epi32(hi0, c3, _mm512_set1_epi32((int)k1), 0x96);
      c3 = lo0;
      k0 += PHILOX_W32_0;
      k1 += PHILOX_W32_1;
    }
    _mm512_storeu_si512(bits + l, c0);
    _mm512_storeu_si512(bits + row_stride + l, c1);
    _mm512_storeu_si512(bits + 2 * row_stride + l, c2);
    _mm512_storeu_si512(bits + 3 * row_stride + l, c3);
  }
}

#else /* no AVX-512 kernel in this build: Random123 one counter at a time */

bool selm_philox16_available(void) {
  return false;
}

void selm_philox16(const uint32_t key[2], const uint32_t ctr[4], int n, int row_stride,
                   uint32_t *bits) {
  const philox4x32_key_t k = {{key[0], key[1]}};
  for (int l = 0; l < n; l++) {
    const philox4x32_ctr_t c = {{ctr[0] + (uint32_t)l, ctr[1], ctr[2], ctr[3]}};
    const philox4x32_ctr_t r = philox4x32(c, k);
    for (int w = 0; w < 4; w++) bits[w * row_stride + l] = r.v[w];
  }
}

#endif
