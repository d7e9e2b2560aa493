/* vec_avx2.h -- the vector ops of body.h for AVX2 + FMA: eight float lanes, fused multiply-add. */
#ifndef TMK_VEC_AVX2_H
#define TMK_VEC_AVX2_H
#if !defined(__AVX2__) || !defined(__FMA__)
#error "vec_avx2.h needs -mavx2 -mfma"
#endif
#include <immintrin.h>
#include <stddef.h>
#include <stdint.h>
#include "vec_x86.h"

typedef __m256 vf;
#define VF_LANES 8
#define VF_FUSED 1
#define VF_HAS_STREAM 1
#define VF_ISA TMK_ISA_AVX2

static inline vf vf_loadu(const float *p) { return _mm256_loadu_ps(p); }
static inline vf vf_load1(const float *p) { return vf_loadu(p); }
static inline void vf_storeu(float *p, vf v) { _mm256_storeu_ps(p, v); }
/* Lanes below n; maskload/maskstore never touch (nor fault on) the lanes masked off. */
static inline __m256i vf_mask_(size_t n)
{
    return _mm256_cmpgt_epi32(_mm256_set1_epi32((int)n), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}
static inline vf vf_load_partial(const float *p, size_t n) { return _mm256_maskload_ps(p, vf_mask_(n)); }
static inline void vf_store_partial(float *p, vf v, size_t n) { _mm256_maskstore_ps(p, vf_mask_(n), v); }
static inline vf vf_set1(float x) { return _mm256_set1_ps(x); }
static inline vf vf_add(vf a, vf b) { return _mm256_add_ps(a, b); }
static inline vf vf_sub(vf a, vf b) { return _mm256_sub_ps(a, b); }
static inline vf vf_mul(vf a, vf b) { return _mm256_mul_ps(a, b); }
static inline vf vf_div(vf a, vf b) { return _mm256_div_ps(a, b); }
static inline vf vf_fma(vf a, vf b, vf c) { return _mm256_fmadd_ps(a, b, c); }
static inline vf vf_fnma(vf a, vf b, vf c) { return _mm256_fnmadd_ps(a, b, c); }
/* vmaxps/vminps return the second operand when either is NaN: exactly a > b ? a : b. */
static inline vf vf_max_sel(vf a, vf b) { return _mm256_max_ps(a, b); }
static inline vf vf_min_sel(vf a, vf b) { return _mm256_min_ps(a, b); }
/* Lane pairs (k, k+4) share a register: each 16-byte half of a row goes into one 128-bit lane,
 * then a 4x4 transpose inside both lanes puts weight j of all eight samples in one vector. */
static inline void vf_transpose4_(__m256 *a, __m256 *b, __m256 *c, __m256 *d)
{
    __m256 t0 = _mm256_unpacklo_ps(*a, *b), t1 = _mm256_unpacklo_ps(*c, *d);
    __m256 t2 = _mm256_unpackhi_ps(*a, *b), t3 = _mm256_unpackhi_ps(*c, *d);
    *a = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t1)));
    *b = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t1)));
    *c = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t2), _mm256_castps_pd(t3)));
    *d = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t2), _mm256_castps_pd(t3)));
}
static inline vf vf_lut_fetch(const float *rows, vf xf, vf r[8])
{
    const __m256i iv = _mm256_cvttps_epi32(xf), ov = _mm256_slli_epi32(iv, 5); /* 32-byte rows */
    uint32_t off[8];
    vec_offsets8_(ov, off);
    const char *base = (const char *)rows;
    for (int h = 0; h < 2; h++) {
        __m256 v[4];
        for (int k = 0; k < 4; k++)
            v[k] = _mm256_insertf128_ps(
                _mm256_castps128_ps256(_mm_load_ps((const float *)(base + off[k]) + 4 * h)),
                _mm_load_ps((const float *)(base + off[k + 4]) + 4 * h), 1);
        vf_transpose4_(&v[0], &v[1], &v[2], &v[3]);
        for (int k = 0; k < 4; k++) r[4 * h + k] = v[k];
    }
    return _mm256_cvtepi32_ps(iv);
}
/* Non-temporal store; p must be 32-byte aligned. */
static inline void vf_stream(float *p, vf v) { _mm256_stream_ps(p, v); }
static inline void vf_stream_fence(void) { _mm_sfence(); }
static inline void vd_stream_fence(void) { _mm_sfence(); }

/* The same for double: four lanes. */
typedef __m256d vd;
#define VD_LANES 4
#define VD_HAS_STREAM 1

