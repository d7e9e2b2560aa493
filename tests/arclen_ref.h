/* arclen_ref.h -- an independent long double arc-length reference: a curve's segments from its points (tmk.h's formulas, written afresh), adaptive Gauss-Kronrod on the speed, Newton in a bisection bracket for the inverse. */
/* Nothing here calls the library: the segments' power-basis coefficients come from the given
 * points in long double (Catmull-Rom in tmk.h's plain tangent form, not the library's
 * cancellation-free one; the clamped B-spline by de Boor's algorithm sampled at four points),
 * the arc length from an adaptive 15-point Gauss-Kronrod rule on sqrt(sum of C'^2), and the
 * arc length's inverse from Newton kept inside a bisection bracket. The lengths at AR_NODES
 * fixed points of each segment are integrated once, at ar_build: a length at u is then the
 * node's below it plus a quadrature over at most 1/AR_NODES of a segment, not one from the
 * segment's start (where long double is software, binary128 under qemu-aarch64, those
 * quadratures were nearly all of the arclen tests' time). */
#ifndef TMK_TESTS_ARCLEN_REF_H
#define TMK_TESTS_ARCLEN_REF_H

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "contract.h"
#include "speed_kinks.h"
#include "tmk.h"

/* Fixed nodes per segment (tau = j / AR_NODES, a power of two so that they are exact). 16 makes a
 * check's quadrature one or two 15-point rules on smooth pieces; more would add to ar_build's
 * quadratures (one per node piece at least) what they take off the checks'. */
#define AR_NODES 16

typedef struct ar_curve {
    size_t dim, nseg;
    long double (*a)[4][TMK_CURVE_MAX_DIM]; /* a[s][r][d]: coefficient of tau^r */
    long double (*d)[3][TMK_CURVE_MAX_DIM]; /* C' = sum_r d[s][r] tau^r, times 2^-e (e per segment) */
    long double *up;                        /* 2^e: so sqrt(sum of squares) cannot overflow or underflow */
    long double *vm;                        /* sum over d of 3 |a_3| + 2 |a_2| + |a_1|: C''s size (ar_gk) */
    long double (*node)[AR_NODES + 1];      /* node[s][j]: the length of segment s from 0 to j / AR_NODES */
    long double (*brk)[2 * TMK_CURVE_MAX_DIM]; /* brk[s][0 .. nbrk[s]): where segment s's speed may kink */
    int *nbrk;
    long double *prefix;                    /* nseg + 1 exact lengths from u = 0 to each joint */
    long double mag;                        /* the sum of |a[s][r][d]| */
} ar_curve;

/* nseg for the kind and ends as tmk.h's table (0: the count does not fit). */
static size_t ar_nseg(const tmk_curve_spec *sp, size_t n)
{
    switch (sp->kind) {
    case TMK_CURVE_CATMULL_ROM: return sp->ends == TMK_ENDS_OPEN ? (n >= 4 ? n - 3 : 0) : sp->ends == TMK_ENDS_THROUGH ? (n >= 2 ? n - 1 : 0) : (n >= 3 ? n : 0);
    case TMK_CURVE_BSPLINE: return sp->ends == TMK_ENDS_CLOSED ? (n >= 3 ? n : 0) : (n >= 4 ? n - 3 : 0);
    case TMK_CURVE_BEZIER: return sp->ends == TMK_ENDS_OPEN ? (n % 3 == 1 && n >= 4 ? (n - 1) / 3 : 0) : (n % 3 == 0 ? n / 3 : 0);
    case TMK_CURVE_HERMITE: return n >= 4 && n % 2 == 0 ? (sp->ends == TMK_ENDS_OPEN ? n / 2 - 1 : n / 2) : 0;
    case TMK_CURVE_BASIS: return sp->ends == TMK_ENDS_OPEN ? (n - 4) / sp->step + 1 : n / sp->step;
    }
    return 0;
}

/* Point i (indices wrap for CLOSED; THROUGH Catmull-Rom reflects past the ends). */
static void ar_point(const long double *pts, size_t n, size_t dim, const tmk_curve_spec *sp, long i,
                     long double *out)
{
    if (sp->ends == TMK_ENDS_THROUGH && sp->kind == TMK_CURVE_CATMULL_ROM && (i < 0 || i >= (long)n)) {
        const long e = i < 0 ? 0 : (long)n - 1, f = i < 0 ? 1 : (long)n - 2;
        for (size_t d = 0; d < dim; d++) out[d] = 2.0L * pts[e * dim + d] - pts[f * dim + d];
        return;
    }
    const long j = ((i % (long)n) + (long)n) % (long)n;
    memcpy(out, pts + j * dim, dim * sizeof *out);
}

