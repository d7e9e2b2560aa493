/* curve_model.c -- the curve driver's model of tmk_curve_create, written from tmk.h's text (not from src/curve.c): statuses in tmk.h's order of checks (segment counts by tests/curve_ref.h's table), exact coefficients per segment. */
/*
 * The coefficients are formed as tmk.h defines each kind, in the widest type at hand (binary128
 * where the compiler has it, else long double) and rounded once to long double for
 * tests/contract.h: Catmull-Rom with alpha from the tangents exactly as tmk.h writes them,
 * m1 = (P1-P0)/D0 - (P2-P0)/(D0+D1) + (P2-P1)/D1, whose terms cancel by up to (D0+D1)/D1 (2^40
 * for alpha 0.5 and a gap ratio of 2^40: past long double's 64 bits against a 2^-44 bound, hence
 * binary128); B-splines, uniform, closed and clamped alike, from their knot vectors by the
 * Cox-de Boor recursion on polynomials in tau; Bezier from the Bernstein polynomials, Hermite
 * from its four basis functions, the basis kind from the rows of its matrix.
 */
#include <float.h>
#include <math.h>

#include "curve.h"
#include "curve_ref.h" /* cr_shape: the tests' model of tmk.h's segment table */

#if defined(__SIZEOF_FLOAT128__) && LDBL_MANT_DIG < 113
typedef __float128 cm_real;
#else
typedef long double cm_real;
#endif

/* ---- Statuses ------------------------------------------------------------------------------- */

static long double coord(const cm_call *k, size_t i, size_t d)
{
    return k->prec->get(k->points, i * k->stride + d);
}

/* |p_{i+1} - p_i|^2 over the dim coordinates, indices modulo N (exact but for binary128's
 * rounding: 0 exactly when the points coincide). */
static cm_real gap2(const cm_call *k, size_t i)
{
    const size_t j = (i + 1) % k->npoints;
    cm_real g = 0;
    for (size_t d = 0; d < k->spec->dim; d++) {
        const cm_real x = (cm_real)coord(k, j, d) - (cm_real)coord(k, i, d);
        g += x * x;
    }
    return g;
}

cm_verdict cm_create_status(const cm_call *k)
{
    cm_verdict v = {TMK_OK, -1, 1, 0};
    const tmk_curve_spec *sp = k->spec;
    if (!sp || !k->points || k->curve_null) return v.want = TMK_ERR_NULL, v;
    const unsigned kind = (unsigned)sp->kind, ends = (unsigned)sp->ends;
    if (kind > TMK_CURVE_BASIS || ends > TMK_ENDS_CLOSED) return v.want = TMK_ERR_INVALID, v;
    if (kind == TMK_CURVE_BASIS && !sp->basis) return v.want = TMK_ERR_NULL, v;
    const int cr = kind == TMK_CURVE_CATMULL_ROM;
    if (sp->dim < 1 || sp->dim > TMK_CURVE_MAX_DIM || k->stride < sp->dim ||
        (sp->flags != 0u && sp->flags != TMK_CURVE_ARC_LENGTH) ||
        (cr && !(sp->alpha >= 0.0 && sp->alpha <= 1.0)) ||
        (ends == TMK_ENDS_THROUGH && kind != TMK_CURVE_CATMULL_ROM && kind != TMK_CURVE_BSPLINE))
        return v.want = TMK_ERR_INVALID, v;
    const size_t N = k->npoints;
    if (cr_shape(sp->kind, sp->ends, N, sp->step, &v.nseg) != TMK_OK) return v.want = TMK_ERR_SIZE, v;
    /* The elements the points span, (N-1)*stride + dim, must be addressable. */
    const unsigned __int128 span = (unsigned __int128)(N - 1) * k->stride + sp->dim;
    if (span > (unsigned __int128)(PTRDIFF_MAX / k->prec->esz)) return v.want = TMK_ERR_SIZE, v;
    if (span > k->avail) return v.readable = 0, v; /* the rest needs every point */
    for (size_t i = 0; i < N; i++)
        for (size_t d = 0; d < sp->dim; d++)
            if (!isfinite(coord(k, i, d))) return v.want = TMK_ERR_DOMAIN, v;
    if (kind == TMK_CURVE_BASIS)
        for (int e = 0; e < 16; e++)
            if (!isfinite(sp->basis->m[e / 4][e % 4])) return v.want = TMK_ERR_DOMAIN, v;
    if (cr && sp->alpha > 0.0) {
        /* Every gap is some segment's: n - 1 of them (OPEN; THROUGH reflects the two end gaps),
         * n closed. */
        const size_t ngaps = ends == TMK_ENDS_CLOSED ? N : N - 1;
        for (size_t i = 0; i < ngaps; i++) {
            const cm_real g = gap2(k, i);
            if (g == 0) return v.want = TMK_ERR_INVALID, v;
            if (g < (cm_real)DBL_MIN) v.alt = TMK_ERR_INVALID;
        }
    }
    return v;
}

