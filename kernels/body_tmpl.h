/* body_tmpl.h -- every strategy's loop, written once; body.h includes it once per element type. */
/* Parameter: T_SFX, f32 or f64 (defined by body.h before each inclusion). What follows from it:
 * T_S the element type, T_V its vector type (vf or vd), T_O(op) the op name for this type
 * (vf_op or vd_op), T_L the lanes, T_STREAM whether the ISA has non-temporal stores for this
 * type, T_KNOTS the knots struct, T_BATCH_UNROLL how many vectors of weights the batched loop
 * keeps in registers (VF_ or VD_ of the ISA header). */

#define T_PFX_f32 vf
#define T_PFX_f64 vd
#define T_UPFX_f32 VF
#define T_UPFX_f64 VD
#define T_V TMK_XCAT(T_PFX_, T_SFX)
#define T_UV TMK_XCAT(T_UPFX_, T_SFX)
#define T_O(op) TMK_XCAT(T_V, _##op)
#define T_S TMK_ELEM(T_SFX)
#define T_KNOTS TMK_KNOTS(T_SFX)
#define T_L TMK_XCAT(T_UV, _LANES)
#define T_STREAM TMK_XCAT(T_UV, _HAS_STREAM)
#define T_BATCH_UNROLL TMK_XCAT(T_UV, _BATCH_UNROLL)

#define T_CAT3_(a, b, c) tmk_##a##_##b##_##c
#define T_CAT3(a, b, c) T_CAT3_(a, b, c)
#define T_FN(name) T_CAT3(name, T_SFX, TMK_SUFFIX)

/* Register copies. A multiply-add instruction overwrites one of its inputs: AArch64's FMLA its
 * addend, an x86 FMA (132/213/231) a factor or the addend. In Horner's steps on basis entries
 * (M0j t + M1j, then w t + M2j, ...) those entries stay live for the next vector, so the compiler
 * copies a register first. Where the copies issue on the pipes the arithmetic needs (NEON's
 * vector pipes; ports 0 and 5 of Intel's 512-bit FMAs), the ISA header asks (VF_FRESH / VD_FRESH)
 * for that input as a fresh load from a copy of the broadcast basis in memory instead: a register
 * of its own, from the load pipes. TMK_FRESH_ADDEND: every step's addend (NEON).
 * TMK_FRESH_FACTOR: the first step's constant factor (AVX-512; the later steps overwrite the
 * weight, which dies). The pointer is laundered once a vector (T_LAUNDER), so that the compiler
 * can neither share one load between vectors nor turn it back into a copy. AVX2 and SSE2 keep
 * their copies: on Intel they issue on port 5 beside the two multiply-add ports, on AMD they are
 * renamed away, and the loads would cost there (LLVM's Zen models send every vector load through
 * the FP45 pipes). Only the registers change: the same operations in the same order, the same bits. */
#define T_FRESH TMK_XCAT(T_UV, _FRESH)
#define T_PREP_AHEAD TMK_XCAT(T_UV, _PREP_AHEAD)
#if defined(__GNUC__)
#define T_LAUNDER(p) __asm__ __volatile__("" : "+r"(p))
#else
#define T_LAUNDER(p) ((void)0)
#endif

/* The basis broadcast once per call; src is where fresh loads read it (see above). */
typedef struct T_FN(mat) {
    T_V m[16];
#if T_FRESH != TMK_FRESH_NONE
    const T_S *src;
#endif
} T_FN(mat);
static inline const T_S *T_FN(mat_src)(const T_FN(mat) *M)
{
#if T_FRESH != TMK_FRESH_NONE
    return M->src;
#else
    (void)M;
    return NULL;
#endif
}

/* Declares M, the basis of the call, and the memory its fresh loads read when they need one
 * (vectors, so that each entry is aligned as its type). */
#if T_FRESH != TMK_FRESH_NONE
#define T_MAT(M, mf) T_V M##_mem_[16]; const T_FN(mat) M = T_FN(load_mat)(mf, (T_S *)(void *)M##_mem_)
#else
#define T_MAT(M, mf) const T_FN(mat) M = T_FN(load_mat)(mf, NULL)
#endif

