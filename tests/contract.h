/* contract.h -- tmk.h's accuracy contract, written once: for every path, the exact value, where the bound applies, and the bound. */
/*
 * Every program that checks results (tests, tests/embed, fuzz, the bench accuracy report) asks
 * this header, so no other file restates a bound. Compiles as C11 and as C++17; only tmk.h and
 * the C library. Everything is long double: for float inputs its 64-bit significand makes the
 * exact value's own rounding (a few dozen roundings at 2^-64 of the sum of magnitudes) far
 * smaller than any bound; for double it needs x86's 80-bit long double or better, which
 * tc_ld_resolves() checks at run time (valgrind computes long double in 64 bits).
 *
 * The contract (tmk.h, "Accuracy contract"), with S = sum_j |k_j| sum_r |t|^(3-r) |M_rj|,
 * K = sum_j |k_j|, A = sum_j |k_j| sum_r |M_rj| and U = tiny (1 + |t|)^3 (1 + K + A):
 *   direct, batched, reference, spline eval:  |out - exact| <= eps S + U
 *   table (t in [0,1], E = tmk_lut_weight_error):  |out - exact| <= E K + eps_table A + U
 *   spline sample at t = j/per_segment:  the segment bound at t + eps_sample A, against the exact
 *     value at the real t
 * Curves (tmk_curve_eval) and their arc length have their own sections at the end.
 * eps, eps_table, eps_sample, tiny: 2^-20, 2^-19, 2^-21, 2^-140 (f32); 2^-49, 2^-48, 2^-50,
 * 2^-1060 (f64). Where it applies: finite inputs, |k_j| and every term max(1,|t|)^(3-r) |M_rj|
 * max(1,|k_j|) below big = FLT_MAX/64 (DBL_MAX/64); f32 nonzero |M_rj| in [2^-100, 2^100], f64
 * |M_rj| below big; the reference also |t|^3 < big; the table t in [0,1] and max(1,|k_j|)
 * sum_r |M_rj| < big. NaN in t, or in a knot whose column of M is not all zero, gives NaN on every
 * path, in or out of that domain. The table's E itself bounds the interpolation error
 * (tc_lut_interp_error) and is at most 1.5 h^2/8 max_j max_t |w_j''(t)| (tc_lut_weight_error_max).
 */
#ifndef TMK_TESTS_CONTRACT_H
#define TMK_TESTS_CONTRACT_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include "tmk.h"

#ifdef __cplusplus
#define TC_INLINE inline
#else
#define TC_INLINE static inline
#endif

typedef enum tc_prec { TC_F32 = 0, TC_F64 = 1 } tc_prec;

/* The paths that have a contract. Batched and spline eval share direct's; they are named so that
 * a caller says what it checks. */
typedef enum tc_path {
    TC_DIRECT = 0,
    TC_BATCHED,
    TC_REFERENCE,
    TC_TABLE,
    TC_SPLINE_EVAL,
    TC_SPLINE_SAMPLE,
    TC_CURVE,       /* tmk_curve_eval, built-in kinds: tc_curve */
    TC_CURVE_BASIS, /* tmk_curve_eval, TMK_CURVE_BASIS: tc_curve_basis */
    TC_ARCLEN_LENGTH, /* tmk_curve_length: tc_arclen_length */
    TC_ARCLEN_AT,     /* tmk_curve_length_at: tc_arclen_at */
    TC_ARCLEN_U,      /* tmk_curve_u_at_length: tc_arclen_u */
    TC_ARCLEN_SAMPLE, /* tmk_curve_sample_by_length: tc_arclen_sample */
    TC_NPATHS
} tc_path;

/* The constants of one precision. */
typedef struct tc_consts {
    long double eps, eps_table, eps_sample, tiny, big, m_lo, m_hi;
} tc_consts;

