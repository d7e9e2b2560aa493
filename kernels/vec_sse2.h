/* vec_sse2.h -- the vector ops of body.h for SSE2: four float lanes, multiply and add separate. */
#ifndef TMK_VEC_SSE2_H
#define TMK_VEC_SSE2_H
#ifndef __SSE2__
#error "vec_sse2.h needs -msse2"
#endif
#include <emmintrin.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

typedef __m128 vf;
#define VF_LANES 4
#define VF_FUSED 0
#define VF_HAS_STREAM 1
#define VF_ISA TMK_ISA_SSE2

static inline vf vf_loadu(const float *p) { return _mm_loadu_ps(p); }
static inline vf vf_load1(const float *p) { return vf_loadu(p); }
static inline void vf_storeu(float *p, vf v) { _mm_storeu_ps(p, v); }
/* SSE2 has no masked moves: go through a buffer, touching only the n floats that exist. */
static inline vf vf_load_partial(const float *p, size_t n)
{
    float b[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    memcpy(b, p, n * sizeof(float));
    return _mm_loadu_ps(b);
}
static inline void vf_store_partial(float *p, vf v, size_t n)
{
    float b[4];
    _mm_storeu_ps(b, v);
    memcpy(p, b, n * sizeof(float));
}
static inline vf vf_set1(float x) { return _mm_set1_ps(x); }
static inline vf vf_add(vf a, vf b) { return _mm_add_ps(a, b); }
static inline vf vf_sub(vf a, vf b) { return _mm_sub_ps(a, b); }
static inline vf vf_mul(vf a, vf b) { return _mm_mul_ps(a, b); }
static inline vf vf_div(vf a, vf b) { return _mm_div_ps(a, b); }
static inline vf vf_fma(vf a, vf b, vf c) { return _mm_add_ps(_mm_mul_ps(a, b), c); }
static inline vf vf_fnma(vf a, vf b, vf c) { return _mm_sub_ps(c, _mm_mul_ps(a, b)); }
/* maxps/minps return the second operand when either is NaN: exactly a > b ? a : b. */
static inline vf vf_max_sel(vf a, vf b) { return _mm_max_ps(a, b); }
static inline vf vf_min_sel(vf a, vf b) { return _mm_min_ps(a, b); }
/* The table kernels' row offsets: the index of each lane, shifted to bytes in the vector unit,
 * moved to general registers two lanes at a time (one 64-bit move, then a shift). */
static inline uint64_t vec_offset_pair_(__m128i o) { return (uint64_t)_mm_cvtsi128_si64(o); }
/* Four rows, each two 16-byte halves (weights, differences), transposed into lanes. */
static inline vf vf_lut_fetch(const float *rows, vf xf, vf r[8])
{
    const __m128i iv = _mm_cvttps_epi32(xf), ov = _mm_slli_epi32(iv, 5); /* 32-byte rows */
    const uint64_t lo = vec_offset_pair_(ov), hi = vec_offset_pair_(_mm_unpackhi_epi64(ov, ov));
    const char *base = (const char *)rows;
    const float *p0 = (const float *)(base + (uint32_t)lo), *p1 = (const float *)(base + (lo >> 32));
    const float *p2 = (const float *)(base + (uint32_t)hi), *p3 = (const float *)(base + (hi >> 32));
    for (int h = 0; h < 2; h++) {
        __m128 a = _mm_load_ps(p0 + 4 * h), b = _mm_load_ps(p1 + 4 * h);
        __m128 c = _mm_load_ps(p2 + 4 * h), d = _mm_load_ps(p3 + 4 * h);
        _MM_TRANSPOSE4_PS(a, b, c, d);
        r[4 * h + 0] = a;
        r[4 * h + 1] = b;
        r[4 * h + 2] = c;
        r[4 * h + 3] = d;
    }
    return _mm_cvtepi32_ps(iv);
}
/* Non-temporal store; p must be 16-byte aligned. */
static inline void vf_stream(float *p, vf v) { _mm_stream_ps(p, v); }
static inline void vf_stream_fence(void) { _mm_sfence(); }
static inline void vd_stream_fence(void) { _mm_sfence(); }

/* The same for double: two lanes. */
typedef __m128d vd;
#define VD_LANES 2
#define VD_HAS_STREAM 1

static inline vd vd_loadu(const double *p) { return _mm_loadu_pd(p); }
static inline vd vd_load1(const double *p) { return vd_loadu(p); }
static inline void vd_storeu(double *p, vd v) { _mm_storeu_pd(p, v); }
static inline vd vd_load_partial(const double *p, size_t n)
{
    double b[2] = {0.0, 0.0};
    memcpy(b, p, n * sizeof(double));
    return _mm_loadu_pd(b);
}
static inline void vd_store_partial(double *p, vd v, size_t n)
{
    double b[2];
    _mm_storeu_pd(b, v);
    memcpy(p, b, n * sizeof(double));
}
static inline vd vd_set1(double x) { return _mm_set1_pd(x); }
static inline vd vd_add(vd a, vd b) { return _mm_add_pd(a, b); }
static inline vd vd_sub(vd a, vd b) { return _mm_sub_pd(a, b); }
static inline vd vd_mul(vd a, vd b) { return _mm_mul_pd(a, b); }
static inline vd vd_div(vd a, vd b) { return _mm_div_pd(a, b); }
static inline vd vd_sqrt(vd a) { return _mm_sqrt_pd(a); }
static inline vd vd_round32(vd a) { return _mm_cvtps_pd(_mm_cvtpd_ps(a)); }
static inline vd vd_fma(vd a, vd b, vd c) { return _mm_add_pd(_mm_mul_pd(a, b), c); }
static inline vd vd_fnma(vd a, vd b, vd c) { return _mm_sub_pd(c, _mm_mul_pd(a, b)); }
static inline vd vd_max_sel(vd a, vd b) { return _mm_max_pd(a, b); }
static inline vd vd_min_sel(vd a, vd b) { return _mm_min_pd(a, b); }
/* Two 64-byte rows, interleaved pairwise. */
static inline vd vd_lut_fetch(const double *rows, vd xf, vd r[8])
{
    const __m128i iv = _mm_cvttpd_epi32(xf);
    const uint64_t o = vec_offset_pair_(_mm_slli_epi32(iv, 6)); /* 64-byte rows */
    const double *p0 = (const double *)((const char *)rows + (uint32_t)o);
    const double *p1 = (const double *)((const char *)rows + (o >> 32));
    for (int h = 0; h < 4; h++) {
        __m128d a = _mm_load_pd(p0 + 2 * h), b = _mm_load_pd(p1 + 2 * h);
        r[2 * h] = _mm_unpacklo_pd(a, b);
        r[2 * h + 1] = _mm_unpackhi_pd(a, b);
    }
    return _mm_cvtepi32_pd(iv);
}
static inline void vd_stream(double *p, vd v) { _mm_stream_pd(p, v); }

/* Spline helpers: segment offsets, and four consecutive points a lane through a transpose. */
static inline vf vf_iota(void) { return _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f); }
static inline vf vf_trunc_offsets(vf x, size_t step, size_t off[4])
{
    const __m128i iv = _mm_cvttps_epi32(x);
    int32_t idx[4];
    _mm_storeu_si128((__m128i *)idx, iv);
    for (int i = 0; i < 4; i++) off[i] = (size_t)idx[i] * step;
    return _mm_cvtepi32_ps(iv);
}
static inline void vf_fetch4(const float *base, const size_t off[4], vf k[4])
{
    __m128 a = _mm_loadu_ps(base + off[0]), b = _mm_loadu_ps(base + off[1]);
    __m128 c = _mm_loadu_ps(base + off[2]), d = _mm_loadu_ps(base + off[3]);
    _MM_TRANSPOSE4_PS(a, b, c, d);
    k[0] = a;
    k[1] = b;
    k[2] = c;
    k[3] = d;
}
static inline vd vd_iota(void) { return _mm_setr_pd(0.0, 1.0); }
static inline vd vd_trunc_offsets(vd x, size_t step, size_t off[2])
{
    const __m128i iv = _mm_cvttpd_epi32(x);
    off[0] = (size_t)_mm_cvtsi128_si32(iv) * step;
    off[1] = (size_t)_mm_cvtsi128_si32(_mm_shuffle_epi32(iv, 1)) * step;
    return _mm_cvtepi32_pd(iv);
}
static inline void vd_fetch4(const double *base, const size_t off[2], vd k[4])
{
    for (int h = 0; h < 2; h++) {
        __m128d a = _mm_loadu_pd(base + off[0] + 2 * h), b = _mm_loadu_pd(base + off[1] + 2 * h);
        k[2 * h] = _mm_unpacklo_pd(a, b);
        k[2 * h + 1] = _mm_unpackhi_pd(a, b);
    }
}
static inline void vd_put4(double *base, const size_t off[2], const vd k[4])
{
    for (int h = 0; h < 2; h++) {
        _mm_storeu_pd(base + off[0] + 2 * h, _mm_unpacklo_pd(k[2 * h], k[2 * h + 1]));
        _mm_storeu_pd(base + off[1] + 2 * h, _mm_unpackhi_pd(k[2 * h], k[2 * h + 1]));
    }
}

#include "vec_quad128.h"

#endif
