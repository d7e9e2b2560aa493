/* curve_ref_test.c -- the long double curve model of curve_ref.h against other constructions: Barry-Goldman pyramids, de Boor and de Casteljau evaluation, the end conditions, the bases' matrices. */
/*
 * curve_obj.c holds the library to curve_ref.h, so a wrong model would pass a wrong library or
 * fail a right one. Here each part of the model meets something built another way, in long
 * double, at a tolerance of 2^13 long double epsilons, at least 2^-50, of the magnitudes (2^-50 on x86, where
 * the model and the checks each round at 2^-64): the segment table's literal rows; Catmull-Rom with alpha against the Barry-Goldman
 * pyramid at five tau (a cubic is fixed by four), its interpolation, its tangent direction
 * continuity at joints (the per-unit-knot tangent m is shared, D1 m is not) and alpha = 0
 * against tmk_basis_catmull_rom (in long double, and through tmk_eval_reference_f64 within the
 * contract); B-splines against de Boor's algorithm, partition of unity, C2 joints, the clamped
 * ends (p_0, p_{N-1}, d/du = 3(p_1 - p_0), 3(p_{N-1} - p_{N-2})), N = 4 = Bezier, interior
 * clamped segments = uniform = tmk.h's 1/6 matrix; Bezier against de Casteljau; Hermite's end
 * values and tangents; closed curves periodic; the basis kind with the built-in matrices equal to
 * the built-in kinds. The library's own result (tmk_eval_reference_f64) is judged by contract.h.
 * Usage: curve_ref_test [--seed N]   (env: TMK_SEED)
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"
#include "curve_ref.h"

typedef long double ld;

static ld scale_of(const cr_curve *c)
{
    ld m = 1.0L;
    for (size_t i = 0; i < c->npoints * c->dim; i++) m = fmaxl(m, fabsl(c->p[i]));
    return m;
}
/* The model and the constructions it meets each round in long double: 2^13 of its epsilons
 * (2^-50 on x86), at least 2^-50, of the magnitudes, a tolerance of this test's arithmetic, not of the library. */
static ld model_tol;
#define CLOSE(x, y, sc) (fabsl((x) - (y)) <= model_tol * (sc))

/* Points: a random walk with step lengths over 2^-5 .. 2^5 (uneven keys), rarely a repeat. */
static void walk(th_rng *r, ld *p, size_t N, size_t dim, int repeats)
{
    for (size_t d = 0; d < dim; d++) p[d] = th_mag(r, -2, 2);
    for (size_t i = 1; i < N; i++) {
        const ld len = ldexpl(1.0L + th_unit(r), (int)th_below(r, 11) - 5);
        for (size_t d = 0; d < dim; d++)
            p[i * dim + d] = repeats && th_below(r, 6) == 0 ? p[(i - 1) * dim + d] : p[(i - 1) * dim + d] + len * (th_unit(r) - 0.5f);
    }
}

static cr_curve model(tmk_curve_kind kind, tmk_curve_ends ends, double alpha, const tmk_basis *b, size_t step,
                      size_t dim, const ld *p, size_t N)
{
    tmk_curve_spec sp = {kind, ends, alpha, b, step, dim, 0};
    cr_curve c;
    const tmk_status st = cr_build(&c, &sp, p, N, dim);
    if (!TH_CHECK(st == TMK_OK, "model of kind %d ends %d N %zu: status %d", kind, ends, N, st)) exit(th_finish());
    return c;
}

