/* curve_ref.h -- an independent long double model of tmk_curve, from issue 12's and tmk.h's text: segment counts, each segment's four points after the end rules, its exact power-basis coefficients. */
/*
 * Written from the specification only (not from src/curve.c): the end rules (reflection for
 * Catmull-Rom THROUGH, indices modulo N for CLOSED), Catmull-Rom with alpha exactly as tmk.h
 * writes the tangents (m1 = (P1-P0)/D0 - (P2-P0)/(D0+D1) + (P2-P1)/D1, the form with the
 * cancellation: long double has 11 bits more than the double the library computes in), B-splines
 * from their knot vectors by the Cox-de Boor recursion on polynomials (uniform and clamped alike),
 * Bezier and Hermite from their definitions. Everything is long double; for float and double
 * points the only rounding is long double's own (2^-64 relative on x86), far below tmk.h's
 * 2^-44 bound. tests/curve_ref_test.c checks this model against other constructions.
 */
#ifndef TMK_TESTS_CURVE_REF_H
#define TMK_TESTS_CURVE_REF_H

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include "harness.h" /* th_calloc */

#define CR_DIM TMK_CURVE_MAX_DIM

/* A curve as the model holds it: the spec's fields, the points packed (point i's coordinate d is
 * p[i*dim + d]) and, per segment s, its four points P[s][j][d] after the end rules and its
 * power-basis coefficients a[s][d][r] of tau^r. */
typedef struct cr_curve {
    tmk_curve_kind kind;
    tmk_curve_ends ends;
    long double alpha;
    tmk_basis basis;
    size_t step, dim, npoints, nseg;
    long double *p;
    long double (*P)[4][CR_DIM];
    long double (*a)[CR_DIM][4];
    int zero_d; /* Catmull-Rom, alpha > 0: some segment uses a D_i == 0 (create must refuse) */
} cr_curve;

/* The segment table of tmk.h: TMK_OK and nseg, TMK_ERR_INVALID for THROUGH where it does not
 * exist, TMK_ERR_SIZE for a count (or step) that does not fit its row, or nseg >= 2^31. */
static inline tmk_status cr_shape(tmk_curve_kind kind, tmk_curve_ends ends, size_t N, size_t step, size_t *nseg)
{
    size_t ns = 0;
    int fits = 0;
    if (ends == TMK_ENDS_THROUGH && (kind == TMK_CURVE_BEZIER || kind == TMK_CURVE_HERMITE || kind == TMK_CURVE_BASIS))
        return TMK_ERR_INVALID;
    switch (kind) {
    case TMK_CURVE_CATMULL_ROM:
        if (ends == TMK_ENDS_OPEN) fits = N >= 4, ns = N - 3;
        else if (ends == TMK_ENDS_THROUGH) fits = N >= 2, ns = N - 1;
        else fits = N >= 3, ns = N;
        break;
    case TMK_CURVE_BSPLINE:
        if (ends == TMK_ENDS_CLOSED) fits = N >= 3, ns = N;
        else fits = N >= 4, ns = N - 3;
        break;
    case TMK_CURVE_BEZIER:
        if (ends == TMK_ENDS_OPEN) fits = N >= 4 && N % 3 == 1, ns = (N - 1) / 3;
        else fits = N >= 3 && N % 3 == 0, ns = N / 3;
        break;
    case TMK_CURVE_HERMITE:
        fits = N >= 4 && N % 2 == 0, ns = ends == TMK_ENDS_OPEN ? N / 2 - 1 : N / 2;
        break;
    case TMK_CURVE_BASIS:
        if (step == 0) return TMK_ERR_SIZE;
        if (ends == TMK_ENDS_OPEN) fits = N >= 4 && (N - 4) % step == 0, ns = N >= 4 ? (N - 4) / step + 1 : 0;
        else fits = N >= 4 && N % step == 0, ns = N / step;
        break;
    default: return TMK_ERR_INVALID;
    }
    if (!fits || ns >= ((size_t)1 << 31)) return TMK_ERR_SIZE;
    *nseg = ns;
    return TMK_OK;
}

/* Point index i of the curve, coordinate d, after the end rules: modulo N for CLOSED; for
 * Catmull-Rom THROUGH, p_{-1} = 2p_0 - p_1 and p_N = 2p_{N-1} - p_{N-2}. */
static inline long double cr_point(const cr_curve *c, long long i, size_t d)
{
    const long long N = (long long)c->npoints;
    if (c->ends == TMK_ENDS_CLOSED) i = ((i % N) + N) % N;
    if (i == -1) return 2.0L * c->p[d] - c->p[c->dim + d];
    if (i == N) return 2.0L * c->p[(size_t)(N - 1) * c->dim + d] - c->p[(size_t)(N - 2) * c->dim + d];
    return c->p[(size_t)i * c->dim + d];
}