/* mem: where T_MAT's copy goes (NULL for none: the kernels that take no fresh basis loads). */
static inline T_FN(mat) T_FN(load_mat)(const T_S *TMK_RESTRICT mf, T_S *mem)
{
    T_FN(mat) r;
    for (int i = 0; i < 16; i++) r.m[i] = T_O(set1)(mf[i]);
#if T_FRESH != TMK_FRESH_NONE
    /* The addends are rows 1-3; first-step factors rows 0-2. */
    if (mem)
        for (int i = T_FRESH == TMK_FRESH_ADDEND ? 4 : 0; i < (T_FRESH == TMK_FRESH_ADDEND ? 16 : 12); i++)
            T_O(storeu)(mem + i * T_L, r.m[i]);
    r.src = mem;
#else
    (void)mem;
#endif
    return r;
}

/* The pointer one vector's fresh loads of the n vectors at mem go through: laundered at the end
 * of the copy, so that the offsets are negative, which AArch64 encodes as LDUR (one micro-op in
 * LLVM 19's Neoverse N1 model, where an LDR of a q register at a positive offset is two). */
static inline const T_S *T_FN(fresh_src)(const T_S *mem, int n)
{
#if T_FRESH != TMK_FRESH_NONE
    const T_S *p = mem + n * T_L;
    T_LAUNDER(p);
    return p - n * T_L;
#else
    (void)mem;
    (void)n;
    return NULL;
#endif
}

/* Horner's first step on constants m[a] and m[c] (m[a] t + m[c]), and a later one (w t + m[c]),
 * with the input the ISA's instruction overwrites loaded fresh: entry i at F + i * T_L. */
static inline T_V T_FN(step1)(const T_V *m, const T_S *F, int a, T_V t, int c)
{
    (void)F;
#if T_FRESH == TMK_FRESH_ADDEND
    return T_O(fma)(m[a], t, T_O(fresh)(F + c * T_L));
#elif T_FRESH == TMK_FRESH_FACTOR
    return T_O(fma)(T_O(fresh)(F + a * T_L), t, m[c]);
#else
    return T_O(fma)(m[a], t, m[c]);
#endif
}
static inline T_V T_FN(step)(const T_V *m, const T_S *F, T_V w, T_V t, int c)
{
    (void)m;
    (void)F;
#if T_FRESH == TMK_FRESH_ADDEND
    return T_O(fma)(w, t, T_O(fresh)(F + c * T_L));
#else
    return T_O(fma)(w, t, m[c]);
#endif
}

/* Weights w_j = ((M0j t + M1j) t + M2j) t + M3j by Horner: 12 multiply-adds, and Horner's error is
 * bounded by the sum of |terms| the contract is stated in. */
#if defined(__GNUC__)
__attribute__((always_inline)) /* (with prep_general: GCC 12's inliner spends one budget a unit, and */
#endif                         /* a change elsewhere in avx512.c had it call them out of line) */
static inline void T_FN(weights)(const T_FN(mat) *M, T_V t, T_V w[4])
{
    const T_V *m = M->m;
    const T_S *F = T_FN(fresh_src)(T_FN(mat_src)(M), 16);
    for (int j = 0; j < 4; j++)
        w[j] = T_FN(step)(m, F, T_FN(step)(m, F, T_FN(step1)(m, F, j, t, 4 + j), t, 8 + j), t, 12 + j);
}

/* w . k in one fixed order, shared by every strategy so batched equals direct bit for bit. */
static inline T_V T_FN(dot)(const T_V w[4], T_V k0, T_V k1, T_V k2, T_V k3)
{
    return T_O(fma)(w[3], k3, T_O(fma)(w[2], k2, T_O(fma)(w[1], k1, T_O(mul)(w[0], k0))));
}

/* u for the spline loops: a plain load for a whole vector, since partial loads can be slow (SSE2
 * goes through a buffer, which cost it 1.5x the scalar kernel's time when every vector did). */
static inline T_V T_FN(load_u)(const T_S *u, size_t rem)
{
    return rem == T_L ? T_O(loadu)(u) : T_O(load_partial)(u, rem);
}

/* Splines: u is clamped to [0, nseg] keeping NaN; the segment s = min(trunc(u), nseg - 1) comes
 * from a copy in which NaN became 0 (so no u can address outside points), and t = u - s is exact
 * because u and s are close. useg = nseg and ulast = nseg - 1, both rounded down to T_S by the
 * caller. */