static void shapes(void)
{
    static const struct { tmk_curve_kind k; tmk_curve_ends e; size_t N, step, nseg; tmk_status st; } rows[] = {
        {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 4, 0, 1, TMK_OK}, {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 3, 0, 0, TMK_ERR_SIZE},
        {TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 2, 0, 1, TMK_OK}, {TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 1, 0, 0, TMK_ERR_SIZE},
        {TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 3, 0, 3, TMK_OK}, {TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 2, 0, 0, TMK_ERR_SIZE},
        {TMK_CURVE_BSPLINE, TMK_ENDS_OPEN, 4, 0, 1, TMK_OK}, {TMK_CURVE_BSPLINE, TMK_ENDS_THROUGH, 4, 0, 1, TMK_OK},
        {TMK_CURVE_BSPLINE, TMK_ENDS_THROUGH, 3, 0, 0, TMK_ERR_SIZE}, {TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 3, 0, 3, TMK_OK},
        {TMK_CURVE_BSPLINE, TMK_ENDS_OPEN, 0, 0, 0, TMK_ERR_SIZE}, {TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 7, 0, 2, TMK_OK},
        {TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 6, 0, 0, TMK_ERR_SIZE}, {TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 1, 0, 0, TMK_ERR_SIZE},
        {TMK_CURVE_BEZIER, TMK_ENDS_CLOSED, 3, 0, 1, TMK_OK}, {TMK_CURVE_BEZIER, TMK_ENDS_CLOSED, 6, 0, 2, TMK_OK},
        {TMK_CURVE_BEZIER, TMK_ENDS_CLOSED, 4, 0, 0, TMK_ERR_SIZE}, {TMK_CURVE_BEZIER, TMK_ENDS_THROUGH, 7, 0, 0, TMK_ERR_INVALID},
        {TMK_CURVE_HERMITE, TMK_ENDS_OPEN, 4, 0, 1, TMK_OK}, {TMK_CURVE_HERMITE, TMK_ENDS_OPEN, 5, 0, 0, TMK_ERR_SIZE},
        {TMK_CURVE_HERMITE, TMK_ENDS_OPEN, 2, 0, 0, TMK_ERR_SIZE}, {TMK_CURVE_HERMITE, TMK_ENDS_CLOSED, 4, 0, 2, TMK_OK},
        {TMK_CURVE_HERMITE, TMK_ENDS_THROUGH, 4, 0, 0, TMK_ERR_INVALID}, {TMK_CURVE_BASIS, TMK_ENDS_OPEN, 10, 3, 3, TMK_OK},
        {TMK_CURVE_BASIS, TMK_ENDS_OPEN, 9, 3, 0, TMK_ERR_SIZE}, {TMK_CURVE_BASIS, TMK_ENDS_OPEN, 4, 0, 0, TMK_ERR_SIZE},
        {TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 6, 2, 3, TMK_OK}, {TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 5, 2, 0, TMK_ERR_SIZE},
        {TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 3, 1, 0, TMK_ERR_SIZE}, {TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 4, 4, 1, TMK_OK},
        {TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, (size_t)1 << 31, 0, 0, TMK_ERR_SIZE},
        {TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, ((size_t)1 << 31) - 1, 0, ((size_t)1 << 31) - 1, TMK_OK},
    };
    for (size_t q = 0; q < sizeof rows / sizeof rows[0]; q++) {
        size_t ns = 12345;
        const tmk_status st = cr_shape(rows[q].k, rows[q].e, rows[q].N, rows[q].step, &ns);
        TH_CHECK(st == rows[q].st && (st != TMK_OK || ns == rows[q].nseg), "shape row %zu: status %d nseg %zu", q, st, ns);
    }
}

/* The Barry-Goldman pyramid on knots 0, D0, D0+D1, D0+D1+D2 at t = t1 + tau (t2 - t1). */
static ld pyramid(const ld P[4], const ld D[3], ld tau)
{
    const ld t0 = 0.0L, t1 = D[0], t2 = t1 + D[1], t3 = t2 + D[2], t = t1 + tau * (t2 - t1);
    const ld A1 = ((t1 - t) * P[0] + (t - t0) * P[1]) / (t1 - t0), A2 = ((t2 - t) * P[1] + (t - t1) * P[2]) / (t2 - t1),
             A3 = ((t3 - t) * P[2] + (t - t2) * P[3]) / (t3 - t2);
    const ld B1 = ((t2 - t) * A1 + (t - t0) * A2) / (t2 - t0), B2 = ((t3 - t) * A2 + (t - t1) * A3) / (t3 - t1);
    return ((t2 - t) * B1 + (t - t1) * B2) / (t2 - t1);
}

