/* body.h -- instantiates body_tmpl.h for float (and double, where the ISA header has it) and the kernel table. */
/* The including file includes its vec_<isa>.h first, then defines TMK_SUFFIX (the ISA's lowercase
 * name). That header names its tmk_isa as VF_ISA and defines the float ops body_tmpl.h uses:
 * vf, VF_LANES, vf_loadu, vf_storeu, vf_load_partial, vf_store_partial, vf_set1, vf_add, vf_sub,
 * vf_mul, vf_fma (a*b+c, fused exactly when VF_FUSED), vf_max_sel (a > b ? a : b, so b when
 * either is NaN), vf_min_sel (a < b ? a : b), vf_lut_fetch, VF_HAS_STREAM with vf_stream /
 * vf_stream_fence, vf_iota ({0, 1, 2, ...}), vf_trunc_offsets (off[i] = trunc(x_i) * step, returning
 * trunc(x) as floats), vf_fetch4 (lane i loads base[off[i] + 0..3]), and optionally VF_BATCH_UNROLL; and the same for double with vd_ / VD_
 * prefixes when it defines VD_LANES. The body also compiles as C++, so that the benchmark harness
 * can instantiate it with a counting number type. Tails run the same vector code on a partial
 * vector, so a result never depends on where in the array its sample sits. */

#include "../src/internal.h"

#ifndef VF_BATCH_UNROLL
#define VF_BATCH_UNROLL 2
#endif

#define T_S float
#define T_V vf
#define T_L VF_LANES
#define T_O(op) vf_##op
#define T_SFX f32
#define T_STREAM VF_HAS_STREAM
#define T_KNOTS tmk_knots_f32
#define T_BATCH_UNROLL VF_BATCH_UNROLL
#include "body_tmpl.h"
#undef T_S
#undef T_V
#undef T_L
#undef T_O
#undef T_SFX
#undef T_STREAM
#undef T_KNOTS
#undef T_BATCH_UNROLL

#ifdef VD_LANES
#ifndef VD_BATCH_UNROLL
#define VD_BATCH_UNROLL VF_BATCH_UNROLL
#endif
#define T_S double
#define T_V vd
#define T_L VD_LANES
#define T_O(op) vd_##op
#define T_SFX f64
#define T_STREAM VD_HAS_STREAM
#define T_KNOTS tmk_knots_f64
#define T_BATCH_UNROLL VD_BATCH_UNROLL
#include "body_tmpl.h"
#undef T_S
#undef T_V
#undef T_L
#undef T_O
#undef T_SFX
#undef T_STREAM
#undef T_KNOTS
#undef T_BATCH_UNROLL
#define TMK_F64_(name) TMK_CAT_(tmk_##name##_f64, TMK_SUFFIX)
#else
#define TMK_F64_(name) NULL
#endif

#define TMK_CAT2_(a, b) a##_##b
#define TMK_CAT_(a, b) TMK_CAT2_(a, b)
#define TMK_F32_(name) TMK_CAT_(tmk_##name##_f32, TMK_SUFFIX)

#ifndef TMK_BODY_NO_TABLE
const tmk_kernels TMK_CAT_(tmk_kernels, TMK_SUFFIX) = {
    VF_ISA,
    TMK_F32_(direct), TMK_F32_(batched), TMK_F32_(lut),
    TMK_F64_(direct), TMK_F64_(batched), TMK_F64_(lut),
    TMK_F32_(spline), TMK_F32_(spline_batched), TMK_F32_(sample),
    TMK_F64_(spline), TMK_F64_(spline_batched), TMK_F64_(sample),
};
#endif
