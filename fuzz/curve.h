/* curve.h -- what the curve and arc-length drivers' files share: their create calls (curve_create.c), the model of tmk_curve_create (curve_model.c), the exact arc length (arclen_model.c) and the memory of a call (curve_layout.c). */
#ifndef TMK_FUZZ_CURVE_H
#define TMK_FUZZ_CURVE_H

#include "fuzz.h"

/* A create call as the driver makes it: the spec and points as passed (spec or points may be
 * NULL), and avail, the elements that really exist at points (a call whose checks must refuse
 * it before reading the points may claim more). */
typedef struct cm_call {
    const tmk_curve_spec *spec;
    const fz_prec *prec; /* the points' element type: create_f32 or create_f64 */
    const void *points;
    size_t npoints, stride, avail;
    int curve_null; /* the curve argument is NULL */
} cm_call;

/* What tmk.h says the call returns, in its order of checks. alt: another status that is also
 * right (-1: none) -- TMK_ERR_INVALID where a Catmull-Rom gap with alpha > 0 is not 0 but its
 * square underflows double, the precision create computes it in. readable: the status needs no
 * point beyond avail, so the call may be made. nseg: the segment count when the shape fits. */
typedef struct cm_verdict {
    tmk_status want;
    int alt, readable;
    size_t nseg;
} cm_verdict;

cm_verdict cm_create_status(const cm_call *k);

#define CM_DIM TMK_CURVE_MAX_DIM

/* One segment of a curve the model accepts: a[d][r] the exact coefficient of tau^r of coordinate
 * d (from the points in real arithmetic, rounded once to long double; Catmull-Rom within err[d][r],
 * the model's own rounding, which the checks add to their slack), k[d][j] its four points (the
 * basis kind's k_j), applies[o]: the conditions of tmk.h's bound hold for order o when the curve
 * is evaluated in ep (gaps and D_i normal and finite for alpha > 0, the nonzero exact
 * coefficients normal and finite in ep; the basis kind also the segment contract's domain). */
typedef struct cm_segment {
    long double a[CM_DIM][4], err[CM_DIM][4], k[CM_DIM][4];
    int applies[3];
} cm_segment;

void cm_segment_of(const cm_call *k, size_t nseg, size_t s, const fz_prec *ep, cm_segment *out);
/* What order o of coordinate d must be at tau when evaluated in ep: tc_curve (built-in kinds) or
 * tc_curve_basis on the segment, with the model's own error in the slack. */
tc_expect cm_expect(const cm_segment *g, const tmk_curve_spec *sp, const fz_prec *ep, int o, size_t d,
                    long double tau);

/* ---- A case's create call (curve_create.c) -------------------------------------------------- */

typedef tmk_status (*cc_create_fn)(const tmk_curve_spec *spec, const void *points, size_t npoints,
                                   size_t stride, tmk_curve **curve);
/* tmk_curve_create_f32 / _f64 through that signature. */
tmk_status cc_create_f32(const tmk_curve_spec *spec, const void *points, size_t npoints, size_t stride,
                         tmk_curve **curve);
tmk_status cc_create_f64(const tmk_curve_spec *spec, const void *points, size_t npoints, size_t stride,
                         tmk_curve **curve);

/* The create call a case makes (the points are the case's pts[0]). */
typedef struct cc_create {
    tmk_curve_spec spec;    /* basis resolved: &c->m, NULL, or a NaN basis (kinds that ignore it) */
    int null_create;        /* 0, or 1 spec / 2 points / 3 curve passed as NULL */
    size_t npoints, stride; /* as passed */
    size_t avail;           /* point elements allocated: all (N-1)*stride + dim, or a few */
    int pmode, inject;
    int held;               /* every point element exists (avail = (N-1)*stride + dim) */
    cm_verdict verdict;     /* the model's create status and nseg (set by the driver) */
} cc_create;

/* dim for sizes and layouts when the spec's is out of range (the call refuses it first). */
size_t cc_dim(const cc_create *x);
/* The spec, the point count and the stride of a curve of precision cp; then (after whatever the
 * driver reads between them) its points. */
void cc_decode_spec(fz_src *r, fz_case *c, const fz_prec *cp, cc_create *x);
void cc_decode_points(fz_src *r, fz_case *c, const fz_prec *cp, cc_create *x);
/* c->n parameters u into c->t in mode umode (0..5) over nseg segments. */
void cc_decode_u(fz_src *r, fz_case *c, int umode, size_t nseg);
/* The model's view of the create call (on the pristine points). */
cm_call cc_model_call(const fz_case *c, const fz_prec *cp, const cc_create *x);
/* After the driver's own fields: the points, the model's verdict, u (c->n of them, in umode). */
void cc_decode_rest(fz_src *r, fz_case *c, const fz_prec *cp, cc_create *x, int umode);
/* Prints the create call (TMK_FUZZ_VERBOSE and failure reports). */
void cc_describe(const fz_case *c, const fz_prec *cp, const cc_create *x);
/* The create call on guarded points, checked (status, *curve, points untouched and copied,
 * shape); the curve or NULL. */
tmk_curve *cc_run_create(const fz_case *c, const fz_prec *cp, cc_create_fn create, const cc_create *x);

/* ---- The exact arc length (arclen_model.c) -------------------------------------------------- */

/* A curve the model accepts, for the arc-length checks: per segment the exact coefficients
 * a[s][d][r] (curve_model.c), the speed scale sum_d sum_r r |a_dr|, tmk_curve_eval's bound (plus
 * slack) of each order and coordinate in the call's precision; the exact arc lengths from u = 0 to
 * each joint, the total, mag (the sum of |a| over segments, coordinates and powers: contract.h's
 * scale of the quadrature's own rounding); applies: tmk_curve_eval's conditions hold for orders 0
 * and 1 on every segment (the arc-length bounds assume them). */