/* ---- Segments ------------------------------------------------------------------------------- */

/* The cubic B-spline basis functions nonzero on the span [T[3], T[4]] = [0, 1] of the integer
 * knots T[0..7] (the span's knot and three on either side), by Cox-de Boor on polynomials in tau:
 * W[j][r], the coefficient of tau^r in the weight of control point j, times 216. Each level
 * divides by a knot interval of 1, 2 or 3 (a zero one drops its term, 0/0 = 0), so 6/interval
 * is an integer and 6^3 W exact: a segment whose points are equal gets derivative coefficients
 * of exactly 0, as the curve has (rounded weights would leave a residue no bound allows). */
static void bspline_weights(const cm_real T[8], cm_real W[4][4])
{
    cm_real B[7][4] = {{0}};
    B[3][0] = 1; /* degree 0: the span's own interval */
    for (int q = 1; q <= 3; q++) {
        cm_real nx[7][4] = {{0}};
        for (int i = 0; i + q < 7; i++) {
            const cm_real d1 = T[i + q] - T[i], d2 = T[i + q + 1] - T[i + 1];
            for (int r = 0; r < 4; r++) {
                const cm_real lo = r ? B[i][r - 1] : 0, hi = r ? B[i + 1][r - 1] : 0;
                if (d1 != 0) nx[i][r] += 6 / d1 * (lo - T[i] * B[i][r]);            /* (tau - T_i)/d1 */
                if (d2 != 0) nx[i][r] += 6 / d2 * (T[i + q + 1] * B[i + 1][r] - hi); /* (T_{i+q+1} - tau)/d2 */
            }
        }
        memcpy(B, nx, sizeof B);
    }
    memcpy(W, B, 4 * sizeof W[0]);
}

/* The segment's four control points P[j][d] after tmk.h's end rules; *refl gets bit j when P_j is
 * a reflected end point of Catmull-Rom THROUGH (p_{-1} = 2 p_0 - p_1, p_N = 2 p_{N-1} - p_{N-2}),
 * whose difference to its neighbour is then the neighbouring gap, exactly. */
static void segment_points(const cm_call *k, size_t s, cm_real P[4][CM_DIM], unsigned *refl)
{
    const tmk_curve_spec *sp = k->spec;
    const size_t N = k->npoints, dim = sp->dim;
    const int closed = sp->ends == TMK_ENDS_CLOSED;
    *refl = 0;
    for (int j = 0; j < 4; j++) {
        long long i; /* the point index before wrapping */
        switch (sp->kind) {
        case TMK_CURVE_CATMULL_ROM: i = (long long)s + j - (sp->ends == TMK_ENDS_OPEN ? 0 : 1); break;
        case TMK_CURVE_BSPLINE: i = (long long)s + j - (closed ? 1 : 0); break;
        case TMK_CURVE_BEZIER: i = 3 * (long long)s + j; break;
        case TMK_CURVE_HERMITE: i = 2 * (long long)s + j; break;
        default: i = (long long)(s * sp->step) + j; break;
        }
        if (closed) i = ((i % (long long)N) + (long long)N) % (long long)N;
        if (i < 0 || (size_t)i >= N) {
            *refl |= 1u << j;
            continue;
        }
        for (size_t d = 0; d < dim; d++) P[j][d] = coord(k, (size_t)i, d);
    }
}

/* Exactly sum_i t[i] (n <= 4 terms, each exact), rounded once: Shewchuk's growing expansion, then
 * its components from the smallest up. Products of a double with a small integer, or of two
 * doubles, are exact in binary128, so the matrix kinds' coefficients are the exact ones rounded
 * once (a plain sum loses a tangent of 2^-113 against points of 1.5 that cancel). */
static cm_real exact_sum(const cm_real *t, int n)
{
    cm_real e[4];
    int m = 0;
    for (int i = 0; i < n; i++) {
        cm_real q = t[i];
        int k = 0;
        for (int j = 0; j < m; j++) { /* TwoSum(q, e[j]) */
            const cm_real x = q + e[j], bv = x - q, h = (q - (x - bv)) + (e[j] - bv);
            q = x;
            if (h != 0) e[k++] = h;
        }
        if (q != 0) e[k++] = q;
        m = k;
    }
    cm_real v = 0;
    for (int j = 0; j < m; j++) v += e[j];
    return v;
}

static cm_real absr(cm_real x) { return x < 0 ? -x : x; }