TC_INLINE tc_consts tc_consts_of(tc_prec p)
{
    tc_consts c;
    if (p == TC_F32) {
        c.eps = 0x1p-20L, c.eps_table = 0x1p-19L, c.eps_sample = 0x1p-21L, c.tiny = 0x1p-140L;
        c.big = (long double)FLT_MAX / 64.0L, c.m_lo = 0x1p-100L, c.m_hi = 0x1p100L;
    } else {
        c.eps = 0x1p-49L, c.eps_table = 0x1p-48L, c.eps_sample = 0x1p-50L, c.tiny = 0x1p-1060L;
        c.big = (long double)DBL_MAX / 64.0L, c.m_lo = 0.0L, c.m_hi = INFINITY; /* any finite entry; see M */
    }
    return c;
}

/* The domain's conditions, as bits, so that a caller exploring past tmk.h (the fuzzer's
 * TMK_FUZZ_LITERAL) can drop one and see why tmk.h states it:
 *   W  the terms bounded with max(1,|k_j|), not |k_j| (a weight past the range overflows however
 *      small its knot);
 *   C  every |k_j| and |M_rj| |k_j| below big at any t (coefficient-form kinds and sampling
 *      combine the knots first);
 *   R  the reference's |t|^3 < big (it forms t^3 first);
 *   M  (f64) every |M_rj| below big (Horner's M_0j t + M_1j).
 * Together with the terms |t|^(3-r) |M_rj| |k_j| < big (and f32's [m_lo, m_hi]) they are tmk.h's
 * max(1,|t|)^(3-r) |M_rj| max(1,|k_j|) < big; apart, each bit drops only its own condition, so W is
 * checked as |t|^(3-r) |M_rj| max(1,|k_j|) (the max(1,|t|) part is C's and M's) and f64's m_hi is
 * infinite (M is the bound on f64 entries). */
enum { TC_COND_W = 1, TC_COND_C = 2, TC_COND_R = 4, TC_COND_M = 8 };

/* What one sample must give. applies: the inputs are in the contract's domain, so
 * |out - exact| <= bound + slack is required; nan: out must be NaN (whatever applies says).
 * slack covers the long double arithmetic of exact and bound themselves. */
typedef struct tc_expect {
    long double exact, bound, slack;
    int applies, nan;
} tc_expect;

/* The long double slack: a few dozen roundings at 2^-64 of the magnitudes involved. */
#define TC_LD_SLACK 0x1p-56L

/* 1 when long double resolves p's bounds here: 64-bit significands or more, really computed
 * (valgrind's emulation rounds long double to double). */
TC_INLINE int tc_ld_resolves(tc_prec p)
{
    if (p == TC_F32) return 1;
    volatile long double one = 1.0L, tiny = 0x1p-60L;
    return LDBL_MANT_DIG >= 64 && one + tiny != one;
}

/* The slack as a multiple of the magnitudes, for the long double really computed here: TC_LD_SLACK
 * where it has 64 significand bits or more, else that of a 53-bit one (128 roundings at 2^-53:
 * valgrind), still far below any f32 bound, so float results stay judged there. */
TC_INLINE long double tc_ld_slack(void)
{
    return tc_ld_resolves(TC_F64) ? TC_LD_SLACK : 0x1p-45L;
}

/* One segment at one t for nk knot sets at once on any path: x[q] is the verdict for knots k[q]
 * (and, on the table path, the table's tmk_lut_weight_error E[q]; E NULL: 0), exactly what
 * tc_point_ex gives for each, with what depends only on m and t worked out once. m is the
 * (double) basis, t and the knots the inputs as given (converted exactly to long double), drop
 * the TC_COND_ bits not to require. For TC_SPLINE_SAMPLE, t is the real t = j/per_segment (see
 * tc_sample_t) and the exact value is taken there. */
