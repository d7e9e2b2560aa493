/* curve_arclen.c -- the arc-length tables, built at create by adaptive Clenshaw-Curtis on the speed (curve_arclen_api.c has the entry points). */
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
 * Order of work. The trees of CHUNK segments grow a level at a time, so that each step of the
 * arithmetic runs over every try of the level that reaches it, one try a vector lane: the
 * kernels' arclen_stage (kernel_abi.h; tmk_build_kernels picks the ISA) computes the speeds, the
 * coefficients and their tails' estimates, the length, the polynomials as stored, the inverse and
 * its errors at the check nodes, each product and sum rounded on its own, so the tables are the
 * same bits on every ISA; the decisions (coarse_ok, fine_ok, keep) stay here. A tree's kept
 * pieces do not depend on the order its tries run in (but for a segment past the budget), and they
 * are emitted in u order.
 */

enum { MV = 20, NV = MV + 1, NP = NV + 1, MC = MV / 2, NC = MC + 1, NCP = NC + 1, MAXDQ = 7 };
enum { BUDGET = 4096, MAXDEPTH = 40 };
#define PI 3.14159265358979323846
#define W32 TMK_ARCLEN_WIDTH(f32)
#define W64 TMK_ARCLEN_WIDTH(f64)
_Static_assert(TMK_ARCLEN_DP_f64 == MV + 1 && TMK_ARCLEN_DP_f32 <= MC + 1,
               "P's degree is one more than its speed interpolant's (f32: truncated)");
_Static_assert(TMK_ARCLEN_DQ_f64 <= MAXDQ && TMK_ARCLEN_DQ_f32 <= MAXDQ, "MAXDQ");

/* The two tables' shapes ([0] f32, [1] f64). Both inverses are the one fit through the nodes
 * {0, 4, 8, 12, 16, 20} (of the NV); f32's is checked at the other nodes but 0 and 20, f64's at
 * {1, 2, 6, 10, 14, 18, 19} (init_ctx; the kernels' stage 2 works them out). */
static const struct tshape {
    int f32, dp, dq, newton;
} shape[2] = {
    {1, TMK_ARCLEN_DP_f32, TMK_ARCLEN_DQ_f32, TMK_ARCLEN_NEWTON_f32},
    {0, TMK_ARCLEN_DP_f64, TMK_ARCLEN_DQ_f64, TMK_ARCLEN_NEWTON_f64},
};
_Static_assert(TMK_ARCLEN_DQ_f32 == 5 && TMK_ARCLEN_DQ_f64 == 5 && TMK_ARCLEN_NEWTON_f32 == 0 && TMK_ARCLEN_NEWTON_f64 > 0,
               "stage 2 fits one quintic inverse; f32 checks it alone, f64 after Newton steps");

/* A segment's scale and tolerances (segment()). */
typedef struct seginfo {
    double vnoise;             /* the speed's rounding in this segment, with a margin */
    double vscale;             /* 2^k: C' is held as 2^-k C', so its squares neither underflow nor overflow */
    double tol_l[2], tol_u[2], cabs[2];
    size_t tries;
} seginfo;

typedef struct ctx {
    size_t dim, n, cap;             /* pieces so far and room for them */
    double lo;                      /* the curve's length from below (three chords a segment) */
    float *r32;
    double *r64;
    int nomem;
    double sum, comp; /* Neumaier: the length up to the next piece is sum + comp */
    /* The 21-node matrices split by parity (the nodes are symmetric, x_{20-j} = -x_j), by columns:
     * even k from v_j + v_{20-j} (j < 10) and v_10, odd k from v_j - v_{20-j}; the integrals of
     * the even and the odd T_k(-x) over [-1, x_j] for j <= 10; the antiderivatives' odd powers
     * from even k, even powers from odd k (kernel_abi.h's tmk_arclen_mats); the nodes in x,
     * -cos(pi j / 20), and gap (xn[j + 1] - xn[j]) and gapmin (the smaller gap next to node j);
     * the f32 table's unit (2^k, lo 2^k in [1, 2) for lo < 1). */
    tmk_arclen_mats m;
    TMK_ARCLEN_STAGE_SIG((*stage));
} ctx;

static double dmin(double a, double b) { return b < a ? b : a; }
static double dmax(double a, double b) { return b > a ? b : a; }