/* Catmull-Rom with alpha, exactly as tmk.h writes it: D_i = |P_{i+1} - P_i|^alpha (1 for alpha
 * = 0), m1 = (P1-P0)/D0 - (P2-P0)/(D0+D1) + (P2-P1)/D1 and likewise m2, the Hermite cubic from P1
 * to P2 with tangents T1 = D1 m1, T2 = D1 m2 -- on the differences d_i = P_{i+1} - P_i (so that
 * P2 - P0 = d0 + d1, and a reflected end's difference is its neighbour's). err[d][r] bounds the
 * model's own error in a[d][r]: binary128's roundings of m1's terms, which cancel by up to
 * (D0+D1)/D1, and long double's in the D_i (powl), through the tangents' cancellation-free form.
 * Returns 0 when a gap or D_i is not normal and finite in double (alpha > 0). */
static int catmull_rom(const cm_call *k, cm_real P[4][CM_DIM], unsigned refl, cm_real a[CM_DIM][4],
                       long double err[CM_DIM][4])
{
    const double alpha = k->spec->alpha;
    const size_t dim = k->spec->dim;
    cm_real dl[3][CM_DIM], D[3];
    for (size_t d = 0; d < dim; d++) {
        dl[1][d] = P[2][d] - P[1][d];
        dl[0][d] = refl & 1u ? dl[1][d] : P[1][d] - P[0][d];
        dl[2][d] = refl & 8u ? dl[1][d] : P[3][d] - P[2][d];
    }
    int ok = 1;
    for (int i = 0; i < 3; i++) {
        cm_real g = 0;
        for (size_t d = 0; d < dim; d++) g += dl[i][d] * dl[i][d];
        const long double gl = (long double)g;
        const long double Dl = alpha == 0.0 ? 1.0L : powl(gl, 0.5L * (long double)alpha);
        D[i] = Dl;
        if (alpha > 0.0 && !(gl >= DBL_MIN && gl <= DBL_MAX && Dl >= DBL_MIN && Dl <= DBL_MAX)) ok = 0;
    }
    const long double q = 0x1p-109L, ld = alpha == 0.0 ? 0.0L : 0x1p-59L;
    for (size_t d = 0; d < dim; d++) {
        const cm_real d0 = dl[0][d], d1 = dl[1][d], d2 = dl[2][d];
        const cm_real m1 = d0 / D[0] - (d0 + d1) / (D[0] + D[1]) + d1 / D[1];
        const cm_real m2 = d1 / D[1] - (d1 + d2) / (D[1] + D[2]) + d2 / D[2];
        const cm_real T1 = D[1] * m1, T2 = D[1] * m2;
        a[d][0] = P[1][d];
        a[d][1] = T1;
        a[d][2] = 3 * d1 - 2 * T1 - T2;
        a[d][3] = T1 + T2 - 2 * d1;
        const long double e1 =
            q * (long double)(D[1] * (absr(d0) / D[0] + (absr(d0) + absr(d1)) / (D[0] + D[1]) + absr(d1) / D[1])) +
            ld * (long double)(D[1] * D[1] * absr(d0) / (D[0] * (D[0] + D[1])) + D[0] * absr(d1) / (D[0] + D[1]));
        const long double e2 =
            q * (long double)(D[1] * (absr(d1) / D[1] + (absr(d1) + absr(d2)) / (D[1] + D[2]) + absr(d2) / D[2])) +
            ld * (long double)(D[2] * absr(d1) / (D[1] + D[2]) + D[1] * D[1] * absr(d2) / (D[2] * (D[1] + D[2])));
        const long double mag = (long double)(3 * absr(d1) + 2 * absr(T1) + absr(T2));
        err[d][0] = 0.0L;
        err[d][1] = e1;
        err[d][2] = 2.0L * e1 + e2 + q * mag;
        err[d][3] = e1 + e2 + q * mag;
    }
    return ok;
}

/* The weights W[j][r] (coefficient of tau^r for control point j) of the matrix kinds, times the
 * returned scale (integers for the built-in kinds, so that equal points cancel exactly). */
