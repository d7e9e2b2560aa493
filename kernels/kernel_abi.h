/* kernel_abi.h -- what a kernel is, for the code that calls kernels: signatures, the kernel table, the table row layout. */
#ifndef TMK_KERNEL_ABI_H
#define TMK_KERNEL_ABI_H

#include <stddef.h>
#include <stdint.h>
#include "tmk.h"

#ifdef __cplusplus
#define TMK_RESTRICT __restrict
#define TMK_STATIC_ASSERT(c, msg) static_assert(c, msg)
extern "C" {
#else
#define TMK_RESTRICT restrict
#define TMK_STATIC_ASSERT(c, msg) _Static_assert(c, msg)
#endif

#define TMK_XCAT_(a, b) a##b
#define TMK_XCAT(a, b) TMK_XCAT_(a, b)

/* Element types by suffix, so that a template needs only its suffix (f32 or f64). */
#define TMK_ELEM_f32 float
#define TMK_ELEM_f64 double
#define TMK_ELEM(sfx) TMK_XCAT(TMK_ELEM_, sfx)
#define TMK_KNOTS(sfx) TMK_XCAT(tmk_knots_, sfx)

/* One signature macro per kernel kind keeps the typedefs, every per-ISA prototype and the table in
 * step; S is the element type (float or double), KNOTS its knots struct. mf is the basis rounded
 * to S, row-major (mf[4*r + j] multiplies t^(3-r) and knot j). Kernels never check arguments:
 * the entry points in src/ have done it. out may equal t or a knot array exactly (in place);
 * kernels read every input of a sample before writing its output. */
#define TMK_DIRECT_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, const S *t, const S *k0, const S *k1, const S *k2,     \
              const S *k3, S *out, size_t n)
#define TMK_BATCHED_SIG(name, S, KNOTS)                                                         \
    void name(const S *TMK_RESTRICT mf, const S *t, const KNOTS *channels, S *const *out,      \
              size_t nchannels, size_t n)
/* rows: TMK_LUT_ROW_WIDTH elements per entry (see below); 2 <= entries <= 2^20. */
#define TMK_LUT_SIG(name, S)                                                                    \
    void name(const S *TMK_RESTRICT rows, size_t entries, const S *t, const S *k0, const S *k1, \
              const S *k2, const S *k3, S *out, size_t n)

/* Splines: segment s uses points[s*step + j]; nseg_down and last_down are nseg and nseg - 1
 * rounded down to S, so that clamping u never rounds up past the last segment (nseg < 2^31). */
#define TMK_SPLINE_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *points, S nseg_down, S last_down, \
              const S *u, S *out, size_t n)
#define TMK_SPLINE_BATCHED_SIG(name, S)                                                         \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *const *points, S nseg_down,      \
              S last_down, const S *u, S *const *out, size_t nchannels, size_t n)
/* Uniform sampling: writes nseg * per_segment + 1 outputs. */
#define TMK_SAMPLE_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *points, size_t nseg,             \
              size_t per_segment, S *out)

/* Curves (src/curve.c): a segment's power-basis coefficients a3, a2, a1, a0 (value = ((a3 tau +
 * a2) tau + a1) tau + a0), each row TMK_CURVE_PAD(dim) elements (coordinates d < dim, the rest
 * zero), the four rows of segment s at coeffs + 4 * TMK_CURVE_PAD(dim) * s. One coordinate packs
 * its four in a row of one (so that one load fetches a segment); more pack into quads, so that one
 * point is a few four-wide vectors. The layout outlives ISA selection, like the table's. out[o]
 * receives order o (0..nderiv) of point i at out[o] + i * out_stride (elements d < dim only). */
#define TMK_CURVE_PAD(dim) ((dim) == 1 ? (size_t)1 : ((size_t)(dim) + 3) / 4 * 4)
#define TMK_CURVE_SIG(name, S)                                                                  \
    void name(const S *TMK_RESTRICT coeffs, size_t dim, S nseg_down, S last_down, const S *u,    \
              size_t n, int nderiv, S *const *out, size_t out_stride)

/* Kernel kinds, listed once: X(ENUM, kernel, name) for each, in tmk_kind order (tmk.h spells the
 * public enum out; the assertions below keep the two in step). kernel names the kind's loops in
 * kernels/ (tmk_direct_<kernel>_f32_<isa>), name is tmk_kind_name's string. */
