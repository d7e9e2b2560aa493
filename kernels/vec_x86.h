/* vec_x86.h -- what the AVX2 and AVX-512 headers share: the table kernels' row offsets and the curve kernels' quads. */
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

/* Quads for the curve kernels (four coordinates of one point): 128-bit float and 256-bit double
 * vectors with the same FMA. store_n writes the first n (1..4) elements only: with 64-bit and
 * single-element moves, since a masked store is microcoded and slow on AMD cores. */
typedef __m128 qf;
static inline qf qf_loadu(const float *p) { return _mm_loadu_ps(p); }
static inline void qf_storeu(float *p, qf a) { _mm_storeu_ps(p, a); }
static inline void qf_store_n(float *p, qf a, size_t n)
{
    if (n >= 4) { _mm_storeu_ps(p, a); return; }
    if (n >= 2) _mm_storel_pi((__m64 *)(void *)p, a);
    if (n == 1) _mm_store_ss(p, a);
    if (n == 3) _mm_store_ss(p + 2, _mm_movehl_ps(a, a));
}
static inline qf qf_set1(float x) { return _mm_set1_ps(x); }
static inline qf qf_mul(qf a, qf b) { return _mm_mul_ps(a, b); }
static inline qf qf_fma(qf a, qf b, qf c) { return _mm_fmadd_ps(a, b, c); }
typedef __m256d qd;
static inline qd qd_loadu(const double *p) { return _mm256_loadu_pd(p); }
static inline void qd_storeu(double *p, qd a) { _mm256_storeu_pd(p, a); }
static inline void qd_store_n(double *p, qd a, size_t n)
{
    if (n >= 4) { _mm256_storeu_pd(p, a); return; }
    const __m128d lo = _mm256_castpd256_pd128(a);
    if (n >= 2) _mm_storeu_pd(p, lo); else _mm_store_sd(p, lo);
    if (n == 3) _mm_store_sd(p + 2, _mm256_extractf128_pd(a, 1));
}
static inline qd qd_set1(double x) { return _mm256_set1_pd(x); }
static inline qd qd_mul(qd a, qd b) { return _mm256_mul_pd(a, b); }
static inline qd qd_fma(qd a, qd b, qd c) { return _mm256_fmadd_pd(a, b, c); }

#endif
