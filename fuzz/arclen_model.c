/* arclen_model.c -- the arc-length driver's exact arc length, from curve_model.c's exact coefficients (not from the library): adaptive long double Gauss-Legendre quadrature of the speed |C'|, its inverse by safeguarded Newton steps, one-sided speeds and the ranges of a derivative over an interval of u. */
/*
 * The speed is the square root of a quartic in tau, smooth except where it vanishes (a kink,
 * |tau - tau0|, in one coordinate; a cusp). Each segment is cut where the speed has a minimum or
 * maximum or a coordinate's derivative vanishes (splits_of), and on each piece the 10-point Gauss-Legendre rule on an interval is
 * compared with its two halves, and the interval halved (at least twice) until they agree to
 * 2^-66 of the segment's speed scale (sum_d sum_r r |a_dr|). The segment lengths are summed with Neumaier's compensation, so the prefix lengths
 * are within a few long double roundings of exact, far below tests/contract.h's slack.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "curve.h"
#include "speed_kinks.h"

#define AM_GL 10

static long double gl_x[AM_GL], gl_w[AM_GL];

/* The nodes and weights by Newton's method on P_10 (long double, no transcribed constants). */
static void gl_init(void)
{
    static int done;
    if (done) return;
    done = 1;
    const long double pi = 3.14159265358979323846264338327950288L;
    for (int i = 0; i < AM_GL; i++) {
        long double x = cosl(pi * ((long double)i + 0.75L) / ((long double)AM_GL + 0.5L)), dp = 1.0L;
        for (int it = 0; it < 12; it++) {
            long double p0 = 1.0L, p1 = x;
            for (int k = 2; k <= AM_GL; k++) {
                const long double p2 = ((2.0L * k - 1.0L) * x * p1 - (k - 1.0L) * p0) / (long double)k;
                p0 = p1, p1 = p2;
            }
            dp = (long double)AM_GL * (x * p1 - p0) / (x * x - 1.0L);
            x -= p1 / dp;
        }
        gl_x[i] = x;
        gl_w[i] = 2.0L / ((1.0L - x * x) * dp * dp);
    }
}

static long double speed_of(const long double (*a)[4], size_t dim, long double t)
{
    long double q = 0.0L;
    for (size_t d = 0; d < dim; d++) {
        const long double g = (3.0L * a[d][3] * t + 2.0L * a[d][2]) * t + a[d][1];
        q += g * g;
    }
    return sqrtl(q);
}

static long double gl(const long double (*a)[4], size_t dim, long double lo, long double hi)
{
    const long double m = 0.5L * (lo + hi), h = 0.5L * (hi - lo);
    long double s = 0.0L;
    for (int i = 0; i < AM_GL; i++) s += gl_w[i] * speed_of(a, dim, m + h * gl_x[i]);
    return h * s;
}

/* budget: the rule's evaluations left (a case never needs many; NaN when they run out). */
static long double adapt(const long double (*a)[4], size_t dim, long double lo, long double hi,
                         long double whole, long double tol, int depth, long *budget)
{
    if ((*budget -= 2) < 0) return NAN;
    const long double m = 0.5L * (lo + hi), l = gl(a, dim, lo, m), r = gl(a, dim, m, hi);
    if (depth >= 48 || (depth >= 2 && fabsl(l + r - whole) <= tol)) return l + r;
    return adapt(a, dim, lo, m, l, tol, depth + 1, budget) + adapt(a, dim, m, hi, r, tol, depth + 1, budget);
}

/* Where speed^2's derivative, 2 sum_d C'_d C''_d (a cubic), changes sign in (0, 1): the speed's
 * minima and maxima; between them the speed is monotone. And the roots of each coordinate's C'
 * (tests/speed_kinks.h), among which are the speed's zeros, where |C'| has a kink in one
 * coordinate or a cusp: across such a kink the rule's two estimates can agree by accident, so the
 * quadrature never spans one. (The sign changes alone missed kinks closer together than the 1/256
 * they are sampled at: a B-spline of dim 1 with points from 1e-40 to 921 came out 1e-11 short.)
 * Sorted. */
