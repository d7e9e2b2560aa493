/* contract_test.c -- the oracle of contract.h can fail: on every path and precision, a result just past its bound is rejected, one just inside accepted. */
/* An oracle that accepts everything would let every other test pass. For each path this program
 * runs the library on inputs inside the contract's domain, requires the oracle to accept what it
 * returned, then moves the exact value by just less and just more than the bound (both signs)
 * and requires accept and reject. It also checks the NaN rule and that inputs outside the domain
 * are not held to the bound, and fails if any path was never exercised. */
#include "harness.h"

static int checked[TC_NPATHS][2];

#define expect(cond, what, p, path) TH_CHECK(cond, "%s (%s, path %d)", what, (p) == TC_F32 ? "f32" : "f64", (int)(path))

/* got: the library's result for x. The oracle must accept it, accept exact +- (1 - 2^-8) bound,
 * and reject exact +- (bound + slack) (1 + 2^-8). */
static void probe(tc_prec p, tc_path path, long double got, const tc_expect *x)
{
    if (!tc_ld_resolves(p)) return;
    expect(x->applies && !x->nan, "case inside the domain", p, path);
    expect(x->bound > 0.0L, "a positive bound", p, path);
    expect(tc_ok(got, x), "the library's result accepted", p, path);
    const long double in = x->bound * (1.0L - 0x1p-8L), out = (x->bound + x->slack) * (1.0L + 0x1p-8L);
    expect(tc_ok(x->exact + in, x) && tc_ok(x->exact - in, x), "just inside accepted", p, path);
    expect(!tc_ok(x->exact + out, x) && !tc_ok(x->exact - out, x), "just past rejected", p, path);
    expect(!tc_ok(NAN, x), "NaN rejected where a value is due", p, path);
    checked[path][p]++;
}

static int same_ld(long double a, long double b) { return a == b || (a != a && b != b); }

/* tc_points_ex for several knot sets gives each set exactly its tc_point_ex verdict: the work it
 * shares per t is right, and nothing of one set (a NaN, a knot past the domain) leaks into the
 * next. */
static void points_as_point(tc_prec p, tc_path path, const tmk_basis *m, long double t, const long double k[4],
                            double E)
{
    long double ks[3][4];
    const double Es[3] = {E, 2 * E, 0.5 * E};
    for (int j = 0; j < 4; j++) {
        ks[0][j] = k[j];
        ks[1][j] = j == 1 ? NAN : k[j] * 0x1p120L;
        ks[2][j] = -k[j];
    }
    tc_expect many[3];
    tc_points_ex(p, path, m, t, 3, (const long double(*)[4])ks, Es, 0, many);
    for (int q = 0; q < 3; q++) {
        const tc_expect one = tc_point_ex(p, path, m, t, ks[q], Es[q], 0);
        expect(same_ld(one.exact, many[q].exact) && same_ld(one.bound, many[q].bound) &&
                   same_ld(one.slack, many[q].slack) && one.applies == many[q].applies && one.nan == many[q].nan,
               "tc_points_ex gives each knot set its tc_point_ex verdict", p, path);
    }
}

