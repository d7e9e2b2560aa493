/* curve.c -- curve objects: argument checks, per-segment power-basis coefficients in double, and the dispatched evaluation. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "curve.h"

/* ---- reading points ------------------------------------------------------------------------- */

/* The caller's points, either element type, read as double (exact for float). */
typedef struct pts {
    const float *f;
    const double *d;
    size_t n, stride, dim;
} pts;

static inline double pt(const pts *p, size_t i, size_t d)
{
    return p->f ? (double)p->f[i * p->stride + d] : p->d[i * p->stride + d];
}

/* ---- shapes --------------------------------------------------------------------------------- */

/* nseg for the kind and ends, or 0 when npoints does not fit the kind's rule. */
static size_t segments_for(const tmk_curve_spec *sp, size_t n)
{
    switch (sp->kind) {
    case TMK_CURVE_CATMULL_ROM:
        if (sp->ends == TMK_ENDS_OPEN) return n >= 4 ? n - 3 : 0;
        if (sp->ends == TMK_ENDS_THROUGH) return n >= 2 ? n - 1 : 0;
        return n >= 3 ? n : 0;
    case TMK_CURVE_BSPLINE:
        if (sp->ends == TMK_ENDS_CLOSED) return n >= 3 ? n : 0;
        return n >= 4 ? n - 3 : 0;
    case TMK_CURVE_BEZIER:
        if (sp->ends == TMK_ENDS_OPEN) return n >= 4 && n % 3 == 1 ? (n - 1) / 3 : 0;
        return n >= 3 && n % 3 == 0 ? n / 3 : 0;
    case TMK_CURVE_HERMITE:
        if (n < 4 || n % 2 != 0) return 0;
        return sp->ends == TMK_ENDS_OPEN ? n / 2 - 1 : n / 2;
    case TMK_CURVE_BASIS:
        if (n < 4) return 0;
        if (sp->ends == TMK_ENDS_OPEN) return (n - 4) % sp->step == 0 ? (n - 4) / sp->step + 1 : 0;
        return n % sp->step == 0 ? n / sp->step : 0;
    }
    return 0;
}

/* |p_{i+1} - p_i|^2 (indices modulo n), the squared norm the centripetal knots come from. */
static double gap2(const pts *p, size_t i)
{
    const size_t j = i + 1 == p->n ? 0 : i + 1;
    double s = 0.0;
    for (size_t d = 0; d < p->dim; d++) {
        const double x = pt(p, j, d) - pt(p, i, d);
        s += x * x;
    }
    return s;
}

/* The differences p_{i+1} - p_i a Catmull-Rom segment uses (i for segment s), or SIZE_MAX where
 * THROUGH reflects an end (the reflected difference equals its neighbour, no gap of its own). */
static void cr_gaps(tmk_curve_ends ends, size_t n, size_t s, size_t g[3])
{
    if (ends == TMK_ENDS_OPEN) {
        g[0] = s, g[1] = s + 1, g[2] = s + 2;
    } else if (ends == TMK_ENDS_CLOSED) {
        g[0] = (s + n - 1) % n, g[1] = s, g[2] = (s + 1) % n;
    } else {
        g[0] = s == 0 ? SIZE_MAX : s - 1, g[1] = s, g[2] = s + 2 > n - 1 ? SIZE_MAX : s + 1;
    }
}

/* ---- coefficients ---------------------------------------------------------------------------- */

/* D = |delta|^alpha from |delta|^2, with the common alphas exact and cheap. */
static double knot_gap(double g2, double alpha)
{
    if (alpha == 0.0) return 1.0;
    if (alpha == 0.5) return sqrt(sqrt(g2));
    if (alpha == 1.0) return sqrt(g2);
    return pow(g2, 0.5 * alpha);
}

/* Catmull-Rom segment s: the Hermite cubic from P1 to P2 with tangents T1 = D1 m1, T2 = D1 m2 in
 * the cancellation-free form of tmk.h (positive weights on the differences d0 = P1 - P0,
 * d1 = P2 - P1, d2 = P3 - P2). a3 = T1 + T2 - 2 d1, a2 = 3 d1 - 2 T1 - T2, a1 = T1, a0 = P1. */