static int splits_of(const long double (*a)[4], size_t dim, long double out[AM_SPLITS])
{
    enum { NS = 256 };
    int n = 0;
    long double prev = 0.0L, tp = 0.0L;
    for (int i = 0; i <= NS && n < AM_EXTREMA; i++) {
        const long double t = (long double)i / NS;
        long double g = 0.0L;
        for (size_t d = 0; d < dim; d++)
            g += ((3.0L * a[d][3] * t + 2.0L * a[d][2]) * t + a[d][1]) * (6.0L * a[d][3] * t + 2.0L * a[d][2]);
        if (i > 0 && ((prev < 0.0L && g > 0.0L) || (prev > 0.0L && g < 0.0L))) {
            long double lo = tp, hi = t; /* bisection: g(lo) has prev's sign */
            for (int it = 0; it < 80 && hi - lo > 0x1p-66L; it++) {
                const long double m = 0.5L * (lo + hi);
                long double gm = 0.0L;
                for (size_t d = 0; d < dim; d++)
                    gm += ((3.0L * a[d][3] * m + 2.0L * a[d][2]) * m + a[d][1]) * (6.0L * a[d][3] * m + 2.0L * a[d][2]);
                if ((gm < 0.0L) == (prev < 0.0L) && gm != 0.0L) lo = m;
                else hi = m;
            }
            out[n++] = 0.5L * (lo + hi);
        }
        if (g != 0.0L) prev = g, tp = t;
    }
    for (size_t d = 0; d < dim; d++) n += tk_roots01(3.0L * a[d][3], 2.0L * a[d][2], a[d][1], out + n);
    tk_sort(out, n);
    return n;
}

/* Arc length of segment s over tau in [0, tau]: the quadrature on each monotone piece. */
static long double seg_length(const am_curve *m, size_t s, long double tau)
{
    if (!(tau > 0.0L) || m->scale[s] == 0.0L) return 0.0L; /* scale 0: the segment stands still */
    const long double (*a)[4] = m->a[s];
    const long double tol = 0x1p-66L * m->scale[s];
    long budget = 200000;
    long double sum = 0.0L, lo = 0.0L;
    for (int i = 0; i <= m->nsplit[s]; i++) {
        const long double hi = i < m->nsplit[s] && m->split[s][i] < tau ? m->split[s][i] : tau;
        if (hi > lo) sum += adapt(a, m->dim, lo, hi, gl(a, m->dim, lo, hi), tol, 0, &budget);
        lo = hi;
        if (hi >= tau) break;
    }
    return sum;
}

void am_build(const cm_call *k, size_t nseg, const fz_prec *ep, am_curve *m)
{
    gl_init();
    const size_t dim = k->spec->dim;
    m->nseg = nseg, m->dim = dim, m->mag = 0.0L;
    m->applies = k->spec->kind != TMK_CURVE_BASIS || (fz_drop & FZ_COND_B); /* FZ_COND_B (oracle.c) */
    m->a = malloc(nseg * sizeof *m->a);
    m->scale = malloc(nseg * sizeof *m->scale);
    m->bound = malloc(nseg * sizeof *m->bound);
    m->prefix = malloc((nseg + 1) * sizeof *m->prefix);
    m->split = malloc(nseg * sizeof *m->split);
    m->nsplit = malloc(nseg * sizeof *m->nsplit);
    if (!m->a || !m->scale || !m->bound || !m->prefix || !m->split || !m->nsplit) fz_fail("out of memory");
    cm_segment *g = malloc(sizeof *g);
    long double sum = 0.0L, comp = 0.0L;
    m->prefix[0] = 0.0L;
    for (size_t s = 0; s < nseg; s++) {
        cm_segment_of(k, nseg, s, ep, g);
        if (!g->applies[0] || !g->applies[1]) m->applies = 0;
        long double sc = 0.0L;
        for (size_t d = 0; d < dim; d++)
            for (int r = 0; r < 4; r++) {
                m->a[s][d][r] = g->a[d][r];
                const long double ra = (long double)r * fabsl(g->a[d][r]);
                m->mag += fabsl(g->a[d][r]);
                sc += ra;
                if (r >= 1 && ra != 0.0L && !(ra >= 0x1p-500L && ra <= 0x1p500L) && !(fz_drop & FZ_COND_S))
                    m->applies = 0; /* FZ_COND_S (oracle.c) */
            }
        m->scale[s] = sc;
        m->nsplit[s] = splits_of((const long double (*)[4])m->a[s], dim, m->split[s]);
        /* tmk_curve_eval's bounds for the segment (independent of tau), with the slack */
        for (int o = 0; o < 3; o++)
            for (size_t d = 0; d < dim; d++) {
                const tc_expect e = cm_expect(g, k->spec, ep, o, d, 0.5L);
                m->bound[s][o][d] = e.bound + e.slack;
            }
        const long double len = seg_length(m, s, 1.0L), t = sum + len; /* Neumaier */
        comp += fabsl(sum) >= fabsl(len) ? (sum - t) + len : (len - t) + sum;
        sum = t;
        m->prefix[s + 1] = sum + comp;
    }
    free(g);
    m->length = m->prefix[nseg];
}

