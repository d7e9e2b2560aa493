/* vec_avx512.h -- the vector ops of body.h for AVX-512 F: sixteen float lanes, fused multiply-add. */
#ifndef TMK_VEC_AVX512_H
#define TMK_VEC_AVX512_H
#if !defined(__AVX512F__) || !defined(__FMA__)
#error "vec_avx512.h needs -mavx512f -mfma"
#endif
#include <immintrin.h>
#include <stddef.h>
#include <stdint.h>
#include "vec_x86.h"

typedef __m512 vf;
#define VF_LANES 16
#define VF_FUSED 1
#define VF_HAS_STREAM 1
#define VF_ISA TMK_ISA_AVX512
/* 32 registers hold four vectors of weights beside the basis (measured: 4 beats 2 here). */
#define VF_BATCH_UNROLL 4

/* The empty asm pins each loaded vector in a register: otherwise GCC folds every use of an input
 * into its own memory operand, and the specialised kernels, which use each knot several times,
 * become bound by the two 512-bit loads a cycle (measured: 9-13 loads per vector instead of 5).
 * With 16 registers (AVX2) the folding pays, so only this header does it. */
#if defined(__GNUC__)
#define VEC_PIN_(v) __asm__("" : "+v"(v))
#else
#define VEC_PIN_(v) ((void)0)
#endif
static inline vf vf_loadu(const float *p)
{
    vf v = _mm512_loadu_ps(p);
    VEC_PIN_(v);
    return v;
}
/* A load whose value feeds one instruction (the weights kinds' knots): left free to fold. */
static inline vf vf_load1(const float *p) { return _mm512_loadu_ps(p); }
static inline void vf_storeu(float *p, vf v) { _mm512_storeu_ps(p, v); }
/* Masked moves suppress faults on the lanes masked off, so a tail never touches memory past n. */
static inline __mmask16 vf_mask_(size_t n) { return (__mmask16)((1u << n) - 1u); }
static inline vf vf_load_partial(const float *p, size_t n) { return _mm512_maskz_loadu_ps(vf_mask_(n), p); }
static inline void vf_store_partial(float *p, vf v, size_t n) { _mm512_mask_storeu_ps(p, vf_mask_(n), v); }
static inline vf vf_set1(float x) { return _mm512_set1_ps(x); }
/* Horner's first step takes its basis factor as a fresh load (body_tmpl.h, "Register copies"):
 * on Intel the copy it replaces issues on ports 0 and 5, the 512-bit FMA ports, and the load does
 * not; the loop also computes all four vectors' weights first (32 registers hold them). The asm
 * keeps the load an instruction of its own: GCC would fold it into the FMA and copy t instead. */
#define VF_FRESH TMK_FRESH_FACTOR
#define VF_PREP_AHEAD 1
static inline vf vf_fresh(const float *p)
{
#if defined(__GNUC__)
    vf v;
    __asm__("vmovups {%1, %0|%0, %1}" : "=v"(v) : "m"(*(const vf *)(const void *)p));
    return v;
#else
    return _mm512_loadu_ps(p);
#endif
}
static inline vf vf_add(vf a, vf b) { return _mm512_add_ps(a, b); }
static inline vf vf_sub(vf a, vf b) { return _mm512_sub_ps(a, b); }
static inline vf vf_mul(vf a, vf b) { return _mm512_mul_ps(a, b); }
static inline vf vf_div(vf a, vf b) { return _mm512_div_ps(a, b); }
static inline vf vf_fma(vf a, vf b, vf c) { return _mm512_fmadd_ps(a, b, c); }
static inline vf vf_fnma(vf a, vf b, vf c) { return _mm512_fnmadd_ps(a, b, c); }
/* vmaxps/vminps return the second operand when either is NaN: exactly a > b ? a : b. */
static inline vf vf_max_sel(vf a, vf b) { return _mm512_max_ps(a, b); }
static inline vf vf_min_sel(vf a, vf b) { return _mm512_min_ps(a, b); }
static inline void vf_transpose4_(__m512 *a, __m512 *b, __m512 *c, __m512 *d)
{
    __m512 t0 = _mm512_unpacklo_ps(*a, *b), t1 = _mm512_unpacklo_ps(*c, *d);
    __m512 t2 = _mm512_unpackhi_ps(*a, *b), t3 = _mm512_unpackhi_ps(*c, *d);
    *a = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t1)));
    *b = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t1)));
    *c = _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t2), _mm512_castps_pd(t3)));
    *d = _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t2), _mm512_castps_pd(t3)));
}
/* One 32-byte load brings a sample's whole row (weights, differences); two rows share a register
 * (samples s and s+4 in group g = 0..1 cover 8g..8g+7). After a 4x4 transpose inside each 128-bit
 * lane, lane 0/2 hold weights and 1/3 differences, and one lane shuffle puts them in sample order. */