static void cr_segment(const pts *p, tmk_curve_ends ends, size_t s, const double D[3],
                       double a[4][TMK_CURVE_MAX_DIM])
{
    const size_t n = p->n;
    size_t g[3];
    cr_gaps(ends, n, s, g);
    /* The segment's first point and the points after it (modulo n). */
    const size_t i1 = ends == TMK_ENDS_OPEN ? s + 1 : s, i2 = (i1 + 1) % n;
    const double w10 = D[1] * D[1] / (D[0] * (D[0] + D[1])), w11 = D[0] / (D[0] + D[1]);
    const double w21 = D[2] / (D[1] + D[2]), w22 = D[1] * D[1] / (D[2] * (D[1] + D[2]));
    for (size_t d = 0; d < p->dim; d++) {
        const double P1 = pt(p, i1, d), d1 = pt(p, i2, d) - P1;
        const double d0 = g[0] == SIZE_MAX ? d1 : P1 - pt(p, g[0], d);
        const double d2 = g[2] == SIZE_MAX ? d1 : pt(p, (g[2] + 1) % n, d) - pt(p, i2, d);
        const double T1 = w10 * d0 + w11 * d1, T2 = w21 * d1 + w22 * d2;
        a[0][d] = (T1 + T2) - 2.0 * d1;
        a[1][d] = 3.0 * d1 - (2.0 * T1 + T2);
        a[2][d] = T1;
        a[3][d] = P1;
    }
}

/* a = M q for control points q_j = p[idx[j]]: rows r = 0..3 give a3..a0 (tmk_basis order). For an
 * affine basis (rows 0..2 summing to 0 over the point columns, row 3 to 1) the points enter as
 * differences from the reference point ref, so the coefficients do not carry the points' absolute
 * size; tangent columns (Hermite) are vectors and enter as they are. */
static void matrix_segment(const pts *p, const double M[4][4], const size_t idx[4], int affine,
                           int ref, unsigned tangents, double a[4][TMK_CURVE_MAX_DIM])
{
    for (size_t d = 0; d < p->dim; d++) {
        const double r0 = affine ? pt(p, idx[ref], d) : 0.0;
        double q[4];
        for (int j = 0; j < 4; j++) q[j] = (tangents >> j & 1u) ? pt(p, idx[j], d) : pt(p, idx[j], d) - r0;
        for (int r = 0; r < 4; r++) {
            const double v = M[r][0] * q[0] + M[r][1] * q[1] + M[r][2] * q[2] + M[r][3] * q[3];
            a[r][d] = r == 3 ? r0 + v : v;
        }
    }
}