static inline vd vd_loadu(const double *p) { return _mm256_loadu_pd(p); }
static inline vd vd_load1(const double *p) { return vd_loadu(p); }
static inline void vd_storeu(double *p, vd v) { _mm256_storeu_pd(p, v); }
static inline __m256i vd_mask_(size_t n)
{
    return _mm256_cmpgt_epi64(_mm256_set1_epi64x((long long)n), _mm256_setr_epi64x(0, 1, 2, 3));
}
static inline vd vd_load_partial(const double *p, size_t n) { return _mm256_maskload_pd(p, vd_mask_(n)); }
static inline void vd_store_partial(double *p, vd v, size_t n) { _mm256_maskstore_pd(p, vd_mask_(n), v); }
static inline vd vd_set1(double x) { return _mm256_set1_pd(x); }
static inline vd vd_add(vd a, vd b) { return _mm256_add_pd(a, b); }
static inline vd vd_sub(vd a, vd b) { return _mm256_sub_pd(a, b); }
static inline vd vd_mul(vd a, vd b) { return _mm256_mul_pd(a, b); }
static inline vd vd_div(vd a, vd b) { return _mm256_div_pd(a, b); }
static inline vd vd_sqrt(vd a) { return _mm256_sqrt_pd(a); }
static inline vd vd_round32(vd a) { return _mm256_cvtps_pd(_mm256_cvtpd_ps(a)); }
static inline vd vd_fma(vd a, vd b, vd c) { return _mm256_fmadd_pd(a, b, c); }
static inline vd vd_fnma(vd a, vd b, vd c) { return _mm256_fnmadd_pd(a, b, c); }
static inline vd vd_max_sel(vd a, vd b) { return _mm256_max_pd(a, b); }
static inline vd vd_min_sel(vd a, vd b) { return _mm256_min_pd(a, b); }
/* Four rows, each two 32-byte halves, through a 4x4 transpose of doubles. */
static inline vd vd_lut_fetch(const double *rows, vd xf, vd r[8])
{
    const __m128i iv = _mm256_cvttpd_epi32(xf);
    uint32_t off[4];
    vec_offsets4_(_mm_slli_epi32(iv, 6), off); /* 64-byte rows */
    const char *base = (const char *)rows;
    for (int h = 0; h < 2; h++) {
        __m256d a = _mm256_load_pd((const double *)(base + off[0]) + 4 * h);
        __m256d b = _mm256_load_pd((const double *)(base + off[1]) + 4 * h);
        __m256d c = _mm256_load_pd((const double *)(base + off[2]) + 4 * h);
        __m256d d = _mm256_load_pd((const double *)(base + off[3]) + 4 * h);
        __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
        __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
        r[4 * h + 0] = _mm256_permute2f128_pd(t0, t2, 0x20);
        r[4 * h + 1] = _mm256_permute2f128_pd(t1, t3, 0x20);
        r[4 * h + 2] = _mm256_permute2f128_pd(t0, t2, 0x31);
        r[4 * h + 3] = _mm256_permute2f128_pd(t1, t3, 0x31);
    }
    return _mm256_cvtepi32_pd(iv);
}
static inline void vd_stream(double *p, vd v) { _mm256_stream_pd(p, v); }

/* Spline helpers: segment offsets, and four consecutive points a lane through a transpose. */
static inline vf vf_iota(void) { return _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7); }
static inline vf vf_trunc_offsets(vf x, size_t step, size_t off[8])
{
    const __m256i iv = _mm256_cvttps_epi32(x);
    int32_t idx[8];
    _mm256_storeu_si256((__m256i *)idx, iv);
    for (int i = 0; i < 8; i++) off[i] = (size_t)idx[i] * step;
    return _mm256_cvtepi32_ps(iv);
}
static inline void vf_fetch4(const float *base, const size_t off[8], vf k[4])
{
    for (int i = 0; i < 4; i++)
        k[i] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(base + off[i])),
                                    _mm_loadu_ps(base + off[i + 4]), 1);
    vf_transpose4_(&k[0], &k[1], &k[2], &k[3]);
}
/* Arc-length grid cells (kernel_abi.h's tmk_arclen_cell_f32: 32-bit words p, c1), each loaded
 * whole as one 64-bit element: lane i's cell g_i, off[i] = ((p & ~bit 31) + (s_i >= c1)) * w;
 * returns whether a lane's p has bit 31 (a cell to search). The cells are used in place: s_i is
 * copied next to its c1, and the offsets come out of the 64-bit lanes the cells arrived in. Plain
 * loads, not gathers: on Zen 3 a four-element vpgatherdq took 8 cycles where four loads and
 * their shuffles take about 4, and u at length spent a third of its time in the two a vector
 * (1.77x curve_eval's time with them, 1.45x without, interleaved in one process); loads cost
 * about as little on every core. The caller keeps g < 2^31. */