TC_INLINE void tc_points_ex(tc_prec prec, tc_path path, const tmk_basis *m, long double t, size_t nk,
                            const long double (*k)[4], const double *E, unsigned drop, tc_expect *x)
{
    const tc_consts c = tc_consts_of(prec);
    const int table = path == TC_TABLE;
    const long double pw[4] = {t * t * t, t * t, t, 1.0L};
    const long double at = fabsl(t);
    /* Per column j: the weight w_j, sum_r |t|^(3-r) |M_rj|, sum_r |M_rj|, and the largest
     * |t|^(3-r) |M_rj| and |M_rj|, which the domain bounds times a knot (rounding is monotonic,
     * so the largest term decides for every r). */
    long double w[4], aw[4], am[4], tp[4], mm[4];
    int nz[4], finite = isfinite(t) != 0, applies = 1;
    for (int j = 0; j < 4; j++) {
        w[j] = aw[j] = am[j] = tp[j] = mm[j] = 0.0L;
        nz[j] = 0;
        for (int r = 0; r < 4; r++) {
            const long double M = (long double)m->m[r][j], aM = fabsl(M);
            if (M != 0.0L || M != M) nz[j] = 1; /* NaN counts as nonzero */
            finite &= isfinite(M) != 0;
            w[j] += pw[r] * M;
            aw[j] += fabsl(pw[r]) * aM;
            am[j] += aM;
            const long double a = fabsl(pw[r]) * aM;
            tp[j] = a > tp[j] ? a : tp[j];
            mm[j] = aM > mm[j] ? aM : mm[j];
            if (!table && aM != 0.0L && !(aM >= c.m_lo && aM <= c.m_hi)) applies = 0;
            if (prec == TC_F64 && !(drop & TC_COND_M) && !(aM < c.big)) applies = 0;
        }
    }
    if (table && !(t >= 0.0L && t <= 1.0L)) applies = 0;
    if (path == TC_REFERENCE && !(drop & TC_COND_R) && !(fabsl(pw[0]) < c.big)) applies = 0;
    const long double t1 = 1.0L + at, t3 = c.tiny * t1 * t1 * t1;
    for (size_t q = 0; q < nk; q++) {
        tc_expect *y = &x[q];
        y->applies = applies, y->nan = isnan(t) != 0;
        long double v = 0.0L, S = 0.0L, K = 0.0L, A = 0.0L;
        int fin = finite;
        for (int j = 0; j < 4; j++) {
            const long double kj = k[q][j], ak = fabsl(kj), mk = ak > 1.0L ? ak : 1.0L;
            fin &= isfinite(kj) != 0;
            if (!(drop & TC_COND_C) && !(ak < c.big)) y->applies = 0;
            if (!table) {
                if (!(tp[j] * ak < c.big)) y->applies = 0;
                if (!(drop & TC_COND_W) && !(tp[j] * mk < c.big)) y->applies = 0;
                if (!(drop & TC_COND_C) && !(mm[j] * ak < c.big)) y->applies = 0;
            }
            if (isnan(kj) && nz[j]) y->nan = 1;
            if (table && !(ak * am[j] < c.big)) y->applies = 0;
            if (table && !(drop & TC_COND_W) && !(mk * am[j] < c.big)) y->applies = 0;
            v += w[j] * kj;
            S += aw[j] * ak;
            K += ak;
            A += am[j] * ak;
        }
        if (!fin) y->applies = 0;
        const long double U = t3 * (1.0L + K + A);
        y->exact = v;
        if (table)
            y->bound = (long double)(E ? E[q] : 0.0) * K + c.eps_table * A + U;
        else if (path == TC_SPLINE_SAMPLE)
            y->bound = c.eps * S + c.eps_sample * A + U;
        else
            y->bound = c.eps * S + U;
        y->slack = tc_ld_slack() * (S + K + A);
    }
}

/* One sample of a segment on any path: m the (double) basis, t and k[4] the inputs as given
 * (converted exactly to long double), E the table's tmk_lut_weight_error (table path only),
 * drop the TC_COND_ bits not to require. For TC_SPLINE_SAMPLE, t is the real t = j/per_segment
 * (see tc_sample_t) and the exact value is taken there. */
TC_INLINE tc_expect tc_point_ex(tc_prec prec, tc_path path, const tmk_basis *m, long double t,
                                const long double k[4], double E, unsigned drop)
{
    tc_expect x;
    tc_points_ex(prec, path, m, t, 1, (const long double(*)[4])k, &E, drop, &x);
    return x;
}

