// arclen_check.h -- the arc-length rows' checks and accuracy figures (arclen_check.c): tests/arclen_ref.h's long double reference against tests/contract.h's bounds.
#ifndef TMK_BENCH_ARCLEN_CHECK_H
#define TMK_BENCH_ARCLEN_CHECK_H
#include <stddef.h>
#include "tmk.h"

#ifdef __cplusplus
extern "C" {
#endif

// The exact curve of npoints interleaved points (float pf or double pd, dim a point) of spec sp.
typedef struct tb_arclen_ref tb_arclen_ref;
tb_arclen_ref *tb_arclen_ref_new(const tmk_curve_spec *sp, const float *pf, const double *pd, size_t npoints);
void tb_arclen_ref_free(tb_arclen_ref *r);
double tb_arclen_ref_length(const tb_arclen_ref *r);
// Every stride-th i of n: the worst |L(u[i]) - s[i]| over tc_arclen_u's bound plus its slack in
// precision f64 or f32 (s clamped to [0, length]; INFINITY where the verdict fails otherwise, as
// a NaN u for a number s). <= 1: within the contract.
double tb_arclen_u_worst(const tb_arclen_ref *r, int f64, const void *s, const void *u, size_t n, size_t stride);
// Every stride-th i of n: the worst |s[i] - L(u[i])| over tc_arclen_at's bound plus its slack
// (u clamped to [0, nseg] as tmk_curve_eval; INFINITY where the verdict fails otherwise).
double tb_arclen_at_worst(const tb_arclen_ref *r, int f64, const void *u, const void *s, size_t n, size_t stride);
// The same for nout points of dim sampled at arc lengths i length / (nout - 1) (interleaved, out
// stride dim): the distance from the exact curve at the exact root, over tc_arclen_sample's bound.
double tb_arclen_sample_worst(const tb_arclen_ref *r, int f64, const void *out, size_t nout, size_t stride);
// The spacing error of n points at parameters u (float, ascending): the largest |gap - mean gap|
// over the mean gap, the gaps the exact arc length between consecutive points.
double tb_spacing_error(const tb_arclen_ref *r, const float *u, size_t n);

#ifdef __cplusplus
}
#endif
#endif
