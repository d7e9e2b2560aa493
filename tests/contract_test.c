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

CT_BODY(float, f32, TC_F32)
CT_BODY(double, f64, TC_F64)

/* The pieces beside tc_point: the long double slack follows the long double really computed here
 * (so it can neither swallow a bound nor miss the exact values' own rounding), and the table's
 * limit on E accepts the library's E but nothing more than 1.5 times it. */
static void slack_and_table_limit(const tmk_basis *m)
{
    const long double eps = th_ld_epsilon(), sl = tc_ld_slack();
    expect(sl >= 64.0L * eps, "the slack covers 64 roundings of this long double", TC_F32, TC_DIRECT);
    expect(sl <= 0x1p-40L, "the slack is far below the f32 bound", TC_F32, TC_DIRECT);
    static const size_t entries[] = {2, 3, 16, 1000, 4096};
    for (size_t q = 0; q < sizeof entries / sizeof entries[0]; q++) {
        tmk_lut *lut = NULL;
        if (!TH_OK(tmk_lut_create(m, entries[q], &lut))) continue;
        const long double E = tmk_lut_weight_error(lut), most = tc_lut_weight_error_max(m, entries[q]);
        expect(E <= most, "the library's E within the limit", TC_F32, TC_TABLE);
        expect(most <= 1.5L * E * (1.0L + 0x1p-40L), "the limit at most 1.5 E (an E past it is rejected)", TC_F32,
               TC_TABLE);
        tmk_lut_destroy(lut);
    }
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
    slack_and_table_limit(&cr);
    slack_and_table_limit(&g);
    const tmk_basis bases[2] = {cr, g};
    for (int b = 0; b < 2; b++) {
        run_f32(&bases[b], &r);
        run_f64(&bases[b], &r);
    }
    for (int p = 0; p < TC_NPATHS; p++)
        for (int q = 0; q < 2; q++)
            if (tc_ld_resolves((tc_prec)q)) expect(checked[p][q] > 0, "every path checked", (tc_prec)q, (tc_path)p);
    if (!th_failures()) printf("contract_test: every path's oracle accepts the library, rejects past the bound\n");
    return th_finish();
}