#define AM_EXTREMA 3 /* the speed's minima and maxima a segment splits_of looks for */
#define AM_SPLITS (AM_EXTREMA + 2 * CM_DIM) /* and each coordinate's roots of C' */
typedef struct am_curve {
    size_t nseg, dim;
    long double (*a)[CM_DIM][4];
    long double *scale, (*bound)[3][CM_DIM];
    long double *prefix, length, mag;
    long double (*split)[AM_SPLITS]; /* per segment, where its speed has a minimum or maximum or may kink */
    int *nsplit;
    int applies;
} am_curve;

void am_build(const cm_call *k, size_t nseg, const fz_prec *ep, am_curve *m);
void am_free(am_curve *m);
/* The exact arc length from 0 to u (clamped as tmk_curve_eval; NaN: NaN). */
long double am_length_at(const am_curve *m, long double u);
/* The speed |C'| of segment s at tau; the larger one-sided speed over [u - h, u + h]. */
long double am_speed(const am_curve *m, size_t s, long double tau);
long double am_speed_near(const am_curve *m, long double u, long double h);
/* The u in [0, nseg] whose arc length is x in [0, length]: the smallest (side 0) or largest
 * (side 1) where the curve stands still. */
long double am_u_at(const am_curve *m, long double x, int side);
/* Order o (0..2) of coordinate d of segment s at tau, exact. */
long double am_value(const am_curve *m, size_t s, int o, size_t d, long double tau);
/* The range [lo, hi] of order o of coordinate d over u in [u0, u1] (joints included: either
 * side's value), and the largest tmk_curve_eval bound (with slack) of the segments it spans. */
void am_range(const am_curve *m, int o, size_t d, long double u0, long double u1, long double *lo,
              long double *hi, long double *bound);

/* ---- An evaluation's memory (curve_layout.c) ------------------------------------------------ */

/* The regions of one evaluation: out[0..2] (one per order) and u, each in one of up to four
 * guarded blocks. */
enum { CL_U = 3, CL_NREG = 4 };
/* Where the regions lie: each in a block of its own; the orders interleaved in one block (in the
 * order perm names, gaps[k] elements after the k-th); u beside an output (after it, before it, or
 * in the padding after its first point); one region (mv_from) moved onto another (mv_to) by
 * mv_shift elements (an overlap or a near miss; LONG_MIN: just past the target's end, or just
 * before its start, as perm says), in the separate or (perm odd) interleaved layout. */
enum { LAY_SEPARATE, LAY_INTERLEAVED, LAY_U_BESIDE, LAY_MOVED };
#define CL_MAX_ELEMS ((size_t)1 << 20) /* the most elements a case allocates for points or outputs */

typedef struct cl_shape {
    size_t n, dim, out_stride; /* u's elements; outputs of n points of dim coordinates */
    int nout;                  /* output regions: nderiv + 1, in 1..3 */
    int lay, perm, gaps[3], mv_from, mv_to;
    long mv_shift;
    unsigned off_u, off_out;   /* guard elements before u's block and the others */
} cl_shape;

/* Each region's block (-1: none) and first element, footprint, and each block's length. */
typedef struct cl_lay {
    int blk[CL_NREG];
    long pos[CL_NREG];
    size_t fp[CL_NREG], blen[CL_NREG];
    int used[CL_NREG]; /* the block holds a region (perhaps of no elements) */
} cl_lay;

/* Lays the regions out. full: the call gets past its size checks, so every output gets its whole
 * footprint, (n-1)*out_stride + dim elements (else dim: the call must touch none). 0 when that is
 * more than a case holds. */
int cl_lay_out(const cl_shape *sh, int full, cl_lay *L);
/* Marks, per element of each block (own[b], calloc'd), the region that owns it, 1 + region:
 * u's n elements, out[o]'s i*out_stride + d for d < dim. Returns 1 when some element would be
 * owned twice: the overlap tmk.h refuses (found element by element, not by the library's
 * arithmetic). */
int cl_mark(const cl_shape *sh, const cl_lay *L, uint8_t *own[CL_NREG]);

/* One call's memory: the blocks (canaries, then u's values), their snapshots, region pointers. */
typedef struct cl_mem {
    gbuf g[CL_NREG];
    unsigned char *snap[CL_NREG];
    void *ptr[CL_NREG];
} cl_mem;

void cl_mem_make(const fz_prec *p, const cl_shape *sh, const cl_lay *L, const void *u, cl_mem *M);
/* Aborts when an element that no output owns changed (own NULL: when any element changed). */
void cl_mem_check(const fz_prec *p, const cl_lay *L, const cl_mem *M, uint8_t *const own[CL_NREG],
                  const char *what);
/* Frees the blocks, checking their guards. */
void cl_mem_free(const cl_lay *L, cl_mem *M);
/* The shift of a moved region (byte shb): exact, within a point, whole points, whole points plus
 * dim (interleaving, valid), the common decoding's ov_shift, or LONG_MIN (just past the target). */
long cl_shift(uint8_t shb, long ov_shift, size_t out_stride, size_t dim);
/* The orders' outputs gathered into g: point i's order o at (i * nout + o) * dim. */
void cl_gather(const fz_prec *p, const cl_shape *sh, const cl_mem *M, void *g);

#endif /* TMK_FUZZ_CURVE_H */