/* An error bound (in arc length) from a tail of coefficients (t: the kernel's numbers of it,
 * kernel_abi.h's TMK_ARCLEN_TAIL_*, E its last pair and E2 the pair four before): the tail
 * extrapolated with ratio r per index, integrated (about 2/M of it: an oscillation of degree M),
 * with a margin of 2 or more. A tail down at the rounding of the coefficients or of the speed itself
 * (vnoise: C' in the power basis cancels near its zeros) counts as converged, with that as its
 * error. */
static double tail_error(const seginfo *sg, const double *t, double h, double *ratio)
{
    const double E = t[TMK_ARCLEN_TAIL_E], E2 = t[TMK_ARCLEN_TAIL_E2];
    const double noise = dmax(t[TMK_ARCLEN_TAIL_FLOOR], sg->vnoise);
    const double r = E2 > 0.0 ? t[TMK_ARCLEN_TAIL_R] : 0.0;
    *ratio = E <= noise ? 0.0 : r;
    if (E <= noise) return h * noise;
    return r < 0.8 ? (E2 > 0.0 ? t[TMK_ARCLEN_TAIL_ERR] : 0.5 * h * E * 0.05) : INFINITY; /* (r = 0: E2 = 0) */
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

/* Whether table i's inverse (stage 2's fit through the nodes qn, kernel_abi.h) brings the run
 * time's Newton steps within tol_u / 4 at the check nodes (where the interpolation error peaks:
 * between its nodes, and next to the ends). Float's, used alone, moves the arc length by (h/2) v
 * dx at node j. For double's, with B bounding |dv/dx| and vlo the speed from below next to it (from
 * its neighbours, with margins), K = B / (2 vlo): a Newton step maps an error dx <= the node
 * spacing to K dx^2 when K dx <= 1/2, and the last one leaves at most (h/4) B dx^2 of arc length. */
static int inverse(const ctx *cx, const seginfo *sg, int i, const tmk_arclen_piece *tv)
{
    const struct tshape *sh = &shape[i];
    if (sh->newton == 0) {
        int ok = 1;
        for (int c = 0; c < 15; c++)
            ok &= (tv->dx32[c] <= cx->m.gapmin[cx->m.ck32[c]]) & (tv->w32[c] <= 0.25 * sg->tol_u[i]);
        return ok;
    }
    for (int c = 0; c < 7; c++) /* (the kernel's bdx64 = B dx, fin64 = h B dx^2 after the steps) */
        if (!(tv->vlo64[c] > 0.0 && tv->dx64[c] <= cx->m.gapmin[cx->m.ck64[c]] && tv->bdx64[c] <= tv->vlo64[c] &&
              tv->fin64[c] <= sg->tol_u[i]))
            return 0;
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
        const double mid_ = (double)seg + a + 0.5 * h, un_ = UNIT;                             \
        for (size_t i_ = (size_t)oa_ + 2; i_ < TMK_ARCLEN_WIDTH(SFX); i_++) (r)[i_] = (T)0;         \
        (r)[0] = (T)(cum * un_), (r)[1] = (T)(len > 0.0 ? 2.0 / (len * un_) : 0.0);                \
        if (nw_) (r)[2] = (T)(0.5 * h), (r)[3] = (T)mid_;                                          \
        for (int j_ = 0; j_ <= TMK_ARCLEN_DQ_##SFX; j_++)                                          \
            (r)[oq_ + j_] = (T)(nw_ ? (q)[j_] : 0.5 * h * (q)[j_] + (j_ == 0 ? mid_ : 0.0));       \
        for (int j_ = 0; j_ <= TMK_ARCLEN_DP_##SFX; j_++) (r)[op_ + j_] = (T)(c)[j_];             \
        (r)[oa_] = (T)a, (r)[oa_ + 1] = (T)(2.0 / h);                                              \
    } while (0)

/* Appends the piece [a, a + h] of length len to both tables. */
static void emit(ctx *cx, size_t seg, double a, double h, const double c[2][NP], const double q[2][MAXDQ + 1],
                 double len)
{
    if (!grow(cx)) return;
    const double cum = cx->sum + cx->comp;
    FILL_ROW(float, f32, cx->m.unit32, cx->r32 + cx->n * W32, c[0], q[0]);
    FILL_ROW(double, f64, 1.0, cx->r64 + cx->n * W64, c[1], q[1]);
    const double s = cx->sum + len;
    cx->comp += fabs(cx->sum) >= fabs(len) ? (cx->sum - s) + len : (len - s) + cx->sum;
    cx->sum = s;
    cx->n++;
}

enum { FAIL = 0, POLY, LINEAR };

/* A try: the piece [a, a + h] of segment seg, depth levels down. */
typedef struct item {
    size_t seg;
    int depth, forced, st[2];
    double a, h, len;
} item;

/* A kept piece, until the pieces of its segments are emitted in order. */
typedef struct rec {
    size_t seg;
    double a, h, len;
    double c[2][NP], q[2][MAXDQ + 1];
} rec;

/* Stage 0's verdict: a piece whose coarse tail predicts an error 16 times the tolerance is halved
 * at once. */
static int coarse_ok(const seginfo *sg, const item *it, const tmk_arclen_piece *tv)
{
    double r;
    const double ec = tail_error(sg, tv->t0, it->h, &r), r2 = r * r, r10 = r2 * r2 * r2 * r2 * r2;
    return it->forced || !(tv->t0[TMK_ARCLEN_TAIL_MORE] > 0.25 * sg->tol_l[1] &&
                           (ec > 16.0 * sg->tol_l[0] || ec * r10 > 16.0 * sg->tol_l[1]));
}

/* Stage 1's: the length, and for each table a polynomial, a linear piece (the whole length within
 * its bound, or the work forced to end) or FAIL (halve). */
static int fine_ok(const seginfo *sg, item *it, const tmk_arclen_piece *tv)
{
    double r;
    const double h = it->h;
    const double len = tv->len[0]; /* (h times half the fine integral, by the kernel) */
    const double e64 = tail_error(sg, tv->t1, h, &r);
    int *st = it->st;
    it->len = len;
    /* f64 first: where its tail fails (the usual failure) f32's bound is not needed */
    st[1] = !(len > 0.25 * sg->tol_l[1]) || !isfinite(len) ? LINEAR : e64 <= sg->tol_l[1] || it->forced ? POLY : FAIL;
    if (st[1] == FAIL) return 0;
    const double e32 = h * tv->t1[TMK_ARCLEN_TAIL_MORE] + e64;
    /* (float cannot hold a piece's length past 2^120: the f32 table of such a curve is linear, as
     * the f32 calls cannot express its lengths anyway) */
    st[0] = !(len > 0.25 * sg->tol_l[0]) || !isfinite(len) || !(len <= 0x1p120) ? LINEAR : e32 <= sg->tol_l[0] || it->forced ? POLY : FAIL;
    return st[0] != FAIL;
}

/* The polynomial tables' sums and inverses (tv: the stage outputs, NULL where neither table
 * takes a polynomial: no stage 2), then the kept piece into out; 0 when a table needs the piece
 * halved. */
static int keep(const ctx *cx, const seginfo *sg, const item *it, const tmk_arclen_piece *tv, rec *out)
{
    const double h = it->h, len = it->len;
    out->seg = it->seg, out->a = it->a, out->h = h, out->len = len;
    memset(out->q, 0, sizeof out->q); /* (a forced piece whose sum is too large keeps no fit) */
    if (tv) {
        for (int i = 0; i < 2; i++) {
            if (it->st[i] != POLY) continue;
            const int dp = shape[i].dp, dq = shape[i].dq;
            const int small = (i ? tv->abs64[0] : tv->abs32[0]) <= sg->cabs[i];
            memcpy(out->c[i], i ? tv->c64 : tv->c32, (size_t)(dp + 1) * sizeof(double));
            if (small) memcpy(out->q[i], i ? tv->q64 : tv->q32, (size_t)(dq + 1) * sizeof(double));
            if (!(small && inverse(cx, sg, i, tv)) && !it->forced) return 0;
        }
    }
    for (int i = 0; i < 2; i++)
        if (it->st[i] == LINEAR) {
            memset(out->c[i], 0, sizeof out->c[i]);
            memset(out->q[i], 0, sizeof out->q[i]);
            out->c[i][0] = out->c[i][1] = round_to(shape[i].f32, 0.5 * len * (shape[i].f32 ? cx->m.unit32 : 1.0));
            out->q[i][1] = 1.0;
        }
    return 1;
}

/* Where to split [a, a + h] (ve: the speeds at the even nodes): where the speed falls steeply towards an end
 * (a near-cusp just beyond it, the usual case at a curve's sharp turns), a quarter of the way
 * from that end, grading the pieces geometrically towards it; else in the middle. The split is
 * rounded to a multiple of h / 64, so that piece starts have few bits (exact in float down to
 * pieces of 2^-17). */
static double split_at(const ctx *cx, const double *ve, double a, double h)
{
    const double gl = (ve[1] - ve[0]) / ((cx->m.xn[2] - cx->m.xn[0]) * ve[0]);
    const double gr = (ve[MC - 1] - ve[MC]) / ((cx->m.xn[MV] - cx->m.xn[MV - 2]) * ve[MC]);
    double f = 0.5;
    if (gl > 4.0 && gl > 4.0 * gr) f = 0.25;
    else if (gr > 4.0 && gr > 4.0 * gl) f = 0.75;
    const double q = h / 64.0;
    return a + q * floor(f * 64.0 + 0.5);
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
static void segment(const ctx *cx, const double *k, size_t pad, seginfo *sg, double *e)
{
    double mag = 0.0, top = 0.0, *e2 = e, *e1 = e + cx->dim, *e0 = e + 2 * cx->dim;
    for (size_t d = 0; d < cx->dim; d++) {
        e2[d] = 3.0 * k[d], e1[d] = 2.0 * k[pad + d], e0[d] = k[2 * pad + d];
        mag += fabs(e2[d]) + fabs(e1[d]) + fabs(e0[d]);
        top = dmax(top, dmax(fabs(e2[d]), dmax(fabs(e1[d]), fabs(e0[d]))));
    }
    /* 2^-ilogb(top): scaling by it is exact, and top becomes [1, 2) (so the squares of 16
     * coordinates' 3-term sums stay far from both ends of double's range) */
    const int ex = top > 0.0 && isfinite(top) ? ilogb(top) : 0;
    if (ex > -1000 && ex < 1000) { /* 2^-ex a normal double: its products are exact, as scalbn's */
        const double sc = scalbn(1.0, -ex);
        for (size_t d = 0; d < 3 * cx->dim; d++) e[d] *= sc;
    } else {
        for (size_t d = 0; d < 3 * cx->dim; d++) e[d] = scalbn(e[d], -ex);
    }
    sg->vscale = scalbn(1.0, ex);
    sg->vnoise = 0x1p-49 * mag;
    sg->tries = 0;
    const double ref = dmax(cx->lo, 0x1p-8 * mag);
    const double tol[2][3] = {{0x1p-23, 0x1p-18, 0x1p-4}, {0x1p-41, 0x1p-37, 0x1p6}}; /* tol_l, tol_u, cabs */
    for (int i = 0; i < 2; i++) sg->tol_l[i] = tol[i][0] * ref, sg->tol_u[i] = tol[i][1] * ref, sg->cabs[i] = tol[i][2] * ref;
}

static void init_ctx(ctx *cx, const tmk_curve *c, double lo)
{
    cx->dim = c->dim;
    cx->lo = lo;
    /* Float's table in units of 2^-k, so that the pieces of a short curve keep 2 / P(1) finite (k
     * at most 120, for 2^k to stay a float) */
    cx->m.unit32 = lo > 0.0 && lo < 1.0 ? scalbn(1.0, ilogb(lo) < -120 ? 120 : -ilogb(lo)) : 1.0;
    cx->m.unit32_inv = 1.0 / cx->m.unit32;
    double cs[2 * MV]; /* cos(pi m / 20) */
    for (int m = 0; m < 2 * MV; m++) cs[m] = cos(PI * m / MV);
    cs[MV / 2] = cs[3 * MV / 2] = 0.0;
    for (int j = 0; j < NV; j++) cx->m.xn[j] = -cs[j];
    for (int j = 0; j < MV; j++) cx->m.gap[j] = cx->m.xn[j + 1] - cx->m.xn[j];
    for (int j = 1; j < MV; j++) cx->m.gapmin[j] = dmin(cx->m.gap[j - 1], cx->m.gap[j]);
    static const int qn[6] = {0, 4, 8, 12, 16, 20}, ck64[7] = {1, 2, 6, 10, 14, 18, 19};
    memcpy(cx->m.qn, qn, sizeof qn);
    memcpy(cx->m.ck64, ck64, sizeof ck64);
    for (int j = 1, c = 0; j < MV; j++)
        if (j % 4) cx->m.ck32[c++] = j;
    for (int j = 0; j < NCP; j++) {
        cx->m.tev[j] = 0.5 * (cx->m.xn[j < NC ? 2 * j : MV] + 1.0);
        cx->m.tod[j] = 0.5 * (cx->m.xn[j < MC ? 2 * j + 1 : MV - 1] + 1.0);
    }
    /* c_k = (2/M) sum''_j f_j cos(pi j k / M), the end terms halved, c_0 and c_M halved again. */
    for (int k = 0; k < NV; k++)
        for (int j = 0; j <= MV / 2; j++) {
            const double w = cs[(j * k) % (2 * MV)] * (2.0 / MV) * (j == 0 ? 0.5 : 1.0) * (k == 0 || k == MV ? 0.5 : 1.0);
            if (k % 2 == 0) cx->m.dct_e[j][k / 2] = w;
            else if (j < MV / 2) cx->m.dct_o[j][k / 2] = w;
        }
    for (int j = 0; j < NC; j++)
        for (int k = 0; k < NC; k++)
            cx->m.dct_c[j][k] = cs[(2 * j * k) % (2 * MV)] * (2.0 / MC) * (j == 0 || j == MC ? 0.5 : 1.0) *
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
            if (k % 2 == 0) cx->m.int_e[k / 2][j] = v;
            else cx->m.int_o[k / 2][j] = v;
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
        cx->m.conv0[k] = c0;
        for (int ii = 0; ii < NCP; ii++) { /* T_k(-x) has powers of k's parity: the antiderivative the other */
            if (k % 2 == 0 && 2 * ii + 1 < NP) cx->m.conv_e[k / 2][ii] = col[2 * ii + 1];
            if (k % 2 == 1 && ii < MC) cx->m.conv_o[k / 2][ii] = col[2 * ii + 2];
        }
        if (k < TMK_ARCLEN_DP_f32) {
            memcpy(cx->m.conv32[k], col, sizeof cx->m.conv32[k]); /* (degree k + 1 <= DP) */
            cx->m.conv32[k][0] = c0;
        }
    }
    for (int k = 0; k < NP; k++) cx->m.wint[k] = (k & 1) || k > MV ? 0.0 : 1.0 / (1.0 - (double)k * k);
}

/* The level loop's arrays, for CHUNK segments at a time: the tries of this level and the next
 * (pieces pc and pn beside them), the stage calls' lists, the kept pieces. */
enum { CHUNK = 16 };
typedef struct work {
    item *cur, *next;
    tmk_arclen_piece *pc, *pn;
    size_t ncur, nnext, capi, *idx;
    rec *recs;
    size_t nrec, caprec, *order;
    seginfo sg[CHUNK];
    double e[CHUNK][3 * TMK_CURVE_MAX_DIM];
} work;

static int room_items(work *w, size_t n)
{
    if (n <= w->capi) return 1;
    const size_t cap = 2 * w->capi > n ? 2 * w->capi : n;
    item *cur = realloc(w->cur, cap * sizeof *cur); /* (the level's tries; the rest holds nothing yet) */
    if (cur) w->cur = cur;
    tmk_arclen_piece *pc = cur ? realloc(w->pc, cap * sizeof *pc) : NULL;
    if (pc) w->pc = pc;
    if (!pc) return 0;
    free(w->next), free(w->pn), free(w->idx);
    w->next = malloc(cap * sizeof *w->next), w->pn = malloc(cap * sizeof *w->pn), w->idx = malloc(cap * sizeof *w->idx);
    w->capi = 0;
    if (!w->next || !w->pn || !w->idx) return 0;
    w->capi = cap;
    return 1;
}

static rec *new_rec(work *w)
{
    if (w->nrec == w->caprec) {
        const size_t cap = w->caprec ? 2 * w->caprec : 256;
        rec *r = realloc(w->recs, cap * sizeof *r);
        size_t *o = r ? realloc(w->order, cap * sizeof *o) : NULL;
        if (r) w->recs = r;
        if (o) w->order = o;
        if (!o) return NULL;
        w->caprec = cap;
    }
    return &w->recs[w->nrec];
}

/* A try of [a, a + h] in segment seg (chunk slot g) at depth, into the next level (room made by
 * the caller). */
static void add(work *w, size_t seg, size_t g, int depth, double a, double h)
{
    item *it = &w->next[w->nnext];
    tmk_arclen_piece *p = &w->pn[w->nnext++];
    it->seg = seg, it->depth = depth, it->a = a, it->h = h;
    p->e = w->e[g], p->in[0] = a, p->in[1] = h, p->in[2] = w->sg[g].vscale, p->in[3] = 0.0;
}

/* The two halves of a try that failed (ve: its even speeds). */
static void split(const ctx *cx, work *w, const item *it, const double *ve, size_t s0)
{
    const double a = it->a, h = it->h, m = split_at(cx, ve, a, h);
    add(w, it->seg, it->seg - s0, it->depth + 1, a, m - a);
    add(w, it->seg, it->seg - s0, it->depth + 1, m, a + h - m);
}

/* Segments s0 .. s1 - 1 (s1 - s0 <= CHUNK): their trees a level at a time, each stage over every
 * try of the level that reaches it (the kernels' lanes), then the kept pieces in u order. */
static int chunk(ctx *cx, work *w, const tmk_curve *curve, size_t s0, size_t s1, uint32_t *first)
{
    w->nrec = w->nnext = 0;
    if (!room_items(w, s1 - s0)) return 0;
    for (size_t s = s0; s < s1; s++) {
        segment(cx, curve->coef_f64 + s * 4 * curve->pad, curve->pad, &w->sg[s - s0], w->e[s - s0]);
        add(w, s, s - s0, 0, 0.0, 1.0);
    }
    for (;;) {
        item *ti = w->cur;
        tmk_arclen_piece *tp = w->pc;
        w->cur = w->next, w->pc = w->pn, w->ncur = w->nnext;
        w->next = ti, w->pn = tp, w->nnext = 0;
        if (!w->ncur) break;
        if (!room_items(w, 2 * w->ncur)) return 0;
        size_t n1 = 0, n2 = 0;
        for (size_t i = 0; i < w->ncur; i++) {
            item *it = &w->cur[i];
            it->forced = it->depth >= MAXDEPTH || ++w->sg[it->seg - s0].tries > BUDGET;
            w->idx[i] = i;
        }
        cx->stage(&cx->m, cx->dim, 0, w->pc, w->idx, w->ncur);
        for (size_t i = 0; i < w->ncur; i++) { /* (idx[n1], n1 <= i, is read) */
            const item *it = &w->cur[i];
            if (coarse_ok(&w->sg[it->seg - s0], it, &w->pc[i])) w->idx[n1++] = i;
            else split(cx, w, it, w->pc[i].ve, s0);
        }
        cx->stage(&cx->m, cx->dim, 1, w->pc, w->idx, n1);
        for (size_t k = 0; k < n1; k++) {
            const size_t i = w->idx[k];
            item *it = &w->cur[i];
            rec *r;
            if (!fine_ok(&w->sg[it->seg - s0], it, &w->pc[i])) split(cx, w, it, w->pc[i].ve, s0);
            else if (it->st[0] == POLY || it->st[1] == POLY) w->idx[n2++] = i;
            else if (!(r = new_rec(w))) return 0;
            else keep(cx, &w->sg[it->seg - s0], it, NULL, r), w->nrec++;
        }
        cx->stage(&cx->m, cx->dim, 2, w->pc, w->idx, n2);
        for (size_t k = 0; k < n2; k++) {
            const size_t i = w->idx[k];
            const item *it = &w->cur[i];
            rec *r = new_rec(w);
            if (!r) return 0;
            if (keep(cx, &w->sg[it->seg - s0], it, &w->pc[i], r)) w->nrec++;
            else split(cx, w, it, w->pc[i].ve, s0);
        }
    }
    /* u order: by segment (counting), then by a (insertion: a few pieces a segment) */
    size_t start[CHUNK + 1] = {0}, end[CHUNK];
    for (size_t i = 0; i < w->nrec; i++) start[w->recs[i].seg - s0 + 1]++;
    for (size_t s = 0; s < s1 - s0; s++) start[s + 1] += start[s], end[s] = start[s];
    for (size_t i = 0; i < w->nrec; i++) {
        const size_t g = w->recs[i].seg - s0;
        size_t j = end[g]++;
        for (; j > start[g] && w->recs[w->order[j - 1]].a > w->recs[i].a; j--) w->order[j] = w->order[j - 1];
        w->order[j] = i;
    }
    for (size_t i = 0, s = s0; i < w->nrec; i++) {
        const rec *r = &w->recs[w->order[i]];
        while (s <= r->seg) first[s++] = (uint32_t)cx->n;
        emit(cx, r->seg, r->a, r->h, r->c, r->q, r->len);
    }
    return !cx->nomem;
}

/* The grid of a table (rows of width W, element T; np pieces, the rows' cum as stored): cell g's
 * first piece at (g - m) cells and the next start up to (g + 1 + m), or the search flag. The next
 * two starts ride along as s1 and s2 (NaN past the last piece: no comparison holds), so that a
 * cell costs two comparisons and a row is read once. */
#define FILL_GRID(T, grid, ng, rows, W, m, length)                                                 \
    do {                                                                                           \
        const double w_ = length / (double)(ng), m_ = (m);                                         \
        size_t p_ = 0;                                                                             \
        double s1_ = np > 1 ? (double)(rows)[W] : NAN, s2_ = np > 2 ? (double)(rows)[2 * (W)] : NAN; \
        for (size_t g_ = 0; g_ < (ng); g_++) {                                                     \
            const double lo_ = ((double)g_ - m_) * w_, hi_ = ((double)g_ + 1.0 + m_) * w_;        \
            while (s1_ <= lo_) {                                                                   \
                p_++, s1_ = s2_;                                                                   \
                s2_ = p_ + 2 < np ? (double)(rows)[(p_ + 2) * (W)] : NAN;                          \
            }                                                                                      \
            const unsigned k_ = s1_ <= hi_ ? 1u + (s2_ <= hi_) : 0u; /* (the first miss ends it) */ \
            (grid)[g_].p = (uint32_t)p_ | (k_ > 1 ? TMK_ARCLEN_CELL_SEARCH : 0u);                  \
            (grid)[g_].c1 = k_ >= 1 ? (T)s1_ : (T)INFINITY;                                        \
        }                                                                                          \
    } while (0)

/* Segment s's pieces in one table (starts a at rows + oa, stride w) for the tau cell [lo, hi):
 * the last p whose a <= lo, and how many start inside (0, 1 or 2: 2 or more). */
static uint32_t ucell(const uint32_t *first, size_t s, const void *rows, int f32, size_t w, size_t oa, double lo,
                      double hi, size_t *pp)
{
    const float *r32 = rows;
    const double *r64 = rows;
#define UA_(q) (f32 ? (double)r32[(q) * w + oa] : r64[(q) * w + oa])
    size_t p = *pp > first[s] ? *pp : first[s], k = 0;
    while (p + 1 < first[s + 1] && UA_(p + 1) <= lo) p++;
    while (k < 2 && p + 1 + k < first[s + 1] && UA_(p + 1 + k) < hi) k++;
#undef UA_
    *pp = p;
    return (uint32_t)k;
}

tmk_status tmk_curve_arclen_build(tmk_curve *curve)
{
    const size_t nseg = curve->nseg;
    ctx *cx = calloc(1, sizeof *cx);
    struct tmk_arclen *al = malloc(sizeof *al + (nseg + 1) * sizeof(uint32_t));
    tmk_status st = TMK_ERR_NOMEM;
    if (!cx || !al) goto fail;
    init_ctx(cx, curve, chord_length(curve));
    cx->cap = nseg <= UINT32_MAX / 4 ? 3 * nseg + 16 : nseg + 16; /* 1 to 3 pieces a segment is usual */
    cx->r32 = malloc(cx->cap * W32 * sizeof(float));
    cx->r64 = malloc(cx->cap * W64 * sizeof(double));
    if (!cx->r32 || !cx->r64) goto fail;
    cx->stage = tmk_build_kernels()->arclen_stage;
    work *w = calloc(1, sizeof *w);
    int ok = w != NULL;
    for (size_t s = 0; s < nseg && ok; s += CHUNK) ok = chunk(cx, w, curve, s, nseg - s < CHUNK ? nseg : s + CHUNK, al->first);
    if (w) free(w->cur), free(w->next), free(w->pc), free(w->pn), free(w->idx), free(w->recs), free(w->order);
    free(w);
    if (!ok || cx->nomem || !grow(cx)) goto fail;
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
    tmk_arclen_cell_f64 *g64 = calloc(ng64, sizeof *g64); /* zeroed: the AVX2 kernels load the padding too */
    /* length at u's grid: a power of 2 cells a segment, at least the pieces a segment (at most 64) */
    unsigned ulog = 0;
    while (ulog < 6 && nseg <= SIZE_MAX >> (ulog + 3) && (nseg << ulog) < np) ulog++; /* (no shift overflows) */
    const size_t nu = nseg <= (SIZE_MAX / sizeof(uint32_t)) >> ulog ? nseg << ulog : 0;
    uint32_t *ug = nu ? malloc(nu * sizeof *ug) : NULL;
    if (al2) al = al2;
    if (!al2 || !g32 || !g64 || !ug) {
        free(g32), free(g64), free(ug);
        goto fail;
    }
    al->first[nseg] = (uint32_t)np;
    /* Cell g covers [g - m, g + 1 + m] cells of arc length, the margin m covering the rounding of
     * the cell index (in float: s * scale is within ngrid 2^-23 cells). */
    FILL_GRID(float, g32, ng32, cx->r32, W32, 0.0625 + (double)ng32 * 0x1p-22, length * cx->m.unit32);
    FILL_GRID(double, g64, ng64, cx->r64, W64, 0.0625, length);
    const size_t ucells = (size_t)1 << ulog;
    for (size_t s = 0, g = 0; s < nseg; s++)
        for (size_t j = 0, p32 = 0, p64 = 0; j < ucells; j++, g++) {
            const double lo = (double)j / (double)ucells, hi = (double)(j + 1) / (double)ucells;
            const uint32_t k32 = ucell(al->first, s, cx->r32, 1, W32, a32, lo, hi, &p32);
            const uint32_t k64 = ucell(al->first, s, cx->r64, 0, W64, a64, lo, hi, &p64);
            const int search = k64 > 1 || k32 != k64 || p32 != p64 || p64 > TMK_ARCLEN_UCELL_P;
            ug[g] = search ? TMK_ARCLEN_CELL_SEARCH : (uint32_t)p64 | (k64 ? TMK_ARCLEN_UCELL_NEXT : 0u);
        }
    al->ugrid = ug;
    al->grid32 = g32, al->grid64 = g64;
    al->rows32 = cx->r32;
    al->rows64 = cx->r64;
    al->length = length;
    al->bytes = sizeof *al + nfirst * sizeof(uint32_t) + ng32 * sizeof *g32 + ng64 * sizeof *g64 + nu * sizeof *ug +
                (np + 1) * (W32 * sizeof(float) + W64 * sizeof(double));
    const float l32 = (float)(length * cx->m.unit32), u32 = (float)cx->m.unit32, ui32 = (float)cx->m.unit32_inv;
    al->t32 = (tmk_arclen_f32){al->rows32, al->first, g32, np, ng32, l32,
                               l32 > 0.0f ? (float)((double)ng32 / (double)l32) : 0.0f, u32, ui32,
                               tmk_round_down_f32(ng32 - 1), tmk_round_down_f32(nseg), tmk_round_down_f32(nseg - 1),
                               ug, ulog, (float)ucells};
    al->t64 = (tmk_arclen_f64){al->rows64, al->first, g64, np, ng64, length,
                               length > 0.0 ? (double)ng64 / length : 0.0, 1.0, 1.0, tmk_round_down_f64(ng64 - 1),
                               tmk_round_down_f64(nseg), tmk_round_down_f64(nseg - 1), ug, ulog, (double)ucells};
    curve->arclen = al;
    free(cx);
    return TMK_OK;
fail:
    if (cx) free(cx->r32), free(cx->r64);
    free(cx);
    free(al);
    return st;
}