/* Hermite from p0 to p1 with tangents m0, m1 into a[r]. */
static void ar_hermite(const long double *p0, const long double *p1, const long double *m0, const long double *m1,
                       size_t dim, long double a[4][TMK_CURVE_MAX_DIM])
{
    for (size_t d = 0; d < dim; d++) {
        a[0][d] = p0[d], a[1][d] = m0[d];
        a[2][d] = 3.0L * (p1[d] - p0[d]) - 2.0L * m0[d] - m1[d];
        a[3][d] = 2.0L * (p0[d] - p1[d]) + m0[d] + m1[d];
    }
}

/* The clamped cubic B-spline at u in [s, s + 1] (knots 0,0,0,0,1,...,K,K,K,K) by de Boor. */
static void ar_deboor(const long double *pts, size_t dim, size_t nseg, size_t s, long double u, long double *out)
{
    long double t[8], P[4][TMK_CURVE_MAX_DIM];
    for (int i = 0; i < 8; i++) { /* knots m-3 .. m+4 around the span's knot m = s + 3 */
        const long double k = (long double)s + i - 3;
        t[i] = k < 0 ? 0 : k > (long double)nseg ? (long double)nseg : k;
    }
    for (int j = 0; j < 4; j++) memcpy(P[j], pts + (s + j) * dim, dim * sizeof(long double));
    for (int r = 1; r <= 3; r++)
        for (int j = 3; j >= r; j--) {
            const long double lo = t[j], hi = t[j + 4 - r], al = hi > lo ? (u - lo) / (hi - lo) : 0;
            for (size_t d = 0; d < dim; d++) P[j][d] = (1 - al) * P[j - 1][d] + al * P[j][d];
        }
    memcpy(out, P[3], dim * sizeof(long double));
}

static const long double ar_bezier[4][4] = {{1, 0, 0, 0}, {-3, 3, 0, 0}, {3, -6, 3, 0}, {-1, 3, -3, 1}};
static const long double ar_bspline[4][4] = {{1 / 6.0L, 4 / 6.0L, 1 / 6.0L, 0}, {-0.5L, 0, 0.5L, 0},
                                              {0.5L, -1, 0.5L, 0}, {-1 / 6.0L, 0.5L, -0.5L, 1 / 6.0L}};