static void rules(const tmk_basis *m)
{
    const long double k[4] = {1, 2, 3, 4};
    tc_expect x = tc_point(TC_F32, TC_DIRECT, m, NAN, k, 0);
    expect(x.nan && tc_ok(NAN, &x) && !tc_ok(1.0L, &x), "NaN t demands NaN", TC_F32, TC_DIRECT);
    const long double kn[4] = {NAN, 1, 1, 1};
    x = tc_point(TC_F32, TC_DIRECT, m, 0.5L, kn, 0);
    expect(x.nan, "NaN knot in a nonzero column demands NaN", TC_F32, TC_DIRECT);
    const long double kh[4] = {1e38L, 1, 1, 1};
    x = tc_point(TC_F32, TC_DIRECT, m, 0.5L, kh, 0);
    expect(!x.applies && tc_ok(12345.0L, &x), "a knot past FLT_MAX/64 is outside the domain", TC_F32, TC_DIRECT);
    x = tc_point(TC_F32, TC_REFERENCE, m, 1e13L, k, 0);
    expect(!x.applies, "the reference's |t|^3 past FLT_MAX/64 is outside the domain", TC_F32, TC_REFERENCE);
    x = tc_point(TC_F32, TC_TABLE, m, 1.5L, k, 1e-3);
    expect(!x.applies, "the table's t outside [0,1] is outside the domain", TC_F32, TC_TABLE);
    long double t;
    expect(tc_spline_segment(5, 5.0L, &t) == 4 && t == 1.0L, "u = nseg is the last segment at t = 1", TC_F32,
           TC_SPLINE_EVAL);
    expect(tc_spline_segment(5, -3.0L, &t) == 0 && t == 0.0L, "u < 0 clamps to 0", TC_F32, TC_SPLINE_EVAL);
    expect(tc_spline_segment(5, NAN, &t) == 0 && t != t, "NaN u: segment 0, t NaN", TC_F32, TC_SPLINE_EVAL);
    expect(tc_spline_segment(5, -0.0L, &t) == 0 && t == 0.0L && signbit(t), "u = -0 gives t = -0 - 0 = -0", TC_F32,
           TC_SPLINE_EVAL);
}

/* Each TC_COND_ bit drops exactly its own condition (the fuzzer's TMK_FUZZ_LITERAL letters w c r m
 * rely on it): every case below lies outside the domain for one reason only, so it is admitted
 * with that bit dropped and with no other. */
static void drops(void)
{
    const tmk_basis cr = tmk_basis_catmull_rom(), bz = tmk_basis_bezier();
    const tmk_basis dcr = tmk_basis_derivative(&cr);
    tmk_basis huge = tmk_basis_bspline();
    huge.m[0][1] = 0.9 * DBL_MAX; /* Horner's M_0j t + M_1j overflows at t ~ 0.12 */
    const long double kw[4] = {0x1p-50L, 0x1p-50L, 0x1p-50L, 0x1p-50L};
    const long double kc[4] = {1, 0x1p121L, 1, 1}; /* |M_11| |k_1| = 6 2^121, at t = 0 every term small */
    const long double km[4] = {0x1p-10L, 0x1p-10L, 0x1p-10L, 0x1p-10L};
    const long double kr[4] = {1, 2, 3, 4};
    const struct {
        unsigned bit;
        tc_prec p;
        tc_path path;
        const tmk_basis *m;
        long double t;
        const long double *k;
    } cases[] = {
        {TC_COND_W, TC_F32, TC_DIRECT, &cr, 0x1p43L, kw}, /* weights near 2^81 on knots near 2^-50 */
        {TC_COND_C, TC_F32, TC_DIRECT, &bz, 0.0L, kc},
        {TC_COND_R, TC_F32, TC_REFERENCE, &dcr, 1e13L, kr}, /* |t|^3 = 1e39, but row 0 is zero */
        {TC_COND_M, TC_F64, TC_DIRECT, &huge, 0.125L, km},
    };
    for (size_t q = 0; q < sizeof cases / sizeof cases[0]; q++)
        for (unsigned bit = 1; bit <= TC_COND_M; bit <<= 1) {
            const tc_expect x = tc_point_ex(cases[q].p, cases[q].path, cases[q].m, cases[q].t, cases[q].k, 0, bit);
            char what[96];
            snprintf(what, sizeof what, "gap %u %s with drop bit %u", cases[q].bit,
                     bit == cases[q].bit ? "admitted" : "still refused", bit);
            expect(x.applies == (bit == cases[q].bit) && !x.nan, what, cases[q].p, cases[q].path);
        }
    /* The table's W: a small knot times a large column sum (t in [0,1]). */
    tmk_basis big = tmk_basis_bspline();
    for (int r = 0; r < 4; r++) big.m[r][0] = 0x1p123;
    const long double kt[4] = {0x1p-10L, 1, 1, 1};
    expect(!tc_point(TC_F32, TC_TABLE, &big, 0.5L, kt, 0).applies &&
               tc_point_ex(TC_F32, TC_TABLE, &big, 0.5L, kt, 0, TC_COND_W).applies,
           "the table's W dropped by its bit", TC_F32, TC_TABLE);
}