static inline __m512 vf_row_pair_(const char *base, uint32_t lo, uint32_t hi)
{
    __m256 a = _mm256_load_ps((const float *)(base + lo)), b = _mm256_load_ps((const float *)(base + hi));
    return _mm512_castpd_ps(_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_castps_pd(a)),
                                               _mm256_castps_pd(b), 1));
}
static inline vf vf_lut_fetch(const float *rows, vf xf, vf r[8])
{
    const __m512i iv = _mm512_cvttps_epi32(xf), ov = _mm512_slli_epi32(iv, 5); /* 32-byte rows */
    uint32_t off[16];
    vec_offsets8_(_mm512_castsi512_si256(ov), off);
    vec_offsets8_(_mm512_extracti64x4_epi64(ov, 1), off + 8);
    const char *base = (const char *)rows;
    __m512 z[8];
    for (int k = 0; k < 4; k++) {
        z[k] = vf_row_pair_(base, off[k], off[k + 4]);
        z[k + 4] = vf_row_pair_(base, off[k + 8], off[k + 12]);
    }
    vf_transpose4_(&z[0], &z[1], &z[2], &z[3]);
    vf_transpose4_(&z[4], &z[5], &z[6], &z[7]);
    for (int j = 0; j < 4; j++) {
        r[j] = _mm512_shuffle_f32x4(z[j], z[j + 4], _MM_SHUFFLE(2, 0, 2, 0));
        r[4 + j] = _mm512_shuffle_f32x4(z[j], z[j + 4], _MM_SHUFFLE(3, 1, 3, 1));
    }
    return _mm512_cvtepi32_ps(iv);
}
/* Non-temporal store; p must be 64-byte aligned. */
static inline void vf_stream(float *p, vf v) { _mm512_stream_ps(p, v); }
static inline void vf_stream_fence(void) { _mm_sfence(); }
static inline void vd_stream_fence(void) { _mm_sfence(); }

/* The same for double: eight lanes. */
typedef __m512d vd;
#define VD_LANES 8
#define VD_HAS_STREAM 1

static inline vd vd_loadu(const double *p)
{
    vd v = _mm512_loadu_pd(p);
    VEC_PIN_(v);
    return v;
}
static inline vd vd_load1(const double *p) { return _mm512_loadu_pd(p); }
static inline void vd_storeu(double *p, vd v) { _mm512_storeu_pd(p, v); }
static inline __mmask8 vd_mask_(size_t n) { return (__mmask8)((1u << n) - 1u); }
static inline vd vd_load_partial(const double *p, size_t n) { return _mm512_maskz_loadu_pd(vd_mask_(n), p); }
static inline void vd_store_partial(double *p, vd v, size_t n) { _mm512_mask_storeu_pd(p, vd_mask_(n), v); }
static inline vd vd_set1(double x) { return _mm512_set1_pd(x); }
static inline vd vd_fresh(const double *p)
{
#if defined(__GNUC__)
    vd v;
    __asm__("vmovupd {%1, %0|%0, %1}" : "=v"(v) : "m"(*(const vd *)(const void *)p));
    return v;
#else
    return _mm512_loadu_pd(p);
#endif
}
static inline vd vd_add(vd a, vd b) { return _mm512_add_pd(a, b); }
static inline vd vd_sub(vd a, vd b) { return _mm512_sub_pd(a, b); }
static inline vd vd_mul(vd a, vd b) { return _mm512_mul_pd(a, b); }
static inline vd vd_div(vd a, vd b) { return _mm512_div_pd(a, b); }
static inline vd vd_sqrt(vd a) { return _mm512_sqrt_pd(a); }
static inline vd vd_round32(vd a) { return _mm512_cvtps_pd(_mm512_cvtpd_ps(a)); }
static inline vd vd_fma(vd a, vd b, vd c) { return _mm512_fmadd_pd(a, b, c); }
static inline vd vd_fnma(vd a, vd b, vd c) { return _mm512_fnmadd_pd(a, b, c); }
static inline vd vd_max_sel(vd a, vd b) { return _mm512_max_pd(a, b); }
static inline vd vd_min_sel(vd a, vd b) { return _mm512_min_pd(a, b); }
/* Rows s and s+2 (s = 0, 1, 4, 5) share a register, one 32-byte half of each row at a time; a
 * 4x4 transpose inside each 256-bit half and one 128-bit lane shuffle put them in sample order. */
