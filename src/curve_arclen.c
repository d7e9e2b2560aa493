/* curve_arclen.c -- arc-length tables, built at create by adaptive Clenshaw-Curtis on the speed, and the arc-length entry points. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "curve.h"

/*
 * Method. Each segment's tau in [0, 1] is split into pieces [a, a + h], one tree for both tables.
 * On a piece the speed v = |C'| (per coordinate from the double coefficients) is sampled at the
 * 21 Chebyshev-Lobatto points; its Chebyshev interpolants through all of them ("fine", degree 20)
 * and through every other one ("coarse", degree 10) give the arc length over the piece as
 * polynomials in x = 2 (tau - a)/h - 1: degree 21 for the f64 table (the fine one), 7 for f32
 * (the coarse one truncated: the f32 bound is 2^19 times looser, and its evaluation the fast
 * one). A piece is kept when, for both tables:
 *   - the error estimate is within tol_l: f32, the coarse-truncated minus fine difference,
 *     integrated (its antiderivative's Chebyshev coefficients bound it), plus the fine's own;
 *     f64, the fine coefficients' tail extrapolated from its geometric decay; a tail at the
 *     rounding of the speed itself counts as converged;
 *   - sum |c_j| <= cabs (Horner's rounding stays well below the bound);
 *   - the inverse x(e) of degree DQ, interpolated at DQ + 1 nodes (where x and the arc length are
 *     known), is close enough to the other nodes' x that the run time's Newton steps converge
 *     there and end within tol_u / 4 (see inverse());
 * else it is split: in the middle, or a quarter of the way towards an end where the speed falls
 * steeply (a near-cusp just beyond it, the usual case before a curve's sharp turn), at a point with
 * few bits (exact in float). A cheap look at the coarse coefficients alone rejects the pieces that
 * are clearly too long before the other ten speeds are computed. Where the speed's square root is
 * not smooth (cusps, isolated zeros) pieces shrink there only, until their whole length is below
 * tol_l / 4: then P is linear and any x in the piece is within the bound. A depth limit and a
 * per-segment budget bound the work on inputs outside tmk.h's conditions (such pieces keep the
 * polynomials they have). A piece's length is the fine interpolant's integral (Clenshaw-Curtis, 21
 * points), summed with Neumaier's compensation into the prefix sums. Tolerances are relative to a
 * lower bound of the length (three chords a segment, or a segment's own floor: segment()), as
 * tmk.h's bounds are relative to the length. The speed is computed from C' scaled by a power of
 * two, so that curves of any size within double's range (2^-970 or 2^900) get their tables.
 * The grids (kernel_abi.h) let u at length find a piece with one load.
 */

struct tmk_arclen {
    double length;
    size_t bytes;
    float *rows32;
    double *rows64;
    tmk_arclen_cell_f32 *grid32;
    tmk_arclen_cell_f64 *grid64;
    tmk_arclen_f32 t32;
    tmk_arclen_f64 t64;
    uint32_t first[]; /* nseg + 1, shared: both tables have the same pieces */
};

enum { MV = 20, NV = MV + 1, NP = NV + 1, MC = MV / 2, NC = MC + 1, NCP = NC + 1, MAXDQ = 7, MAXCK = 16 };
enum { BUDGET = 4096, MAXDEPTH = 40 };
#define PI 3.14159265358979323846
#define W32 TMK_ARCLEN_WIDTH(f32)
#define W64 TMK_ARCLEN_WIDTH(f64)
_Static_assert(TMK_ARCLEN_DP_f64 == MV + 1 && TMK_ARCLEN_DP_f32 <= MC + 1,
               "P's degree is one more than its speed interpolant's (f32: truncated)");
_Static_assert(TMK_ARCLEN_DQ_f64 <= MAXDQ && TMK_ARCLEN_DQ_f32 <= MAXDQ, "MAXDQ");
#include "curve_arclen_poly.h" /* (after MAXDQ) */

/* The two tables' shapes ([0] f32, [1] f64); qn: the nodes (of the NV) the inverse interpolates. */
static const struct tshape {
    int f32, dp, dq, newton, qn[MAXDQ + 1], nck, ck[MAXCK]; /* ck: the nodes the inverse is checked at */
} shape[2] = {
    {1, TMK_ARCLEN_DP_f32, TMK_ARCLEN_DQ_f32, TMK_ARCLEN_NEWTON_f32, {0, 4, 8, 12, 16, 20}, 15, {1, 2, 3, 5, 6, 7, 9, 10, 11, 13, 14, 15, 17, 18, 19}},
    {0, TMK_ARCLEN_DP_f64, TMK_ARCLEN_DQ_f64, TMK_ARCLEN_NEWTON_f64, {0, 4, 8, 12, 16, 20}, 7, {1, 2, 6, 10, 14, 18, 19}},
};