static ld norm_pow(const ld *a, const ld *b, size_t dim, ld alpha)
{
    ld s = 0.0L;
    for (size_t d = 0; d < dim; d++) s += (a[d] - b[d]) * (a[d] - b[d]);
    return alpha == 0.0L ? 1.0L : powl(sqrtl(s), alpha);
}

static void catmull_rom(th_rng *r)
{
    static const double alphas[] = {0.0, 0.3, 0.5, 1.0};
    const tmk_basis cm = tmk_basis_catmull_rom();
    ld p[40 * CR_DIM];
    for (int e = 0; e < 3; e++)
        for (size_t ai = 0; ai < 4; ai++)
            for (size_t dim = 1; dim <= 4; dim++)
                for (size_t N = e == 1 ? 2 : e == 2 ? 3 : 4; N <= 9; N += 3) {
                    walk(r, p, N, dim, alphas[ai] == 0.0);
                    cr_curve c = model(TMK_CURVE_CATMULL_ROM, (tmk_curve_ends)e, alphas[ai], NULL, 0, dim, p, N);
                    const ld sc = scale_of(&c) * 64.0L;
                    for (size_t s = 0; s < c.nseg; s++) {
                        /* The ends: OPEN from p_{s+1} to p_{s+2}, else from p_s to p_{s+1 mod N}. */
                        const size_t i0 = e == 0 ? s + 1 : s, i1 = (i0 + 1) % N;
                        ld D[3];
                        for (int i = 0; i < 3; i++) D[i] = norm_pow(c.P[s][i], c.P[s][i + 1], dim, c.alpha);
                        for (size_t d = 0; d < dim; d++) {
                            TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, 0.0L), p[i0 * dim + d], sc) &&
                                      CLOSE(cr_eval(&c, s, d, 0, 1.0L), p[i1 * dim + d], sc),
                                  "catmull-rom ends %d alpha %g: segment %zu does not run from p%zu to p%zu", e, alphas[ai], s, i0, i1);
                            const ld P4[4] = {c.P[s][0][d], c.P[s][1][d], c.P[s][2][d], c.P[s][3][d]};
                            static const ld taus[5] = {0.0L, 0.25L, 0.5L, 0.8125L, 1.0L};
                            for (int q = 0; q < 5; q++)
                                TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, taus[q]), pyramid(P4, D, taus[q]), sc),
                                      "catmull-rom alpha %g dim %zu N %zu seg %zu: coefficients != Barry-Goldman at tau %Lg",
                                      alphas[ai], dim, N, s, taus[q]);
                            if (alphas[ai] == 0.0) {
                                const ld t = th_unit(r);
                                ld v = 0.0L;
                                for (int j = 0; j < 4; j++)
                                    v += P4[j] * (cm.m[0][j] * t * t * t + cm.m[1][j] * t * t + cm.m[2][j] * t + cm.m[3][j]);
                                TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, t), v, sc), "alpha 0 != tmk_basis_catmull_rom at %Lg", t);
                                const double td = (double)t, k0 = (double)P4[0], k1 = (double)P4[1], k2 = (double)P4[2], k3 = (double)P4[3];
                                const tmk_knots_f64 kk = {{&k0, &k1, &k2, &k3}};
                                double out = 0.0;
                                const ld kl[4] = {k0, k1, k2, k3};
                                const tc_expect x = tc_point(TC_F64, TC_REFERENCE, &cm, td, kl, 0.0);
                                TH_OK(tmk_eval_reference_f64(&cm, &td, kk, &out, 1));
                                TH_VALUE(NULL, TC_F64, out, &x, "alpha 0: tmk_eval_reference_f64(catmull_rom) at t %a", td);
                                /* On the model's own points: k0..k3 are them rounded to double (the
                                 * end segments' extrapolated points have more bits). */
                                const tc_expect xm = tc_point(TC_F64, TC_REFERENCE, &cm, td, P4, 0.0);
                                TH_CHECK(CLOSE(xm.exact, cr_eval(&c, s, d, 0, td), sc),
                                         "alpha 0: the model != tmk_basis_catmull_rom's exact value at t %a", td);
                            }
                        }
                        /* Joints: the per-unit-knot tangent m = (D1 m) / D1 is shared. */
                        if (s + 1 < c.nseg || e == 2) {
                            const size_t s2 = (s + 1) % c.nseg;
                            const ld Da = norm_pow(c.P[s][1], c.P[s][2], dim, c.alpha), Db = norm_pow(c.P[s2][1], c.P[s2][2], dim, c.alpha);
                            for (size_t d = 0; d < dim; d++)
                                TH_CHECK(CLOSE(cr_eval(&c, s, d, 1, 1.0L) / Da, cr_eval(&c, s2, d, 1, 0.0L) / Db, sc * 64.0L) &&
                                          CLOSE(cr_eval(&c, s, d, 0, 1.0L), cr_eval(&c, s2, d, 0, 0.0L), sc),
                                      "catmull-rom ends %d alpha %g: joint %zu not G1", e, alphas[ai], s);
                        }
                    }
                    cr_free(&c);
                }
    /* Coincident consecutive points: refused for alpha > 0 only. */
    ld q[5] = {0, 1, 1, 2, 3};
    cr_curve c = model(TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, NULL, 0, 1, q, 5);
    TH_CHECK(c.zero_d, "coincident points with alpha 0.5 not flagged");
    cr_free(&c);
    c = model(TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.0, NULL, 0, 1, q, 5);
    TH_CHECK(!c.zero_d, "coincident points with alpha 0 flagged");
    cr_free(&c);
    ld w[4] = {0, 1, 2, 0}; /* closed: p_3 -> p_0 is a pair too */
    c = model(TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 1.0, NULL, 0, 1, w, 4);
    TH_CHECK(c.zero_d, "closed: the wrapping pair p_{N-1} = p_0 not flagged");
    cr_free(&c);
}