static inline __m512d vd_half_pair_(const double *rows, int32_t lo, int32_t hi, int h)
{
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(rows + (size_t)lo * 8 + 4 * h)),
                              _mm256_load_pd(rows + (size_t)hi * 8 + 4 * h), 1);
}
/* (The f32 kernel's byte offsets would trade skylake-avx512's 6.51 -> 5.83 cycles a sample in
 * LLVM's models for znver4's 3.77 -> 4.14, where the shuffle pipe binds: kept as it was.) */
static inline vd vd_lut_fetch(const double *rows, vd xf, vd r[8])
{
    const __m256i iv = _mm512_cvttpd_epi32(xf);
    int32_t idx[8];
    _mm256_storeu_si256((__m256i *)idx, iv);
    for (int h = 0; h < 2; h++) {
        __m512d z0 = vd_half_pair_(rows, idx[0], idx[2], h), z1 = vd_half_pair_(rows, idx[1], idx[3], h);
        __m512d z2 = vd_half_pair_(rows, idx[4], idx[6], h), z3 = vd_half_pair_(rows, idx[5], idx[7], h);
        __m512d t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);
        __m512d t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
        r[4 * h + 0] = _mm512_shuffle_f64x2(t0, t2, _MM_SHUFFLE(2, 0, 2, 0));
        r[4 * h + 1] = _mm512_shuffle_f64x2(t1, t3, _MM_SHUFFLE(2, 0, 2, 0));
        r[4 * h + 2] = _mm512_shuffle_f64x2(t0, t2, _MM_SHUFFLE(3, 1, 3, 1));
        r[4 * h + 3] = _mm512_shuffle_f64x2(t1, t3, _MM_SHUFFLE(3, 1, 3, 1));
    }
    return _mm512_cvtepi32_pd(iv);
}
static inline void vd_stream(double *p, vd v) { _mm512_stream_pd(p, v); }

/* Spline helpers: segment offsets, and four consecutive points a lane: register k holds samples
 * k, 4+k, 8+k, 12+k in its 128-bit lanes, so one transpose inside the lanes gives sample order. */