typedef struct ctx {
    size_t dim, seg, tries, n, cap; /* pieces so far and room for them */
    double vnoise;                  /* the speed's rounding in this segment, with a margin */
    double vscale;                  /* 2^k: C' is held as 2^-k C', so its squares neither underflow nor overflow */
    double lo;                      /* the curve's length from below (three chords a segment) */
    double unit32, unit32_inv;      /* the f32 table's unit (kernel_abi.h): 2^k, lo 2^k in [1, 2) for lo < 1 */
    float *r32;
    double *r64;
    int nomem;
    double sum, comp; /* Neumaier: the length up to the next piece is sum + comp */
    double tol_l[2], tol_u[2], cabs[2];
    double e2[TMK_CURVE_MAX_DIM], e1[TMK_CURVE_MAX_DIM], e0[TMK_CURVE_MAX_DIM]; /* C' = vscale ((e2 t + e1) t + e0) */
    double xn[NV];              /* the nodes in x: -cos(pi j / 20) */
    double gap[MV], gapmin[MV]; /* xn[j + 1] - xn[j], and the smaller gap next to node j (j >= 1) */
    double tev[NCP], tod[NCP];  /* the even and odd nodes in [0, 1], padded */
    /* The 21-node matrices split by parity (the nodes are symmetric, x_{20-j} = -x_j), by columns:
     * even k from v_j + v_{20-j} (j < 10) and v_10, odd k from v_j - v_{20-j}; the integrals of
     * the even and the odd T_k(-x) over [-1, x_j] for j <= 10; the antiderivatives' odd powers
     * from even k, even powers from odd k. */
    /* (16-byte aligned, with columns of an even number of rows: matvec's SSE2 multiplies read them
     * from memory directly) */
    _Alignas(16) double dct_e[NC][NCP];
    _Alignas(16) double dct_o[MC][MC];
    _Alignas(16) double int_e[NC][NCP];
    _Alignas(16) double int_o[MC][NCP];
    _Alignas(16) double conv_e[NC][NCP];
    _Alignas(16) double conv_o[MC][MC];
    _Alignas(16) double dct_c[NC][NCP];
    double conv0[NV];
    _Alignas(16) double conv32[TMK_ARCLEN_DP_f32][TMK_ARCLEN_DP_f32 + 1]; /* [k][i]: x^i in the antiderivative
                                of T_k(-x) that vanishes at -1, k < DP (f32's truncation) */
    double wint[NP];            /* 1 / (1 - k^2) for even k, else 0: half the integral of T_k */
    double rk[NP + 1];          /* 1 / k (rk[0] = 0) */
} ctx;

static double dmin(double a, double b) { return b < a ? b : a; }
static double dmax(double a, double b) { return b > a ? b : a; }

/* The speed at a + h t_j for the NCP nodes t. GCC's vectors hold the nodes in pairs (SSE2 on
 * x86-64): GCC would vectorize the plain loops over the coordinates instead, adding lanes one by
 * one. Either way each lane's operations are the same. */
static void speeds(const ctx *cx, double a, double h, const double *restrict t, double *restrict v)
{
#if defined(__GNUC__)
    typedef double v2d __attribute__((vector_size(16)));
    enum { NH = NCP / 2 };
    v2d tt[NH], q[NH];
    for (int j = 0; j < NH; j++) {
        const v2d tj = {t[2 * j], t[2 * j + 1]};
        tt[j] = a + h * tj, q[j] = (v2d){0.0, 0.0};
    }
    for (size_t d = 0; d < cx->dim; d++) {
        const v2d e2 = {cx->e2[d], cx->e2[d]}, e1 = {cx->e1[d], cx->e1[d]}, e0 = {cx->e0[d], cx->e0[d]};
        for (int j = 0; j < NH; j++) {
            const v2d g = (e2 * tt[j] + e1) * tt[j] + e0;
            q[j] += g * g;
        }
    }
    for (int j = 0; j < NH; j++) v[2 * j] = sqrt(q[j][0]) * cx->vscale, v[2 * j + 1] = sqrt(q[j][1]) * cx->vscale;
#else
    double tt[NCP], q[NCP] = {0};
    for (int j = 0; j < NCP; j++) tt[j] = a + h * t[j];
    for (size_t d = 0; d < cx->dim; d++) {
        const double e2 = cx->e2[d], e1 = cx->e1[d], e0 = cx->e0[d];
        for (int j = 0; j < NCP; j++) {
            const double g = (e2 * tt[j] + e1) * tt[j] + e0;
            q[j] += g * g;
        }
    }
    for (int j = 0; j < NCP; j++) v[j] = sqrt(q[j]) * cx->vscale;
#endif
}

/* The integral over x in [-1, 1] of sum_{k<=M} c_k T_k, halved (the piece's length over h). */
static double half_integral(const ctx *cx, const double *c, int M)
{
    double s = 0.0;
    for (int k = 0; k <= M; k++) s += c[k] * cx->wint[k];
    return s;
}

/* A bound of |integral over [-1, x] of sum_k d_k T_k| / 2 for x in [-1, 1]: the antiderivative's
 * Chebyshev coefficients A_1 = d_0 - d_2 / 2, A_k = (d_{k-1} - d_{k+1}) / (2k), each term moving
 * by at most 2 |A_k|. */
static double cheb_integral_bound(const ctx *cx, const double *d, int M)
{
    double t[NP + 1], s = fabs(2.0 * d[0] - d[2]) * 0.5; /* d[M + 1], d[M + 2]: zeros */
    for (int k = 2; k <= M + 1; k++) t[k] = fabs(d[k - 1] - d[k + 1]) * 0.5 * cx->rk[k]; /* (vectorizes) */
    for (int k = 2; k <= M + 1; k++) s += t[k];
    return s;
}

/* An error bound (in arc length) from coefficients ck whose last pair is E and the pair four
 * before E2: the tail extrapolated with ratio r per index, integrated (about 2/M of it: an
 * oscillation of degree M), with a margin of 2 or more. A tail down at the rounding of the
 * coefficients or of the speed itself (vnoise: C' in the power basis cancels near its zeros)
 * counts as converged, with that as its error. */
static double tail_error(const ctx *cx, const double *ck, int M, double h, double *ratio)
{
    const double E = dmax(fabs(ck[M]), fabs(ck[M - 1])), E2 = dmax(fabs(ck[M - 4]), fabs(ck[M - 5]));
    const double noise = dmax(0x1p-46 * (fabs(ck[0]) + fabs(ck[1])), cx->vnoise);
    const double r = E2 > 0.0 ? sqrt(sqrt(E / E2)) : 0.0;
    *ratio = E <= noise ? 0.0 : r;
    if (E <= noise) return h * noise;
    return r < 0.8 ? 0.5 * h * E * (r / (1.0 - r) + 0.05) : INFINITY;
}

