/* basis.c -- the built-in bases against their definitions and analytic invariants, in long double; their kernel kinds. */
/*
 * Matrices are compared with the literal entries; curve properties (partition of unity,
 * interpolation, tangents, continuity between segments, derivatives) are checked on the matrices
 * in long double, where the only rounding is the basis entries' own (at most 2^-53 relative).
 * Usage: basis [--seed N]   (env: TMK_SEED)
 */
#include "harness.h"

/* Tolerance for sums of basis entries that are each within 2^-53 relative of exact. */
#define TOL(scale) (4.0L * DBL_EPSILON * (scale))

typedef long double ld;

/* P(t) = sum_j k_j sum_r t^(3-r) M_rj and its first two derivatives, straight from the definition. */
static ld curve(const tmk_basis *m, const ld k[4], ld t)
{
    ld v = 0;
    for (int j = 0; j < 4; j++)
        v += k[j] * (m->m[0][j] * t * t * t + m->m[1][j] * t * t + m->m[2][j] * t + m->m[3][j]);
    return v;
}
static ld curve_d1(const tmk_basis *m, const ld k[4], ld t)
{
    ld v = 0;
    for (int j = 0; j < 4; j++) v += k[j] * (3 * m->m[0][j] * t * t + 2 * m->m[1][j] * t + m->m[2][j]);
    return v;
}
static ld curve_d2(const tmk_basis *m, const ld k[4], ld t)
{
    ld v = 0;
    for (int j = 0; j < 4; j++) v += k[j] * (6 * m->m[0][j] * t + 2 * m->m[1][j]);
    return v;
}
/* Magnitude scale for tolerances: sum_j |k_j| sum_r |M_rj|. */
static ld scale_of(const tmk_basis *m, const ld k[4])
{
    ld s = 0;
    for (int j = 0; j < 4; j++)
        for (int r = 0; r < 4; r++) s += fabsl(k[j]) * fabsl((ld)m->m[r][j]);
    return s;
}

static int same_matrix(const tmk_basis *a, const double want[4][4])
{
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++)
            if (a->m[r][j] != want[r][j] || signbit(a->m[r][j]) != signbit(want[r][j])) return 0;
    return 1;
}

static void print_matrix(const char *name, const tmk_basis *b)
{
    fprintf(stderr, "  %s =", name);
    for (int r = 0; r < 4; r++)
        fprintf(stderr, " [%a %a %a %a]", b->m[r][0], b->m[r][1], b->m[r][2], b->m[r][3]);
    fputc('\n', stderr);
}

/* Rows of M summing to (0, 0, 0, 1): the weights sum to 1 for every t (partition of unity). */
static void partition_of_unity(const char *name, const tmk_basis *b)
{
    for (int r = 0; r < 4; r++) {
        ld s = 0, a = 0;
        for (int j = 0; j < 4; j++) {
            s += b->m[r][j];
            a += fabsl((ld)b->m[r][j]);
        }
        TH_CHECK(fabsl(s - (r == 3 ? 1 : 0)) <= TOL(a), "%s: row %d sums to %Lg", name, r, s);
    }
}