/* Segment s's coefficients from the points (pts: n points of dim, long double). */
static void ar_segment(const tmk_curve_spec *sp, const long double *pts, size_t n, size_t nseg, size_t s,
                       long double a[4][TMK_CURVE_MAX_DIM])
{
    const size_t dim = sp->dim;
    long double q[4][TMK_CURVE_MAX_DIM];
    const long double(*M)[4] = NULL;
    if (sp->kind == TMK_CURVE_CATMULL_ROM) {
        const long b = sp->ends == TMK_ENDS_OPEN ? (long)s : (long)s - 1;
        for (int j = 0; j < 4; j++) ar_point(pts, n, dim, sp, b + j, q[j]);
        long double D[3], m1[TMK_CURVE_MAX_DIM], m2[TMK_CURVE_MAX_DIM], T1[TMK_CURVE_MAX_DIM], T2[TMK_CURVE_MAX_DIM];
        for (int i = 0; i < 3; i++) {
            long double g = 0;
            for (size_t d = 0; d < dim; d++) g += (q[i + 1][d] - q[i][d]) * (q[i + 1][d] - q[i][d]);
            D[i] = sp->alpha == 0.0 || g == 0 ? 1.0L : powl(sqrtl(g), (long double)sp->alpha);
        }
        for (size_t d = 0; d < dim; d++) {
            m1[d] = (q[1][d] - q[0][d]) / D[0] - (q[2][d] - q[0][d]) / (D[0] + D[1]) + (q[2][d] - q[1][d]) / D[1];
            m2[d] = (q[2][d] - q[1][d]) / D[1] - (q[3][d] - q[1][d]) / (D[1] + D[2]) + (q[3][d] - q[2][d]) / D[2];
            T1[d] = D[1] * m1[d], T2[d] = D[1] * m2[d];
        }
        ar_hermite(q[1], q[2], T1, T2, dim, a);
        return;
    }
    if (sp->kind == TMK_CURVE_HERMITE) {
        for (int j = 0; j < 4; j++) ar_point(pts, n, dim, sp, (long)(2 * s) + j, q[j]);
        ar_hermite(q[0], q[2], q[1], q[3], dim, a);
        return;
    }
    if (sp->kind == TMK_CURVE_BSPLINE && sp->ends == TMK_ENDS_THROUGH) {
        /* The cubic through four de Boor values at tau = 0, 1/3, 2/3, 1 (divided differences). */
        long double f[4][TMK_CURVE_MAX_DIM];
        for (int j = 0; j < 4; j++) ar_deboor(pts, dim, nseg, s, (long double)s + j / 3.0L, f[j]);
        for (size_t d = 0; d < dim; d++) {
            const long double d1 = 3 * (f[1][d] - f[0][d]), d12 = 3 * (f[2][d] - f[1][d]), d23 = 3 * (f[3][d] - f[2][d]);
            const long double d2 = 1.5L * (d12 - d1), d22 = 1.5L * (d23 - d12), d3 = (d22 - d2);
            /* Newton form f0 + d1 t + d2 t (t - 1/3) + d3 t (t - 1/3)(t - 2/3) */
            a[0][d] = f[0][d];
            a[1][d] = d1 - d2 / 3 + d3 * (2.0L / 9);
            a[2][d] = d2 - d3;
            a[3][d] = d3;
        }
        return;
    }
    long base = (long)s;
    if (sp->kind == TMK_CURVE_BEZIER) M = ar_bezier, base = 3 * (long)s;
    else if (sp->kind == TMK_CURVE_BSPLINE) M = ar_bspline, base = sp->ends == TMK_ENDS_OPEN ? (long)s : (long)s - 1;
    else base = (long)(s * sp->step);
    for (int j = 0; j < 4; j++) ar_point(pts, n, dim, sp, base + j, q[j]);
    for (int r = 0; r < 4; r++)
        for (size_t d = 0; d < dim; d++) {
            long double v = 0;
            for (int j = 0; j < 4; j++)
                v += (M ? M[r][j] : (long double)sp->basis->m[3 - r][j]) * q[j][d];
            a[r][d] = v;
        }
}

/* The speed of segment s at tau. The derivative's coefficients are scaled by a power of two
 * (exactly) to about 1, so that the squares neither overflow nor underflow whatever the range of
 * long double: under valgrind, which computes it as a double, a curve at 2^900 gave infinite
 * speeds and one at 2^-1000 zero ones. */
static long double ar_speed(const ar_curve *c, size_t s, long double t)
{
    long double q = 0;
    for (size_t d = 0; d < c->dim; d++) {
        const long double g = (c->d[s][2][d] * t + c->d[s][1][d]) * t + c->d[s][0][d];
        q += g * g;
    }
    return sqrtl(q) * c->up[s];
}

/* The precision long double really has here (LDBL_EPSILON, unless an emulator computes it in
 * double: valgrind), found once. */
static long double ar_eps(void)
{
    static long double e;
    if (e == 0) {
        volatile long double x = 1;
        while ((long double)(1 + x / 2) != 1) x /= 2;
        e = x;
    }
    return e;
}

/* Gauss-Kronrod 7-15 on [lo, hi] of segment s, halving until the two rules agree to tol (halved
 * with the piece, so that the pieces' differences add up to at most the first tol) or to their own
 * rounding, which no halving lowers: 128 epsilons of K (the 15 positive terms and the speeds'
 * roundings) plus the cancellation in C' = 3 a_3 t^2 + 2 a_2 t + a_1 near a zero of the speed,
 * about eps (3 |a_3| + 2 |a_2| + |a_1|) in each speed, however small. Without that floor a piece
 * whose rules differed by a few epsilons of rounding halved down to the depth limit, 2^48 pieces.
 * Both tol and the floor shrink as the piece does; on a piece holding a kink of the speed (a zero
 * of C' that the breaks place only to rounding) |K - G| is about h^2 |C''|, so its ratio to them
 * halves each level and it stops within some 50 levels of two pieces each: a cost linear in the
 * bits. At depth 48 (2^-48 of a segment) such a piece is off by some 2^-96 of the segment's size,
 * far below any tolerance here: that is the depth limit. A NaN (a speed that overflowed: valgrind
 * computes long double with a double's range, the reason ar_speed scales; or NaN points) never
 * compares below a tolerance and no halving mends it: it is returned at once, not halved down to
 * depth 48 everywhere (2^48 pieces: what kept the curve at 2^900 from finishing under valgrind). */