/* The table's weight error: t^2 (M_10 = 1) interpolated between rows h apart is off by h^2/4 at a
 * midpoint, exactly, and tmk.h allows E up to 1.5 h^2/8 |w''| = 1.5 h^2/4; a linear weight is
 * interpolated exactly; a real table's E reaches the error at midpoints and stays within the cap. */
static void table_error(void)
{
    tmk_basis sq = {{{0}}};
    sq.m[1][0] = 1.0, sq.m[2][1] = 1.0, sq.m[3][2] = 1.0;
    const size_t ent = 33;
    const long double h = 1.0L / 32.0L;
    long double sl, e = tc_lut_interp_error(&sq, ent, 0, 5.5L * h, &sl);
    /* The slack is tiny beside the error where long double has its 64 bits (valgrind's 53 get more). */
    expect(fabsl(e - h * h / 4.0L) <= sl && (sl < h * h * 0x1p-40L || !tc_ld_resolves(TC_F64)),
           "t^2's midpoint error is h^2/4", TC_F64, TC_TABLE);
    e = tc_lut_interp_error(&sq, ent, 1, 0.3L, &sl);
    expect(e <= sl, "a linear weight interpolates exactly", TC_F64, TC_TABLE);
    expect(tc_lut_weight_error_max(&sq, ent) == 1.5L * h * h / 4.0L, "the cap is 1.5 h^2/8 max|w''|", TC_F64, TC_TABLE);
    tmk_basis inf = sq;
    inf.m[0][3] = DBL_MAX;
    expect(tc_lut_weight_error_max(&inf, 2) == INFINITY, "a cap past DBL_MAX is infinite", TC_F64, TC_TABLE);
    const tmk_basis cr = tmk_basis_catmull_rom();
    tmk_lut *lut = NULL;
    if (tmk_lut_create(&cr, ent, &lut) != TMK_OK) {
        expect(0, "tmk_lut_create", TC_F64, TC_TABLE);
        return;
    }
    const long double E = tmk_lut_weight_error(lut), cap = tc_lut_weight_error_max(&cr, ent);
    long double worst = 0.0L;
    for (size_t i = 0; i + 1 < ent; i++)
        for (int j = 0; j < 4; j++) {
            e = tc_lut_interp_error(&cr, ent, j, ((long double)i + 0.5L) * h, &sl);
            expect(e <= E + sl, "Catmull-Rom's E bounds its midpoint errors", TC_F64, TC_TABLE);
            worst = fmaxl(worst, e);
        }
    expect(E <= cap && worst > E / 1.5L, "Catmull-Rom's E within the cap, and near the error it bounds", TC_F64, TC_TABLE);
    tmk_lut_destroy(lut);
}