#define T_SPLINE_T(name, trunc)                                                                 \
    static inline T_V T_FN(name)(T_V u, T_V useg, T_V ulast, size_t step, size_t off[T_L])     \
    {                                                                                          \
        const T_V zero = T_O(set1)(0);                                                         \
        T_V uc = T_O(min_sel)(useg, T_O(max_sel)(zero, u));  /* NaN stays NaN */               \
        T_V us = T_O(min_sel)(T_O(max_sel)(uc, zero), ulast); /* NaN becomes 0 */              \
        return T_O(sub)(uc, T_O(trunc)(us, step, off));                                        \
    }
T_SPLINE_T(spline_t, trunc_offsets)
T_SPLINE_T(spline_t_shared, trunc_offsets_shared) /* the batched loop's: every channel reuses off */
#undef T_SPLINE_T

/* ---- Kernel kinds ------------------------------------------------------------------------
 * Each kind is a per-sample part every channel shares (K_PREP: weights, or just t) and a
 * per-channel part (K_APPLY). The general kind is the 4x4 product; the others use the structure
 * src/kind.c recognised, and each keeps the accuracy contract stated with the basis's entries. */

typedef struct T_FN(st) { T_V w[4]; } T_FN(st);

/* General: weights by Horner (12 multiply-adds), then the dot (4). */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void T_FN(prep_general)(const T_FN(mat) *M, T_V t, T_FN(st) *st)
{
    T_FN(weights)(M, t, st->w);
}
static inline T_V T_FN(apply_weights)(const T_FN(mat) *M, const T_FN(st) *st, T_V k0, T_V k1,
                                      T_V k2, T_V k3)
{
    (void)M;
    return T_FN(dot)(st->w, k0, k1, k2, k3);
}

/* Zero first row (every derivative basis): two multiply-adds a weight. For finite t this equals
 * the general kernel bit for bit, since fma(0, t, x) = x. */
static inline void T_FN(prep_quadratic)(const T_FN(mat) *M, T_V t, T_FN(st) *st)
{
    const T_V *m = M->m;
    const T_S *F = T_FN(fresh_src)(T_FN(mat_src)(M), 16);
    for (int j = 0; j < 4; j++) st->w[j] = T_FN(step)(m, F, T_FN(step1)(m, F, 4 + j, t, 8 + j), t, 12 + j);
}

/* Zero first two rows (second derivatives): one multiply-add a weight. */
static inline void T_FN(prep_linear)(const T_FN(mat) *M, T_V t, T_FN(st) *st)
{
    const T_S *F = T_FN(fresh_src)(T_FN(mat_src)(M), 16);
    for (int j = 0; j < 4; j++) st->w[j] = T_FN(step1)(M->m, F, 8 + j, t, 12 + j);
}

/* Coefficient kinds share only t, and build the power-basis coefficients from the knots with
 * adds and subtracts (which run beside the multiply-add pipes) before three steps of Horner. */
static inline void T_FN(prep_t)(const T_FN(mat) *M, T_V t, T_FN(st) *st)
{
    (void)M;
    st->w[0] = t;
}

/* Hermite form with end values p0, p1 and tangents m0, m1: a3 = s - 2B, a2 = 3B - (m0 + s),
 * a1 = m0, a0 = p0 with B = p1 - p0 and s = m0 + m1. Horner runs on -(a3 t + a2) so that every
 * step is one fma or fnma. */
static inline T_V T_FN(hermite_form)(T_V t, T_V p0, T_V p1, T_V m0, T_V m1)
{
    const T_V two = T_O(set1)(2), three = T_O(set1)(3);
    T_V B = T_O(sub)(p1, p0), s = T_O(add)(m0, m1);
    T_V a3 = T_O(fnma)(two, B, s);
    T_V na2 = T_O(fnma)(three, B, T_O(add)(m0, s));
    T_V g = T_O(fnma)(a3, t, na2);
    return T_O(fma)(T_O(fnma)(g, t, m0), t, p0);
}
static inline T_V T_FN(apply_hermite)(const T_FN(mat) *M, const T_FN(st) *st, T_V k0, T_V k1,
                                      T_V k2, T_V k3)
{
    (void)M;
    return T_FN(hermite_form)(st->w[0], k0, k1, k2, k3);
}

/* Cardinal(c): the Hermite cubic between k1 and k2 with tangents m0 = c (k2 - k0) and
 * m1 = c (k3 - k1), written with D = B - m0 and F = B - m1 (B = k2 - k1, F fused):
 * -a3 = D + F, a2 = D + (D + F), a1 = m0, a0 = k1, then Horner: 11 operations where
 * hermite_form's takes 12, and each overwrites a value at its last use, so no ISA needs a
 * register copy. c is the basis entry M_22 (recognised only for |c| <= 1, where no entry nearly
 * cancels). */