static long double ar_gk(const ar_curve *c, size_t s, long double lo, long double hi, long double tol, int depth)
{
    static const long double xk[8] = {0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
                                      0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
                                      0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
                                      0.207784955007898467600689403773245L, 0.0L};
    static const long double wk[8] = {0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
                                      0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
                                      0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
                                      0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
    static const long double wg[4] = {0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
                                      0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};
    const long double m = (lo + hi) / 2, h = (hi - lo) / 2, fm = ar_speed(c, s, m);
    long double K = wk[7] * fm, G = wg[3] * fm;
    for (int i = 0; i < 7; i++) {
        const long double f = ar_speed(c, s, m - h * xk[i]) + ar_speed(c, s, m + h * xk[i]);
        K += wk[i] * f;
        if (i % 2) G += wg[i / 2] * f;
    }
    K *= h, G *= h;
    const long double diff = fabsl(K - G);
    if (depth >= 48 || diff != diff || diff <= tol || diff <= 128 * ar_eps() * (fabsl(K) + 2 * h * c->vm[s])) return K;
    return ar_gk(c, s, lo, m, tol / 2, depth + 1) + ar_gk(c, s, m, hi, tol / 2, depth + 1);
}

/* Where the speed may have a kink in segment s: the real roots in (0, 1) of each coordinate's
 * derivative (the speed is smooth but where they all vanish at once, so among these). Sorted;
 * returns the count (at most 2 dim). Once a segment, at ar_build: every quadrature of the segment
 * splits at them. */
static int ar_breaks(const ar_curve *c, size_t s, long double *b)
{
    int n = 0;
    for (size_t d = 0; d < c->dim; d++) n += tk_roots01(3 * c->a[s][3][d], 2 * c->a[s][2][d], c->a[s][1][d], b + n);
    tk_sort(b, n);
    return n;
}

/* The tolerance of every piece of segment s's quadratures, from its length (or an estimate):
 * 2^-63 of it over the AR_NODES + 1 pieces a length at tau adds up. */
static long double ar_tol(long double seg) { return 0x1p-67L * seg + 0x1p-16000L; }

/* The arc length over segment s from lo to hi, in pieces between the possible kinks, each to tol
 * (or to the rules' rounding: ar_gk). */
static long double ar_integral(const ar_curve *c, size_t s, long double lo, long double hi, long double tol)
{
    const long double *b = c->brk[s];
    const int nb = c->nbrk[s];
    long double sum = 0, from = lo;
    for (int i = 0; i <= nb; i++) {
        const long double to = i < nb && b[i] < hi ? b[i] : hi;
        if (to > from) sum += ar_gk(c, s, from, to, tol, 0);
        from = to > from ? to : from;
        if (to == hi) break;
    }
    return sum;
}

/* The arc length over segment s from 0 to tau: the node's at or below tau, plus the rest. */
static long double ar_seg_length(const ar_curve *c, size_t s, long double t)
{
    if (!(t > 0)) return 0;
    long double jf = floorl(t * AR_NODES); /* (exact: a power of two) */
    if (jf > AR_NODES - 1) jf = AR_NODES - 1;
    return c->node[s][(int)jf] + ar_integral(c, s, jf / AR_NODES, t, ar_tol(c->node[s][AR_NODES]));
}

/* L(u) for u already clamped to [0, nseg]. */
static long double ar_length_at(const ar_curve *c, long double u)
{
    long double sf = floorl(u);
    if (sf > (long double)c->nseg - 1) sf = (long double)c->nseg - 1;
    const size_t s = (size_t)sf;
    return c->prefix[s] + ar_seg_length(c, s, u - sf);
}

/* The u in [0, nseg] with L(u) = target: the segment by bisection on the prefix sums, the node
 * piece by bisection on its node lengths, then Newton on the exact speed from the linear guess
 * between them, kept inside that bracket (where the curve stands still, any u there). */
static long double ar_u_at(const ar_curve *c, long double target)
{
    size_t lo = 0, hi = c->nseg;
    while (hi - lo > 1) { /* the segment: prefix[lo] <= target < prefix[hi] */
        const size_t mid = (lo + hi) / 2;
        if (c->prefix[mid] <= target) lo = mid;
        else hi = mid;
    }
    /* The rest from the segment's start, rounded once: f below is then free of the rounding of
     * the sum up to the segment (about eps target, far above 2^-60 of a segment on a long curve,
     * where Newton then ran to the bracket's limit), and u is as close as the target allows. */
    const long double *node = c->node[lo], rem = target - c->prefix[lo];
    int jl = 0, jh = AR_NODES;
    while (jh - jl > 1) { /* the node piece: node[jl] <= rem < node[jh] */
        const int mid = (jl + jh) / 2;
        if (node[mid] <= rem) jl = mid;
        else jh = mid;
    }
    /* Done when L is within 2^-60 of the segment's length of the target (or at the rounding of
     * long double as it runs here): stopping only on a bracket below an ulp took some 60
     * bisections after Newton had converged, each a quadrature (and under valgrind, whose long
     * double is a double, all 200). The bracket's ends are known without one: a target on a node
     * (a joint's, say) needs none. */
    const long double ftol = (0x1p-60L > 64 * ar_eps() ? 0x1p-60L : 64 * ar_eps()) * node[AR_NODES];
    long double a = (long double)jl / AR_NODES, b = (long double)jh / AR_NODES;
    const long double fa = node[jl] - rem, fb = node[jh] - rem;
    if (fabsl(fa) <= ftol) return (long double)lo + a;
    if (fabsl(fb) <= ftol) return (long double)lo + b;
    long double t = a + (b - a) * (-fa / (fb - fa));
    if (!(t > a && t < b)) t = (a + b) / 2;
    for (int it = 0; it < 200 && b - a > 0x1p-66L; it++) {
        const long double f = ar_seg_length(c, lo, t) - rem;
        if (fabsl(f) <= ftol) break;
        if (f < 0) a = t;
        else b = t;
        const long double v = ar_speed(c, lo, t), tn = v > 0 ? t - f / v : -1;
        t = tn > a && tn < b ? tn : (a + b) / 2;
    }
    return (long double)lo + t;
}

/* The larger speed over [u - w, u + w] for a small w (both sides of a joint inside it). */
static long double ar_speed_near(const ar_curve *c, long double u, long double w)
{
    long double v = 0;
    const long double pts[3] = {u - w, u, u + w};
    for (int i = 0; i < 3; i++) {
        long double x = pts[i] < 0 ? 0 : pts[i] > (long double)c->nseg ? (long double)c->nseg : pts[i];
        long double sf = floorl(x);
        if (sf > (long double)c->nseg - 1) sf = (long double)c->nseg - 1;
        const long double sp = ar_speed(c, (size_t)sf, x - sf);
        v = sp > v ? sp : v;
    }
    for (long double k = ceill(u - w); k <= u + w; k += 1) /* a joint: both one-sided speeds */
        if (k >= 1 && k <= (long double)c->nseg - 1) {
            const long double l = ar_speed(c, (size_t)k - 1, 1), r = ar_speed(c, (size_t)k, 0);
            v = l > v ? l : v, v = r > v ? r : v;
        }
    return v;
}

/* The exact point at u (in [0, nseg]) into p[0 .. dim-1]. */
static void ar_point_at(const ar_curve *c, long double u, long double *p)
{
    long double sf = floorl(u);
    if (sf > (long double)c->nseg - 1) sf = (long double)c->nseg - 1;
    const size_t s = (size_t)sf;
    const long double t = u - sf;
    for (size_t d = 0; d < c->dim; d++)
        p[d] = ((c->a[s][3][d] * t + c->a[s][2][d]) * t + c->a[s][1][d]) * t + c->a[s][0][d];
}

/* The norm over the coordinates of tmk_curve_eval's value bound (tests/contract.h's tc_curve) on
 * the segments at and next to u (a sample may sit on either side of a joint). */
static long double ar_eval_bound(const ar_curve *c, tc_prec p, long double u)
{
    long double best = 0;
    const long sf = (long)floorl(u);
    for (long k = sf - 1; k <= sf + 1; k++) {
        if (k < 0 || k >= (long)c->nseg) continue;
        long double q = 0;
        for (size_t d = 0; d < c->dim; d++) {
            const long double a[4] = {c->a[k][0][d], c->a[k][1][d], c->a[k][2][d], c->a[k][3][d]};
            const long double b = tc_curve(p, 0, a, 0.5L).bound;
            q += b * b;
        }
        best = sqrtl(q) > best ? sqrtl(q) : best;
    }
    return best;
}

/* Segment s's derivative, scaled (ar_speed), and its size vm (ar_gk's floor). */
static void ar_derivative(ar_curve *c, size_t s)
{
    long double big = 0;
    c->vm[s] = 0;
    for (size_t d = 0; d < c->dim; d++) {
        const long double g[3] = {c->a[s][1][d], 2 * c->a[s][2][d], 3 * c->a[s][3][d]};
        for (int r = 0; r < 3; r++) big = fabsl(g[r]) > big ? fabsl(g[r]) : big;
        c->vm[s] += fabsl(g[2]) + fabsl(g[1]) + fabsl(g[0]);
    }
    int e = 0;
    if (big > 0 && isfinite(big)) frexpl(big, &e);
    c->up[s] = ldexpl(1.0L, e);
    for (size_t d = 0; d < c->dim; d++)
        for (int r = 0; r < 3; r++) c->d[s][r][d] = ldexpl((long double)(r + 1) * c->a[s][r + 1][d], -e);
}

/* The reference for n points (float or double, stride as tmk_curve_create's) of the spec;
 * returns 0 when the count does not fit. */
static int ar_build(ar_curve *c, const tmk_curve_spec *sp, const float *pf, const double *pd, size_t n,
                    size_t stride)
{
    memset(c, 0, sizeof *c);
    c->dim = sp->dim, c->nseg = ar_nseg(sp, n);
    if (!c->nseg) return 0;
    long double *pts = malloc(n * sp->dim * sizeof *pts);
    c->a = malloc(c->nseg * sizeof *c->a);
    c->d = malloc(c->nseg * sizeof *c->d);
    c->up = malloc(c->nseg * sizeof *c->up);
    c->vm = malloc(c->nseg * sizeof *c->vm);
    c->node = malloc(c->nseg * sizeof *c->node);
    c->brk = malloc(c->nseg * sizeof *c->brk);
    c->nbrk = malloc(c->nseg * sizeof *c->nbrk);
    c->prefix = malloc((c->nseg + 1) * sizeof *c->prefix);
    if (!pts || !c->a || !c->d || !c->up || !c->vm || !c->node || !c->brk || !c->nbrk || !c->prefix) abort();
    for (size_t i = 0; i < n; i++)
        for (size_t d = 0; d < sp->dim; d++) pts[i * sp->dim + d] = pf ? pf[i * stride + d] : pd[i * stride + d];
    c->prefix[0] = 0;
    for (size_t s = 0; s < c->nseg; s++) {
        ar_segment(sp, pts, n, c->nseg, s, c->a[s]);
        for (int r = 0; r < 4; r++)
            for (size_t d = 0; d < sp->dim; d++) c->mag += fabsl(c->a[s][r][d]);
        ar_derivative(c, s);
        c->nbrk[s] = ar_breaks(c, s, c->brk[s]);
        /* The lengths at the nodes: tolerance from a first 15-point estimate of the segment's. */
        const long double tol = ar_tol(ar_gk(c, s, 0, 1, INFINITY, 0));
        c->node[s][0] = 0;
        for (int j = 1; j <= AR_NODES; j++)
            c->node[s][j] = c->node[s][j - 1] +
                            ar_integral(c, s, (long double)(j - 1) / AR_NODES, (long double)j / AR_NODES, tol);
        c->prefix[s + 1] = c->prefix[s] + c->node[s][AR_NODES];
    }
    free(pts);
    return 1;
}

static void ar_free(ar_curve *c)
{
    free(c->a);
    free(c->d);
    free(c->up);
    free(c->vm);
    free(c->node);
    free(c->brk);
    free(c->nbrk);
    free(c->prefix);
}

#endif /* TMK_TESTS_ARCLEN_REF_H */
