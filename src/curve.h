/* curve.h -- what the curve sources share: the curve object, strided-output overlap tests, the arc-length hooks. */
#ifndef TMK_CURVE_H
#define TMK_CURVE_H

#include "internal.h"

/* The block create allocates is aligned so that a float segment (4 rows of a quad) is one
 * cache line. */
#define TMK_CURVE_ALIGN 64

struct tmk_curve {
    tmk_curve_kind kind;
    tmk_curve_ends ends;
    size_t dim, pad, nseg;
    double *coef_f64; /* nseg * 4 * pad, layout of TMK_CURVE_SIG (kernels/kernel_abi.h) */
    float *coef_f32;  /* the same, rounded to float */
    struct tmk_arclen *arclen; /* TMK_CURVE_ARC_LENGTH: the tables of curve_arclen.c, else NULL */
};

/* n points of dim elements of esz bytes, stride elements apart, from p: an output of the curve
 * calls. */
typedef struct tmk_points_span {
    const void *p;
    size_t n, stride, dim, esz;
} tmk_points_span;
/* Whether a's elements share a byte with [lo, lo + len). */
int tmk_points_meet_range(const tmk_points_span *a, const void *lo, size_t len);
/* Whether two spans of the same shape share a byte. */
int tmk_points_meet_points(const tmk_points_span *a, const tmk_points_span *b);
/* tmk_curve_eval's checks after its NULL checks (nderiv, out_stride, out[o], sizes, overlaps
 * with in -- n elements of esz bytes, or NULL -- and between the orders). */
tmk_status tmk_curve_check_out(const tmk_curve *curve, const void *in, size_t esz, size_t n,
                               int nderiv, void *const *out, size_t out_stride);

/* The arc-length tables (kernel_abi.h's layout), built by curve_arclen.c. */
struct tmk_arclen {
    double length;
    size_t bytes;
    float *rows32;
    double *rows64;
    tmk_arclen_cell_f32 *grid32;
    tmk_arclen_cell_f64 *grid64;
    uint32_t *ugrid;
    tmk_arclen_f32 t32;
    tmk_arclen_f64 t64;
    uint32_t first[]; /* nseg + 1, shared: both tables have the same pieces */
};

/* curve_arclen.c: builds curve->arclen from the double coefficients (TMK_OK, or TMK_ERR_NOMEM with
 * nothing allocated); curve_arclen_api.c: frees it. */
tmk_status tmk_curve_arclen_build(tmk_curve *curve);
void tmk_curve_arclen_free(tmk_curve *curve);

#endif /* TMK_CURVE_H */
