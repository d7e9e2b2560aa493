// counts.hpp -- operation counts per sample, found by running the real code on a counting type.
#ifndef TMK_BENCH_COUNTS_HPP
#define TMK_BENCH_COUNTS_HPP
#include <string>
#include "tmk.h"

namespace tb {

// Per sample (per channel-sample for batched); broadcasts of the basis happen once per call and
// are left out.
struct OpCounts {
    double mul = 0, addsub = 0, fma = 0, minmax = 0, cvt = 0, load = 0, store = 0;
    // What a fused multiply-add unit must execute. Adds, min/max and conversions issue to other
    // pipes on current x86 and Arm cores, so the FMA bound does not charge them.
    double fma_class() const { return mul + fma; }
    // Every floating-point operation: what FMA ports execute where adds share them (issue 14).
    double fp_ops() const { return mul + addsub + fma; }
    // The counts of a machine without FMA: each fused op becomes one multiply and one add.
    double split_mul() const { return mul + fma; }
    double split_add() const { return addsub + fma; }
};

// A basis the library serves with kind k.
tmk_basis basis_of_kind(tmk_kind k);

OpCounts count_reference();                     // src/reference.c's expression, as written
OpCounts count_direct(tmk_kind k);              // kernels/body_*.h, direct strategy of kind k
OpCounts count_batched(tmk_kind k, size_t nch); // ... batched, per channel-sample
OpCounts count_table();                         // ... table strategy (clamp, index, lerp, dot)
OpCounts count_spline(tmk_kind k);              // ... spline_eval of kind k (clamp, segment, fetch, kind)
OpCounts count_spline_batched(tmk_kind k, size_t nch); // ... per channel-sample
OpCounts count_sample(size_t per_segment);      // ... spline_sample, per output (coefficients shared)
// ... the curve kernel (tmk_curve_eval), per point: for dim > 1 a quad of four coordinates counts
// as one operation (one load, one FMA, ...); dim 1 runs whole vectors of points, counted per point.
OpCounts count_curve(size_t dim, int nderiv);
OpCounts count_glm();                           // glm::catmullRom's formula, as written

// Checks that the counted code is the code the library runs: the reference template against
// tmk_eval_reference_f32, and the counted body of every kind against the scalar ISA's kernels
// (specialized and forced general; direct, batched, spline_eval and its batched form; the table,
// spline_sample and the curve kernel), bit for bit on random inputs. Returns "" when every check
// holds, else what drifted.
std::string check_counted_code();

} // namespace tb
#endif