/* The index of segment s's point j (j = 0..3), before the end rules. */
static inline long long cr_index(const cr_curve *c, size_t s, int j)
{
    const long long S = (long long)s;
    switch (c->kind) {
    case TMK_CURVE_CATMULL_ROM: return c->ends == TMK_ENDS_OPEN ? S + j : S - 1 + j;
    case TMK_CURVE_BSPLINE: return c->ends == TMK_ENDS_CLOSED ? S - 1 + j : S + j;
    case TMK_CURVE_BEZIER: return 3 * S + j;
    case TMK_CURVE_HERMITE: return 2 * S + j; /* value, tangent, value, tangent */
    default: return S * (long long)c->step + j;
    }
}

/* The four nonzero B-spline basis functions of degree 3 on the knot interval [kn[3], kn[4]], as
 * polynomials in tau (u = kn[3] + tau (kn[4] - kn[3])): B[j][r] multiplies tau^r for the control
 * point of local index j. kn holds the eight knots t_{i-3} .. t_{i+4} around the interval's
 * t_i. Cox-de Boor: N_{i,0} = 1 on the interval, N_{i,k} = (u - t_i)/(t_{i+k} - t_i) N_{i,k-1}
 * + (t_{i+k+1} - u)/(t_{i+k+1} - t_{i+1}) N_{i+1,k-1}, a term with a zero denominator absent. */
static inline void cr_bspline_local(const long double kn[8], long double B[4][4])
{
    long double nb[5][4] = {{0}};
    const long double u0 = kn[3], h = kn[4] - kn[3];
    nb[3][0] = 1.0L;
    for (int k = 1; k <= 3; k++) {
        long double nx[5][4] = {{0}};
        for (int i = 3 - k; i <= 3; i++) {
            const long double d1 = kn[i + k] - kn[i], d2 = kn[i + k + 1] - kn[i + 1];
            for (int r = 3; r >= 0; r--) {
                long double v = 0.0L;
                if (d1 != 0.0L) v += (u0 - kn[i]) / d1 * nb[i][r] + (r ? h / d1 * nb[i][r - 1] : 0.0L);
                if (d2 != 0.0L) v += (kn[i + k + 1] - u0) / d2 * nb[i + 1][r] - (r ? h / d2 * nb[i + 1][r - 1] : 0.0L);
                nx[i][r] = v;
            }
        }
        for (int i = 0; i < 5; i++)
            for (int r = 0; r < 4; r++) nb[i][r] = nx[i][r];
    }
    for (int j = 0; j < 4; j++)
        for (int r = 0; r < 4; r++) B[j][r] = nb[j][r];
}

/* Segment s's B-spline basis: uniform knots, or (THROUGH) the clamped knots t_i = min(max(i-3,
 * 0), N-3), i = 0 .. N+3, whose interval [s, s+1] is t_{s+3} .. t_{s+4}. */
static inline void cr_bspline_basis(const cr_curve *c, size_t s, long double B[4][4])
{
    long double kn[8];
    for (int q = 0; q < 8; q++) {
        long double t = (long double)s + (long double)q - 3.0L;
        if (c->ends == TMK_ENDS_THROUGH) {
            if (t < 0.0L) t = 0.0L;
            if (t > (long double)(c->npoints - 3)) t = (long double)(c->npoints - 3);
        }
        kn[q] = t;
    }
    cr_bspline_local(kn, B);
}

/* D = |Q - P|^alpha over the dim coordinates; 1 for alpha = 0 (coincident points too). */
static inline long double cr_dist(const long double *P, const long double *Q, size_t dim, long double alpha)
{
    if (alpha == 0.0L) return 1.0L;
    long double s = 0.0L;
    for (size_t d = 0; d < dim; d++) s += (Q[d] - P[d]) * (Q[d] - P[d]);
    return powl(s, alpha / 2.0L);
}