/* x as the f32 table stores it. Through a volatile float: GCC 12.2's SLP vectorizer at -O3 drops
 * the double -> float -> double round trip from some lanes of such a loop (seen here: q[m] =
 * (double)(float)f[m] for m < 6 left q[4] and q[5] unrounded), and the f32 checks must see the
 * floats the kernels will read. (The tables were the same with and without it on 4320 curves.) */
static double round_to(int f32, double x)
{
    if (!f32) return x;
    volatile float f = (float)x;
    return f;
}

/* The arc length over the piece as c_0 + ... + c_dp x^dp, (h/2) times the antiderivative
 * vanishing at x = -1 of the speed's Chebyshev series (f64: all 21 coefficients; f32: the first
 * DP), rounded as stored. Returns sum |c_j|. */
static double arc_poly(const ctx *cx, int f32, const double *ck, double h, double *c)
{
    double sabs = 0.0;
    const int dp = f32 ? TMK_ARCLEN_DP_f32 : TMK_ARCLEN_DP_f64;
    if (f32) {
        matvec(&cx->conv32[0][0], ck, TMK_ARCLEN_DP_f32, TMK_ARCLEN_DP_f32 + 1, c);
    } else {
        double ce[NCP], co[MC], oe[NCP], oo[MC];
        for (int kk = 0; kk < NC; kk++) ce[kk] = ck[2 * kk];
        for (int kk = 0; kk < MC; kk++) co[kk] = ck[2 * kk + 1];
        matvec(&cx->conv_e[0][0], ce, NC, NCP, oe);
        matvec(&cx->conv_o[0][0], co, MC, MC, oo);
        double c0 = 0.0;
        for (int k = 0; k < NV; k++) c0 += cx->conv0[k] * ck[k];
        c[0] = c0;
        for (int ii = 0; ii < NC; ii++) c[2 * ii + 1] = oe[ii];
        for (int ii = 0; ii < MC; ii++) c[2 * ii + 2] = oo[ii];
    }
    const double un = f32 ? cx->unit32 : 1.0, ui = f32 ? cx->unit32_inv : 1.0; /* (/ un, exactly) */
    for (int i = 0; i <= dp; i++) {
        c[i] = round_to(f32, 0.5 * h * c[i] * un);
        sabs += fabs(c[i]) * ui;
    }
    return sabs;
}

/* The last inverse fitted in a piece, for the other table to reuse when its nodes are the same. */
struct fit {
    const struct tshape *sh;
    double q[MAXDQ + 1];
};

/* The inverse of table i from the nodes' x and scaled arc lengths e (2 L / len - 1, -1 to 1), and
 * whether the run time's Newton steps from it converge within tol_u / 4 at the check nodes (where
 * the interpolation error peaks: between its nodes, and next to the ends). At check node j, with
 * B bounding |dv/dx| and vlo the speed from below next to it (from its neighbours, with margins),
 * K = B / (2 vlo): a Newton step maps an error dx <= the node spacing to K dx^2 when K dx <= 1/2,
 * and the last one leaves at most (h/4) B dx^2 of arc length. */
static int inverse(const ctx *cx, int i, const double *en, const double *v, double h, double *q,
                   struct fit *fit)
{
    const struct tshape *sh = &shape[i];
    if (!fit->sh || fit->sh->dq != sh->dq || memcmp(fit->sh->qn, sh->qn, sizeof sh->qn)) {
        double e[MAXDQ + 1], x[MAXDQ + 1]; /* (the tables' fits are one when their nodes are) */
        for (int m = 0; m <= sh->dq; m++) e[m] = en[sh->qn[m]], x[m] = cx->xn[sh->qn[m]];
        interp(e, x, sh->dq, fit->q);
        fit->sh = sh;
    }
    for (int m = 0; m <= sh->dq; m++) q[m] = round_to(sh->f32, fit->q[m]);
    if (sh->newton == 0) { /* the inverse alone: its x moves the arc length by (h/2) v dx (every
                              node, no early exit: the loop has no branches) */
        int ok = 1;
        for (int c = 0; c < sh->nck; c++) {
            const int j = sh->ck[c];
            double x0 = horner(q, sh->dq, en[j]);
            x0 = x0 < -1.0 ? -1.0 : x0 > 1.0 ? 1.0 : x0;
            const double dx = fabs(x0 - cx->xn[j]), vhi = 1.5 * dmax(v[j], dmax(v[j - 1], v[j + 1]));
            ok &= (dx <= cx->gapmin[j]) & (0.5 * h * vhi * dx <= 0.25 * cx->tol_u[i]);
        }
        return ok;
    }
    for (int c = 0; c < sh->nck; c++) {
        const int j = sh->ck[c];
        const double gl = cx->gap[j - 1], gr = cx->gap[j], gmin = cx->gapmin[j];
        double x0 = horner(q, sh->dq, en[j]);
        x0 = x0 < -1.0 ? -1.0 : x0 > 1.0 ? 1.0 : x0;
        double dx = fabs(x0 - cx->xn[j]);
        const double B = 1.5 * dmax(fabs(v[j] - v[j - 1]) / gl, fabs(v[j + 1] - v[j]) / gr);
        const double vlo = 0.75 * dmin(v[j], dmin(v[j - 1], v[j + 1]));
        if (!(vlo > 0.0 && dx <= gmin && B * dx <= vlo)) return 0;
        for (int it = 1; it < sh->newton; it++) dx = 0.5 * B / vlo * dx * dx;
        if (!(h * B * dx * dx <= cx->tol_u[i])) return 0;
    }
    return 1;
}

