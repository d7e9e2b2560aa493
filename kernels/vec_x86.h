/* vec_x86.h -- what the AVX2 and AVX-512 headers share: the table kernels' row offsets. */
#ifndef TMK_VEC_X86_H
#define TMK_VEC_X86_H
#if !defined(__AVX2__)
#error "vec_x86.h needs -mavx2 (vec_avx2.h, vec_avx512.h)"
#endif
#include <immintrin.h>
#include <stdint.h>

/* Row offsets: the index of each lane, shifted to bytes in the vector unit by the caller, moved to
 * general registers two lanes at a time (one 64-bit move, then a shift): fewer vector-to-integer
 * moves, which take port 5 on Intel, than one a lane, and no store and reload, which the store
 * forwarding latency made 8 % slower on Zen 3 (measured). */
static inline void vec_offsets4_(__m128i o, uint32_t off[4])
{
    const uint64_t lo = (uint64_t)_mm_cvtsi128_si64(o), hi = (uint64_t)_mm_extract_epi64(o, 1);
    off[0] = (uint32_t)lo;
    off[1] = (uint32_t)(lo >> 32);
    off[2] = (uint32_t)hi;
    off[3] = (uint32_t)(hi >> 32);
}
static inline void vec_offsets8_(__m256i o, uint32_t off[8])
{
    vec_offsets4_(_mm256_castsi256_si128(o), off);
    vec_offsets4_(_mm256_extracti128_si256(o, 1), off + 4);
}

#endif