/* de Boor's algorithm at u in [t_k, t_{k+1}], k = s + 3, on the global knots of the model. */
static ld de_boor(const cr_curve *c, size_t s, size_t d, ld u)
{
    const size_t k = s + 3, N = c->npoints;
    ld kn[64], dd[4];
    for (size_t i = 0; i < N + 8 && i < 64; i++) { /* closed curves use the uniform knots past t_{N+3} */
        ld t = (ld)i - 3.0L;
        if (c->ends == TMK_ENDS_THROUGH) t = fminl(fmaxl(t, 0.0L), (ld)(N - 3));
        kn[i] = t;
    }
    for (int j = 0; j < 4; j++) dd[j] = c->P[s][j][d];
    for (int q = 1; q <= 3; q++)
        for (int j = 3; j >= q; j--) {
            const ld a = (u - kn[j + k - 3]) / (kn[j + 1 + k - q] - kn[j + k - 3]);
            dd[j] = (1.0L - a) * dd[j - 1] + a * dd[j];
        }
    return dd[3];
}

static void bsplines(th_rng *r)
{
    const tmk_basis bs = tmk_basis_bspline();
    static const ld six[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}}; /* tmk.h, times 6 */
    ld p[40 * CR_DIM];
    for (int e = 0; e < 3; e++)
        for (size_t dim = 1; dim <= 3; dim++)
            for (size_t N = e == 2 ? 3 : 4; N <= 13; N++) {
                walk(r, p, N, dim, 1);
                cr_curve c = model(TMK_CURVE_BSPLINE, (tmk_curve_ends)e, 0.0, NULL, 0, dim, p, N);
                const ld sc = scale_of(&c) * 64.0L;
                for (size_t s = 0; s < c.nseg; s++) {
                    ld B[4][4];
                    cr_bspline_basis(&c, s, B);
                    for (int rr = 0; rr < 4; rr++)
                        TH_CHECK(CLOSE(B[0][rr] + B[1][rr] + B[2][rr] + B[3][rr], rr == 0 ? 1.0L : 0.0L, 64.0L),
                              "b-spline ends %d N %zu seg %zu: no partition of unity", e, N, s);
                    const int interior = e != 1 || (s >= 3 && s + 7 <= N);
                    for (size_t d = 0; d < dim; d++) {
                        for (int q = 0; q < 3; q++) {
                            const ld tau = q == 0 ? 0.0L : q == 1 ? 1.0L : th_unit(r);
                            TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, tau), de_boor(&c, s, d, (ld)s + tau), sc),
                                  "b-spline ends %d N %zu seg %zu: coefficients != de Boor at %Lg", e, N, s, tau);
                            if (!interior) continue;
                            ld v = 0.0L, vb = 0.0L;
                            for (int j = 0; j < 4; j++) {
                                const ld w = six[0][j] * tau * tau * tau + six[1][j] * tau * tau + six[2][j] * tau + six[3][j];
                                v += w / 6.0L * c.P[s][j][d];
                                vb += (bs.m[0][j] * tau * tau * tau + bs.m[1][j] * tau * tau + bs.m[2][j] * tau + bs.m[3][j]) * c.P[s][j][d];
                            }
                            TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, tau), v, sc) && CLOSE(v, vb, sc),
                                  "uniform b-spline segment != tmk.h's 1/6 matrix (ends %d seg %zu)", e, s);
                        }
                        if (s + 1 < c.nseg || e == 2) /* C2 joints, closed ones included */
                            for (int o = 0; o < 3; o++)
                                TH_CHECK(CLOSE(cr_eval(&c, s, d, o, 1.0L), cr_eval(&c, (s + 1) % c.nseg, d, o, 0.0L), sc),
                                      "b-spline ends %d N %zu: joint %zu not C2 (order %d)", e, N, s, o);
                    }
                }
                if (e == 1)
                    for (size_t d = 0; d < dim; d++) {
                        const size_t L = c.nseg - 1;
                        TH_CHECK(CLOSE(cr_eval(&c, 0, d, 0, 0.0L), p[d], sc) &&
                                  CLOSE(cr_eval(&c, L, d, 0, 1.0L), p[(N - 1) * dim + d], sc),
                              "clamped b-spline N %zu does not pass through its end points", N);
                        TH_CHECK(CLOSE(cr_eval(&c, 0, d, 1, 0.0L), 3.0L * (p[dim + d] - p[d]), sc) &&
                                  CLOSE(cr_eval(&c, L, d, 1, 1.0L), 3.0L * (p[(N - 1) * dim + d] - p[(N - 2) * dim + d]), sc),
                              "clamped b-spline N %zu: end derivatives are not 3(p1 - p0), 3(p_{N-1} - p_{N-2})", N);
                        if (N == 4) {
                            cr_curve z = model(TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0.0, NULL, 0, dim, p, 4);
                            for (int rr = 0; rr < 4; rr++)
                                TH_CHECK(CLOSE(c.a[0][d][rr], z.a[0][d][rr], sc), "clamped b-spline N = 4 is not the Bezier curve");
                            cr_free(&z);
                        }
                    }
                cr_free(&c);
            }
}

