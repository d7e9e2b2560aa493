/* internal.h -- what only src/ shares: the table object, CPU detection, per-suffix helpers of the entry points. */
#ifndef TMK_INTERNAL_H
#define TMK_INTERNAL_H

#include <math.h>
#include "testing.h"

struct tmk_lut {
    tmk_basis basis;
    size_t entries;
    double weight_error;
    float *rows_f32;  /* entries * TMK_LUT_ROW_WIDTH floats, TMK_LUT_ALIGN-aligned */
    double *rows_f64; /* the same rows in double */
};

/* cpu.c: 1 if this CPU and OS can run isa's kernels (whether compiled in or not). */
int tmk_cpu_supports(tmk_isa isa);

/* dispatch.c: the kernels for create's table builders, whose results do not depend on the ISA:
 * the active ones once resolved (scalar's where TMK_ISA named one that cannot run), else the best
 * this CPU runs, without resolving: create is not a dispatched call, so TMK_ISA and
 * tmk_isa_select still decide at the first one. */
const tmk_kernels *tmk_build_kernels(void);

/* For templates over the element suffix: nextafter of the type, and the largest per_segment whose
 * sample numbers j are exact in it (t = j * (1/per_segment)). */
#define tmk_nextafter_f32 nextafterf
#define tmk_nextafter_f64 nextafter
#define TMK_SAMPLE_MAX_f32 ((size_t)1 << 24)
#define TMK_SAMPLE_MAX_f64 ((size_t)1 << 53)

/* nseg_down and last_down for the spline and curve kernels: x (< 2^31, so exact in double)
 * rounded down to the element type, so that clamping a parameter never rounds up past a segment. */
static inline float tmk_round_down_f32(size_t x)
{
    float f = (float)x;
    if ((double)f > (double)x) f = nextafterf(f, 0.0f);
    return f;
}
static inline double tmk_round_down_f64(size_t x) { return (double)x; }

#endif /* TMK_INTERNAL_H */