static inline T_V T_FN(apply_cardinal)(const T_FN(mat) *M, const T_FN(st) *st, T_V k0, T_V k1,
                                       T_V k2, T_V k3)
{
    const T_V c = M->m[10], t = st->w[0];
    const T_V m0 = T_O(mul)(c, T_O(sub)(k2, k0)), B = T_O(sub)(k2, k1);
    const T_V D = T_O(sub)(B, m0), F = T_O(fnma)(c, T_O(sub)(k3, k1), B);
    const T_V na3 = T_O(add)(D, F);
    const T_V g = T_O(fnma)(na3, t, T_O(add)(D, na3)); /* a3 t + a2 */
    return T_O(fma)(T_O(fma)(g, t, m0), t, k1);
}

/* d/dt of cardinal(c): 3 a3 t^2 + 2 a2 t + a1 with the cardinal's a3, a2, a1 in its D, F form
 * (12 operations; 2 a2 = a2 + a2 is exact); c is M_32. */
static inline T_V T_FN(apply_dcardinal)(const T_FN(mat) *M, const T_FN(st) *st, T_V k0, T_V k1,
                                        T_V k2, T_V k3)
{
    const T_V c = M->m[14], three = T_O(set1)(3), t = st->w[0];
    const T_V m0 = T_O(mul)(c, T_O(sub)(k2, k0)), B = T_O(sub)(k2, k1);
    const T_V D = T_O(sub)(B, m0), F = T_O(fnma)(c, T_O(sub)(k3, k1), B);
    const T_V na3 = T_O(add)(D, F), a2 = T_O(add)(D, na3);
    const T_V q = T_O(fnma)(na3, T_O(mul)(three, t), T_O(add)(a2, a2)); /* 3 a3 t + 2 a2 */
    return T_O(fma)(q, t, m0);
}

/* Bezier: a3 = (k3 - k0) + 3 (k1 - k2), a2 = 3 (k0 + k2 - 2 k1), a1 = 3 (k1 - k0), a0 = k0. */
static inline T_V T_FN(apply_bezier)(const T_FN(mat) *M, const T_FN(st) *st, T_V k0, T_V k1,
                                     T_V k2, T_V k3)
{
    (void)M;
    const T_V two = T_O(set1)(2), three = T_O(set1)(3), t = st->w[0];
    T_V a3 = T_O(fma)(three, T_O(sub)(k1, k2), T_O(sub)(k3, k0));
    T_V a2 = T_O(mul)(three, T_O(fnma)(two, k1, T_O(add)(k0, k2)));
    T_V a1 = T_O(mul)(three, T_O(sub)(k1, k0));
    return T_O(fma)(T_O(fma)(T_O(fma)(a3, t, a2), t, a1), t, k0);
}

/* Uniform B-spline, six times its coefficients: (k3 - k0) + 3 (k1 - k2), 3 e - 6 k1, 3 (k2 - k0),
 * e + 4 k1 with e = k0 + k2; one multiply by 1/6 at the end. 3 e is its own product, so that
 * only the last use of e is overwritten by a multiply-add (no register copy). */
static inline T_V T_FN(apply_bspline)(const T_FN(mat) *M, const T_FN(st) *st, T_V k0, T_V k1,
                                      T_V k2, T_V k3)
{
    (void)M;
    const T_V three = T_O(set1)(3), four = T_O(set1)(4), six = T_O(set1)(6), t = st->w[0];
    T_V e = T_O(add)(k0, k2);
    T_V a3 = T_O(fma)(three, T_O(sub)(k1, k2), T_O(sub)(k3, k0));
    T_V a2 = T_O(fnma)(six, k1, T_O(mul)(three, e));
    T_V a1 = T_O(mul)(three, T_O(sub)(k2, k0));
    T_V a0 = T_O(fma)(four, k1, e);
    T_V p6 = T_O(fma)(T_O(fma)(T_O(fma)(a3, t, a2), t, a1), t, a0);
    return T_O(mul)(p6, T_O(set1)((T_S)1 / (T_S)6));
}