#define CT_BODY(S, SFX, PREC)                                                                           \
    static void run_##SFX(const tmk_basis *m, th_rng *r)                                                \
    {                                                                                                   \
        enum { N = 200, NP = 40 };                                                                      \
        static S t[N], k[4][N], out[N], ref[N], bat[2][N], lut_out[N], pts[NP], u[N], sp[N];           \
        static S smp[(NP - 3) * 5 + 1];                                                                 \
        for (int i = 0; i < N; i++) {                                                                   \
            t[i] = (S)(th_unit(r) * 1.5 - 0.25);                                                        \
            u[i] = (S)(th_unit(r) * (NP - 2) - 0.5);                                                    \
            for (int j = 0; j < 4; j++) k[j][i] = (S)(th_unit(r) * 8 - 4);                              \
        }                                                                                               \
        for (int i = 0; i < NP; i++) pts[i] = (S)(th_unit(r) * 8 - 4);                                  \
        tmk_knots_##SFX kn = {{k[0], k[1], k[2], k[3]}};                                                \
        tmk_knots_##SFX ch[2] = {kn, kn};                                                               \
        S *outs[2] = {bat[0], bat[1]};                                                                  \
        tmk_lut *lut = NULL;                                                                            \
        int ok = tmk_eval_##SFX(m, t, kn, out, N) == TMK_OK &&                                          \
                 tmk_eval_reference_##SFX(m, t, kn, ref, N) == TMK_OK &&                                \
                 tmk_eval_batched_##SFX(m, t, ch, outs, 2, N) == TMK_OK &&                              \
                 tmk_lut_create(m, 64, &lut) == TMK_OK &&                                               \
                 tmk_eval_lut_##SFX(lut, t, kn, lut_out, N) == TMK_OK &&                                \
                 tmk_spline_eval_##SFX(m, 1, pts, NP, u, sp, N) == TMK_OK &&                            \
                 tmk_spline_sample_##SFX(m, 1, pts, NP, 5, smp, (NP - 3) * 5 + 1) == TMK_OK;            \
        expect(ok, "every call succeeds", PREC, TC_DIRECT);                                             \
        if (!ok) return;                                                                                \
        const double E = tmk_lut_weight_error(lut);                                                     \
        for (int i = 0; i < N; i++) {                                                                   \
            const long double kk[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};                             \
            tc_expect x = tc_point(PREC, TC_DIRECT, m, t[i], kk, 0);                                    \
            probe(PREC, TC_DIRECT, out[i], &x);                                                         \
            points_as_point(PREC, (tc_path)(i % TC_NPATHS), m, i % 7 ? t[i] : tc_table_t(t[i]), kk, E);  \
            x = tc_point(PREC, TC_BATCHED, m, t[i], kk, 0);                                             \
            probe(PREC, TC_BATCHED, bat[1][i], &x);                                                     \
            x = tc_point(PREC, TC_REFERENCE, m, t[i], kk, 0);                                           \
            probe(PREC, TC_REFERENCE, ref[i], &x);                                                      \
            x = tc_point(PREC, TC_TABLE, m, tc_table_t(t[i]), kk, E);                                   \
            probe(PREC, TC_TABLE, lut_out[i], &x);                                                      \
            long double ts;                                                                             \
            const size_t s = tc_spline_segment(NP - 3, u[i], &ts);                                      \
            const long double ks[4] = {pts[s], pts[s + 1], pts[s + 2], pts[s + 3]};                     \
            x = tc_point(PREC, TC_SPLINE_EVAL, m, ts, ks, 0);                                           \
            probe(PREC, TC_SPLINE_EVAL, sp[i], &x);                                                     \
        }                                                                                               \
        for (size_t o = 0; o < (NP - 3) * 5 + 1; o++) {                                                 \
            const size_t s = o / 5 < NP - 3 ? o / 5 : NP - 4, j = o - s * 5;                            \
            const long double ks[4] = {pts[s], pts[s + 1], pts[s + 2], pts[s + 3]};                     \
            tc_expect x = tc_point(PREC, TC_SPLINE_SAMPLE, m, tc_sample_t(j, 5), ks, 0);                \
            probe(PREC, TC_SPLINE_SAMPLE, smp[o], &x);                                                  \
        }                                                                                               \
        tmk_lut_destroy(lut);                                                                           \
    }

/* Curves: a Bezier curve (tc_curve, from its exact coefficients) and the same points as a basis
 * curve (tc_curve_basis), every order at a few tau. */