#define TMK_KIND_LIST(X)                                      \
    X(GENERAL, general, "general")                            \
    X(QUADRATIC, quadratic, "quadratic")                      \
    X(LINEAR, linear, "linear")                               \
    X(CARDINAL, cardinal, "cardinal")                         \
    X(CARDINAL_DERIVATIVE, dcardinal, "cardinal_derivative") \
    X(BSPLINE, bspline, "bspline")                            \
    X(BEZIER, bezier, "bezier")                               \
    X(HERMITE, hermite, "hermite")
#define TMK_NKINDS ((int)TMK_KIND_COUNT)
enum tmk_kind_position_ {
#define TMK_KIND_POS_(E, k, s) TMK_KIND_POS_##E,
    TMK_KIND_LIST(TMK_KIND_POS_)
#undef TMK_KIND_POS_
    TMK_KIND_POS_COUNT_
};
#define TMK_KIND_SAME_(E, k, s) TMK_STATIC_ASSERT((int)TMK_KIND_POS_##E == (int)TMK_KIND_##E, "TMK_KIND_LIST order differs from tmk_kind");
TMK_KIND_LIST(TMK_KIND_SAME_)
#undef TMK_KIND_SAME_
TMK_STATIC_ASSERT((int)TMK_KIND_POS_COUNT_ == (int)TMK_KIND_COUNT, "TMK_KIND_LIST misses a tmk_kind");

/* One element type's kernels; per-kind arrays are indexed by tmk_kind. */
#define TMK_KERNEL_PART(S, KNOTS, name)                                                        \
    typedef struct name {                                                                      \
        TMK_DIRECT_SIG((*direct[TMK_NKINDS]), S);                                              \
        TMK_BATCHED_SIG((*batched[TMK_NKINDS]), S, KNOTS);                                     \
        TMK_LUT_SIG((*lut), S);                                                                \
        TMK_SPLINE_SIG((*spline[TMK_NKINDS]), S);                                              \
        TMK_SPLINE_BATCHED_SIG((*spline_batched[TMK_NKINDS]), S);                              \
        TMK_SAMPLE_SIG((*sample), S);                                                          \
        TMK_CURVE_SIG((*curve), S);                                                            \
    } name
TMK_KERNEL_PART(float, tmk_knots_f32, tmk_kernels_f32_part);
TMK_KERNEL_PART(double, tmk_knots_f64, tmk_kernels_f64_part);

/* One ISA's kernels. fused: its multiply-adds round once (avx2, avx512, neon) or twice (scalar,
 * sse2); the ISAs of one fusedness agree bit for bit (tmk.h), and the tests check this flag. */
typedef struct tmk_kernels {
    tmk_isa isa;
    int fused;
    const tmk_kernels_f32_part *f32;
    const tmk_kernels_f64_part *f64;
} tmk_kernels;

/* Table layout, shared by every ISA because a table outlives ISA selection: row i is
 * w_0(t_i) .. w_3(t_i) followed by d_j = w_j(t_{i+1}) - w_j(t_i), both rounded once from long
 * double, so one 32-byte (float) or 64-byte (double) load brings everything a sample needs and the
 * lerp is one FMA a weight. The last row has d = 0 and is never the base of an interpolation. */
#define TMK_LUT_ROW_WIDTH 8
#define TMK_LUT_ALIGN 64

/* Direct calls whose output is at least this many samples stream it with non-temporal stores:
 * 24 bytes a sample, so 2^21 samples move 48 MiB, well past any last-level cache a core sees
 * (measured with bench/, see README). */
#ifndef TMK_STREAM_MIN_N /* overridable for measuring where it belongs */
#define TMK_STREAM_MIN_N ((size_t)1 << 21)
#endif

/* Vectors a pass of the steady-state loops (scripts/ divides instruction counts by them): direct,
 * direct past TMK_STREAM_MIN_N, and the table. The batched loop's is VF_BATCH_UNROLL, per ISA. */
#define TMK_UNROLL_DIRECT 4
#define TMK_UNROLL_DIRECT_STREAM 2
#define TMK_UNROLL_LUT 2

/* Kernel tables, NULL-free only for the ISAs compiled in (TMK_HAVE_<ISA>). */
extern const tmk_kernels tmk_kernels_scalar;
extern const tmk_kernels tmk_kernels_sse2;
extern const tmk_kernels tmk_kernels_avx2;
extern const tmk_kernels tmk_kernels_avx512;
extern const tmk_kernels tmk_kernels_neon;

#ifdef __cplusplus
}
#endif

#endif /* TMK_KERNEL_ABI_H */