#define K_NAME general
#define K_LOADK T_O(load1) /* each knot feeds one fma */
#define K_PREP T_FN(prep_general)
#define K_APPLY T_FN(apply_weights)
#include "body_kind.h"
#define K_NAME quadratic
#define K_LOADK T_O(load1) /* each knot feeds one fma */
#define K_PREP T_FN(prep_quadratic)
#define K_APPLY T_FN(apply_weights)
#include "body_kind.h"
#define K_NAME linear
#define K_LOADK T_O(load1) /* each knot feeds one fma */
#define K_PREP T_FN(prep_linear)
#define K_APPLY T_FN(apply_weights)
#include "body_kind.h"
#define K_NAME cardinal
#define K_LOADK T_O(loadu) /* knots used several times: kept in registers */
#define K_PREP T_FN(prep_t)
#define K_APPLY T_FN(apply_cardinal)
#include "body_kind.h"
#define K_NAME dcardinal
#define K_LOADK T_O(loadu) /* knots used several times: kept in registers */
#define K_PREP T_FN(prep_t)
#define K_APPLY T_FN(apply_dcardinal)
#include "body_kind.h"
#define K_NAME bspline
#define K_LOADK T_O(loadu) /* knots used several times: kept in registers */
#define K_PREP T_FN(prep_t)
#define K_APPLY T_FN(apply_bspline)
#include "body_kind.h"
#define K_NAME bezier
#define K_LOADK T_O(loadu) /* knots used several times: kept in registers */
#define K_PREP T_FN(prep_t)
#define K_APPLY T_FN(apply_bezier)
#include "body_kind.h"
#define K_NAME hermite
#define K_LOADK T_O(loadu) /* knots used several times: kept in registers */
#define K_PREP T_FN(prep_t)
#define K_APPLY T_FN(apply_hermite)
#include "body_kind.h"

/* Table: clamp t to [0,1] keeping NaN, find the row below, lerp each weight with the stored
 * difference to the next row, dot with the knots. The index is computed from a copy in which NaN
 * became 0, so no t can address outside the table; the fraction keeps NaN, so NaN t gives NaN. */
#if defined(__GNUC__)
__attribute__((always_inline)) /* GCC otherwise calls it out of line, with spills */
#endif
static inline T_V T_FN(lut1)(const T_S *TMK_RESTRICT rows, T_V e1, T_V e2, T_V t, T_V k0, T_V k1,
                             T_V k2, T_V k3)
{
    const T_V zero = T_O(set1)(0), one = T_O(set1)(1);
    T_V x = T_O(mul)(T_O(min_sel)(one, T_O(max_sel)(zero, t)), e1); /* NaN stays NaN */
    T_V xi = T_O(min_sel)(T_O(max_sel)(x, zero), e2);               /* NaN becomes 0 */
    T_V r[8];
    T_V f = T_O(sub)(x, T_O(lut_fetch)(rows, xi, r));
    T_V w[4];
    for (int j = 0; j < 4; j++) w[j] = T_O(fma)(f, r[4 + j], r[j]);
    return T_FN(dot)(w, k0, k1, k2, k3);
}

static TMK_LUT_SIG(T_FN(lut), T_S)
{
    /* entries <= 2^20, so both are exact in either type. */
    const T_V e1 = T_O(set1)((T_S)(entries - 1)), e2 = T_O(set1)((T_S)(entries - 2));
    size_t i = 0;
    TMK_STATIC_ASSERT(TMK_UNROLL_LUT == 2, "the table loop is written out for 2 vectors");
    for (; i + TMK_UNROLL_LUT * T_L <= n; i += TMK_UNROLL_LUT * T_L) {
        const size_t j = i + T_L;
        T_V r0 = T_FN(lut1)(rows, e1, e2, T_O(loadu)(t + i), T_O(loadu)(k0 + i),
                            T_O(loadu)(k1 + i), T_O(loadu)(k2 + i), T_O(loadu)(k3 + i));
        T_V r1 = T_FN(lut1)(rows, e1, e2, T_O(loadu)(t + j), T_O(loadu)(k0 + j),
                            T_O(loadu)(k1 + j), T_O(loadu)(k2 + j), T_O(loadu)(k3 + j));
        T_O(storeu)(out + i, r0);
        T_O(storeu)(out + j, r1);
    }
    for (; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        T_V r = T_FN(lut1)(rows, e1, e2, T_O(load_partial)(t + i, rem),
                           T_O(load_partial)(k0 + i, rem), T_O(load_partial)(k1 + i, rem),
                           T_O(load_partial)(k2 + i, rem), T_O(load_partial)(k3 + i, rem));
        T_O(store_partial)(out + i, r, rem);
    }
}