static const double bezier_m[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
static const double hermite_m[4][4] = {{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}};
static const double bspline_m[4][4] = {{-1 / 6.0, 3 / 6.0, -3 / 6.0, 1 / 6.0},
                                       {3 / 6.0, -6 / 6.0, 3 / 6.0, 0},
                                       {-3 / 6.0, 0, 3 / 6.0, 0},
                                       {1 / 6.0, 4 / 6.0, 1 / 6.0, 0}};

/* The clamped cubic B-spline (knots 0,0,0,0,1,...,K,K,K,K with K = nseg) on span s = [s, s+1]:
 * the power-basis matrix of its control points p_s .. p_{s+3}, from the Bezier points of the
 * span (blossoms b(s,s,s), b(s,s,s+1), b(s,s+1,s+1), b(s+1,s+1,s+1) by de Boor's recurrence on
 * unit control values; the weights are convex, so nothing cancels). */
static void clamped_span(size_t nseg, size_t s, double M[4][4])
{
    double T[8]; /* knots m-3 .. m+4 around the span's knot m = s + 3 */
    for (int i = 0; i < 8; i++) {
        const double k = (double)s + (double)i - 3.0;
        T[i] = k < 0.0 ? 0.0 : k > (double)nseg ? (double)nseg : k;
    }
    /* T[3] = s, T[4] = s + 1; control point j (0..3) is p_{s+j}, knot index of p_{s+j} is j. */
    double B[4][4];
    const double a = (double)s, b = (double)s + 1.0;
    const double args[4][3] = {{a, a, a}, {a, a, b}, {a, b, b}, {b, b, b}};
    for (int k = 0; k < 4; k++) {
        double w[4][4]; /* w[i][j]: weight of control point j in the de Boor point i */
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) w[i][j] = i == j;
        for (int lev = 1; lev <= 3; lev++) {
            const double u = args[k][lev - 1];
            for (int i = 3; i >= lev; i--) {
                /* de Boor point i at this level from points i-1 and i: knots T[i] .. T[i+4-lev]. */
                const double lo = T[i], hi = T[i + 4 - lev], al = hi > lo ? (u - lo) / (hi - lo) : 0.0;
                for (int j = 0; j < 4; j++) w[i][j] = (1.0 - al) * w[i - 1][j] + al * w[i][j];
            }
        }
        for (int j = 0; j < 4; j++) B[k][j] = w[3][j];
    }
    for (int j = 0; j < 4; j++) {
        M[0][j] = (B[3][j] - B[0][j]) + 3.0 * (B[1][j] - B[2][j]);
        M[1][j] = 3.0 * ((B[0][j] - B[1][j]) + (B[2][j] - B[1][j]));
        M[2][j] = 3.0 * (B[1][j] - B[0][j]);
        M[3][j] = B[0][j];
    }
}

/* Coefficients of every segment into c64 (4 rows of pad an segment, padding zero). */
static void build(const tmk_curve_spec *sp, const pts *p, size_t nseg, size_t pad, double *c64)
{
    const size_t n = p->n;
    double a[4][TMK_CURVE_MAX_DIM];
    memset(c64, 0, nseg * 4 * pad * sizeof(double));
    double D[3] = {1.0, 1.0, 1.0};
    size_t gprev[3] = {SIZE_MAX, SIZE_MAX, SIZE_MAX};
    for (size_t s = 0; s < nseg; s++) {
        size_t idx[4];
        switch (sp->kind) {
        case TMK_CURVE_CATMULL_ROM: {
            size_t g[3];
            cr_gaps(sp->ends, n, s, g);
            if (g[1] == SIZE_MAX) g[1] = 0;
            const size_t gg[3] = {g[0] == SIZE_MAX ? g[1] : g[0], g[1], g[2] == SIZE_MAX ? g[1] : g[2]};
            /* Each gap's D once: the window slides by one gap a segment. */
            double Dn[3];
            for (int k = 0; k < 3; k++) {
                int found = 0;
                for (int q = 0; q < 3 && !found; q++)
                    if (gprev[q] == gg[k]) Dn[k] = D[q], found = 1;
                if (!found) Dn[k] = knot_gap(gap2(p, gg[k]), sp->alpha);
            }
            memcpy(D, Dn, sizeof D);
            memcpy(gprev, gg, sizeof gprev);
            cr_segment(p, sp->ends, s, D, a);
            break;
        }
        case TMK_CURVE_BSPLINE:
            if (sp->ends == TMK_ENDS_THROUGH) {
                double M[4][4];
                clamped_span(nseg, s, M);
                for (int j = 0; j < 4; j++) idx[j] = s + (size_t)j;
                matrix_segment(p, M, idx, 1, 1, 0u, a);
            } else {
                for (int j = 0; j < 4; j++)
                    idx[j] = sp->ends == TMK_ENDS_OPEN ? s + (size_t)j : (s + n - 1 + (size_t)j) % n;
                matrix_segment(p, bspline_m, idx, 1, 1, 0u, a);
            }
            break;
        case TMK_CURVE_BEZIER:
            for (int j = 0; j < 4; j++) idx[j] = (3 * s + (size_t)j) % n;
            matrix_segment(p, bezier_m, idx, 1, 0, 0u, a);
            break;
        case TMK_CURVE_HERMITE:
            /* columns in point order: p_{2s}, m_{2s+1}, p_{2s+2}, m_{2s+3} */
            for (int j = 0; j < 4; j++) idx[j] = (2 * s + (size_t)j) % n;
            matrix_segment(p, hermite_m, idx, 1, 0, 0xAu, a);
            break;
        case TMK_CURVE_BASIS:
            for (int j = 0; j < 4; j++) idx[j] = (s * sp->step + (size_t)j) % n;
            matrix_segment(p, (const double(*)[4])sp->basis->m, idx, 0, 0, 0u, a);
            break;
        }
        double *c = c64 + s * 4 * pad;
        for (int r = 0; r < 4; r++)
            for (size_t d = 0; d < p->dim; d++) c[(size_t)r * pad + d] = a[r][d];
    }
}