TC_INLINE tc_expect tc_point(tc_prec prec, tc_path path, const tmk_basis *m, long double t,
                             const long double k[4], double E)
{
    return tc_point_ex(prec, path, m, t, k, E, 0u);
}

/* The table clamps t to [0,1] before it interpolates (NaN stays NaN); its contract is stated at
 * the clamped t. */
TC_INLINE long double tc_table_t(long double t)
{
    return t < 0.0L ? 0.0L : t > 1.0L ? 1.0L : t;
}

/* Splines: u clamped to [0, nseg], s = min(floor(u), nseg - 1), t = u - s (exact in long double
 * for float and double u). NaN u gives s = 0 and t NaN (the point must be NaN, never out of
 * bounds). Returns s. */
TC_INLINE size_t tc_spline_segment(size_t nseg, long double u, long double *t)
{
    if (u != u) {
        *t = u;
        return 0;
    }
    const long double uc = u < 0.0L ? 0.0L : u > (long double)nseg ? (long double)nseg : u;
    long double s = floorl(uc);
    if (s > (long double)(nseg - 1)) s = (long double)(nseg - 1);
    /* s as an index, as tmk.h's t = u - s: u = -0 gives t = -0 (floorl(-0) is -0, and -0 - -0 is +0) */
    const size_t si = (size_t)s;
    *t = uc - (long double)si;
    return si;
}

/* Sampling: output s*per_segment + j is segment s at the real t = j/per_segment. */
TC_INLINE long double tc_sample_t(size_t j, size_t per_segment)
{
    return (long double)j / (long double)per_segment;
}

/* The table's E = tmk_lut_weight_error (tmk.h) bounds the interpolation error alone: for t in
 * [0,1] and every j, |w_j(t) - w^_j(t)| <= E, w_j(t) = sum_r t^(3-r) M_rj the exact weight and w^_j
 * its linear interpolation between the exact rows at i/(entries-1); and E <= 1.5 h^2/8 max_j max_t
 * |w_j''(t)| with h = 1/(entries-1). tc_lut_interp_error returns weight j's error at t (entries >=
 * 2), *slack that of computing it in long double: E must reach error - slack. */
TC_INLINE long double tc_lut_interp_error(const tmk_basis *m, size_t entries, int j, long double t,
                                          long double *slack)
{
    const long double last = (long double)(entries - 1), x = t * last;
    long double i = floorl(x);
    if (i > last - 1.0L) i = last - 1.0L;
    const long double f = x - i, t0 = i / last, t1 = (i + 1.0L) / last;
    long double w = 0.0L, w0 = 0.0L, w1 = 0.0L, mag = 0.0L;
    for (int r = 0; r < 4; r++) {
        const long double M = (long double)m->m[r][j];
        w = w * t + M, w0 = w0 * t0 + M, w1 = w1 * t1 + M;
        mag += fabsl(M);
    }
    *slack = tc_ld_slack() * 4.0L * mag;
    return fabsl(w - (w0 + f * (w1 - w0)));
}

/* The largest E tmk.h allows for m and entries: 1.5 h^2/8 max_j max_t |w_j''(t)| (w_j'' = 6 M_0j t +
 * 2 M_1j is linear, so largest at t = 0 or 1); INFINITY when that is past DBL_MAX (E, a double,
 * cannot hold it). */
TC_INLINE long double tc_lut_weight_error_max(const tmk_basis *m, size_t entries)
{
    const long double h = 1.0L / (long double)(entries - 1);
    long double w2 = 0.0L;
    for (int j = 0; j < 4; j++) {
        const long double a0 = fabsl(2.0L * m->m[1][j]);
        const long double a1 = fabsl(6.0L * m->m[0][j] + 2.0L * m->m[1][j]);
        w2 = fmaxl(w2, fmaxl(a0, a1));
    }
    const long double cap = 1.5L * h * h / 8.0L * w2;
    return cap <= (long double)DBL_MAX ? cap : INFINITY;
}

/* The verdict for one output: 1 when got meets x (NaN where NaN is due; within the bound where the
 * contract applies; anything finite or not elsewhere). */