void am_free(am_curve *m)
{
    free(m->a), free(m->scale), free(m->bound), free(m->prefix), free(m->split), free(m->nsplit);
    m->a = NULL, m->scale = NULL, m->bound = NULL, m->prefix = NULL, m->split = NULL, m->nsplit = NULL;
}

/* Segment and tau of u (clamped as tmk_curve_eval). */
static size_t locate(const am_curve *m, long double u, long double *tau)
{
    return tc_spline_segment(m->nseg, u, tau);
}

long double am_length_at(const am_curve *m, long double u)
{
    if (u != u) return NAN;
    long double tau;
    const size_t s = locate(m, u, &tau);
    return m->prefix[s] + seg_length(m, s, tau);
}

long double am_speed(const am_curve *m, size_t s, long double tau)
{
    return speed_of((const long double (*)[4])m->a[s], m->dim, tau);
}

/* The larger one-sided speed over [u - h, u + h] (within [0, nseg]): at both ends, at u, on both
 * sides of a joint inside, plus how much the speed can rise between those points (h times a
 * bound on |C''|). */
long double am_speed_near(const am_curve *m, long double u, long double h)
{
    const long double lo = fmaxl(0.0L, u - h), hi = fminl((long double)m->nseg, u + h);
    long double v = 0.0L, acc = 0.0L;
    const long double at[3] = {lo, u, hi};
    for (int i = 0; i < 3; i++) {
        long double tau;
        const size_t s = locate(m, at[i], &tau);
        v = fmaxl(v, am_speed(m, s, tau));
    }
    for (long double j = ceill(lo); j <= hi; j += 1.0L) {
        const size_t s = (size_t)j;
        if (s >= 1) v = fmaxl(v, am_speed(m, s - 1, 1.0L));
        if (s < m->nseg) v = fmaxl(v, am_speed(m, s, 0.0L));
    }
    for (long double j = floorl(lo); j <= hi && j < (long double)m->nseg; j += 1.0L) {
        const size_t s = (size_t)j;
        long double c2 = 0.0L;
        for (size_t d = 0; d < m->dim; d++) c2 += 6.0L * fabsl(m->a[s][d][3]) + 2.0L * fabsl(m->a[s][d][2]);
        acc = fmaxl(acc, c2);
    }
    return v + 2.0L * h * acc;
}

/* The u whose arc length is x (within [0, length]): leftmost (side 0) or rightmost (side 1) where
 * whole segments stand still (within a segment whose speed is not identically 0 the arc length is
 * strictly increasing, its zeros of speed isolated). */