/* Uniform sampling: per segment the power-basis coefficients c_r = sum_j M_rj k_j once, then three
 * FMAs of Horner an output. t = j * (1/per_segment), with j exact (per_segment <= 2^24 in float). */
static inline void T_FN(coeffs)(const T_FN(mat) *M, const T_S *p, T_V c[4])
{
    const T_V k0 = T_O(set1)(p[0]), k1 = T_O(set1)(p[1]), k2 = T_O(set1)(p[2]), k3 = T_O(set1)(p[3]);
    for (int r = 0; r < 4; r++)
        c[r] = T_O(fma)(M->m[4 * r + 3], k3,
                        T_O(fma)(M->m[4 * r + 2], k2, T_O(fma)(M->m[4 * r + 1], k1, T_O(mul)(M->m[4 * r], k0))));
}

/* Horner on the segment's coefficients. (Fresh loads of the constant coefficients, as in
 * "Register copies", modeled 16 % faster on Neoverse N1 and V1 but 16 % slower on Cortex-A72,
 * whose three-wide decode the extra address arithmetic binds; no gain on x86: not taken.) */
static inline T_V T_FN(horner)(const T_V c[4], T_V t)
{
    return T_O(fma)(T_O(fma)(T_O(fma)(c[0], t, c[1]), t, c[2]), t, c[3]);
}

static TMK_SAMPLE_SIG(T_FN(sample), T_S)
{
    const T_FN(mat) M = T_FN(load_mat)(mf, NULL);
    const T_V inv = T_O(set1)((T_S)1 / (T_S)per_segment), iota = T_O(iota)();
    T_V c[4];
    for (size_t s = 0; s < nseg; s++) {
        T_FN(coeffs)(&M, points + s * step, c);
        T_S *o = out + s * per_segment;
        size_t j = 0;
        for (; j + T_L <= per_segment; j += T_L)
            T_O(storeu)(o + j, T_FN(horner)(c, T_O(mul)(T_O(add)(T_O(set1)((T_S)j), iota), inv)));
        if (j < per_segment)
            T_O(store_partial)(o + j, T_FN(horner)(c, T_O(mul)(T_O(add)(T_O(set1)((T_S)j), iota), inv)),
                               per_segment - j);
    }
    /* The curve's end, u = nseg: the last segment (nseg >= 1) at t = 1. */
    T_FN(coeffs)(&M, points + (nseg - 1) * step, c);
    T_O(store_partial)(out + nseg * per_segment, T_FN(horner)(c, T_O(set1)(1)), 1);
}

#include "body_curve.h"
#include "body_arclen.h"

/* This element type's part of the kernel table, kinds in tmk_kind order (TMK_KIND_LIST). */
#define T_DIRECT_(E, k, s) T_FN(direct_##k),
#define T_BATCHED_(E, k, s) T_FN(batched_##k),
#define T_SPLINE_(E, k, s) T_FN(spline_##k),
#define T_SPLINE_BATCHED_(E, k, s) T_FN(spline_batched_##k),
static const T_CAT3(kernels, T_SFX, part) T_FN(part) = {
    {TMK_KIND_LIST(T_DIRECT_)}, {TMK_KIND_LIST(T_BATCHED_)}, T_FN(lut),
    {TMK_KIND_LIST(T_SPLINE_)}, {TMK_KIND_LIST(T_SPLINE_BATCHED_)}, T_FN(sample), T_FN(curve),
    T_FN(arclen_at), T_FN(arclen_u), T_FN(arclen_sample),
};
#undef T_DIRECT_
#undef T_BATCHED_
#undef T_SPLINE_
#undef T_SPLINE_BATCHED_
#undef T_MAT
#undef T_LAUNDER
#undef T_FRESH
#undef T_PREP_AHEAD
#undef T_FN
#undef T_CAT3
#undef T_CAT3_
#undef T_BATCH_UNROLL
#undef T_STREAM
#undef T_L
#undef T_KNOTS
#undef T_S
#undef T_O
#undef T_UV
#undef T_V
#undef T_UPFX_f64
#undef T_UPFX_f32
#undef T_PFX_f64
#undef T_PFX_f32