TC_INLINE int tc_ok(long double got, const tc_expect *x)
{
    if (x->nan) return got != got;
    if (!x->applies) return 1;
    return fabsl(got - x->exact) <= x->bound + x->slack;
}

/* |got - exact| / bound, for reporting how close a path comes (0 when the bound is 0 and got is
 * exact). */
TC_INLINE long double tc_ratio(long double got, const tc_expect *x)
{
    const long double e = fabsl(got - x->exact);
    return x->bound > 0.0L ? e / x->bound : (e == 0.0L ? 0.0L : INFINITY);
}


/* ---- Curves (tmk_curve_eval) ---------------------------------------------------------------- */
/* tc_curve and tc_curve_basis in parts, for a caller that checks many parameters of one segment
 * (under emulation long double is software, and most of that work does not depend on tau): what
 * depends on tau alone (tc_curve_tau_of), on the segment and order alone (tc_curve_prep,
 * tc_curve_basis_prep with tc_curve_basis_deriv's M^(o), tc_curve_basis_weights), and the value at
 * tau (tc_curve_at). The parts do the arithmetic of the whole in the same order, so the
 * expectation is the same to the bit (tests/contract_test.c checks it); tc_curve and
 * tc_curve_basis are their composition. */

/* tau, its powers pw[k] = tau^k (formed by repeated products, as both bounds form them) and
 * where it lies. */
typedef struct tc_curve_tau {
    long double tau, pw[4];
    int in, nan; /* tau in [0, 1]; tau NaN */
} tc_curve_tau;

TC_INLINE tc_curve_tau tc_curve_tau_of(long double tau)
{
    tc_curve_tau t;
    t.tau = tau;
    t.pw[0] = 1.0L, t.pw[1] = tau, t.pw[2] = tau * tau, t.pw[3] = t.pw[2] * tau;
    t.in = tau >= 0.0L && tau <= 1.0L;
    t.nan = tau != tau;
    return t;
}

/* One segment's coordinate at one order, all but tau: the exact value is sum_k c[k] w[k] over k <
 * n (w: tau's powers for the built-in kinds, the basis weights for the basis kind); bound and
 * slack; applies: the coefficients (knots) are finite. */
typedef struct tc_curve_seg {
    long double c[4], bound, slack;
    int n, applies;
} tc_curve_seg;

/* tc_curve's part from the coefficients a[r] of tau^r: c[k] = (k+o)!/k! a_(k+o), the bound of
 * S = sum_r r^o |a_r|. */
TC_INLINE tc_curve_seg tc_curve_prep(tc_prec prec, int order, const long double a[4])
{
    const long double eps = prec == TC_F32 ? 0x1p-19L : 0x1p-44L;
    tc_curve_seg s;
    long double S = 0.0L;
    s.applies = 1, s.n = 4 - order;
    for (int r = 0; r < 4; r++) {
        long double f = 1.0L, w = 1.0L; /* r! / (r - order)!, r^order */
        for (int q = 0; q < order; q++) f *= (long double)(r - q), w *= (long double)r;
        if (!isfinite(a[r])) s.applies = 0;
        S += w * fabsl(a[r]);
        s.c[r < order ? 3 - r : r - order] = r < order ? 0.0L : f * a[r]; /* c[n..3] unused, 0 */
    }
    s.bound = eps * S;
    s.slack = tc_ld_slack() * S;
    return s;
}

/* The expectation at t of segment part s, w its weights at t (t->pw for the built-in kinds). */
TC_INLINE tc_expect tc_curve_at(const tc_curve_seg *s, const long double *w, const tc_curve_tau *t)
{
    tc_expect x;
    long double v = 0.0L;
    for (int k = 0; k < s->n; k++) v += s->c[k] * w[k];
    x.exact = v, x.bound = s->bound, x.slack = s->slack;
    x.applies = s->applies && t->in, x.nan = t->nan;
    return x;
}

