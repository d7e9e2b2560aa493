/* body.h -- instantiates body_tmpl.h for float (and double, where the ISA header has it) and the kernel table. */
/* The including file includes its vec_<isa>.h first, then defines TMK_SUFFIX (the ISA's lowercase
 * name). That header names its tmk_isa as VF_ISA and defines the float ops body_tmpl.h uses:
 *   vf, VF_LANES, vf_loadu, vf_storeu, vf_load_partial, vf_store_partial (n < VF_LANES lanes,
 *   never touching memory past them), vf_set1, vf_add, vf_sub, vf_mul, vf_div (correctly rounded,
 *   for the arc-length kernels), vf_fma (a*b + c) and
 *   vf_fnma (c - a*b), both fused exactly when VF_FUSED, vf_max_sel (a > b ? a : b, so b when
 *   either is NaN), vf_min_sel (a < b ? a : b), vf_lut_fetch (a table row a lane, transposed),
 *   vf_iota ({0, 1, 2, ...}), vf_trunc_offsets (off[i] = trunc(x_i) * step, returning trunc(x)),
 *   vf_fetch4 (lane i loads base[off[i] + 0..3], transposed), VF_HAS_STREAM with vf_stream and
 *   vf_stream_fence, vf_load1 (vf_loadu for a value that feeds one instruction), and optionally
 *   VF_BATCH_UNROLL and vf_trunc_offsets_shared (vf_trunc_offsets for offsets that every channel
 *   of a batched spline call reuses; VF_HAS_TRUNC_SHARED says the header has it);
 * and the same for double with vd_ / VD_ prefixes (VD_LANES, VD_HAS_STREAM, ...), and for the
 * arc-length builder (body_arclen_build.h) vd_sqrt (correctly rounded), vd_round32 (to float and
 * back, to nearest) and vd_put4 (vd_fetch4's inverse: lane i stores its four values at
 * base[off[i] + 0..3]). The body also
 * compiles as C++, so that the benchmark harness can instantiate it with a counting number type
 * (defining TMK_BODY_NO_TABLE, and the vd_ ops only if it wants the double kernels). Tails run the
 * same vector code on a partial vector, so a result never depends on where in the array its
 * sample sits. */

#include "kernel_abi.h"

#ifndef VF_BATCH_UNROLL
#define VF_BATCH_UNROLL 2
#endif
#if defined(VD_LANES) && !defined(VD_BATCH_UNROLL)
#define VD_BATCH_UNROLL VF_BATCH_UNROLL
#endif
/* Optional, per ISA header (the defaults below leave the code as written):
 * VF_FRESH: which multiply-add input body_tmpl.h loads fresh rather than copies (TMK_FRESH_NONE,
 *   TMK_FRESH_FACTOR or TMK_FRESH_ADDEND; see "Register copies" there); the header then has
 *   vf_fresh (a full-vector load the compiler keeps a register of its own, never a memory
 *   operand of the instruction that consumes it).
 * VF_PREP_AHEAD: the direct loop computes the shared part of all four vectors (the weights)
 *   before it applies any, rather than one vector after another: the same operations, ordered so
 *   that a core with a small reorder window finds them ready (NEON; with 16 registers it spills).
 * And likewise VD_FRESH, VD_PREP_AHEAD (default: the VF_ value). */
#define TMK_FRESH_NONE 0
#define TMK_FRESH_FACTOR 1
#define TMK_FRESH_ADDEND 2
#ifndef VF_FRESH
#define VF_FRESH TMK_FRESH_NONE
#endif
#if defined(VD_LANES) && !defined(VD_FRESH)
#define VD_FRESH VF_FRESH
#endif
#ifndef VF_PREP_AHEAD
#define VF_PREP_AHEAD 0
#endif
#if defined(VD_LANES) && !defined(VD_PREP_AHEAD)
#define VD_PREP_AHEAD VF_PREP_AHEAD
#endif
#ifndef VF_HAS_TRUNC_SHARED
#define vf_trunc_offsets_shared vf_trunc_offsets
#endif
#ifndef VD_HAS_TRUNC_SHARED
#define vd_trunc_offsets_shared vd_trunc_offsets
#endif

#define T_SFX f32
#include "body_tmpl.h"
#undef T_SFX

#ifdef VD_LANES
#define T_SFX f64
#include "body_tmpl.h"
#undef T_SFX
#endif

#ifndef TMK_BODY_NO_TABLE
#ifndef VD_LANES
#error "a kernel table needs the double ops (vd_*) too"
#endif
#include "body_arclen_build.h"
const tmk_kernels TMK_XCAT(tmk_kernels_, TMK_SUFFIX) = {
    VF_ISA,
    VF_FUSED,
    &TMK_XCAT(tmk_part_f32_, TMK_SUFFIX),
    &TMK_XCAT(tmk_part_f64_, TMK_SUFFIX),
    TMK_XCAT(tmk_arclen_stage_, TMK_SUFFIX),
};
#endif
