/* Philox4x32-10 (Random123) of 16 consecutive counters at once with AVX-512, for the
 * block generator of rng.c (DESIGN.md §5). GCC's auto-vectorization of Random123's
 * scalar rounds emulates the 32x32->64 bit products with three 64-bit multiplies each;
 * written with vpmuludq the rounds take about a third of the time, which is what
 * brings a normal variate under 3 ns. Internal to core/. */
#ifndef SELM_PHILOX16_H
#define SELM_PHILOX16_H

#include <stdbool.h>
#include <stdint.h>

enum { SELM_PHILOX16_LANES = 16 };

/* True if this build has the kernel and the processor runs it. */
bool selm_philox16_available(void);

/* bits[w][l], l < n: word w of philox4x32(ctr + l, key), where ctr + l adds l to
 * ctr[0] alone (the caller keeps ctr[0] + n - 1 from wrapping past 2^32). bits rows
 * have room for n rounded up to a multiple of 16. Bit-identical to Random123. */
void selm_philox16(const uint32_t key[2], const uint32_t ctr[4], int n, int row_stride,
                   uint32_t *bits);

#endif
