/* vec_neon.h -- the vector ops of body.h for AArch64 Advanced SIMD: four float lanes, fused multiply-add. */
#ifndef TMK_VEC_NEON_H
#define TMK_VEC_NEON_H
#if !defined(__aarch64__) || !defined(__ARM_NEON)
#error "vec_neon.h needs an AArch64 target with Advanced SIMD (NEON)"
#endif
#include <arm_neon.h>
#include <stddef.h>
#include <stdint.h>

/* The general direct loop keeps 16 broadcast basis entries live beside four unrolled samples;
 * GCC's pre-allocation scheduler interleaves the four so far that it spills (GCC 12 -O3: 18 stack
 * accesses a pass, 5 in the quadratic kind). Without it no kernel loop spills; the price is that
 * fewer neighbouring loads pair into LDP (the same accesses in more instructions). Scheduling
 * after allocation still runs, and the core reorders anyway. */
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-schedule-insns")
#endif

typedef float32x4_t vf;
#define VF_LANES 4
/* vfmaq_f32 rounds once, and body.h fixes the order, so neon agrees bit for bit with avx2/avx512. */
#define VF_FUSED 1
/* No streaming stores: Cortex-A and Neoverse cores detect runs of full-line writes by themselves
 * and stop allocating them ("write streaming mode"), and STNP is only a hint with no intrinsic. */
#define VF_HAS_STREAM 0
#define VF_ISA TMK_ISA_NEON
/* FMLA/FMLS accumulate into their addend: Horner's addends (basis entries) come as fresh loads
 * (body_tmpl.h, "Register copies"), which issue on the load pipes, where the copies took the
 * vector pipes the arithmetic needs (12 of them a vector in the general kind). And the direct
 * loop computes the four vectors' weights before their dots: with the copies gone 32 registers
 * hold them, and the core's reorder buffer, the limit once the pipes are balanced (LLVM's
 * Neoverse N1 model: 3.63 -> 2.38 cycles a sample, 2.51 without it), finds them ready. */
#define VF_FRESH TMK_FRESH_ADDEND
#define VF_PREP_AHEAD 1

static inline vf vf_loadu(const float *p) { return vld1q_f32(p); }
static inline vf vf_load1(const float *p) { return vf_loadu(p); }
static inline void vf_storeu(float *p, vf v) { vst1q_f32(p, v); }
static inline vf vf_fresh(const float *p) { return vld1q_f32(p); }
/* NEON has no masked moves: 64-bit and single-lane moves touch only the n floats that exist, and
 * lanes past n read as zero. n <= VF_LANES (the batched and table tails pass VF_LANES too). */
static inline vf vf_load_partial(const float *p, size_t n)
{
    const float32x2_t z2 = vdup_n_f32(0.0f);
    switch (n) {
    case 0: return vdupq_n_f32(0.0f);
    case 1: return vld1q_lane_f32(p, vdupq_n_f32(0.0f), 0);
    case 2: return vcombine_f32(vld1_f32(p), z2);
    case 3: return vcombine_f32(vld1_f32(p), vld1_lane_f32(p + 2, z2, 0));
    default: return vld1q_f32(p);
    }
}
static inline void vf_store_partial(float *p, vf v, size_t n)
{
    switch (n) {
    case 0: break;
    case 1: vst1q_lane_f32(p, v, 0); break;
    case 2: vst1_f32(p, vget_low_f32(v)); break;
    case 3:
        vst1_f32(p, vget_low_f32(v));
        vst1q_lane_f32(p + 2, v, 2);
        break;
    default: vst1q_f32(p, v); break;
    }
}
static inline vf vf_set1(float x) { return vdupq_n_f32(x); }
static inline vf vf_add(vf a, vf b) { return vaddq_f32(a, b); }
static inline vf vf_sub(vf a, vf b) { return vsubq_f32(a, b); }
static inline vf vf_mul(vf a, vf b) { return vmulq_f32(a, b); }
static inline vf vf_div(vf a, vf b) { return vdivq_f32(a, b); }
static inline vf vf_fma(vf a, vf b, vf c) { return vfmaq_f32(c, a, b); }
/* FMLS negates the product and rounds once, as x86's vfnmadd does. */
static inline vf vf_fnma(vf a, vf b, vf c) { return vfmsq_f32(c, a, b); }
/* FMAX/FMIN return NaN and FMAXNM/FMINNM the number, and both order -0 below +0; the body needs
 * a > b ? a : b exactly (b when either is NaN, b for equal zeros), so compare and select. clang 14
 * folds that pair into FMAX/FMIN anyway (giving +0 for max_sel(0, -0)); an empty asm on the mask
 * hides the compare from it at no cost. */