long double am_u_at(const am_curve *m, long double x, int side)
{
    const size_t ns = m->nseg;
    if (!(x > 0.0L) && side == 0) return 0.0L;
    if (!(x < m->length) && side == 1) return (long double)ns;
    size_t lo = 0, hi = ns; /* side 0: the first s with prefix[s + 1] >= x; 1: the last with prefix[s] <= x */
    if (side == 0) {
        while (lo < hi) {
            const size_t mid = lo + (hi - lo) / 2;
            if (m->prefix[mid + 1] >= x) hi = mid;
            else lo = mid + 1;
        }
        if (lo >= ns) return (long double)ns;
    } else {
        lo = 0, hi = ns - 1;
        while (lo < hi) {
            const size_t mid = lo + (hi - lo + 1) / 2;
            if (m->prefix[mid] <= x) lo = mid;
            else hi = mid - 1;
        }
    }
    const size_t s = lo;
    const long double want = x - m->prefix[s];
    long double a = 0.0L, b = 1.0L, t = 0.5L;
    if (!(want > 0.0L)) return (long double)s;
    if (!(want < m->prefix[s + 1] - m->prefix[s])) return (long double)s + 1.0L;
    for (int it = 0; it < 200 && b - a > 0x1p-63L; it++) {
        const long double f = seg_length(m, s, t) - want, v = am_speed(m, s, t);
        if (f == 0.0L) return (long double)s + t;
        if (f < 0.0L) a = t;
        else b = t;
        const long double nt = v > 0.0L ? t - f / v : -1.0L;
        t = nt > a && nt < b ? nt : 0.5L * (a + b); /* Newton inside the bracket, else bisection */
    }
    return (long double)s + t;
}

/* Coordinate d of order o (0..2) of segment s at tau, from the exact coefficients. */
long double am_value(const am_curve *m, size_t s, int o, size_t d, long double tau)
{
    const long double *a = m->a[s][d];
    switch (o) {
    case 0: return ((a[3] * tau + a[2]) * tau + a[1]) * tau + a[0];
    case 1: return (3.0L * a[3] * tau + 2.0L * a[2]) * tau + a[1];
    default: return 6.0L * a[3] * tau + 2.0L * a[2];
    }
}

/* The range of order o of coordinate d over segment s's tau in [t0, t1]: ends and interior
 * extrema (order 1's derivative is linear, order 0's quadratic). */
static void seg_range(const am_curve *m, size_t s, int o, size_t d, long double t0, long double t1,
                      long double *lo, long double *hi)
{
    long double pts[4] = {t0, t1, t0, t0};
    int np = 2;
    const long double *a = m->a[s][d];
    if (o == 1 && a[3] != 0.0L) pts[np++] = -a[2] / (3.0L * a[3]); /* 6 a3 tau + 2 a2 = 0 */
    if (o == 0) { /* 3 a3 tau^2 + 2 a2 tau + a1 = 0 */
        const long double A = 3.0L * a[3], B = 2.0L * a[2], C = a[1];
        if (A != 0.0L) {
            const long double disc = B * B - 4.0L * A * C;
            if (disc >= 0.0L) {
                pts[np++] = (-B + sqrtl(disc)) / (2.0L * A);
                pts[np++] = (-B - sqrtl(disc)) / (2.0L * A);
            }
        } else if (B != 0.0L) {
            pts[np++] = -C / B;
        }
    }
    for (int i = 0; i < np; i++) {
        if (!(pts[i] >= t0 && pts[i] <= t1)) continue;
        const long double v = am_value(m, s, o, d, pts[i]);
        *lo = fminl(*lo, v), *hi = fmaxl(*hi, v);
    }
}

void am_range(const am_curve *m, int o, size_t d, long double u0, long double u1, long double *lo,
              long double *hi, long double *bound)
{
    *lo = INFINITY, *hi = -INFINITY, *bound = 0.0L;
    long double tau0, tau1;
    const size_t s0 = locate(m, u0, &tau0), s1 = locate(m, u1, &tau1);
    for (size_t s = s0; s <= s1; s++) {
        seg_range(m, s, o, d, s == s0 ? tau0 : 0.0L, s == s1 ? tau1 : 1.0L, lo, hi);
        *bound = fmaxl(*bound, m->bound[s][o][d]);
    }
}