#define VF_HAS_CELLS 1
static inline __m256i vf_cells_load4_(const void *cells, const int32_t *ix)
{
    const char *c = (const char *)cells;
    const __m128i a = _mm_loadl_epi64((const __m128i *)(const void *)(c + 8 * (size_t)ix[0]));
    const __m128i b = _mm_loadl_epi64((const __m128i *)(const void *)(c + 8 * (size_t)ix[1]));
    const __m128i d = _mm_loadl_epi64((const __m128i *)(const void *)(c + 8 * (size_t)ix[2]));
    const __m128i e = _mm_loadl_epi64((const __m128i *)(const void *)(c + 8 * (size_t)ix[3]));
    return _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_unpacklo_epi64(a, b)), _mm_unpacklo_epi64(d, e), 1);
}
static inline int vf_cells_half(const void *cells, const int32_t *ix, __m256 sd, __m256i wv, size_t *off)
{
    const __m256i pc = vf_cells_load4_(cells, ix); /* [p c1] per lane */
    const __m256i ge = _mm256_castps_si256(_mm256_cmp_ps(sd, _mm256_castsi256_ps(pc), _CMP_GE_OQ));
    /* p without its bit 31 (the low word), plus 1 where s >= c1 (the high word's all-ones mask) */
    const __m256i q = _mm256_add_epi64(_mm256_and_si256(pc, _mm256_set1_epi64x(0x7fffffff)), _mm256_srli_epi64(ge, 63));
    _mm256_storeu_si256((__m256i *)(void *)off, _mm256_mul_epu32(q, wv));
    return _mm256_movemask_ps(_mm256_castsi256_ps(pc)) & 0x55;
}
static inline int vf_cells(const void *cells, vf g, vf s, size_t w, size_t off[8])
{
    const __m256i gi = _mm256_cvttps_epi32(g), wv = _mm256_set1_epi64x((long long)w);
    /* s_i in the high word of 64-bit lane i (the low word's comparison is not used) */
    const __m256 slo = _mm256_permutevar8x32_ps(s, _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3));
    const __m256 shi = _mm256_permutevar8x32_ps(s, _mm256_setr_epi32(4, 4, 5, 5, 6, 6, 7, 7));
    int32_t ix[8];
    _mm256_storeu_si256((__m256i *)(void *)ix, gi);
    return vf_cells_half(cells, ix, slo, wv, off) | vf_cells_half(cells, ix + 4, shi, wv, off + 4);
}
static inline vd vd_iota(void) { return _mm256_setr_pd(0, 1, 2, 3); }
static inline vd vd_trunc_offsets(vd x, size_t step, size_t off[4])
{
    const __m128i iv = _mm256_cvttpd_epi32(x);
    int32_t idx[4];
    _mm_storeu_si128((__m128i *)idx, iv);
    for (int i = 0; i < 4; i++) off[i] = (size_t)idx[i] * step;
    return _mm256_cvtepi32_pd(iv);
}
/* The same for tmk_arclen_cell_f64 (p, 4 bytes of padding, double c1: 16 bytes), each cell one
 * 128-bit load; the padding, zero (curve_arclen.c allocates the grid zeroed, so that no byte read
 * is undefined), is masked off with bit 31. g < 2^31. */
#define VD_HAS_CELLS 1
static inline int vd_cells(const void *cells, vd g, vd s, size_t w, size_t off[4])
{
    int32_t ix[4];
    _mm_storeu_si128((__m128i *)(void *)ix, _mm256_cvttpd_epi32(g));
    const char *c = (const char *)cells;
    __m128i k[4]; /* [p, padding, c1] per lane */
    for (int i = 0; i < 4; i++) k[i] = _mm_loadu_si128((const __m128i *)(const void *)(c + 16 * (size_t)ix[i]));
    const __m256i p = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_unpacklo_epi64(k[0], k[1])), _mm_unpacklo_epi64(k[2], k[3]), 1);
    const __m256i c1 = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_unpackhi_epi64(k[0], k[1])), _mm_unpackhi_epi64(k[2], k[3]), 1);
    const __m256i m1 = _mm256_castpd_si256(_mm256_cmp_pd(s, _mm256_castsi256_pd(c1), _CMP_GE_OQ));
    /* p without its bit 31 (and without the padding above it), plus 1 where s >= c1 */
    const __m256i q = _mm256_sub_epi64(_mm256_and_si256(p, _mm256_set1_epi64x(0x7fffffff)), m1);
    _mm256_storeu_si256((__m256i *)(void *)off, _mm256_mul_epu32(q, _mm256_set1_epi64x((long long)w)));
    return _mm256_movemask_ps(_mm256_castsi256_ps(p)) & 0x55;
}
static inline void vd_fetch4(const double *base, const size_t off[4], vd k[4])
{
    __m256d a = _mm256_loadu_pd(base + off[0]), b = _mm256_loadu_pd(base + off[1]);
    __m256d c = _mm256_loadu_pd(base + off[2]), d = _mm256_loadu_pd(base + off[3]);
    __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
    __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
    k[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    k[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    k[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    k[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}
static inline void vd_put4(double *base, const size_t off[4], const vd k[4])
{
    const __m256d t0 = _mm256_unpacklo_pd(k[0], k[1]), t1 = _mm256_unpackhi_pd(k[0], k[1]);
    const __m256d t2 = _mm256_unpacklo_pd(k[2], k[3]), t3 = _mm256_unpackhi_pd(k[2], k[3]);
    _mm256_storeu_pd(base + off[0], _mm256_permute2f128_pd(t0, t2, 0x20));
    _mm256_storeu_pd(base + off[1], _mm256_permute2f128_pd(t1, t3, 0x20));
    _mm256_storeu_pd(base + off[2], _mm256_permute2f128_pd(t0, t2, 0x31));
    _mm256_storeu_pd(base + off[3], _mm256_permute2f128_pd(t1, t3, 0x31));
}

#endif