/* Segment s's points and coefficients (into c->P[s], c->a[s]). */
static inline void cr_segment(cr_curve *c, size_t s)
{
    long double (*P)[CR_DIM] = c->P[s];
    long double (*a)[4] = c->a[s];
    for (int j = 0; j < 4; j++)
        for (size_t d = 0; d < c->dim; d++) P[j][d] = cr_point(c, cr_index(c, s, j), d);
    switch (c->kind) {
    case TMK_CURVE_CATMULL_ROM: {
        const long double D0 = cr_dist(P[0], P[1], c->dim, c->alpha), D1 = cr_dist(P[1], P[2], c->dim, c->alpha),
                          D2 = cr_dist(P[2], P[3], c->dim, c->alpha);
        if (D0 == 0.0L || D1 == 0.0L || D2 == 0.0L) {
            c->zero_d = 1;
            for (size_t d = 0; d < c->dim; d++) a[d][0] = a[d][1] = a[d][2] = a[d][3] = NAN;
            break;
        }
        for (size_t d = 0; d < c->dim; d++) {
            const long double m1 = (P[1][d] - P[0][d]) / D0 - (P[2][d] - P[0][d]) / (D0 + D1) + (P[2][d] - P[1][d]) / D1;
            const long double m2 = (P[2][d] - P[1][d]) / D1 - (P[3][d] - P[1][d]) / (D1 + D2) + (P[3][d] - P[2][d]) / D2;
            const long double T1 = D1 * m1, T2 = D1 * m2, p1 = P[1][d], p2 = P[2][d];
            a[d][0] = p1;
            a[d][1] = T1;
            a[d][2] = 3.0L * (p2 - p1) - 2.0L * T1 - T2;
            a[d][3] = 2.0L * (p1 - p2) + T1 + T2;
        }
        break;
    }
    case TMK_CURVE_BSPLINE: {
        long double B[4][4];
        cr_bspline_basis(c, s, B);
        /* From differences to P1, as the library forms its coefficients: the basis functions sum
         * to 1 (r = 0) and 0 (r > 0) exactly, so only the rounding of B is dropped, which would
         * otherwise leave 2^-64 |P| where a_r is 0 (equal points). */
        for (size_t d = 0; d < c->dim; d++)
            for (int r = 0; r < 4; r++)
                a[d][r] = (r == 0 ? P[1][d] : 0.0L) + B[0][r] * (P[0][d] - P[1][d]) + B[2][r] * (P[2][d] - P[1][d]) +
                          B[3][r] * (P[3][d] - P[1][d]);
        break;
    }
    case TMK_CURVE_BEZIER:
        for (size_t d = 0; d < c->dim; d++) {
            const long double b0 = P[0][d], b1 = P[1][d], b2 = P[2][d], b3 = P[3][d];
            a[d][0] = b0;
            a[d][1] = 3.0L * (b1 - b0);
            a[d][2] = 3.0L * ((b2 - b1) - (b1 - b0));
            a[d][3] = (b3 - b2) - 2.0L * (b2 - b1) + (b1 - b0);
        }
        break;
    case TMK_CURVE_HERMITE:
        for (size_t d = 0; d < c->dim; d++) {
            const long double p0 = P[0][d], m0 = P[1][d], p1 = P[2][d], m1 = P[3][d];
            a[d][0] = p0;
            a[d][1] = m0;
            a[d][2] = 3.0L * (p1 - p0) - 2.0L * m0 - m1;
            a[d][3] = 2.0L * (p0 - p1) + m0 + m1;
        }
        break;
    default: /* the basis: row r of M multiplies t^(3-r) */
        for (size_t d = 0; d < c->dim; d++)
            for (int r = 0; r < 4; r++) {
                long double v = 0.0L;
                for (int j = 0; j < 4; j++) v += (long double)c->basis.m[3 - r][j] * P[j][d];
                a[d][r] = v;
            }
        break;
    }
}

/* Builds the model of a valid spec over N points (point i's coordinate d = pts[i*stride + d]).
 * Returns cr_shape's status; on TMK_OK the caller frees with cr_free. */
static inline tmk_status cr_build(cr_curve *c, const tmk_curve_spec *spec, const long double *pts, size_t N, size_t stride)
{
    size_t nseg = 0;
    const tmk_status st = cr_shape(spec->kind, spec->ends, N, spec->step, &nseg);
    if (st != TMK_OK) return st;
    c->kind = spec->kind;
    c->ends = spec->ends;
    c->alpha = spec->kind == TMK_CURVE_CATMULL_ROM ? (long double)spec->alpha : 0.0L;
    if (spec->kind == TMK_CURVE_BASIS) c->basis = *spec->basis;
    c->step = spec->step;
    c->dim = spec->dim;
    c->npoints = N;
    c->nseg = nseg;
    c->zero_d = 0;
    c->p = th_calloc(N * c->dim, sizeof *c->p);
    c->P = th_calloc(nseg, sizeof *c->P);
    c->a = th_calloc(nseg, sizeof *c->a);
    for (size_t i = 0; i < N; i++)
        for (size_t d = 0; d < c->dim; d++) c->p[i * c->dim + d] = pts[i * stride + d];
    for (size_t s = 0; s < nseg; s++) cr_segment(c, s);
    return TMK_OK;
}

static inline void cr_free(cr_curve *c)
{
    free(c->p);
    free(c->P);
    free(c->a);
    c->p = NULL, c->P = NULL, c->a = NULL;
}

/* Order o (0..2) of coordinate d of segment s at tau, from the coefficients. */
static inline long double cr_eval(const cr_curve *c, size_t s, size_t d, int o, long double tau)
{
    long double v = 0.0L;
    for (int r = 3; r >= o; r--) {
        long double f = 1.0L;
        for (int q = 0; q < o; q++) f *= (long double)(r - q);
        v = v * tau + f * c->a[s][d][r];
    }
    return v;
}

#endif /* TMK_TESTS_CURVE_REF_H */