/* ---- create ----------------------------------------------------------------------------------- */

static tmk_status create(const tmk_curve_spec *sp, const float *pf, const double *pd, size_t npoints,
                         size_t stride, tmk_curve **curve)
{
    if (curve) *curve = NULL;
    if (!sp || (!pf && !pd) || !curve) return TMK_ERR_NULL;
    if ((unsigned)sp->kind > (unsigned)TMK_CURVE_BASIS || (unsigned)sp->ends > (unsigned)TMK_ENDS_CLOSED)
        return TMK_ERR_INVALID;
    if (sp->kind == TMK_CURVE_BASIS && !sp->basis) return TMK_ERR_NULL;
    if (sp->dim < 1 || sp->dim > TMK_CURVE_MAX_DIM || stride < sp->dim ||
        (sp->flags & ~TMK_CURVE_ARC_LENGTH) != 0u)
        return TMK_ERR_INVALID;
    if (sp->kind == TMK_CURVE_CATMULL_ROM && !(sp->alpha >= 0.0 && sp->alpha <= 1.0)) return TMK_ERR_INVALID;
    if (sp->ends == TMK_ENDS_THROUGH && sp->kind != TMK_CURVE_CATMULL_ROM && sp->kind != TMK_CURVE_BSPLINE)
        return TMK_ERR_INVALID;
    if (sp->kind == TMK_CURVE_BASIS && sp->step == 0) return TMK_ERR_SIZE;
    const size_t esz = pf ? sizeof(float) : sizeof(double);
    const size_t nseg = segments_for(sp, npoints);
    if (nseg == 0 || nseg > INT32_MAX) return TMK_ERR_SIZE;
    if ((npoints - 1) > (PTRDIFF_MAX / esz - sp->dim) / stride) return TMK_ERR_SIZE;
    const pts p = {pf, pd, npoints, stride, sp->dim};
    for (size_t i = 0; i < npoints; i++)
        for (size_t d = 0; d < sp->dim; d++)
            if (!isfinite(pt(&p, i, d))) return TMK_ERR_DOMAIN;
    if (sp->kind == TMK_CURVE_BASIS)
        for (int r = 0; r < 4; r++)
            for (int j = 0; j < 4; j++)
                if (!isfinite(sp->basis->m[r][j])) return TMK_ERR_DOMAIN;
    if (sp->kind == TMK_CURVE_CATMULL_ROM && sp->alpha > 0.0) {
        /* Every gap a segment uses: all n - 1 (OPEN, THROUGH) or n (CLOSED) of them. */
        const size_t ngaps = sp->ends == TMK_ENDS_CLOSED ? npoints : npoints - 1;
        for (size_t i = 0; i < ngaps; i++)
            if (!(gap2(&p, i) > 0.0)) return TMK_ERR_INVALID;
    }
    const size_t pad = TMK_CURVE_PAD(sp->dim);
    if (nseg > (SIZE_MAX / 2 - TMK_CURVE_ALIGN) / (4 * pad * (sizeof(float) + sizeof(double))))
        return TMK_ERR_NOMEM;
    const size_t n64 = nseg * 4 * pad * sizeof(double), n32 = nseg * 4 * pad * sizeof(float);
    const size_t head = (sizeof(tmk_curve) + TMK_CURVE_ALIGN - 1) / TMK_CURVE_ALIGN * TMK_CURVE_ALIGN;
    const size_t total = (head + n64 + n32 + TMK_CURVE_ALIGN - 1) / TMK_CURVE_ALIGN * TMK_CURVE_ALIGN;
    unsigned char *block = aligned_alloc(TMK_CURVE_ALIGN, total);
    if (!block) return TMK_ERR_NOMEM;
    tmk_curve *c = (tmk_curve *)(void *)block;
    memset(c, 0, sizeof *c);
    c->kind = sp->kind;
    c->ends = sp->ends;
    c->dim = sp->dim;
    c->pad = pad;
    c->nseg = nseg;
    c->coef_f64 = (double *)(void *)(block + head);
    c->coef_f32 = (float *)(void *)(block + head + n64);
    build(sp, &p, nseg, pad, c->coef_f64);
    for (size_t i = 0; i < nseg * 4 * pad; i++) c->coef_f32[i] = (float)c->coef_f64[i];
    if (sp->flags & TMK_CURVE_ARC_LENGTH) {
        const tmk_status st = tmk_curve_arclen_build(c);
        if (st != TMK_OK) {
            free(block);
            return st;
        }
    }
    *curve = c;
    return TMK_OK;
}