/* A segment of a built-in kind at tau in [0, 1], order o (0 value, 1 d/du, 2 d2/du2), from the
 * exact power-basis coefficients a[r] of tau^r (r = 0..3, computed by the caller from the points
 * in long double): |err| <= eps_c sum_r r^o |a_r|, eps_c 2^-19 (f32) or 2^-44 (f64). NaN tau
 * demands NaN. r^o, not the r!/(r-o)! the exact value has: a_2 and a_3 may cancel to 0 while the
 * point differences and tangents they are formed from do not (chordal Catmull-Rom through
 * collinear keys is a straight line), so d2/du2's bound keeps the first derivative's terms. */
TC_INLINE tc_expect tc_curve(tc_prec prec, int order, const long double a[4], long double tau)
{
    const tc_curve_tau t = tc_curve_tau_of(tau);
    const tc_curve_seg s = tc_curve_prep(prec, order, a);
    return tc_curve_at(&s, t.pw, &t);
}

/* One basis at one order: M^(o) (tmk_basis_derivative applied o times), its column sums
 * am[j] = sum_r |M^(o)_rj| and eps_b. */
typedef struct tc_curve_dbasis {
    long double M[4][4], am[4], eps;
} tc_curve_dbasis;

TC_INLINE tc_curve_dbasis tc_curve_basis_deriv(tc_prec prec, int order, const tmk_basis *m)
{
    tc_curve_dbasis b;
    b.eps = prec == TC_F32 ? 0x1p-19L : 0x1p-47L;
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++) b.M[r][j] = (long double)m->m[r][j];
    for (int o = 0; o < order; o++) /* d/dt: row r of t^(3-r) moves down, times its power */
        for (int j = 0; j < 4; j++) {
            for (int r = 3; r >= 1; r--) b.M[r][j] = (long double)(4 - r) * b.M[r - 1][j];
            b.M[0][j] = 0.0L;
        }
    for (int j = 0; j < 4; j++) {
        b.am[j] = 0.0L;
        for (int r = 0; r < 4; r++) b.am[j] += fabsl(b.M[r][j]);
    }
    return b;
}

/* The basis weights at t: w[j] = sum_r t^(3-r) M^(o)_rj. */
TC_INLINE void tc_curve_basis_weights(const tc_curve_dbasis *b, const tc_curve_tau *t, long double w[4])
{
    const long double pw[4] = {t->pw[3], t->pw[2], t->pw[1], 1.0L};
    for (int j = 0; j < 4; j++) {
        w[j] = 0.0L;
        for (int r = 0; r < 4; r++) w[j] += pw[r] * b->M[r][j];
    }
}

/* tc_curve_basis's part from the segment's four points k: c = k, the bound of
 * S = sum_j |k_j| am[j]. */
TC_INLINE tc_curve_seg tc_curve_basis_prep(const tc_curve_dbasis *b, const long double k[4])
{
    tc_curve_seg s;
    long double S = 0.0L;
    s.applies = 1, s.n = 4;
    for (int j = 0; j < 4; j++) {
        if (!isfinite(k[j])) s.applies = 0;
        S += fabsl(k[j]) * b->am[j];
        s.c[j] = k[j];
    }
    s.bound = b->eps * S;
    s.slack = tc_ld_slack() * S;
    return s;
}

/* A segment of the basis kind (TMK_CURVE_BASIS) at tau in [0, 1], order o: tmk.h's segment form
 * with the curve's constant, eps_b sum_j |k_j| sum_r |M^(o)_rj| where M^(o) is tmk_basis_derivative
 * applied o times and k the segment's four points; eps_b 2^-19 (f32) or 2^-47 (f64). The exact
 * value is the derivative basis's segment value at tau. */
TC_INLINE tc_expect tc_curve_basis(tc_prec prec, int order, const tmk_basis *m, const long double k[4],
                                   long double tau)
{
    const tc_curve_tau t = tc_curve_tau_of(tau);
    const tc_curve_dbasis b = tc_curve_basis_deriv(prec, order, m);
    const tc_curve_seg s = tc_curve_basis_prep(&b, k);
    long double w[4];
    tc_curve_basis_weights(&b, &t, w);
    return tc_curve_at(&s, w, &t);
}