static void test_exact_matrices(void)
{
    static const double bezier[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
    static const double hermite[4][4] = {{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}};
    static const double bs6[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}};
    static const double catmull[4][4] = {{-0.5, 1.5, -1.5, 0.5}, {1, -2.5, 2, -0.5},
                                         {-0.5, 0, 0.5, 0}, {0, 1, 0, 0}};
    tmk_basis b = tmk_basis_bezier();
    TH_CHECK(same_matrix(&b, bezier), "bezier matrix");
    if (!same_matrix(&b, bezier)) print_matrix("bezier", &b);
    b = tmk_basis_hermite();
    TH_CHECK(same_matrix(&b, hermite), "hermite matrix");
    b = tmk_basis_catmull_rom();
    TH_CHECK(same_matrix(&b, catmull), "catmull_rom matrix (entries exact in binary)");
    if (!same_matrix(&b, catmull)) print_matrix("catmull_rom", &b);

    /* The B-spline's k/6: the correctly rounded double of each, within half an ulp of k/6. */
    b = tmk_basis_bspline();
    double want[4][4];
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++) {
            want[r][j] = bs6[r][j] / 6.0; /* IEEE division: correctly rounded */
            const ld err = fabsl((ld)b.m[r][j] * 6 - bs6[r][j]);
            TH_CHECK(err <= 0x1p-53L * 6 * fabsl((ld)b.m[r][j]), "bspline[%d][%d] = %a", r, j, b.m[r][j]);
        }
    TH_CHECK(same_matrix(&b, want), "bspline matrix is 1/6 [[-1,3,-3,1],[3,-6,3,0],[-3,0,3,0],[1,4,1,0]]");
    if (!same_matrix(&b, want)) print_matrix("bspline", &b);

    /* Cardinal: [[-c,2-c,c-2,c],[2c,c-3,3-2c,-c],[-c,0,c,0],[0,1,0,0]], each entry one rounding of
     * the exact value (exact for these c, which are short binary fractions). */
    static const double cs[] = {0.0, 0.5, 0.25, -0.5, 1.0, 1.75, -3.0, 0.125, 1024.0};
    for (size_t q = 0; q < sizeof cs / sizeof cs[0]; q++) {
        const double c = cs[q];
        const double w[4][4] = {{-c, 2 - c, c - 2, c}, {2 * c, c - 3, 3 - 2 * c, -c}, {-c, 0, c, 0}, {0, 1, 0, 0}};
        b = tmk_basis_cardinal(c);
        int ok = 1;
        for (int r = 0; r < 4; r++)
            for (int j = 0; j < 4; j++) ok &= b.m[r][j] == w[r][j]; /* +-0 alike: c = 0 gives -0 */
        TH_CHECK(ok, "cardinal(%g) matrix", c);
        if (!ok) print_matrix("cardinal", &b);
    }
    /* A tension that is not a short binary fraction: each entry within one rounding of exact. */
    const ld c3 = 0.3;
    b = tmk_basis_cardinal(0.3);
    const ld w3[4][4] = {{-c3, 2 - c3, c3 - 2, c3}, {2 * c3, c3 - 3, 3 - 2 * c3, -c3}, {-c3, 0, c3, 0}, {0, 1, 0, 0}};
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++)
            TH_CHECK(fabsl(b.m[r][j] - w3[r][j]) <= 0x1p-53L * fabsl(w3[r][j]), "cardinal(0.3)[%d][%d]", r, j);

    /* Catmull-Rom is cardinal(0.5), bit for bit. */
    tmk_basis cr = tmk_basis_catmull_rom(), c5 = tmk_basis_cardinal(0.5);
    TH_CHECK(memcmp(&cr, &c5, sizeof cr) == 0, "catmull_rom != cardinal(0.5) bit for bit");
    /* A non-finite tension gives a non-finite basis, as tmk.h says. */
    b = tmk_basis_cardinal(NAN);
    TH_CHECK(isnan(b.m[0][0]), "cardinal(NaN) has a finite entry");
}

static void rand_knots(th_rng *r, ld k[4])
{
    for (int j = 0; j < 4; j++) k[j] = (ld)th_mag(r, -10, 10);
}

#define NEAR(a, b, scale) (fabsl((a) - (b)) <= TOL(scale))