tmk_status tmk_curve_create_f32(const tmk_curve_spec *spec, const float *points, size_t npoints,
                                size_t stride, tmk_curve **curve)
{
    if (!points) {
        if (curve) *curve = NULL;
        return TMK_ERR_NULL;
    }
    return create(spec, points, NULL, npoints, stride, curve);
}

tmk_status tmk_curve_create_f64(const tmk_curve_spec *spec, const double *points, size_t npoints,
                                size_t stride, tmk_curve **curve)
{
    if (!points) {
        if (curve) *curve = NULL;
        return TMK_ERR_NULL;
    }
    return create(spec, NULL, points, npoints, stride, curve);
}

void tmk_curve_destroy(tmk_curve *curve)
{
    if (!curve) return;
    tmk_curve_arclen_free(curve);
    free(curve);
}

size_t tmk_curve_segments(const tmk_curve *curve) { return curve ? curve->nseg : 0; }

size_t tmk_curve_dim(const tmk_curve *curve) { return curve ? curve->dim : 0; }

const float *tmk_curve_coefficients_f32(const tmk_curve *curve, size_t *pad)
{
    if (pad) *pad = curve ? curve->pad : 0;
    return curve ? curve->coef_f32 : NULL;
}

const double *tmk_curve_coefficients_f64(const tmk_curve *curve, size_t *pad)
{
    if (pad) *pad = curve ? curve->pad : 0;
    return curve ? curve->coef_f64 : NULL;
}

/* ---- overlaps of strided outputs ---------------------------------------------------------------- */

int tmk_points_meet_range(const tmk_points_span *a, const void *lo, size_t len)
{
    const uintptr_t P = (uintptr_t)a->p, L = (uintptr_t)lo, H = L + len;
    const uintptr_t blk = a->dim * a->esz, per = a->stride * a->esz;
    if (len == 0 || a->n == 0) return 0;
    /* The first point whose block ends past lo, then whether it starts before hi. One point does
     * not use the stride, which may then be any value (per may wrap, even to 0). */
    size_t i0 = 0;
    if (L >= P + blk) {
        if (a->n == 1) return 0;
        i0 = (size_t)((L - P - blk) / per) + 1;
    }
    return i0 < a->n && P + i0 * per < H;
}

/* floor(x / y) for y > 0. */
static intmax_t floor_div(intmax_t x, intmax_t y)
{
    intmax_t q = x / y;
    return (x % y != 0 && x < 0) ? q - 1 : q;
}