#if defined(__clang__)
#define TMK_NEON_OPAQUE_(m) __asm__("" : "+w"(m))
#else
#define TMK_NEON_OPAQUE_(m) ((void)0)
#endif
static inline vf vf_max_sel(vf a, vf b)
{
    uint32x4_t m = vcgtq_f32(a, b);
    TMK_NEON_OPAQUE_(m);
    return vbslq_f32(m, a, b);
}
static inline vf vf_min_sel(vf a, vf b)
{
    uint32x4_t m = vcltq_f32(a, b);
    TMK_NEON_OPAQUE_(m);
    return vbslq_f32(m, a, b);
}
/* 4x4 transpose of 32-bit lanes: trn on floats pairs up neighbours, trn on 64-bit halves finishes. */
static inline void vf_transpose4_(vf *a, vf *b, vf *c, vf *d)
{
    const float64x2_t t0 = vreinterpretq_f64_f32(vtrn1q_f32(*a, *b));
    const float64x2_t t1 = vreinterpretq_f64_f32(vtrn2q_f32(*a, *b));
    const float64x2_t t2 = vreinterpretq_f64_f32(vtrn1q_f32(*c, *d));
    const float64x2_t t3 = vreinterpretq_f64_f32(vtrn2q_f32(*c, *d));
    *a = vreinterpretq_f32_f64(vtrn1q_f64(t0, t2));
    *b = vreinterpretq_f32_f64(vtrn1q_f64(t1, t3));
    *c = vreinterpretq_f32_f64(vtrn2q_f64(t0, t2));
    *d = vreinterpretq_f32_f64(vtrn2q_f64(t1, t3));
}
/* xf holds row indices in [0, entries-2], not yet truncated; r receives w0..w3, d0..d3 of each
 * lane's row. The indices become byte offsets in the vector unit (a row is 32 bytes, and
 * entries <= 2^20 keeps them far below 2^32), so each lane costs a move, an add and one LD1 of
 * its whole row; two transposes put weight j (and difference j) of all four samples in one vector. */
static inline vf vf_lut_fetch(const float *rows, vf xf, vf r[8])
{
    const int32x4_t iv = vcvtq_s32_f32(xf);
    const uint32x4_t off = vshlq_n_u32(vreinterpretq_u32_s32(iv), 5);
    const char *base = (const char *)rows;
    const float32x4x2_t a = vld1q_f32_x2((const float *)(base + vgetq_lane_u32(off, 0)));
    const float32x4x2_t b = vld1q_f32_x2((const float *)(base + vgetq_lane_u32(off, 1)));
    const float32x4x2_t c = vld1q_f32_x2((const float *)(base + vgetq_lane_u32(off, 2)));
    const float32x4x2_t d = vld1q_f32_x2((const float *)(base + vgetq_lane_u32(off, 3)));
    for (int h = 0; h < 2; h++) {
        vf x0 = a.val[h], x1 = b.val[h], x2 = c.val[h], x3 = d.val[h];
        vf_transpose4_(&x0, &x1, &x2, &x3);
        r[4 * h + 0] = x0;
        r[4 * h + 1] = x1;
        r[4 * h + 2] = x2;
        r[4 * h + 3] = x3;
    }
    return vcvtq_f32_s32(iv);
}

/* ---- Double precision: the same ops over two double lanes (float64x2_t). --------------------- */
typedef float64x2_t vd;
#define VD_LANES 2
#define VD_HAS_STREAM 0

static inline vd vd_loadu(const double *p) { return vld1q_f64(p); }
static inline vd vd_load1(const double *p) { return vd_loadu(p); }
static inline void vd_storeu(double *p, vd v) { vst1q_f64(p, v); }
static inline vd vd_fresh(const double *p) { return vld1q_f64(p); }
/* n <= VD_LANES; the lane past n reads as zero and is never written. */
static inline vd vd_load_partial(const double *p, size_t n)
{
    if (n >= 2) return vld1q_f64(p);
    return n ? vld1q_lane_f64(p, vdupq_n_f64(0.0), 0) : vdupq_n_f64(0.0);
}
static inline void vd_store_partial(double *p, vd v, size_t n)
{
    if (n >= 2)
        vst1q_f64(p, v);
    else if (n)
        vst1q_lane_f64(p, v, 0);
}
static inline vd vd_set1(double x) { return vdupq_n_f64(x); }
static inline vd vd_add(vd a, vd b) { return vaddq_f64(a, b); }
static inline vd vd_sub(vd a, vd b) { return vsubq_f64(a, b); }
static inline vd vd_mul(vd a, vd b) { return vmulq_f64(a, b); }
static inline vd vd_div(vd a, vd b) { return vdivq_f64(a, b); }
static inline vd vd_sqrt(vd a) { return vsqrtq_f64(a); }
static inline vd vd_round32(vd a) { return vcvt_f64_f32(vcvt_f32_f64(a)); }
static inline vd vd_fma(vd a, vd b, vd c) { return vfmaq_f64(c, a, b); }
static inline vd vd_fnma(vd a, vd b, vd c) { return vfmsq_f64(c, a, b); }
static inline vd vd_max_sel(vd a, vd b)
{
    uint64x2_t m = vcgtq_f64(a, b);
    TMK_NEON_OPAQUE_(m);
    return vbslq_f64(m, a, b);
}
static inline vd vd_min_sel(vd a, vd b)
{
    uint64x2_t m = vcltq_f64(a, b);
    TMK_NEON_OPAQUE_(m);
    return vbslq_f64(m, a, b);
}
/* Rows of 8 doubles (w0..w3, d0..d3; 64 bytes): one LD1 of four registers brings a lane's whole
 * row, and zipping the two lanes' rows piece by piece gives r[j] = entry j of both rows. */