static cm_real kind_weights(const cm_call *k, size_t nseg, size_t s, cm_real W[4][4])
{
    /* Bernstein: (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3. Hermite (p0, m0, p1, m1): h00 = 1 - 3t^2 +
     * 2t^3, h10 = t - 2t^2 + t^3, h01 = 3t^2 - 2t^3, h11 = t^3 - t^2. */
    static const double bern[4][4] = {{1, -3, 3, -1}, {0, 3, -6, 3}, {0, 0, 3, -3}, {0, 0, 0, 1}};
    static const double herm[4][4] = {{1, 0, -3, 2}, {0, 1, -2, 1}, {0, 0, 3, -2}, {0, 0, -1, 1}};
    const tmk_curve_spec *sp = k->spec;
    switch (sp->kind) {
    case TMK_CURVE_BSPLINE: {
        /* Knots relative to the span's start: uniform (OPEN, CLOSED) or the clamped vector
         * 0,0,0,0,1,...,K,K,K,K, K = nseg (THROUGH). */
        cm_real T[8];
        for (int i = 0; i < 8; i++) {
            long long t = (long long)s + i - 3;
            if (sp->ends == TMK_ENDS_THROUGH) t = t < 0 ? 0 : t > (long long)nseg ? (long long)nseg : t;
            T[i] = (cm_real)(t - (long long)s);
        }
        bspline_weights(T, W);
        return 216;
    }
    case TMK_CURVE_BEZIER:
    case TMK_CURVE_HERMITE:
        for (int j = 0; j < 4; j++)
            for (int r = 0; r < 4; r++) W[j][r] = sp->kind == TMK_CURVE_BEZIER ? bern[j][r] : herm[j][r];
        return 1;
    default: /* the basis kind: row 3-r multiplies tau^r */
        for (int j = 0; j < 4; j++)
            for (int r = 0; r < 4; r++) W[j][r] = sp->basis->m[3 - r][j];
        return 1;
    }
}

/* m differentiated o times (row r multiplies t^(3-r)), for the basis kind's derivative orders. */
static tmk_basis derivative_basis(const tmk_basis *m, int o)
{
    tmk_basis b = *m;
    for (int q = 0; q < o; q++)
        for (int j = 0; j < 4; j++) {
            for (int r = 3; r >= 1; r--) b.m[r][j] = (double)(4 - r) * b.m[r - 1][j];
            b.m[0][j] = 0.0;
        }
    return b;
}

void cm_segment_of(const cm_call *k, size_t nseg, size_t s, const fz_prec *ep, cm_segment *out)
{
    const tmk_curve_spec *sp = k->spec;
    const size_t dim = sp->dim;
    cm_real P[4][CM_DIM], a[CM_DIM][4];
    unsigned refl;
    segment_points(k, s, P, &refl);
    int ok = 1;
    memset(out->err, 0, sizeof out->err);
    if (sp->kind == TMK_CURVE_CATMULL_ROM) {
        ok = catmull_rom(k, P, refl, a, out->err);
    } else {
        cm_real W[4][4];
        const cm_real scale = kind_weights(k, nseg, s, W);
        for (size_t d = 0; d < dim; d++)
            for (int r = 0; r < 4; r++) {
                cm_real t[4];
                for (int j = 0; j < 4; j++) t[j] = W[j][r] * P[j][d];
                a[d][r] = exact_sum(t, 4) / scale;
            }
    }
    /* The coefficients stay normal and finite in the precision the evaluation keeps them in, and
     * (FZ_COND_H, oracle.c) below contract.h's big, so that Horner and the derivatives' factors
     * cannot overflow. */
    const long double lo = ep->tc == TC_F32 ? FLT_MIN : DBL_MIN;
    const long double max = ep->tc == TC_F32 ? FLT_MAX : DBL_MAX, big = tc_consts_of(ep->tc).big;
    for (size_t d = 0; d < dim; d++)
        for (int r = 0; r < 4; r++) {
            out->a[d][r] = (long double)a[d][r];
            out->k[d][r] = refl >> r & 1u ? NAN : (long double)P[r][d]; /* reflected: Catmull-Rom only */
            const long double m = fabsl(out->a[d][r]);
            if (m != 0.0L && !(m >= lo && (fz_drop & FZ_COND_H ? m <= max : m < big))) ok = 0;
        }
    for (int o = 0; o < 3; o++) {
        out->applies[o] = ok;
        if (sp->kind != TMK_CURVE_BASIS || !ok) continue;
        /* The basis kind: also the segment contract's domain, for o's derivative basis, at
         * t = 1 (where every term |t|^(3-r) |M_rj| |k_j| is largest on [0, 1]). */
        const tmk_basis mo = derivative_basis(sp->basis, o);
        for (size_t d = 0; d < dim; d++)
            if (!tc_point_ex(ep->tc, TC_DIRECT, &mo, 1.0L, out->k[d], 0.0, 0u).applies) out->applies[o] = 0;
    }
}

tc_expect cm_expect(const cm_segment *g, const tmk_curve_spec *sp, const fz_prec *ep, int o, size_t d,
                    long double tau)
{
    tc_expect e = sp->kind == TMK_CURVE_BASIS ? tc_curve_basis(ep->tc, o, sp->basis, g->k[d], tau)
                                              : tc_curve(ep->tc, o, g->a[d], tau);
    if (!g->applies[o]) e.applies = 0;
    for (int r = o; r < 4; r++) /* the model's own error, times d^o tau^r / dtau^o */
        e.slack += (long double)(o == 0 ? 1 : o == 1 ? r : r * (r - 1)) * g->err[d][r];
    return e;
}