static void test_named(th_rng *r)
{
    static const double cs[] = {0.0, 0.5, 0.25, -0.5, 1.75, 0.3, -2.2, 7.0};
    tmk_basis bz = tmk_basis_bezier(), bs = tmk_basis_bspline(), he = tmk_basis_hermite();
    partition_of_unity("bezier", &bz);
    partition_of_unity("bspline", &bs);
    tmk_basis cr = tmk_basis_catmull_rom();
    partition_of_unity("catmull_rom", &cr);
    for (size_t q = 0; q < sizeof cs / sizeof cs[0]; q++) {
        tmk_basis c = tmk_basis_cardinal(cs[q]);
        char name[32];
        snprintf(name, sizeof name, "cardinal(%g)", cs[q]);
        partition_of_unity(name, &c);
    }
    for (int trial = 0; trial < 200; trial++) {
        ld k[4], k5[5];
        rand_knots(r, k);
        for (int j = 0; j < 5; j++) k5[j] = (ld)th_mag(r, -10, 10);
        const ld t = (ld)th_unit(r);

        /* Cardinal (Duff): through k1 at t=0 and k2 at t=1, tangents c(k2-k0) and c(k3-k1), so
         * neighbouring segments join with equal value and tangent (C1). */
        for (size_t q = 0; q < sizeof cs / sizeof cs[0]; q++) {
            const ld c = cs[q];
            tmk_basis m = tmk_basis_cardinal(cs[q]);
            const ld sc = scale_of(&m, k);
            TH_CHECK(NEAR(curve(&m, k, 0), k[1], sc), "cardinal(%g): P(0) = %Lg != k1 = %Lg", cs[q], curve(&m, k, 0), k[1]);
            TH_CHECK(NEAR(curve(&m, k, 1), k[2], sc), "cardinal(%g): P(1) = %Lg != k2 = %Lg", cs[q], curve(&m, k, 1), k[2]);
            TH_CHECK(NEAR(curve_d1(&m, k, 0), c * (k[2] - k[0]), sc), "cardinal(%g): P'(0)", cs[q]);
            TH_CHECK(NEAR(curve_d1(&m, k, 1), c * (k[3] - k[1]), 3 * sc), "cardinal(%g): P'(1)", cs[q]);
            const ld *a = k5, *b = k5 + 1; /* segments (p0..p3) and (p1..p4) */
            const ld s2 = scale_of(&m, a) + scale_of(&m, b);
            TH_CHECK(NEAR(curve(&m, a, 1), curve(&m, b, 0), s2), "cardinal(%g): segments do not join", cs[q]);
            TH_CHECK(NEAR(curve_d1(&m, a, 1), curve_d1(&m, b, 0), 3 * s2), "cardinal(%g): tangent jumps", cs[q]);
        }
        /* c = 0: the straight segment from k1 to k2 (k0, k3 unused, weights 1-s and s, s in [0,1]). */
        tmk_basis l = tmk_basis_cardinal(0.0);
        for (int rr = 0; rr < 4; rr++)
            TH_CHECK(l.m[rr][0] == 0 && l.m[rr][3] == 0, "cardinal(0) uses k0 or k3 (row %d)", rr);
        {
            const ld w1 = l.m[0][1] * t * t * t + l.m[1][1] * t * t + l.m[2][1] * t + l.m[3][1];
            const ld w2 = l.m[0][2] * t * t * t + l.m[1][2] * t * t + l.m[2][2] * t + l.m[3][2];
            TH_CHECK(NEAR(w1 + w2, 1, 4) && w2 >= -TOL(4) && w2 <= 1 + TOL(4),
                  "cardinal(0) at t=%Lg: weights %Lg %Lg are not a point on the segment", t, w1, w2);
            /* 2D: P lies on the line through K1 and K2 (cross product zero). */
            ld x[4], y[4];
            rand_knots(r, x);
            rand_knots(r, y);
            const ld px = curve(&l, x, t) - x[1], py = curve(&l, y, t) - y[1];
            const ld dx = x[2] - x[1], dy = y[2] - y[1];
            TH_CHECK(fabsl(px * dy - py * dx) <= TOL(16 * (fabsl(dx) + fabsl(dy)) * (scale_of(&l, x) + scale_of(&l, y))),
                  "cardinal(0): point off the line");
        }
        /* Bezier: through k0 and k3, tangents 3(k1-k0) and 3(k3-k2); Bernstein weights >= 0. */
        {
            const ld sc = scale_of(&bz, k);
            TH_CHECK(NEAR(curve(&bz, k, 0), k[0], sc), "bezier: P(0) != k0");
            TH_CHECK(NEAR(curve(&bz, k, 1), k[3], sc), "bezier: P(1) != k3");
            TH_CHECK(NEAR(curve_d1(&bz, k, 0), 3 * (k[1] - k[0]), sc), "bezier: P'(0) != 3(k1-k0)");
            TH_CHECK(NEAR(curve_d1(&bz, k, 1), 3 * (k[3] - k[2]), 3 * sc), "bezier: P'(1) != 3(k3-k2)");
            const ld u = 1 - t, bern[4] = {u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t};
            for (int j = 0; j < 4; j++) {
                const ld w = bz.m[0][j] * t * t * t + bz.m[1][j] * t * t + bz.m[2][j] * t + bz.m[3][j];
                TH_CHECK(NEAR(w, bern[j], 8), "bezier weight %d at t=%Lg is %Lg, Bernstein %Lg", j, t, w, bern[j]);
            }
        }
        /* Hermite (p0, p1, m0, m1): P(0)=p0, P(1)=p1, P'(0)=m0, P'(1)=m1. */
        {
            const ld sc = scale_of(&he, k);
            TH_CHECK(NEAR(curve(&he, k, 0), k[0], sc), "hermite: P(0) != p0");
            TH_CHECK(NEAR(curve(&he, k, 1), k[1], sc), "hermite: P(1) != p1");
            TH_CHECK(NEAR(curve_d1(&he, k, 0), k[2], sc), "hermite: P'(0) != m0");
            TH_CHECK(NEAR(curve_d1(&he, k, 1), k[3], 3 * sc), "hermite: P'(1) != m1");
        }
        /* Uniform B-spline: weights >= 0, segments join with equal value, tangent and curvature
         * (C2); the joint is (p0 + 4 p1 + p2) / 6 of the shared knots. */
        {
            const ld *a = k5, *b = k5 + 1;
            const ld s2 = scale_of(&bs, a) + scale_of(&bs, b);
            TH_CHECK(NEAR(curve(&bs, a, 1), curve(&bs, b, 0), s2), "bspline: value jumps");
            TH_CHECK(NEAR(curve_d1(&bs, a, 1), curve_d1(&bs, b, 0), 3 * s2), "bspline: tangent jumps");
            TH_CHECK(NEAR(curve_d2(&bs, a, 1), curve_d2(&bs, b, 0), 6 * s2), "bspline: curvature jumps");
            TH_CHECK(NEAR(curve(&bs, b, 0), (k5[1] + 4 * k5[2] + k5[3]) / 6, s2), "bspline: P(0) != (p0+4p1+p2)/6");
            for (int j = 0; j < 4; j++) {
                const ld w = bs.m[0][j] * t * t * t + bs.m[1][j] * t * t + bs.m[2][j] * t + bs.m[3][j];
                TH_CHECK(w >= -TOL(4), "bspline weight %d negative at t=%Lg", j, t);
            }
        }
    }
}