static inline vd vd_lut_fetch(const double *rows, vd xf, vd r[8])
{
    const int64x2_t iv = vcvtq_s64_f64(xf);
    const float64x2x4_t a = vld1q_f64_x4(rows + (size_t)vgetq_lane_s64(iv, 0) * 8);
    const float64x2x4_t b = vld1q_f64_x4(rows + (size_t)vgetq_lane_s64(iv, 1) * 8);
    for (int m = 0; m < 4; m++) {
        r[2 * m] = vzip1q_f64(a.val[m], b.val[m]);
        r[2 * m + 1] = vzip2q_f64(a.val[m], b.val[m]);
    }
    return vcvtq_f64_s64(iv);
}

/* ---- Spline helpers: segment offsets, and four consecutive points a lane. ------------------- */
static inline vf vf_iota(void)
{
    static const float iota[4] = {0.0f, 1.0f, 2.0f, 3.0f};
    return vld1q_f32(iota);
}
/* x holds segment numbers in [0, 2^31), not yet truncated: off[i] = trunc(x_i) * step elements. */
static inline vf vf_trunc_offsets(vf x, size_t step, size_t off[4])
{
    const int32x4_t iv = vcvtq_s32_f32(x);
    off[0] = (size_t)(uint32_t)vgetq_lane_s32(iv, 0) * step;
    off[1] = (size_t)(uint32_t)vgetq_lane_s32(iv, 1) * step;
    off[2] = (size_t)(uint32_t)vgetq_lane_s32(iv, 2) * step;
    off[3] = (size_t)(uint32_t)vgetq_lane_s32(iv, 3) * step;
    return vcvtq_f32_s32(iv);
}
/* k[j] lane i = base[off[i] + j]: exactly the four floats of each lane are read, then transposed. */
static inline void vf_fetch4(const float *base, const size_t off[4], vf k[4])
{
    vf a = vld1q_f32(base + off[0]), b = vld1q_f32(base + off[1]);
    vf c = vld1q_f32(base + off[2]), d = vld1q_f32(base + off[3]);
    vf_transpose4_(&a, &b, &c, &d);
    k[0] = a;
    k[1] = b;
    k[2] = c;
    k[3] = d;
}
static inline vd vd_iota(void)
{
    static const double iota[2] = {0.0, 1.0};
    return vld1q_f64(iota);
}
static inline vd vd_trunc_offsets(vd x, size_t step, size_t off[2])
{
    const int64x2_t iv = vcvtq_s64_f64(x);
    off[0] = (size_t)vgetq_lane_s64(iv, 0) * step;
    off[1] = (size_t)vgetq_lane_s64(iv, 1) * step;
    return vcvtq_f64_s64(iv);
}
/* k[j] lane i = base[off[i] + j]: one 32-byte load a lane, zipped pairwise. */
static inline void vd_fetch4(const double *base, const size_t off[2], vd k[4])
{
    const float64x2x2_t a = vld1q_f64_x2(base + off[0]), b = vld1q_f64_x2(base + off[1]);
    k[0] = vzip1q_f64(a.val[0], b.val[0]);
    k[1] = vzip2q_f64(a.val[0], b.val[0]);
    k[2] = vzip1q_f64(a.val[1], b.val[1]);
    k[3] = vzip2q_f64(a.val[1], b.val[1]);
}
static inline void vd_put4(double *base, const size_t off[2], const vd k[4])
{
    for (int h = 0; h < 2; h++) {
        vst1q_f64(base + off[0] + 2 * h, vzip1q_f64(k[2 * h], k[2 * h + 1]));
        vst1q_f64(base + off[1] + 2 * h, vzip2q_f64(k[2 * h], k[2 * h + 1]));
    }
}

#include "vec_quad128.h"

#endif