static void bezier_hermite_basis(th_rng *r)
{
    ld p[40 * CR_DIM];
    const tmk_basis bz = tmk_basis_bezier(), cm = tmk_basis_catmull_rom(), bs = tmk_basis_bspline();
    for (int e = 0; e <= 2; e += 2)
        for (size_t dim = 1; dim <= 3; dim++) {
            const size_t N = e == 0 ? 13 : 12;
            walk(r, p, N, dim, 1);
            cr_curve c = model(TMK_CURVE_BEZIER, (tmk_curve_ends)e, 0.0, NULL, 0, dim, p, N);
            cr_curve b = model(TMK_CURVE_BASIS, (tmk_curve_ends)e, 0.0, &bz, 3, dim, p, N);
            const ld sc = scale_of(&c) * 64.0L;
            for (size_t s = 0; s < c.nseg; s++)
                for (size_t d = 0; d < dim; d++) {
                    const ld tau = th_unit(r);
                    ld q[4];
                    for (int j = 0; j < 4; j++) q[j] = c.P[s][j][d];
                    for (int k = 1; k < 4; k++) /* de Casteljau */
                        for (int j = 0; j + k < 4; j++) q[j] = (1.0L - tau) * q[j] + tau * q[j + 1];
                    TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, tau), q[0], sc), "bezier ends %d seg %zu != de Casteljau", e, s);
                    TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, 1.0L), p[((3 * s + 3) % N) * dim + d], sc),
                          "bezier ends %d seg %zu does not end at p_{3s+3 mod N}", e, s);
                    for (int rr = 0; rr < 4; rr++)
                        TH_CHECK(CLOSE(c.a[s][d][rr], b.a[s][d][rr], sc), "basis kind with the Bezier matrix, step 3 != bezier kind");
                }
            cr_free(&c);
            cr_free(&b);
            /* Hermite: p_{2s}, p_{2s+2} at the ends with tangents p_{2s+1}, p_{2s+3} (mod N when closed). */
            c = model(TMK_CURVE_HERMITE, (tmk_curve_ends)e, 0.0, NULL, 0, dim, p, 12);
            for (size_t s = 0; s < c.nseg; s++)
                for (size_t d = 0; d < dim; d++) {
                    const ld v0 = p[2 * s * dim + d], m0 = p[(2 * s + 1) * dim + d], v1 = p[((2 * s + 2) % 12) * dim + d],
                             m1 = p[((2 * s + 3) % 12) * dim + d];
                    TH_CHECK(CLOSE(cr_eval(&c, s, d, 0, 0.0L), v0, sc) && CLOSE(cr_eval(&c, s, d, 0, 1.0L), v1, sc) &&
                              CLOSE(cr_eval(&c, s, d, 1, 0.0L), m0, sc) && CLOSE(cr_eval(&c, s, d, 1, 1.0L), m1, sc),
                          "hermite ends %d seg %zu: end values or tangents wrong", e, s);
                }
            cr_free(&c);
            /* The basis kind with the Catmull-Rom and B-spline matrices, step 1, open: the uniform kinds. */
            if (e == 0) {
                const tmk_basis *mats[2] = {&cm, &bs};
                for (int k = 0; k < 2; k++) {
                    c = model(k ? TMK_CURVE_BSPLINE : TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.0, NULL, 0, dim, p, 9);
                    b = model(TMK_CURVE_BASIS, TMK_ENDS_OPEN, 0.0, mats[k], 1, dim, p, 9);
                    for (size_t s = 0; s < c.nseg; s++)
                        for (size_t d = 0; d < dim; d++)
                            for (int rr = 0; rr < 4; rr++)
                                TH_CHECK(CLOSE(c.a[s][d][rr], b.a[s][d][rr], sc), "basis kind, step 1, matrix %d != built-in kind", k);
                    cr_free(&c);
                    cr_free(&b);
                }
            }
        }
}

int main(int argc, char **argv)
{
    th_start("curve_ref_test");
    const uint64_t seed = th_seed(argc, argv);
    /* Never below 2^-50: the constructions meet matrices given in double (tmk.h's 1/6, 1/2), so
     * a wider long double (AArch64's 113 bits) does not make them agree more closely. */
    model_tol = 0x1p13L * fmaxl(th_ld_epsilon(), 0x1p-63L);
    th_rng r;
    th_rng_seed(&r, seed);
    shapes();
    catmull_rom(&r);
    bsplines(&r);
    bezier_hermite_basis(&r);
    return th_finish();
}