/* Room for one more piece in both tables. */
static int grow(ctx *cx)
{
    if (cx->n < cx->cap) return 1;
    const size_t cap = 2 * cx->cap;
    if (cap > UINT32_MAX || cap > SIZE_MAX / (W64 * sizeof(double))) return cx->nomem = 1, 0;
    float *r32 = realloc(cx->r32, cap * W32 * sizeof(float));
    if (r32) cx->r32 = r32;
    double *r64 = r32 ? realloc(cx->r64, cap * W64 * sizeof(double)) : NULL;
    if (r64) cx->r64 = r64;
    if (!r32 || !r64) return cx->nomem = 1, 0;
    cx->cap = cap;
    return 1;
}

/* A row of kernel_abi.h's layout into r (element type T, suffix SFX). Without Newton steps the
 * inverse is stored in u: w_j = q_j h/2, w_0 plus the piece's middle. Lengths times UNIT. */
#define FILL_ROW(T, SFX, UNIT, r, c, q)                                                                  \
    do {                                                                                           \
        const int nw_ = TMK_ARCLEN_NEWTON_##SFX, oq_ = TMK_ARCLEN_OFF_Q(SFX);                      \
        const int op_ = TMK_ARCLEN_OFF_P(SFX), oa_ = TMK_ARCLEN_OFF_A(SFX);                        \
        const double mid_ = (double)cx->seg + a + 0.5 * h, un_ = UNIT;                             \
        for (size_t i_ = (size_t)oa_ + 2; i_ < TMK_ARCLEN_WIDTH(SFX); i_++) (r)[i_] = (T)0;         \
        (r)[0] = (T)(cum * un_), (r)[1] = (T)(len > 0.0 ? 2.0 / (len * un_) : 0.0);                \
        if (nw_) (r)[2] = (T)(0.5 * h), (r)[3] = (T)mid_;                                          \
        for (int j_ = 0; j_ <= TMK_ARCLEN_DQ_##SFX; j_++)                                          \
            (r)[oq_ + j_] = (T)(nw_ ? (q)[j_] : 0.5 * h * (q)[j_] + (j_ == 0 ? mid_ : 0.0));       \
        for (int j_ = 0; j_ <= TMK_ARCLEN_DP_##SFX; j_++) (r)[op_ + j_] = (T)(c)[j_];             \
        (r)[oa_] = (T)a, (r)[oa_ + 1] = (T)(2.0 / h);                                              \
    } while (0)

/* Appends the piece [a, a + h] of length len to both tables. */
static void emit(ctx *cx, double a, double h, double c[2][NP], double q[2][MAXDQ + 1], double len)
{
    if (!grow(cx)) return;
    const double cum = cx->sum + cx->comp;
    FILL_ROW(float, f32, cx->unit32, cx->r32 + cx->n * W32, c[0], q[0]);
    FILL_ROW(double, f64, 1.0, cx->r64 + cx->n * W64, c[1], q[1]);
    const double s = cx->sum + len;
    cx->comp += fabs(cx->sum) >= fabs(len) ? (cx->sum - s) + len : (len - s) + cx->sum;
    cx->sum = s;
    cx->n++;
}

enum { FAIL = 0, POLY, LINEAR };

/* The piece [a, a + h] (depth levels down): both tables' polynomials, or a linear piece for a
 * table where the whole length is within its bound or the work is forced to end; 0 when a table
 * needs it halved (nothing appended). */
static int try_piece(ctx *cx, double a, double h, int depth, double *ve)
{
    const int forced = depth >= MAXDEPTH || ++cx->tries > BUDGET;
    double v[NV], vo[NCP], cc[NCP], r;
    speeds(cx, a, h, cx->tev, ve);
    matvec(&cx->dct_c[0][0], ve, NC, NCP, cc);
    /* The coarse coefficients alone: a piece whose tail predicts an error 16 times the tolerance
     * is halved at once. */
    const double ec = tail_error(cx, cc, MC, h, &r), r2 = r * r, r10 = r2 * r2 * r2 * r2 * r2;
    if (!forced && h * half_integral(cx, cc, MC) > 0.25 * cx->tol_l[1] &&
        (ec > 16.0 * cx->tol_l[0] || ec * r10 > 16.0 * cx->tol_l[1]))
        return 0;
    speeds(cx, a, h, cx->tod, vo);
    double cf[NP], dif[NP + 1], vs[NCP], va[MC], ce[NCP], co[MC];
    for (int j = 0; j < MC; j++) v[2 * j] = ve[j], v[2 * j + 1] = vo[j];
    v[MV] = ve[MC];
    for (int j = 0; j < MC; j++) vs[j] = v[j] + v[MV - j], va[j] = v[j] - v[MV - j];
    vs[MC] = v[MC];
    matvec(&cx->dct_e[0][0], vs, NC, NCP, ce);
    matvec(&cx->dct_o[0][0], va, MC, MC, co);
    for (int kk = 0; kk < NC; kk++) cf[2 * kk] = ce[kk];
    for (int kk = 0; kk < MC; kk++) cf[2 * kk + 1] = co[kk];
    cf[NV] = 0.0;
    const double len = h * half_integral(cx, cf, MV);
    const double e64 = tail_error(cx, cf, MV, h, &r);
    int st[2];
    /* f64 first: where its tail fails (the usual failure) f32's bound is not needed */
    st[1] = !(len > 0.25 * cx->tol_l[1]) || !isfinite(len) ? LINEAR : e64 <= cx->tol_l[1] || forced ? POLY : FAIL;
    if (st[1] == FAIL) return 0;
    for (int k = 0; k < TMK_ARCLEN_DP_f32; k++) dif[k] = cf[k] - cc[k];
    for (int k = TMK_ARCLEN_DP_f32; k < NV; k++) dif[k] = cf[k];
    dif[NV] = dif[NV + 1] = 0.0;
    const double e32 = h * cheb_integral_bound(cx, dif, MV) + e64;
    /* (float cannot hold a piece's length past 2^120: the f32 table of such a curve is linear, as
     * the f32 calls cannot express its lengths anyway) */
    st[0] = !(len > 0.25 * cx->tol_l[0]) || !isfinite(len) || !(len <= 0x1p120) ? LINEAR : e32 <= cx->tol_l[0] || forced ? POLY : FAIL;
    if (st[0] == FAIL) return 0;
    double c[2][NP], q[2][MAXDQ + 1] = {{0}}, y[NP]; /* (q: a forced piece may skip its fit) */
    if (st[0] == POLY || st[1] == POLY) {
        /* 2 L(x_j) / len - 1 at the nodes, the right half by symmetry: the integral to x_{20-j}
         * is the whole less the integral to x_j of the reflected speed (the odd part negated). */
        double ie[NCP], io[NCP];
        matvec(&cx->int_e[0][0], ce, NC, NCP, ie);
        matvec(&cx->int_o[0][0], co, MC, NCP, io);
        const double sc = h / len;
        for (int j = 0; j <= MC; j++) {
            y[j] = (ie[j] + io[j]) * sc - 1.0;
            y[MV - j] = 1.0 - (ie[j] - io[j]) * sc;
        }
        struct fit fit = {NULL, {0}};
        for (int i = 0; i < 2; i++) {
            if (st[i] != POLY) continue;
            const int ok = arc_poly(cx, shape[i].f32, i ? cf : cc, h, c[i]) <= cx->cabs[i] &&
                           inverse(cx, i, y, v, h, q[i], &fit);
            if (!ok && !forced) return 0;
        }
    }
    for (int i = 0; i < 2; i++)
        if (st[i] == LINEAR) {
            memset(c[i], 0, sizeof c[i]);
            memset(q[i], 0, sizeof q[i]);
            c[i][0] = c[i][1] = round_to(shape[i].f32, 0.5 * len * (shape[i].f32 ? cx->unit32 : 1.0));
            q[i][1] = 1.0;
        }
    emit(cx, a, h, c, q, len);
    return 1;
}

/* Where to split [a, a + h] (ve: the speeds at the even nodes): where the speed falls steeply towards an end
 * (a near-cusp just beyond it, the usual case at a curve's sharp turns), a quarter of the way
 * from that end, grading the pieces geometrically towards it; else in the middle. The split is
 * rounded to a multiple of h / 64, so that piece starts have few bits (exact in float down to
 * pieces of 2^-17). */
static double split_at(const ctx *cx, const double *ve, double a, double h)
{
    const double gl = (ve[1] - ve[0]) / ((cx->xn[2] - cx->xn[0]) * ve[0]);
    const double gr = (ve[MC - 1] - ve[MC]) / ((cx->xn[MV] - cx->xn[MV - 2]) * ve[MC]);
    double f = 0.5;
    if (gl > 4.0 && gl > 4.0 * gr) f = 0.25;
    else if (gr > 4.0 && gr > 4.0 * gl) f = 0.75;
    const double q = h / 64.0;
    return a + q * floor(f * 64.0 + 0.5);
}

/* The subtree of [a, a + h]: the piece if both tables take it, else its parts. */
static void node(ctx *cx, double a, double h, int depth)
{
    double ve[NCP];
    if (try_piece(cx, a, h, depth, ve) || cx->nomem) return;
    const double m = split_at(cx, ve, a, h);
    node(cx, a, m - a, depth + 1);
    node(cx, m, a + h - m, depth + 1);
}

/* A lower bound of the length: three chords a segment (norms scaled, so tiny curves stay > 0).
 * Each chord from the coefficients' differences of t^r, not from two positions, whose constant
 * term can swallow the motion (all points equal up to a basis's rounding). */
static double chord_length(const tmk_curve *c)
{
    double sum = 0.0;
    for (size_t s = 0; s < c->nseg; s++) {
        const double *k = c->coef_f64 + s * 4 * c->pad;
        for (int i = 1; i <= 3; i++) {
            const double t1 = i / 3.0, t0 = (i - 1) / 3.0;
            const double d3 = t1 * t1 * t1 - t0 * t0 * t0, d2 = t1 * t1 - t0 * t0, d1 = t1 - t0;
            double ch[TMK_CURVE_MAX_DIM], m = 0.0, q = 0.0;
            for (size_t d = 0; d < c->dim; d++) {
                ch[d] = k[d] * d3 + k[c->pad + d] * d2 + k[2 * c->pad + d] * d1;
                m = dmax(m, fabs(ch[d]));
            }
            if (m > 0.0 && isfinite(m)) {
                const double rm = 1.0 / m; /* (its rounding moves a lower bound by 2^-52) */
                for (size_t d = 0; d < c->dim; d++) q += (ch[d] * rm) * (ch[d] * rm);
                sum += m * sqrt(q);
            }
        }
    }
    return sum;
}

/* Segment s's derivative C' = (e2 t + e1) t + e0 (from its coefficients k), scaled by a power of
 * two, and the tolerances for its pieces: relative to the curve's length from below, lo, or to
 * 2^-8 m, m = sum |e_r| over the coordinates, where that is larger. Every segment's length is at
 * least 2^-8 m: in one coordinate the integral of |e2 t^2 + e1 t + e0| over [0, 1] is at least
 * 0.0277 (|e2| + |e1| + |e0|) (its minimum over the sphere), and the Euclidean norm over up to 16
 * coordinates at least their sum / 4. So the floor keeps the bounds relative to the length, and
 * the tolerances never fall below the speed's own rounding (vnoise, 2^-49 m) where the chords
 * lost the motion to rounding (points equal up to a basis's rounding: C' is that rounding). */
static void segment(ctx *cx, const double *k, size_t pad)
{
    double mag = 0.0, top = 0.0;
    for (size_t d = 0; d < cx->dim; d++) {
        cx->e2[d] = 3.0 * k[d], cx->e1[d] = 2.0 * k[pad + d], cx->e0[d] = k[2 * pad + d];
        mag += fabs(cx->e2[d]) + fabs(cx->e1[d]) + fabs(cx->e0[d]);
        top = dmax(top, dmax(fabs(cx->e2[d]), dmax(fabs(cx->e1[d]), fabs(cx->e0[d]))));
    }
    /* 2^-ilogb(top): scaling by it is exact, and top becomes [1, 2) (so the squares of 16
     * coordinates' 3-term sums stay far from both ends of double's range) */
    const int ex = top > 0.0 && isfinite(top) ? ilogb(top) : 0;
    if (ex > -1000 && ex < 1000) { /* 2^-ex a normal double: its products are exact, as scalbn's */
        const double sc = scalbn(1.0, -ex);
        for (size_t d = 0; d < cx->dim; d++) cx->e2[d] *= sc, cx->e1[d] *= sc, cx->e0[d] *= sc;
    } else {
        for (size_t d = 0; d < cx->dim; d++)
            cx->e2[d] = scalbn(cx->e2[d], -ex), cx->e1[d] = scalbn(cx->e1[d], -ex), cx->e0[d] = scalbn(cx->e0[d], -ex);
    }
    cx->vscale = scalbn(1.0, ex);
    cx->vnoise = 0x1p-49 * mag;
    const double ref = dmax(cx->lo, 0x1p-8 * mag);
    const double tol[2][3] = {{0x1p-23, 0x1p-18, 0x1p-4}, {0x1p-41, 0x1p-37, 0x1p6}}; /* tol_l, tol_u, cabs */
    for (int i = 0; i < 2; i++) cx->tol_l[i] = tol[i][0] * ref, cx->tol_u[i] = tol[i][1] * ref, cx->cabs[i] = tol[i][2] * ref;
}

static void init_ctx(ctx *cx, const tmk_curve *c, double lo)
{
    cx->dim = c->dim;
    cx->lo = lo;
    /* Float's table in units of 2^-k, so that the pieces of a short curve keep 2 / P(1) finite (k
     * at most 120, for 2^k to stay a float) */
    cx->unit32 = lo > 0.0 && lo < 1.0 ? scalbn(1.0, ilogb(lo) < -120 ? 120 : -ilogb(lo)) : 1.0;
    cx->unit32_inv = 1.0 / cx->unit32;
    double cs[2 * MV]; /* cos(pi m / 20) */
    for (int m = 0; m < 2 * MV; m++) cs[m] = cos(PI * m / MV);
    cs[MV / 2] = cs[3 * MV / 2] = 0.0;
    for (int j = 0; j < NV; j++) cx->xn[j] = -cs[j];
    for (int j = 0; j < MV; j++) cx->gap[j] = cx->xn[j + 1] - cx->xn[j];
    for (int j = 1; j < MV; j++) cx->gapmin[j] = dmin(cx->gap[j - 1], cx->gap[j]);
    for (int j = 0; j < NCP; j++) {
        cx->tev[j] = 0.5 * (cx->xn[j < NC ? 2 * j : MV] + 1.0);
        cx->tod[j] = 0.5 * (cx->xn[j < MC ? 2 * j + 1 : MV - 1] + 1.0);
    }
    /* c_k = (2/M) sum''_j f_j cos(pi j k / M), the end terms halved, c_0 and c_M halved again. */
    for (int k = 0; k < NV; k++)
        for (int j = 0; j <= MV / 2; j++) {
            const double w = cs[(j * k) % (2 * MV)] * (2.0 / MV) * (j == 0 ? 0.5 : 1.0) * (k == 0 || k == MV ? 0.5 : 1.0);
            if (k % 2 == 0) cx->dct_e[j][k / 2] = w;
            else if (j < MV / 2) cx->dct_o[j][k / 2] = w;
        }
    for (int j = 0; j < NC; j++)
        for (int k = 0; k < NC; k++)
            cx->dct_c[j][k] = cs[(2 * j * k) % (2 * MV)] * (2.0 / MC) * (j == 0 || j == MC ? 0.5 : 1.0) *
                              (k == 0 || k == MC ? 0.5 : 1.0);
    /* The integral over [-1, x_j] of T_k(-x) dx = F_k(1) - F_k(cos t_j), F_k the antiderivative of
     * T_k: F_0 = xi, F_1 = xi^2 / 2, F_k = T_{k+1} / (2 (k+1)) - T_{k-1} / (2 (k-1)). */
    for (int k = 0; k < NV; k++)
        for (int j = 0; j <= MV / 2; j++) {
            const double ck = cs[j];
            const double v = k == 0   ? 1.0 - ck
                             : k == 1 ? 0.5 * (1.0 - ck * ck)
                                      : (1.0 - cs[((k + 1) * j) % (2 * MV)]) / (2.0 * (k + 1)) -
                                            (1.0 - cs[((k - 1) * j) % (2 * MV)]) / (2.0 * (k - 1));
            if (k % 2 == 0) cx->int_e[k / 2][j] = v;
            else cx->int_o[k / 2][j] = v;
        }
    /* T_k(-x) = (-1)^k T_k(x); T_{k+1} = 2 x T_k - T_{k-1} (integers, exact). Its antiderivative
     * sum_i T[k][i] x^(i+1) / (i+1), less its value at -1. */
    double T[NV][NV] = {{0}};
    T[0][0] = 1.0, T[1][1] = 1.0;
    for (int k = 1; k + 1 < NV; k++)
        for (int i = 0; i <= k + 1; i++) T[k + 1][i] = (i ? 2.0 * T[k][i - 1] : 0.0) - T[k - 1][i];
    for (int k = 0; k < NV; k++) {
        double col[NP] = {0}, c0 = 0.0;
        for (int i = 0; i <= k; i++) {
            col[i + 1] = ((k & 1) ? -T[k][i] : T[k][i]) / (i + 1);
            c0 += (i & 1) ? -col[i + 1] : col[i + 1]; /* minus the value at -1 */
        }
        cx->conv0[k] = c0;
        for (int ii = 0; ii < NCP; ii++) { /* T_k(-x) has powers of k's parity: the antiderivative the other */
            if (k % 2 == 0 && 2 * ii + 1 < NP) cx->conv_e[k / 2][ii] = col[2 * ii + 1];
            if (k % 2 == 1 && ii < MC) cx->conv_o[k / 2][ii] = col[2 * ii + 2];
        }
        if (k < TMK_ARCLEN_DP_f32) {
            memcpy(cx->conv32[k], col, sizeof cx->conv32[k]); /* (degree k + 1 <= DP) */
            cx->conv32[k][0] = c0;
        }
    }
    for (int k = 0; k < NP; k++) cx->wint[k] = (k & 1) || k > MV ? 0.0 : 1.0 / (1.0 - (double)k * k);
    for (int k = 1; k <= NP; k++) cx->rk[k] = 1.0 / k;
}

/* The grid of a table (rows of width W, element T; np pieces, the rows' cum as stored): cell g's
 * first piece at (g - m) cells and the next start up to (g + 1 + m), or the search flag. */
#define FILL_GRID(T, grid, ng, rows, W, m, length)                                                         \
    do {                                                                                           \
        const double w_ = length / (double)(ng);                                                   \
        for (size_t g_ = 0, p_ = 0; g_ < (ng); g_++) {                                             \
            const double lo_ = ((double)g_ - (m)) * w_, hi_ = ((double)g_ + 1.0 + (m)) * w_;      \
            while (p_ + 1 < np && (double)(rows)[(p_ + 1) * (W)] <= lo_) p_++;                     \
            size_t k_ = 0;                                                                         \
            while (k_ < 2 && p_ + 1 + k_ < np && (double)(rows)[(p_ + 1 + k_) * (W)] <= hi_) k_++; \
            (grid)[g_].p = (uint32_t)p_ | (k_ > 1 ? TMK_ARCLEN_CELL_SEARCH : 0u);                  \
            (grid)[g_].c1 = k_ >= 1 ? (rows)[(p_ + 1) * (W)] : (T)INFINITY;                        \
        }                                                                                          \
    } while (0)

tmk_status tmk_curve_arclen_build(tmk_curve *curve)
{
    const size_t nseg = curve->nseg, pad = curve->pad;
    ctx *cx = calloc(1, sizeof *cx);
    struct tmk_arclen *al = malloc(sizeof *al + (nseg + 1) * sizeof(uint32_t));
    tmk_status st = TMK_ERR_NOMEM;
    if (!cx || !al) goto fail;
    init_ctx(cx, curve, chord_length(curve));
    cx->cap = nseg <= UINT32_MAX / 4 ? 3 * nseg + 16 : nseg + 16; /* 1 to 3 pieces a segment is usual */
    cx->r32 = malloc(cx->cap * W32 * sizeof(float));
    cx->r64 = malloc(cx->cap * W64 * sizeof(double));
    if (!cx->r32 || !cx->r64) goto fail;
    for (size_t s = 0; s < nseg && !cx->nomem; s++) {
        segment(cx, curve->coef_f64 + s * 4 * pad, pad);
        cx->seg = s, cx->tries = 0;
        al->first[s] = (uint32_t)cx->n;
        node(cx, 0.0, 1.0, 0);
    }
    if (cx->nomem || !grow(cx)) goto fail;
    const size_t np = cx->n;
    /* The sentinel row after the last piece: a = cum = +inf, so searches stop before it. */
    const size_t a32 = TMK_ARCLEN_OFF_A(f32), a64 = TMK_ARCLEN_OFF_A(f64);
    for (size_t i = 0; i < W32; i++) cx->r32[np * W32 + i] = i == 0 || i == a32 ? INFINITY : 0.0f;
    for (size_t i = 0; i < W64; i++) cx->r64[np * W64 + i] = i == 0 || i == a64 ? INFINITY : 0.0;
    /* Shrinking in place, usually; a failure leaves the larger block, which is as good. */
    float *r32 = realloc(cx->r32, (np + 1) * W32 * sizeof(float));
    if (r32) cx->r32 = r32;
    double *r64 = realloc(cx->r64, (np + 1) * W64 * sizeof(double));
    if (r64) cx->r64 = r64;
    const size_t nfirst = nseg + 1, ng32 = np < ((size_t)1 << 27) ? 8 * np : (size_t)1 << 30;
    const size_t ng64 = np < ((size_t)1 << 28) ? 4 * np : (size_t)1 << 30;
    const double length = cx->sum + cx->comp;
    struct tmk_arclen *al2 = realloc(al, sizeof *al + nfirst * sizeof(uint32_t));
    tmk_arclen_cell_f32 *g32 = malloc(ng32 * sizeof *g32);
    tmk_arclen_cell_f64 *g64 = malloc(ng64 * sizeof *g64);
    if (al2) al = al2;
    if (!al2 || !g32 || !g64) {
        free(g32), free(g64);
        goto fail;
    }
    al->first[nseg] = (uint32_t)np;
    /* Cell g covers [g - m, g + 1 + m] cells of arc length, the margin m covering the rounding of
     * the cell index (in float: s * scale is within ngrid 2^-23 cells). */
    FILL_GRID(float, g32, ng32, cx->r32, W32, 0.0625 + (double)ng32 * 0x1p-22, length * cx->unit32);
    FILL_GRID(double, g64, ng64, cx->r64, W64, 0.0625, length);
    al->grid32 = g32, al->grid64 = g64;
    al->rows32 = cx->r32;
    al->rows64 = cx->r64;
    al->length = length;
    al->bytes = sizeof *al + nfirst * sizeof(uint32_t) + ng32 * sizeof *g32 + ng64 * sizeof *g64 +
                (np + 1) * (W32 * sizeof(float) + W64 * sizeof(double));
    const float l32 = (float)(length * cx->unit32), u32 = (float)cx->unit32, ui32 = (float)cx->unit32_inv;
    al->t32 = (tmk_arclen_f32){al->rows32, al->first, g32, np, ng32, l32,
                               l32 > 0.0f ? (float)((double)ng32 / (double)l32) : 0.0f, u32, ui32,
                               tmk_round_down_f32(ng32 - 1), tmk_round_down_f32(nseg), tmk_round_down_f32(nseg - 1)};
    al->t64 = (tmk_arclen_f64){al->rows64, al->first, g64, np, ng64, length,
                               length > 0.0 ? (double)ng64 / length : 0.0, 1.0, 1.0, tmk_round_down_f64(ng64 - 1),
                               tmk_round_down_f64(nseg), tmk_round_down_f64(nseg - 1)};
    curve->arclen = al;
    free(cx);
    return TMK_OK;
fail:
    if (cx) free(cx->r32), free(cx->r64);
    free(cx);
    free(al);
    return st;
}

void tmk_curve_arclen_free(tmk_curve *curve)
{
    if (curve->arclen) {
        free(curve->arclen->rows32), free(curve->arclen->rows64);
        free(curve->arclen->grid32), free(curve->arclen->grid64);
    }
    free(curve->arclen);
    curve->arclen = NULL;
}

size_t tmk_curve_arclen_pieces(const tmk_curve *curve) { return curve && curve->arclen ? curve->arclen->t64.npieces : 0; }
size_t tmk_curve_arclen_bytes(const tmk_curve *curve) { return curve && curve->arclen ? curve->arclen->bytes : 0; }
const tmk_arclen_f32 *tmk_curve_arclen_f32(const tmk_curve *curve) { return curve->arclen ? &curve->arclen->t32 : NULL; }
const tmk_arclen_f64 *tmk_curve_arclen_f64(const tmk_curve *curve) { return curve->arclen ? &curve->arclen->t64 : NULL; }

/* ---- entry points ------------------------------------------------------------------------------ */

double tmk_curve_length(const tmk_curve *curve)
{
    return curve && curve->arclen ? curve->arclen->length : NAN;
}

/* The checks of the two array calls after n == 0 and the NULL checks: the flag, the size, and
 * in and out either the same array or apart. */
static tmk_status arclen_check(const tmk_curve *curve, const void *in, const void *out, size_t n, size_t esz)
{
    if (!curve->arclen) return TMK_ERR_INVALID;
    if (n > PTRDIFF_MAX / esz) return TMK_ERR_SIZE;
    const uintptr_t a = (uintptr_t)in, b = (uintptr_t)out;
    if (a != b && a < b + n * esz && b < a + n * esz) return TMK_ERR_OVERLAP;
    return TMK_OK;
}

#define ARCLEN_ARRAY(NAME, SFX, S, IN, OUT, KER, TAB)                                            \
    tmk_status NAME(const tmk_curve *curve, const S *IN, S *OUT, size_t n)                       \
    {                                                                                            \
        if (n == 0) return TMK_OK;                                                               \
        if (!curve || !IN || !OUT) return TMK_ERR_NULL;                                          \
        const tmk_status st = arclen_check(curve, IN, OUT, n, sizeof(S));                        \
        if (st != TMK_OK) return st;                                                             \
        const tmk_kernels *kt = tmk_active_kernels();                                            \
        if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;                                \
        kt->SFX->KER(&curve->arclen->TAB, IN, OUT, n);                                           \
        return TMK_OK;                                                                           \
    }
ARCLEN_ARRAY(tmk_curve_length_at_f32, f32, float, u, s, arclen_at, t32)
ARCLEN_ARRAY(tmk_curve_length_at_f64, f64, double, u, s, arclen_at, t64)
ARCLEN_ARRAY(tmk_curve_u_at_length_f32, f32, float, s, u, arclen_u, t32)
ARCLEN_ARRAY(tmk_curve_u_at_length_f64, f64, double, s, u, arclen_u, t64)

/* tmk_curve_eval's checks with nout for n; nout == 1 is TMK_ERR_SIZE at the size step. */
#define ARCLEN_SAMPLE(SFX, S, TAB)                                                               \
    tmk_status tmk_curve_sample_by_length_##SFX(const tmk_curve *curve, size_t nout, int nderiv, \
                                                S *const *out, size_t out_stride)                \
    {                                                                                            \
        if (nout == 0) return TMK_OK;                                                            \
        if (!curve || !out) return TMK_ERR_NULL;                                                 \
        if (!curve->arclen) return TMK_ERR_INVALID;                                              \
        const tmk_status st = tmk_curve_check_out(curve, NULL, sizeof(S), nout, nderiv,          \
                                                  (void *const *)out, out_stride);               \
        if (st == TMK_ERR_INVALID || st == TMK_ERR_NULL) return st;                              \
        if (nout == 1) return TMK_ERR_SIZE;                                                      \
        if (st != TMK_OK) return st;                                                             \
        const tmk_kernels *kt = tmk_active_kernels();                                            \
        if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;                                \
        kt->SFX->arclen_sample(&curve->arclen->TAB, curve->coef_##SFX, curve->dim, nout, nderiv, \
                               out, out_stride);                                                 \
        return TMK_OK;                                                                           \
    }
ARCLEN_SAMPLE(f32, float, t32)
ARCLEN_SAMPLE(f64, double, t64)