static inline vf vf_iota(void)
{
    return _mm512_setr_ps(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}
static inline vf vf_trunc_offsets(vf x, size_t step, size_t off[16])
{
    const __m512i iv = _mm512_cvttps_epi32(x);
    int32_t idx[16];
    _mm512_storeu_si512((void *)idx, iv);
    for (int i = 0; i < 16; i++) off[i] = (size_t)idx[i] * step;
    return _mm512_cvtepi32_ps(iv);
}
/* For the batched spline loop, whose channels all reuse the offsets: two vector multiplies
 * (vpmuludq; index < 2^31, step < 2^32) and a store, so the sixteen offsets wait in memory. Kept in
 * registers, as vf_trunc_offsets leaves them, they pushed that loop's vectors onto the stack
 * (measured: 1.19 vs 1.88 ms for 3 channels at 10^6 u); the single-channel loop is faster with
 * vf_trunc_offsets (0.45 vs 0.53 ms). */
#define VF_HAS_TRUNC_SHARED 1
_Static_assert(sizeof(size_t) == 8, "vf_trunc_offsets_shared stores 64-bit lanes as size_t");
static inline vf vf_trunc_offsets_shared(vf x, size_t step, size_t off[16])
{
    const __m512i iv = _mm512_cvttps_epi32(x), sv = _mm512_set1_epi64((long long)step);
    _mm512_storeu_si512((void *)off, _mm512_mul_epu32(_mm512_cvtepu32_epi64(_mm512_castsi512_si256(iv)), sv));
    _mm512_storeu_si512((void *)(off + 8),
                        _mm512_mul_epu32(_mm512_cvtepu32_epi64(_mm512_extracti64x4_epi64(iv, 1)), sv));
    return _mm512_cvtepi32_ps(iv);
}
static inline void vf_fetch4(const float *base, const size_t off[16], vf k[4])
{
    for (int i = 0; i < 4; i++) {
        __m512 z = _mm512_castps128_ps512(_mm_loadu_ps(base + off[i]));
        z = _mm512_insertf32x4(z, _mm_loadu_ps(base + off[4 + i]), 1);
        z = _mm512_insertf32x4(z, _mm_loadu_ps(base + off[8 + i]), 2);
        k[i] = _mm512_insertf32x4(z, _mm_loadu_ps(base + off[12 + i]), 3);
    }
    vf_transpose4_(&k[0], &k[1], &k[2], &k[3]);
}
static inline vd vd_iota(void) { return _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7); }
static inline vd vd_trunc_offsets(vd x, size_t step, size_t off[8])
{
    const __m256i iv = _mm512_cvttpd_epi32(x);
    int32_t idx[8];
    _mm256_storeu_si256((__m256i *)idx, iv);
    for (int i = 0; i < 8; i++) off[i] = (size_t)idx[i] * step;
    return _mm512_cvtepi32_pd(iv);
}
/* Lanes s and s+2 (s = 0, 1, 4, 5) share a register, as in vd_lut_fetch. */
static inline void vd_fetch4(const double *base, const size_t off[8], vd k[4])
{
    __m512d z[4];
    static const int pair[4][2] = {{0, 2}, {1, 3}, {4, 6}, {5, 7}};
    for (int i = 0; i < 4; i++)
        z[i] = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(base + off[pair[i][0]])),
                                  _mm256_loadu_pd(base + off[pair[i][1]]), 1);
    __m512d t0 = _mm512_unpacklo_pd(z[0], z[1]), t1 = _mm512_unpackhi_pd(z[0], z[1]);
    __m512d t2 = _mm512_unpacklo_pd(z[2], z[3]), t3 = _mm512_unpackhi_pd(z[2], z[3]);
    k[0] = _mm512_shuffle_f64x2(t0, t2, _MM_SHUFFLE(2, 0, 2, 0));
    k[1] = _mm512_shuffle_f64x2(t1, t3, _MM_SHUFFLE(2, 0, 2, 0));
    k[2] = _mm512_shuffle_f64x2(t0, t2, _MM_SHUFFLE(3, 1, 3, 1));
    k[3] = _mm512_shuffle_f64x2(t1, t3, _MM_SHUFFLE(3, 1, 3, 1));
}
static inline void vd_put4(double *base, const size_t off[8], const vd k[4])
{
    /* u0 = (k0 k1) of lanes 0 2 4 6, u1 of lanes 1 3 5 7, u2 and u3 the same of k2 k3; each
     * permute joins two lanes' rows (l, l + 2) as halves */
    const __m512d u0 = _mm512_unpacklo_pd(k[0], k[1]), u1 = _mm512_unpackhi_pd(k[0], k[1]);
    const __m512d u2 = _mm512_unpacklo_pd(k[2], k[3]), u3 = _mm512_unpackhi_pd(k[2], k[3]);
    const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), hi = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
    const __m512d r02 = _mm512_permutex2var_pd(u0, lo, u2), r46 = _mm512_permutex2var_pd(u0, hi, u2);
    const __m512d r13 = _mm512_permutex2var_pd(u1, lo, u3), r57 = _mm512_permutex2var_pd(u1, hi, u3);
    _mm256_storeu_pd(base + off[0], _mm512_castpd512_pd256(r02));
    _mm256_storeu_pd(base + off[2], _mm512_extractf64x4_pd(r02, 1));
    _mm256_storeu_pd(base + off[1], _mm512_castpd512_pd256(r13));
    _mm256_storeu_pd(base + off[3], _mm512_extractf64x4_pd(r13, 1));
    _mm256_storeu_pd(base + off[4], _mm512_castpd512_pd256(r46));
    _mm256_storeu_pd(base + off[6], _mm512_extractf64x4_pd(r46, 1));
    _mm256_storeu_pd(base + off[5], _mm512_castpd512_pd256(r57));
    _mm256_storeu_pd(base + off[7], _mm512_extractf64x4_pd(r57, 1));
}

#endif