int tmk_points_meet_points(const tmk_points_span *a, const tmk_points_span *b)
{
    /* Same n, stride, dim and element size. Elements i*S + d of a and j*S + e of b share a byte
     * when |delta - m E| < E for m = (i - j) S + (d - e): m is floor(delta/E) or the next one, and
     * such an m exists when some |k| < n has |m - k S| < dim. */
    const intmax_t N = (intmax_t)a->n; /* (one point: k = 0 only, whatever the stride, which need not fit) */
    const intmax_t E = (intmax_t)a->esz, S = N > 1 ? (intmax_t)a->stride : 1, D = (intmax_t)a->dim;
    const uintptr_t pa = (uintptr_t)a->p, pb = (uintptr_t)b->p;
    const uintptr_t span = ((uintptr_t)(a->n - 1) * a->stride + a->dim) * a->esz;
    if (pb >= pa + span || pa >= pb + span) return 0; /* apart: also bounds delta below */
    const intmax_t delta = pb >= pa ? (intmax_t)(pb - pa) : -(intmax_t)(pa - pb);
    const intmax_t m0 = floor_div(delta, E);
    for (intmax_t m = m0; m <= m0 + 1; m++) {
        if (m == m0 + 1 && m0 * E == delta) break; /* exactly aligned: only m0 */
        const intmax_t k0 = N > 1 ? floor_div(m, S) : 0;
        for (intmax_t k = k0; k <= k0 + 1; k++) {
            if (k <= -N || k >= N) continue;
            const intmax_t x = m - k * S;
            if (x > -D && x < D) return 1;
        }
    }
    return 0;
}

/* ---- evaluation -------------------------------------------------------------------------------- */

/* The shared checks of the evaluation calls: steps 2-4 of tmk_curve_eval (after n == 0). */
tmk_status tmk_curve_check_out(const tmk_curve *curve, const void *in, size_t esz, size_t n,
                               int nderiv, void *const *out, size_t out_stride)
{
    if (nderiv < 0 || nderiv > 2 || out_stride < curve->dim) return TMK_ERR_INVALID;
    for (int o = 0; o <= nderiv; o++)
        if (!out[o]) return TMK_ERR_NULL;
    if ((n - 1) > (PTRDIFF_MAX / esz - curve->dim) / out_stride) return TMK_ERR_SIZE;
    if (in && n > PTRDIFF_MAX / esz) return TMK_ERR_SIZE;
    tmk_points_span sp[3];
    for (int o = 0; o <= nderiv; o++) {
        sp[o] = (tmk_points_span){out[o], n, out_stride, curve->dim, esz};
        if (in && tmk_points_meet_range(&sp[o], in, n * esz)) return TMK_ERR_OVERLAP;
        for (int q = 0; q < o; q++)
            if (tmk_points_meet_points(&sp[q], &sp[o])) return TMK_ERR_OVERLAP;
    }
    return TMK_OK;
}

#define CURVE_EVAL(SFX, S)                                                                       \
    tmk_status tmk_curve_eval_##SFX(const tmk_curve *curve, const S *u, size_t n, int nderiv,     \
                                    S *const *out, size_t out_stride)                             \
    {                                                                                            \
        if (n == 0) return TMK_OK;                                                               \
        if (!curve || !u || !out) return TMK_ERR_NULL;                                           \
        tmk_status st = tmk_curve_check_out(curve, u, sizeof(S), n, nderiv, (void *const *)out,   \
                                            out_stride);                                         \
        if (st != TMK_OK) return st;                                                             \
        const tmk_kernels *kt = tmk_active_kernels();                                            \
        if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;                                \
        kt->SFX->curve(curve->coef_##SFX, curve->dim, tmk_round_down_##SFX(curve->nseg),           \
                       tmk_round_down_##SFX(curve->nseg - 1), u, n, nderiv, out, out_stride);     \
        return TMK_OK;                                                                           \
    }
CURVE_EVAL(f32, float)
CURVE_EVAL(f64, double)