/* ---- Arc length (tmk_curve_length, length_at, u_at_length, sample_by_length) -------------- */
/* The exact values come from the caller's own quadrature of the curve's exact speed (from the
 * points), in long double; length is the exact total length, L(u) the exact arc length from 0;
 * mag, the sum of |coefficients| over the segments and coordinates, scales the slack for that
 * quadrature's own rounding (a curve of length 0 has coefficients of rounding size there). */

/* The spacing of precision p's numbers just above |x| (the smallest subnormal at 0): ulp(x). */
TC_INLINE long double tc_ulp(tc_prec p, long double x)
{
    const long double ax = fabsl(x);
    if (p == TC_F32) {
        const float f = (float)ax;
        return (long double)nextafterf(f, INFINITY) - (long double)f;
    }
    const double d = (double)ax;
    return (long double)nextafter(d, INFINITY) - (long double)d;
}

/* tmk_curve_length against the exact length: relative error <= 1e-11 (either precision's
 * curve: the tables are built from the double coefficients). */
TC_INLINE tc_expect tc_arclen_length(long double length, long double mag)
{
    tc_expect x;
    x.exact = length, x.bound = 1e-11L * fabsl(length), x.slack = TC_LD_SLACK * (fabsl(length) + mag);
    x.applies = isfinite(length) != 0, x.nan = 0;
    return x;
}

/* length_at: s = got at a u whose exact arc length is Lu (u clamped as tmk_curve_eval; nan: u was
 * NaN): |s - Lu| <= 2^-21 length + ulp(s) (f32), 2^-40 length (f64). */
TC_INLINE tc_expect tc_arclen_at(tc_prec p, long double Lu, long double length, long double mag, long double got,
                                 int nan)
{
    tc_expect x;
    x.exact = Lu, x.applies = isfinite(Lu) && isfinite(length), x.nan = nan;
    x.bound = p == TC_F32 ? 0x1p-21L * length + tc_ulp(p, got) : 0x1p-40L * length;
    x.slack = TC_LD_SLACK * (length + fabsl(Lu) + mag);
    return x;
}

/* u_at_length: at the u returned for the target s (already clamped to [0, length]), the exact
 * arc length (the got to compare) must be within 2^-18 length + ulp(u) v (f32), 2^-38 length +
 * ulp(u) v (f64) of s; v is the larger one-sided speed |C'| over [u - ulp(u), u + ulp(u)]. nan:
 * s was NaN, u must be. */
TC_INLINE tc_expect tc_arclen_u(tc_prec p, long double s, long double length, long double mag, long double u,
                                long double v, int nan)
{
    tc_expect x;
    x.exact = s, x.applies = isfinite(s) && isfinite(length) && isfinite(v), x.nan = nan;
    x.bound = (p == TC_F32 ? 0x1p-18L : 0x1p-38L) * length + tc_ulp(p, u) * v;
    x.slack = TC_LD_SLACK * (length + fabsl(s) + mag);
    return x;
}

/* sample_by_length: the distance (Euclidean, over the coordinates) of point i from the exact
 * curve at the exact u* whose arc length is point i's target (a root the caller finds), the got
 * to compare with 0. The point is the curve at a u within the u_at_length bound of the target,
 * evaluated within tmk_curve_eval's bound there: so within that bound (the chord is at most the
 * arc) plus eval_bound, the norm of tc_curve's bounds over the coordinates. v as tc_arclen_u's
 * (at u*), first/last: u* = 0 / nseg exactly, where only eval_bound remains. */
TC_INLINE tc_expect tc_arclen_sample(tc_prec p, long double length, long double mag, long double ustar,
                                     long double v, long double eval_bound, int end)
{
    tc_expect x;
    x.exact = 0.0L, x.applies = isfinite(length) && isfinite(v) && isfinite(eval_bound), x.nan = 0;
    x.bound = (end ? 0.0L : (p == TC_F32 ? 0x1p-18L : 0x1p-38L) * length + 2.0L * tc_ulp(p, ustar) * v) + eval_bound;
    x.slack = TC_LD_SLACK * (length + eval_bound + mag);
    return x;
}

#endif /* TMK_TESTS_CONTRACT_H */