#define CT_CURVE(S, SFX, PREC)                                                                          \
    static void curve_##SFX(th_rng *r)                                                                  \
    {                                                                                                   \
        S p[4];                                                                                         \
        for (int j = 0; j < 4; j++) p[j] = (S)(th_unit(r) * 8 - 4);                                     \
        const long double B[4] = {p[0], p[1], p[2], p[3]};                                              \
        const long double a[4] = {B[0], 3 * (B[1] - B[0]), 3 * (B[0] - 2 * B[1] + B[2]),                \
                                  B[3] - B[0] + 3 * (B[1] - B[2])};                                    \
        const tmk_basis bz = tmk_basis_bezier();                                                       \
        for (int kind = 0; kind < 2; kind++) {                                                          \
            tmk_curve_spec sp = {kind ? TMK_CURVE_BASIS : TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0.0, &bz, 1, 1, 0}; \
            tmk_curve *c = NULL;                                                                        \
            expect(tmk_curve_create_##SFX(&sp, p, 4, 1, &c) == TMK_OK, "curve created", PREC, TC_CURVE); \
            if (!c) continue;                                                                           \
            S u[5] = {0, (S)0.25, (S)0.5, (S)0.875, 1}, o0[5], o1[5], o2[5];                             \
            S *outs[3] = {o0, o1, o2};                                                                  \
            expect(tmk_curve_eval_##SFX(c, u, 5, 2, outs, 1) == TMK_OK, "curve evaluated", PREC, TC_CURVE); \
            for (int i = 0; i < 5; i++)                                                                 \
                for (int o = 0; o < 3; o++) {                                                           \
                    const tc_expect x = kind ? tc_curve_basis(PREC, o, &bz, B, u[i]) : tc_curve(PREC, o, a, u[i]); \
                    if (x.bound > 0) probe(PREC, kind ? TC_CURVE_BASIS : TC_CURVE, outs[o][i], &x);     \
                }                                                                                       \
            tmk_curve_destroy(c);                                                                       \
        }                                                                                               \
    }
CT_CURVE(float, f32, TC_F32)
CT_CURVE(double, f64, TC_F64)

static int same_x(const tc_expect *a, const tc_expect *b)
{
    return same_ld(a->exact, b->exact) && signbit(a->exact) == signbit(b->exact) && same_ld(a->bound, b->bound) &&
           same_ld(a->slack, b->slack) && a->applies == b->applies && a->nan == b->nan;
}

/* The curve bounds in parts as a caller that checks many parameters uses them (each segment's
 * part made once and kept across every tau, a tau's powers across orders and coordinates, the
 * basis weights across coordinates) give exactly tc_curve's and tc_curve_basis's expectation,
 * called afresh, on varied coefficients (zeros, -0, huge, tiny, Inf, NaN) and tau (inside,
 * ends, -0, outside, NaN, Inf): the split cannot drift from the bound. */
static void curve_parts(uint64_t seed)
{
    enum { NC = 6, NT = 40 };
    th_rng r;
    th_rng_seed(&r, seed ^ 0x9a7c5ULL);
    long double a[NC][4];
    static const long double odd[] = {0.0L, -0.0L, 0x1p-900L, -0x1p900L, INFINITY, NAN};
    for (int d = 0; d < NC; d++)
        for (int k = 0; k < 4; k++)
            a[d][k] = th_below(&r, 6) == 0 ? odd[th_below(&r, 6)]
                                           : ldexpl((long double)th_unit64(&r) - 0.5L, (int)th_below(&r, 120) - 60);
    for (int k = 0; k < 4; k++) a[0][k] = ldexpl((long double)th_unit64(&r) - 0.5L, 3); /* one all finite */
    long double taus[NT];
    static const long double tspec[] = {0.0L, -0.0L, 1.0L, 0x1p-149L, -0x1p-60L, 1.5L, NAN, INFINITY, -INFINITY};
    for (int i = 0; i < NT; i++) taus[i] = i < 9 ? tspec[i] : (long double)th_unit64(&r) * (i % 7 ? 1.0L : 3.0L);
    tmk_basis rb;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rb.m[i][j] = th_below(&r, 4) ? ldexp(th_unit64(&r) - 0.5, 3) : 0.0;
    const tmk_basis bases[2] = {tmk_basis_bezier(), rb};
    for (int p = 0; p < 2; p++) {
        const tc_prec prec = (tc_prec)p;
        tc_curve_seg seg[3][NC], bseg[2][3][NC];
        tc_curve_dbasis db[2][3];
        for (int o = 0; o < 3; o++)
            for (int b = 0; b < 2; b++) db[b][o] = tc_curve_basis_deriv(prec, o, &bases[b]);
        for (int o = 0; o < 3; o++)
            for (int d = 0; d < NC; d++) {
                seg[o][d] = tc_curve_prep(prec, o, a[d]);
                for (int b = 0; b < 2; b++) bseg[b][o][d] = tc_curve_basis_prep(&db[b][o], a[d]);
            }
        int bad = 0;
        for (int i = 0; i < NT; i++) {
            const tc_curve_tau t = tc_curve_tau_of(taus[i]);
            for (int o = 0; o < 3; o++) {
                long double w[2][4];
                for (int b = 0; b < 2; b++) tc_curve_basis_weights(&db[b][o], &t, w[b]);
                for (int d = 0; d < NC; d++) {
                    const tc_expect x = tc_curve_at(&seg[o][d], t.pw, &t), y = tc_curve(prec, o, a[d], taus[i]);
                    bad += !same_x(&x, &y);
                    for (int b = 0; b < 2; b++) {
                        const tc_expect xb = tc_curve_at(&bseg[b][o][d], w[b], &t);
                        const tc_expect yb = tc_curve_basis(prec, o, &bases[b], a[d], taus[i]);
                        bad += !same_x(&xb, &yb);
                    }
                }
            }
        }
        expect(bad == 0, "the curve bounds in parts give tc_curve's and tc_curve_basis's expectation", prec, TC_CURVE);
    }
}


/* Arc length: the curve (3t, 3t^2) as a Bezier segment on (0,0) (1,0) (2,1) (3,3), whose arc
 * length 3 (t sqrt(1 + 4t^2) / 2 + asinh(2t) / 4) and speed 3 sqrt(1 + 4t^2) are known in closed
 * form; every arc-length path's result must be accepted and its bound bite. */
static long double ct_L(long double t) { return 3.0L * (t * sqrtl(1 + 4 * t * t) / 2 + asinhl(2 * t) / 4); }
static long double ct_v(long double t) { return 3.0L * sqrtl(1 + 4 * t * t); }
static long double ct_root(long double target)
{
    long double a = 0, b = 1;
    for (int i = 0; i < 90; i++) {
        const long double m = (a + b) / 2;
        if (ct_L(m) < target) a = m;
        else b = m;
    }
    return (a + b) / 2;
}
#define CT_ARCLEN(S, SFX, PREC)                                                                         \
    static void arclen_##SFX(void)                                                                      \
    {                                                                                                   \
        const S p[8] = {0, 0, 1, 0, 2, 1, 3, 3};                                                        \
        const tmk_curve_spec sp = {TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0.0, NULL, 1, 2, TMK_CURVE_ARC_LENGTH}; \
        tmk_curve *c = NULL;                                                                            \
        expect(tmk_curve_create_##SFX(&sp, p, 4, 2, &c) == TMK_OK, "arc-length curve created", PREC, TC_ARCLEN_AT); \
        if (!c) return;                                                                                 \
        const long double L = ct_L(1), mag = 12;                                                        \
        tc_expect x = tc_arclen_length(L, mag);                                                        \
        if (PREC == TC_F64) probe(PREC, TC_ARCLEN_LENGTH, tmk_curve_length(c), &x);                     \
        S u[5] = {(S)0.1, (S)0.3, (S)0.5, (S)0.7, (S)0.95}, s[5], w[5], o[10];                          \
        S *outs[1] = {o};                                                                               \
        expect(tmk_curve_length_at_##SFX(c, u, s, 5) == TMK_OK, "length_at", PREC, TC_ARCLEN_AT);      \
        for (int i = 0; i < 5; i++) {                                                                   \
            x = tc_arclen_at(PREC, ct_L(u[i]), L, mag, s[i], 0);                                        \
            probe(PREC, TC_ARCLEN_AT, s[i], &x);                                                        \
            s[i] = (S)(L * (i + 0.5L) / 5);                                                             \
        }                                                                                               \
        expect(tmk_curve_u_at_length_##SFX(c, s, w, 5) == TMK_OK, "u_at_length", PREC, TC_ARCLEN_U);   \
        for (int i = 0; i < 5; i++) {                                                                   \
            x = tc_arclen_u(PREC, s[i], L, mag, w[i], ct_v(w[i]), 0);                                   \
            probe(PREC, TC_ARCLEN_U, ct_L(w[i]), &x);                                                   \
        }                                                                                               \
        x = tc_arclen_at(PREC, 0, L, mag, NAN, 1);                                                      \
        expect(tc_ok(NAN, &x) && !tc_ok(0.0L, &x), "NaN u demands NaN", PREC, TC_ARCLEN_AT);            \
        expect(tmk_curve_sample_by_length_##SFX(c, 5, 0, outs, 2) == TMK_OK, "sample", PREC, TC_ARCLEN_SAMPLE); \
        for (int i = 1; i < 4; i++) {                                                                   \
            const long double us = ct_root(L * i / 4), dx = o[2 * i] - 3 * us, dy = o[2 * i + 1] - 3 * us * us; \
            x = tc_arclen_sample(PREC, L, mag, us, ct_v(us), tc_curve(PREC, 0, (const long double[4]){0, 3, 3, 0}, us).bound * 2, 0); \
            probe(PREC, TC_ARCLEN_SAMPLE, sqrtl(dx * dx + dy * dy), &x);                                \
        }                                                                                               \
        tmk_curve_destroy(c);                                                                           \
    }
CT_ARCLEN(float, f32, TC_F32)
CT_ARCLEN(double, f64, TC_F64)

CT_BODY(float, f32, TC_F32)
CT_BODY(double, f64, TC_F64)

/* The long double slack follows the long double really computed here (valgrind's has 53 bits):
 * it can neither miss the exact values' own rounding nor swallow an f32 bound. */
static void slack(void)
{
    const long double eps = th_ld_epsilon(), sl = tc_ld_slack();
    expect(sl >= 64.0L * eps, "the slack covers 64 roundings of this long double", TC_F32, TC_DIRECT);
    expect(sl <= 0x1p-40L, "the slack is far below the f32 bound", TC_F32, TC_DIRECT);
}

int main(int argc, char **argv)
{
    th_start("contract_test");
    const uint64_t seed = th_seed(argc, argv);
    th_rng r;
    th_rng_seed(&r, seed);
    const tmk_basis cr = tmk_basis_catmull_rom();
    tmk_basis g;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) g.m[i][j] = th_unit(&r) * 4 - 2;
    rules(&cr);
    drops();
    table_error();
    slack();
    const tmk_basis bases[2] = {cr, g};
    for (int b = 0; b < 2; b++) {
        run_f32(&bases[b], &r);
        run_f64(&bases[b], &r);
    }
    for (int k = 0; k < 8; k++) {
        curve_f32(&r);
        curve_f64(&r);
    }
    arclen_f32();
    arclen_f64();
    curve_parts(seed);
    for (int p = 0; p < TC_NPATHS; p++)
        for (int q = 0; q < 2; q++)
            if (tc_ld_resolves((tc_prec)q) && !(p == TC_ARCLEN_LENGTH && q == TC_F32))
                expect(checked[p][q] > 0, "every path checked", (tc_prec)q, (tc_path)p);
    if (!th_failures()) printf("contract_test: every path's oracle accepts the library, rejects past the bound\n");
    return th_finish();
}