/* A random basis with entries that are not short binary fractions, so 3*m rounds. */
static tmk_basis rand_basis(th_rng *r)
{
    tmk_basis m;
    for (int rr = 0; rr < 4; rr++)
        for (int j = 0; j < 4; j++)
            m.m[rr][j] = (double)th_mag(r, -6, 6) * (1.0 + (double)(th_next(r) >> 11) * 0x1p-60);
    return m;
}

/* The derivative basis: coefficients shift down one power (3 M0, 2 M1, M2; the t^3 row zero), each
 * the correctly rounded double of the exact product, and its curve is the derivative of the
 * original's. */
static void test_derivative(th_rng *r)
{
    tmk_basis all[16];
    const char *names[16];
    int n = 0;
    all[n] = tmk_basis_bezier(), names[n++] = "bezier";
    all[n] = tmk_basis_catmull_rom(), names[n++] = "catmull_rom";
    all[n] = tmk_basis_cardinal(0.3), names[n++] = "cardinal(0.3)";
    all[n] = tmk_basis_cardinal(-1.25), names[n++] = "cardinal(-1.25)";
    all[n] = tmk_basis_bspline(), names[n++] = "bspline";
    all[n] = tmk_basis_hermite(), names[n++] = "hermite";
    for (int q = 0; q < 6; q++) all[n] = rand_basis(r), names[n++] = "random";
    for (int q = 0; q < n; q++) {
        const tmk_basis *m = &all[q];
        const tmk_basis d = tmk_basis_derivative(m), d2 = tmk_basis_derivative(&d);
        const tmk_basis d3 = tmk_basis_derivative(&d2), d4 = tmk_basis_derivative(&d3);
        for (int j = 0; j < 4; j++) {
            TH_CHECK(d.m[0][j] == 0, "%s: derivative row 0 not zero", names[q]);
            TH_CHECK(d.m[1][j] == (double)(3.0L * m->m[0][j]), "%s: d[1][%d] = %a, 3*M0 = %La", names[q], j,
                  d.m[1][j], 3.0L * m->m[0][j]);
            TH_CHECK(d.m[2][j] == 2.0 * m->m[1][j], "%s: d[2][%d] != 2 M1", names[q], j);
            TH_CHECK(d.m[3][j] == m->m[2][j], "%s: d[3][%d] != M2", names[q], j);
            TH_CHECK(d2.m[0][j] == 0 && d2.m[1][j] == 0, "%s: second derivative not linear", names[q]);
            TH_CHECK(NEAR((ld)d3.m[3][j], 6.0L * m->m[0][j], fabsl(6.0L * m->m[0][j])),
                  "%s: third derivative %a != 6 M0", names[q], d3.m[3][j]);
            for (int rr = 0; rr < 4; rr++) TH_CHECK(d4.m[rr][j] == 0, "%s: fourth derivative not zero", names[q]);
        }
        /* Values: the derivative bases' curves against the first, second and third derivative of
         * the original polynomial, written out from the definition. */
        for (int trial = 0; trial < 100; trial++) {
            ld k[4];
            rand_knots(r, k);
            const ld t = trial % 4 == 3 ? (ld)th_mag(r, -2, 4) : (ld)th_unit(r);
            const ld a = 1 + fabsl(t), sc = scale_of(m, k) * a * a * a * 6;
            TH_CHECK(NEAR(curve(&d, k, t), curve_d1(m, k, t), sc), "%s: derivative curve at t=%Lg: %Lg vs %Lg",
                  names[q], t, curve(&d, k, t), curve_d1(m, k, t));
            TH_CHECK(NEAR(curve(&d2, k, t), curve_d2(m, k, t), sc), "%s: second derivative at t=%Lg", names[q], t);
            ld third = 0;
            for (int j = 0; j < 4; j++) third += 6 * k[j] * m->m[0][j];
            TH_CHECK(NEAR(curve(&d3, k, t), third, sc), "%s: third derivative at t=%Lg", names[q], t);
        }
        /* And through the library: tmk_eval_f32 with the derivative basis within contract.h's
         * bound for the basis d that was passed, whose exact value is the analytic derivative up
         * to d's own rounding. */
        enum { N = 64 };
        float t[N], kf[4][N], out[N];
        for (int i = 0; i < N; i++) {
            t[i] = i % 8 == 7 ? th_mag(r, -3, 3) : th_unit(r);
            for (int j = 0; j < 4; j++) kf[j][i] = th_mag(r, -10, 10);
        }
        tmk_knots_f32 kk = {{kf[0], kf[1], kf[2], kf[3]}};
        tmk_status s = tmk_eval_f32(&d, t, kk, out, N);
        TH_CHECK(s == TMK_OK, "tmk_eval_f32 with a derivative basis: %d", (int)s);
        for (int i = 0; s == TMK_OK && i < N; i++) {
            const ld k[4] = {kf[0][i], kf[1][i], kf[2][i], kf[3][i]};
            const tc_expect x = tc_point(TC_F32, TC_DIRECT, &d, t[i], k, 0);
            const ld want = curve_d1(m, k, t[i]), a = 1 + fabsl((ld)t[i]);
            TH_CHECK(NEAR(x.exact, want, scale_of(m, k) * a * a * a * 6),
                     "%s: the exact value for the derivative basis at t=%a: %La vs analytic %La", names[q], (double)t[i],
                     x.exact, want);
            TH_VALUE(NULL, TC_F32, out[i], &x, "%s: tmk_eval_f32(derivative) at t=%a", names[q], (double)t[i]);
        }
    }
}


/* ---- kernel kinds: what tmk_basis_kind reports, and the tmk_specialize switch ---------------- */

/* The structural kind of a matrix that is no exact built-in: general unless its first row (and
 * second) is zero, as tmk.h defines the quadratic and linear kinds. */
static tmk_kind structural_kind(const tmk_basis *m)
{
    int z0 = 1, z1 = 1;
    for (int j = 0; j < 4; j++) {
        z0 &= m->m[0][j] == 0.0;
        z1 &= m->m[1][j] == 0.0;
    }
    return !z0 ? TMK_KIND_GENERAL : !z1 ? TMK_KIND_QUADRATIC : TMK_KIND_LINEAR;
}

static void test_kinds(void)
{
    static const char *const names[TMK_KIND_COUNT] = {"general", "quadratic", "linear", "cardinal",
                                                      "cardinal_derivative", "bspline", "bezier", "hermite"};
    TH_CHECK(TMK_KIND_COUNT == 8 && TMK_KIND_GENERAL == 0, "kind values");
    for (int k = 0; k < TMK_KIND_COUNT; k++)
        TH_CHECK(strcmp(tmk_kind_name((tmk_kind)k), names[k]) == 0, "tmk_kind_name(%d) = %s", k, tmk_kind_name((tmk_kind)k));
    static const int bad[] = {TMK_KIND_COUNT, 9, -1, 1000, 0x7fffffff, -0x7fffffff - 1};
    for (size_t q = 0; q < sizeof bad / sizeof bad[0]; q++) {
        const char *s = tmk_kind_name((tmk_kind)bad[q]);
        TH_CHECK(s && strcmp(s, "unknown") == 0, "tmk_kind_name(%d) = %s", bad[q], s ? s : "(null)");
    }
    TH_CHECK(tmk_basis_kind(NULL) == TMK_KIND_GENERAL, "tmk_basis_kind(NULL)");

    /* Each built-in and the kind tmk.h documents for it. */
    struct { const char *name; tmk_basis b; tmk_kind want; } c[40];
    int n = 0, ndn = 0;
    static char dnames[40][64];
#define ADD(nm, bb, k) (c[n].name = (nm), c[n].b = (bb), c[n].want = (k), n++)
    const tmk_basis bz = tmk_basis_bezier(), cr = tmk_basis_catmull_rom(), bs = tmk_basis_bspline(), he = tmk_basis_hermite();
    ADD("bezier", bz, TMK_KIND_BEZIER);
    ADD("catmull_rom", cr, TMK_KIND_CARDINAL);
    ADD("bspline", bs, TMK_KIND_BSPLINE);
    ADD("hermite", he, TMK_KIND_HERMITE);
    static const double cards[] = {0.0, 0.25, 0.5, -0.5, 1.0, -1.0, 0.3, 1e-300};
    static const char *const cnames[] = {"cardinal(0)", "cardinal(0.25)", "cardinal(0.5)", "cardinal(-0.5)",
                                         "cardinal(1)", "cardinal(-1)", "cardinal(0.3)", "cardinal(1e-300)"};
    for (int i = 0; i < 8; i++) ADD(cnames[i], tmk_basis_cardinal(cards[i]), TMK_KIND_CARDINAL);
    ADD("cardinal(1.5)", tmk_basis_cardinal(1.5), TMK_KIND_GENERAL);
    ADD("cardinal(-1.0000000000000002)", tmk_basis_cardinal(-1.0000000000000002), TMK_KIND_GENERAL);
    ADD("cardinal(1.0000000000000002)", tmk_basis_cardinal(1.0000000000000002), TMK_KIND_GENERAL);
    ADD("cardinal(NaN)", tmk_basis_cardinal(NAN), TMK_KIND_GENERAL);
    ADD("cardinal(Inf)", tmk_basis_cardinal(INFINITY), TMK_KIND_GENERAL);
    const int nexact = n;
    for (int i = 0; i < nexact; i++) {
        if (c[i].want == TMK_KIND_GENERAL) continue;
        char *nm = dnames[ndn++];
        snprintf(nm, 64, "d/%s", c[i].name);
        const tmk_kind dk = c[i].want == TMK_KIND_CARDINAL ? TMK_KIND_CARDINAL_DERIVATIVE : TMK_KIND_QUADRATIC;
        const tmk_basis d = tmk_basis_derivative(&c[i].b);
        if (n < 38 && i < 6) {
            ADD(nm, d, dk);
            char *nm2 = dnames[ndn++];
            snprintf(nm2, 64, "d2/%s", c[i].name);
            ADD(nm2, tmk_basis_derivative(&d), TMK_KIND_LINEAR);
        } else {
            TH_CHECK(tmk_basis_kind(&d) == dk, "%s: kind %s, want %s", nm, tmk_kind_name(tmk_basis_kind(&d)), tmk_kind_name(dk));
        }
    }
    {
        tmk_basis d = tmk_basis_derivative(&bz);
        d = tmk_basis_derivative(&d);
        d = tmk_basis_derivative(&d);
        ADD("d3/bezier", d, TMK_KIND_LINEAR);
        tmk_basis z;
        memset(&z, 0, sizeof z);
        ADD("zero", z, TMK_KIND_LINEAR);
    }
    for (int i = 0; i < n; i++) {
        const tmk_kind got = tmk_basis_kind(&c[i].b);
        TH_CHECK(got == c[i].want, "tmk_basis_kind(%s) = %s, want %s", c[i].name, tmk_kind_name(got), tmk_kind_name(c[i].want));
        /* One ulp off, each entry in turn, both ways: never the built-in's own kind. */
        if (c[i].want == TMK_KIND_GENERAL || c[i].want == TMK_KIND_LINEAR || !strcmp(c[i].name, "cardinal(1e-300)")) continue;
        for (int e = 0; e < 16; e++)
            for (int dir = 0; dir < 2; dir++) {
                tmk_basis m = c[i].b;
                double *x = &m.m[e / 4][e % 4];
                *x = nextafter(*x, dir ? INFINITY : -INFINITY);
                const tmk_kind k = tmk_basis_kind(&m), w = structural_kind(&m);
                TH_CHECK(k == w, "%s with entry [%d][%d] one ulp %s: kind %s, want %s", c[i].name, e / 4, e % 4,
                      dir ? "up" : "down", tmk_kind_name(k), tmk_kind_name(w));
            }
    }
#undef ADD

    /* The switch: 1 by default, -1 (or any other value) only asks, 0/1 set; each returns the
     * previous setting. */
    TH_CHECK(tmk_specialize(-1) == 1, "default setting");
    TH_CHECK(tmk_specialize(0) == 1, "tmk_specialize(0) returns the previous 1");
    TH_CHECK(tmk_specialize(-1) == 0, "query after 0");
    TH_CHECK(tmk_specialize(7) == 0, "7 only asks");
    TH_CHECK(tmk_specialize(-1) == 0, "7 changed the setting");
    TH_CHECK(tmk_specialize(1) == 0, "tmk_specialize(1) returns the previous 0");
    TH_CHECK(tmk_specialize(1) == 1, "tmk_specialize(1) twice");
    TH_CHECK(tmk_specialize(-1) == 1, "query after 1");
    TH_CHECK(tmk_basis_kind(&cr) == TMK_KIND_CARDINAL, "tmk_basis_kind does not depend on the switch");
    tmk_specialize(0);
    TH_CHECK(tmk_basis_kind(&cr) == TMK_KIND_CARDINAL, "tmk_basis_kind with the switch off");
    tmk_specialize(1);
}

int main(int argc, char **argv)
{
    th_start("basis");
    const uint64_t seed = th_seed(argc, argv);
    th_rng r;
    th_rng_seed(&r, seed);
    test_exact_matrices();
    test_named(&r);
    test_derivative(&r);
    test_kinds();
    return th_finish();
}
