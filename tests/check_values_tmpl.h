/* check_values_tmpl.h -- check's cases for one element type: input generators, contract.h's verdict per sample and path, every path judged on the active ISA, ISAs of one fusedness bit for bit, NaN and infinity. */
/* Included by check_prec.c after elem_tmpl.h's parameter TH_F64. For float the generators draw
 * exactly the stream check.c drew before it became a template, so a seed reproduces old runs. */
#include "elem_tmpl.h"

#if TH_F64
#define R_UNIT(r) th_unit64(r)
#define R_MAG(r, lo, hi) th_mag64((r), (lo), (hi))
#define R_SUBNORMAL(r) th_subnormal64(r)
#define R_MAX DBL_MAX
#define R_EMIN (-1022)      /* the smallest normal exponent */
#define R_TINY_T (-1060)    /* t from 2^R_TINY_T on: its powers underflow */
#define R_DENORM_T 1e-310   /* a subnormal t */
#else
#define R_UNIT(r) th_unit(r)
#define R_MAG(r, lo, hi) th_mag((r), (lo), (hi))
#define R_SUBNORMAL(r) th_subnormal(r)
#define R_MAX FLT_MAX
#define R_EMIN (-126)
#define R_TINY_T (-140)
#define R_DENORM_T 1e-40f
#endif

/* One of the 4095 smallest subnormals, sign given (the bits, in either type). */
static R F(tiny_subnormal)(uint32_t small, int neg)
{
#if TH_F64
    const uint64_t bits = (uint64_t)small | (uint64_t)neg << 63;
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
#else
    return th_from_bits(small | (uint32_t)neg << 31);
#endif
}

static const char *const gen_names[NGEN] = {"unit", "mixed", "cancel", "special-t",
                                            "outside-[0,1]", "denormal-knots", "huge", "one-hot"};

struct F(case) {
    size_t n, per_gen;
    R *t, *tc;                /* t, and t clamped to [0,1] */
    R *k[MAXCH][4];           /* knot j of channel c */
    tc_expect *x[MAXCH], *xr; /* contract.h per channel (direct, batched), the reference (channel 0) */
    tc_expect *xl[NENT];      /* the table at the clamped t, channel 0, per entry count */
};
typedef struct F(case) F(case);

static int F(gen_of)(const F(case) *cs, size_t i)
{
    const size_t g = i / cs->per_gen;
    return g < NGEN ? (int)g : NGEN - 1;
}

/* Every failure names the sample: generator, index, t and channel c's knots. */
#define C_DESC_FMT "%s sample %zu: t=%a k=(%a, %a, %a, %a)"
#define C_DESC(cs, c, i)                                                                               \
    gen_names[F(gen_of)((cs), (i))], (size_t)(i), (double)(cs)->t[i], (double)(cs)->k[c][0][i],       \
        (double)(cs)->k[c][1][i], (double)(cs)->k[c][2][i], (double)(cs)->k[c][3][i]

static F(case) *F(case_alloc)(size_t per_gen)
{
    F(case) *cs = th_calloc(1, sizeof *cs);
    cs->per_gen = per_gen;
    cs->n = per_gen * NGEN + CASE_TAIL;
    const size_t n = cs->n;
    cs->t = th_calloc(n, sizeof(R));
    cs->tc = th_calloc(n, sizeof(R));
    for (int c = 0; c < MAXCH; c++) {
        for (int j = 0; j < 4; j++) cs->k[c][j] = th_calloc(n, sizeof(R));
        cs->x[c] = th_calloc(n, sizeof(tc_expect));
    }
    cs->xr = th_calloc(n, sizeof(tc_expect));
    return cs;
}

void F(case_free)(F(case) *cs)
{
    free(cs->t);
    free(cs->tc);
    for (int c = 0; c < MAXCH; c++) {
        for (int j = 0; j < 4; j++) free(cs->k[c][j]);
        free(cs->x[c]);
    }
    free(cs->xr);
    for (int e = 0; e < NENT; e++) free(cs->xl[e]);
    free(cs);
}

/* Halve k until every term |t|^(3-r) |M_rj| |k| is below the contract's limit (its big), to keep
 * inputs near the top of its domain. */
static R F(limit_knot)(const tmk_basis *m, R t, int j, R k)
{
    const long double big = tc_consts_of(R_PREC).big;
    const long double a = fabsl((long double)t), p[4] = {a * a * a, a * a, a, 1.0L};
    long double mx = 0.0L;
    for (int r = 0; r < 4; r++) {
        const long double v = p[r] * fabsl((long double)m->m[r][j]);
        mx = v > mx ? v : mx;
    }
    while (fabsl((long double)k) * mx >= big) k *= (R)0.5;
    return k;
}

/* tmk.h's domain bounds max(1,|t|)^(3-r) |M_rj| max(1,|k_j|), whatever t: halve the knots past 1
 * until contract.h covers the sample (the huge generator aims at the limit at t itself). */
static void F(into_domain)(const tmk_basis *m, R t, R k[4])
{
    for (;;) {
        const long double kk[4] = {k[0], k[1], k[2], k[3]};
        const tc_expect x = tc_point(R_PREC, TC_REFERENCE, m, t, kk, 0);
        int halved = 0;
        for (int j = 0; j < 4 && !x.applies && !x.nan; j++)
            if (fabsl((long double)k[j]) > 1.0L) k[j] *= (R)0.5, halved = 1;
        if (!halved) return;
    }
}

/* Values of t that sit on edges: the ends, an ulp inside and outside them, tiny and subnormal
 * values, table grid points and their neighbours (filled in per sample below). */
static R F(special_t)(th_rng *r, size_t i)
{
    const R fixed[] = {
        0, (R)-0.0, 1, R_NEXT((R)1, (R)0), R_NEXT((R)1, (R)2), (R)0.5, (R)0.25, (R)0.75, (R)1 / (R)3,
        (R)2 / (R)3, R_MIN, R_TRUE_MIN, R_DENORM_T, RC(1e-30), RC(1e-10), RC(1e-7), R_EPSILON / 2, R_EPSILON,
        RC(0.999), RC(1e-3), -R_DENORM_T, -R_MIN, -RC(1e-7), R_NEXT((R)0.5, (R)0), R_NEXT((R)0.5, (R)1), R_MIN,
        1 - (R)ldexp(1.0, -12), (R)0.75};
    const size_t nfixed = sizeof fixed / sizeof fixed[0];
    if (i < nfixed) return fixed[i];
    if (th_below(r, 4) == 0) /* tiny and subnormal t, where weights underflow */
        return th_below(r, 2) ? R_SUBNORMAL(r) : R_MAG(r, R_TINY_T, R_TINY_T + 40);
    static const size_t grids[] = {3, 16, 1000, 4096, (size_t)1 << 20};
    const size_t e = grids[th_below(r, 5)];
    const uint32_t idx = th_below(r, (uint32_t)e);
    const R g = (R)((double)idx / (double)(e - 1));
    switch (th_below(r, 3)) {
    case 0: return g;
    case 1: return g > 0 ? R_NEXT(g, (R)0) : g;
    default: return g < 1 ? R_NEXT(g, (R)1) : g;
    }
}

/* Fills sample i of every channel with generator g (t is shared by the channels). */
static void F(gen_sample)(th_rng *r, const tmk_basis *m, F(case) *cs, size_t i, int g)
{
    const long double big = tc_consts_of(R_PREC).big;
    const size_t local = i - (size_t)g * cs->per_gen;
    R t;
    switch (g) {
    case G_SPECIAL: t = F(special_t)(r, local); break;
    case G_OUTSIDE:
        t = th_below(r, 2) ? (R)-3 + (R)7 * R_UNIT(r) : R_MAG(r, 0, 9); /* |t| < 1024 */
        break;
    case G_DENORM: /* t in [0,1], on edges, or far outside (where coefficients get multiplied by |t|^3) */
        t = local < 8           ? R_MAG(r, 3, 9)
            : th_below(r, 2)    ? R_UNIT(r)
            : th_below(r, 2)    ? F(special_t)(r, th_below(r, 40))
                                : R_MAG(r, 0, 9);
        break;
    case G_HUGE: t = th_below(r, 4) ? R_UNIT(r) : R_MAG(r, -3, 6); break;
    case G_ONEHOT: t = th_below(r, 2) ? R_UNIT(r) : F(special_t)(r, th_below(r, 200)); break;
    default: t = R_UNIT(r); break;
    }
    if (g == G_UNIT && local == 0) t = 0;
    if (g == G_UNIT && local == 1) t = 1;
    cs->t[i] = t;
    cs->tc[i] = t < 0 ? 0 : t > 1 ? 1 : t;

    long double w[4], s[4];
    th_weights_ld(m, t, w, s);
    for (int c = 0; c < MAXCH; c++) {
        R k[4];
        for (int j = 0; j < 4; j++) {
            switch (g) {
            case G_UNIT: k[j] = 2 * R_UNIT(r) - 1; break;
            case G_MIXED: k[j] = R_MAG(r, -40, 40); break;
            case G_SPECIAL: k[j] = R_MAG(r, -30, 30); break;
            case G_OUTSIDE: k[j] = R_MAG(r, -20, 20); break;
            case G_CANCEL: k[j] = R_MAG(r, -10, 10); break;
            case G_DENORM: {
                const uint32_t kind = th_below(r, 8);
                k[j] = kind < 4   ? R_SUBNORMAL(r)
                       : kind < 6 ? R_MAG(r, R_EMIN, R_EMIN + 26)
                       : kind < 7 ? 0
                                  : R_MAG(r, -2, 2);
                break;
            }
            case G_HUGE: {
                const long double a = fabsl((long double)t), p[4] = {a * a * a, a * a, a, 1.0L};
                long double mx = 0.0L;
                for (int rr = 0; rr < 4; rr++) {
                    const long double v = p[rr] * fabsl((long double)m->m[rr][j]);
                    mx = v > mx ? v : mx;
                }
                long double lim = mx > 0.0L ? big / (2.0L * mx) : big;
                if (lim > big) lim = big;
                k[j] = (R)th_sign(r) * (R)(lim * (0.5L + 0.5L * (long double)R_UNIT(r)));
                break;
            }
            default: /* one-hot: 1 (the table's weights themselves) or one big knot alone */
                k[j] = (j == (int)((i + (size_t)c) % 4)) ? (local % 2 ? R_MAG(r, 0, 40) : 1) : 0;
                break;
            }
        }
        if (g == G_DENORM && local < 8) {
            /* One small subnormal knot alone, far outside [0,1]: a kernel that multiplies knots by
             * basis constants before the powers of t turns their rounding (half the smallest
             * subnormal) into an error of that times |t|^3, past the contract. */
            const uint32_t small = 1u + th_below(r, 4095u);
            const int neg = (int)(th_next(r) >> 63);
            for (int j = 0; j < 4; j++) k[j] = 0;
            k[(local + (size_t)c) % 4] = F(tiny_subnormal)(small, neg);
        }
        if (g == G_CANCEL) {
            /* Make the result nearly cancel: solve for the knot with the largest weight, or (a
             * third of the time) make all knots almost equal, which cancels for derivative bases
             * and for every column-sum-zero part. */
            if (th_below(r, 3) == 0) {
                const R base = R_MAG(r, -10, 10);
                for (int j = 0; j < 4; j++) k[j] = base * (1 + (R)(j - 1) * (R)ldexp(1.0, -20));
            } else {
                int jm = 0;
                for (int j = 1; j < 4; j++)
                    if (fabsl(w[j]) > fabsl(w[jm])) jm = j;
                if (w[jm] != 0.0L) {
                    long double rest = 0.0L;
                    for (int j = 0; j < 4; j++)
                        if (j != jm) rest += w[j] * (long double)k[j];
                    k[jm] = (R)(-rest / w[jm]);
                }
            }
        }
        for (int j = 0; j < 4; j++) k[j] = F(limit_knot)(m, t, j, k[j]);
        if (g == G_HUGE) F(into_domain)(m, t, k); /* the only generator that aims past it */
        for (int j = 0; j < 4; j++) cs->k[c][j][i] = k[j];
    }
}

/* Generates every sample and what contract.h requires of it. */
F(case) *F(case_new)(const tmk_basis *m, th_rng *r, size_t per_gen)
{
    F(case) *cs = F(case_alloc)(per_gen);
    for (size_t i = 0; i < cs->n; i++) {
        F(gen_sample)(r, m, cs, i, F(gen_of)(cs, i));
        long double k[MAXCH][4];
        tc_expect x[MAXCH];
        for (int c = 0; c < MAXCH; c++)
            for (int j = 0; j < 4; j++) k[c][j] = cs->k[c][j][i];
        tc_points_ex(R_PREC, TC_DIRECT, m, cs->t[i], MAXCH, (const long double(*)[4])k, NULL, 0, x);
        for (int c = 0; c < MAXCH; c++) cs->x[c][i] = x[c];
        cs->xr[i] = tc_point(R_PREC, TC_REFERENCE, m, cs->t[i], k[0], 0);
    }
    return cs;
}

/* The table's verdicts, once its tables exist (they depend on each table's E). */
static void F(case_tables)(F(case) *cs, const tmk_basis *m, tmk_lut *const luts[NENT])
{
    int e_of[NENT], ne = 0;
    double E[NENT];
    for (int e = 0; e < NENT; e++) {
        free(cs->xl[e]);
        cs->xl[e] = NULL;
        if (!luts[e]) continue;
        cs->xl[e] = th_calloc(cs->n, sizeof(tc_expect));
        E[ne] = tmk_lut_weight_error(luts[e]);
        e_of[ne++] = e;
    }
    /* Every table at once: the same knots (channel 0) and clamped t, each with its own E. */
    for (size_t i = 0; i < cs->n; i++) {
        long double k[NENT][4];
        tc_expect x[NENT];
        for (int q = 0; q < ne; q++)
            for (int j = 0; j < 4; j++) k[q][j] = cs->k[0][j][i];
        tc_points_ex(R_PREC, TC_TABLE, m, cs->tc[i], (size_t)ne, (const long double(*)[4])k, E, 0, x);
        for (int q = 0; q < ne; q++) cs->xl[e_of[q]][i] = x[q];
    }
}

/* ---- evaluation on one ISA -------------------------------------------------------------------- */

typedef struct F(outs) {
    R *ref, *dir[MAXCH], *bat[NCHSETS][MAXCH], *lut[NENT], *lutc[NENT];
} F(outs);

static void F(outs_alloc)(F(outs) *o, size_t n)
{
    o->ref = th_calloc(n, sizeof(R));
    for (int c = 0; c < MAXCH; c++) o->dir[c] = th_calloc(n, sizeof(R));
    for (int s = 0; s < NCHSETS; s++)
        for (int c = 0; c < MAXCH; c++) o->bat[s][c] = th_calloc(n, sizeof(R));
    for (int e = 0; e < NENT; e++) {
        o->lut[e] = th_calloc(n, sizeof(R));
        o->lutc[e] = th_calloc(n, sizeof(R));
    }
}

static void F(outs_free)(F(outs) *o)
{
    free(o->ref);
    for (int c = 0; c < MAXCH; c++) free(o->dir[c]);
    for (int s = 0; s < NCHSETS; s++)
        for (int c = 0; c < MAXCH; c++) free(o->bat[s][c]);
    for (int e = 0; e < NENT; e++) {
        free(o->lut[e]);
        free(o->lutc[e]);
    }
}

static RK F(knots_of)(const F(case) *cs, int c)
{
    RK k;
    for (int j = 0; j < 4; j++) k.k[j] = cs->k[c][j];
    return k;
}

/* Every path on the active ISA. */
static void F(eval_all)(const tmk_basis *m, const F(case) *cs, tmk_lut *const luts[NENT], F(outs) *o)
{
    const size_t n = cs->n;
    TH_OK(API(eval_reference)(m, cs->t, F(knots_of)(cs, 0), o->ref, n));
    for (int c = 0; c < MAXCH; c++) TH_OK(API(eval)(m, cs->t, F(knots_of)(cs, c), o->dir[c], n));
    RK ch[MAXCH];
    for (int c = 0; c < MAXCH; c++) ch[c] = F(knots_of)(cs, c);
    for (int s = 0; s < NCHSETS; s++) TH_OK(API(eval_batched)(m, cs->t, ch, o->bat[s], chsets[s], n));
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        TH_OK(API(eval_lut)(luts[e], cs->t, F(knots_of)(cs, 0), o->lut[e], n));
        TH_OK(API(eval_lut)(luts[e], cs->tc, F(knots_of)(cs, 0), o->lutc[e], n));
    }
}

/* ---- the outputs against the contract and against each other -------------------------------- */

/* a and b (channel c's outputs of cs) equal bit for bit; counted for isa when it is one. */
static void F(same_bits)(const char *what, const F(case) *cs, int c, const R *a, const R *b, size_t n, tmk_isa isa)
{
    size_t i = n;
    if (memcmp(a, b, n * sizeof(R)) != 0)
        for (i = 0; memcmp(a + i, b + i, sizeof(R)) == 0;) i++;
    const size_t at = i < n ? i : 0;
    TH_CHECK(i == n, "%s: " C_DESC_FMT ": %a != %a", what, C_DESC(cs, c, at), (double)a[at], (double)b[at]);
    if ((unsigned)isa < TMK_ISA_COUNT) check_stats_of[TH_F64].bitwise[isa] += n;
}

/* general: the same case evaluated with specialisation off (NULL: not at hand). Batched calls with
 * two or more channels share weights, so with specialisation on they take the general kernel
 * for the coefficient-form kinds (tmk.h, TMK_SPECIALIZE_MIN_N): their bits are the general
 * direct ones (quadratic and linear equal general for finite t), single-channel ones the
 * specialised direct ones. */
static void F(check_outputs)(tmk_isa isa, int spec, const F(case) *cs, tmk_lut *const luts[NENT], const F(outs) *o,
                             const F(outs) *general)
{
    const size_t n = cs->n;
    th_stat *st = check_stats_of[TH_F64].s[isa][spec];
    const char *const dname = spec ? "direct (specialised)" : "direct (general)";
    const char *const bname = spec ? "batched (specialised)" : "batched (general)";
    for (size_t i = 0; i < n; i++)
        TH_VALUE(&st[S_REF], R_PREC, o->ref[i], &cs->xr[i], "reference: " C_DESC_FMT, C_DESC(cs, 0, i));
    for (int c = 0; c < MAXCH; c++)
        for (size_t i = 0; i < n; i++)
            TH_VALUE(&st[S_DIRECT], R_PREC, o->dir[c][i], &cs->x[c][i], "%s: " C_DESC_FMT, dname, C_DESC(cs, c, i));
    for (int s = 0; s < NCHSETS; s++) {
        for (size_t c = 0; c < chsets[s]; c++) {
            char what[128];
            const R *want = spec && chsets[s] > 1 ? (general ? general->dir[c] : NULL) : o->dir[c];
            snprintf(what, sizeof what, "batched %zu channels, channel %zu vs direct%s", chsets[s], c,
                     want && want != o->dir[c] ? " (general)" : "");
            if (want) F(same_bits)(what, cs, (int)c, o->bat[s][c], want, n, TMK_ISA_COUNT);
            for (size_t i = 0; i < n; i++)
                TH_VALUE(&st[S_BATCHED], R_PREC, o->bat[s][c][i], &cs->x[c][i], "%s: " C_DESC_FMT, bname,
                         C_DESC(cs, (int)c, i));
        }
    }
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        th_stat one = {0};
        for (size_t i = 0; i < n; i++)
            TH_VALUE(&one, R_PREC, o->lut[e][i], &cs->xl[e][i], "table %zu entries: " C_DESC_FMT, lut_sizes[e],
                     C_DESC(cs, 0, i));
        th_stat_add(&st[S_TABLE], &one);
        th_stat_add(&check_stats_of[TH_F64].table[isa][e], &one);
        char what[128];
        snprintf(what, sizeof what, "table %zu entries: t vs t clamped to [0,1]", lut_sizes[e]);
        F(same_bits)(what, cs, 0, o->lut[e], o->lutc[e], n, TMK_ISA_COUNT);
    }
}

static void F(compare_outs)(tmk_isa x, tmk_isa y, const F(case) *cs, const F(outs) *a, const F(outs) *b,
                            tmk_lut *const luts[NENT])
{
    char what[128];
    const size_t n = cs->n;
    snprintf(what, sizeof what, "direct %s vs %s", tmk_isa_name(x), tmk_isa_name(y));
    for (int c = 0; c < MAXCH; c++) F(same_bits)(what, cs, c, a->dir[c], b->dir[c], n, x);
    snprintf(what, sizeof what, "batched %s vs %s", tmk_isa_name(x), tmk_isa_name(y));
    for (int s = 0; s < NCHSETS; s++)
        for (size_t c = 0; c < chsets[s]; c++) F(same_bits)(what, cs, (int)c, a->bat[s][c], b->bat[s][c], n, x);
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        snprintf(what, sizeof what, "table %zu entries %s vs %s", lut_sizes[e], tmk_isa_name(x), tmk_isa_name(y));
        F(same_bits)(what, cs, 0, a->lut[e], b->lut[e], n, x);
    }
}

/* ---- NaN and infinity ---------------------------------------------------------------------- */

static void F(test_nonfinite)(const basis_case *bc, th_rng *r, int spec)
{
    th_set_case(R_STR " %s, the NaN/Inf test, specialize %d", bc->name, spec);
    /* Past TMK_SPECIALIZE_MIN_N, so that with specialisation on the basis's own kernels run. */
    enum { N = 200 };
    R t[N], tn[N], tcl[N], k[2][4][N], kn[4][N];
    for (int i = 0; i < N; i++) {
        t[i] = R_UNIT(r);
        for (int c = 0; c < 2; c++)
            for (int j = 0; j < 4; j++) k[c][j][i] = R_MAG(r, -8, 8);
    }
    tmk_lut *lut = NULL;
    TH_OK(tmk_lut_create(&bc->b, 1000, &lut));
    if (!lut) return;
    const double E = tmk_lut_weight_error(lut);
    const tmk_basis *m = &bc->b;
    /* Clean results of every path. */
    R clean[5][N], got[5][N];
    RK ch[2];
    for (int c = 0; c < 2; c++)
        for (int j = 0; j < 4; j++) ch[c].k[j] = k[c][j];
    R *bo[2] = {clean[2], clean[3]};
    TH_OK(API(eval_reference)(m, t, ch[0], clean[0], N));
    TH_OK(API(eval)(m, t, ch[0], clean[1], N));
    TH_OK(API(eval_batched)(m, t, ch, bo, 2, N));
    TH_OK(API(eval_lut)(lut, t, ch[0], clean[4], N));
    static const char *const pname[5] = {"reference", "direct", "batched ch0", "batched ch1", "table"};
    static const tc_path ppath[5] = {TC_REFERENCE, TC_DIRECT, TC_BATCHED, TC_BATCHED, TC_TABLE};

    /* NaN t at a few positions (head, main loop, tail), NaN knot j elsewhere when M's column j is
     * not all zero: contract.h must demand NaN exactly there, the outputs must be NaN, all others
     * unchanged bit for bit. */
    static const int nan_t[] = {0, 17, 48, 66, 131, 190, 199};
    int is_nan_pos[N] = {0}, is_nan_ch0[N] = {0};
    memcpy(tn, t, sizeof t);
    memcpy(kn, k[0], sizeof kn);
    for (size_t q = 0; q < sizeof nan_t / sizeof nan_t[0]; q++) {
        tn[nan_t[q]] = (R)NAN;
        is_nan_pos[nan_t[q]] = 1;
    }
    for (int j = 0; j < 4; j++) {
        int nonzero = 0;
        for (int rr = 0; rr < 4; rr++) nonzero |= m->m[rr][j] != 0.0;
        if (!nonzero) continue;
        const int pos[4] = {2 + j, 24 + j, 60 + j, 194 + j};
        for (int q = 0; q < 4; q++) {
            kn[j][pos[q]] = (q == 1) ? (R)-NAN : (R)NAN;
            is_nan_ch0[pos[q]] = 1;
        }
    }
    RK chn[2] = {{{kn[0], kn[1], kn[2], kn[3]}}, ch[1]};
    R *go[2] = {got[2], got[3]};
    TH_OK(API(eval_reference)(m, tn, chn[0], got[0], N));
    TH_OK(API(eval)(m, tn, chn[0], got[1], N));
    TH_OK(API(eval_batched)(m, tn, chn, go, 2, N));
    TH_OK(API(eval_lut)(lut, tn, chn[0], got[4], N));
    for (int p = 0; p < 5; p++)
        for (int i = 0; i < N; i++) {
            const RK *kc = &chn[p == 3];
            const long double kk[4] = {kc->k[0][i], kc->k[1][i], kc->k[2][i], kc->k[3][i]};
            const long double ti = ppath[p] == TC_TABLE ? tc_table_t(tn[i]) : (long double)tn[i];
            const tc_expect x = tc_point(R_PREC, ppath[p], m, ti, kk, E);
            const int planted = is_nan_pos[i] || (p != 3 && is_nan_ch0[i]);
            TH_CHECK(x.nan == planted, "contract.h: NaN inputs, %s, out[%d]: NaN %s, planted %d", pname[p], i,
                     x.nan ? "demanded" : "not demanded", planted);
            if (x.nan)
                TH_VALUE(NULL, R_PREC, got[p][i], &x, "NaN inputs, %s, specialize=%d: out[%d]", pname[p], spec, i);
            else
                TH_SAME(&got[p][i], &clean[p][i], 1, "NaN inputs, %s, specialize=%d: out[%d] vs the clean result",
                        pname[p], spec, i);
        }

    /* Infinite and huge t: any value on the direct paths, but no crash and no effect on other
     * samples; the table clamps them to t = 1 or t = 0, bit for bit. */
    const R big_t[] = {(R)INFINITY, (R)-INFINITY, R_MAX, -R_MAX, RC(1e30), -RC(1e30), RC(3e38), RC(1e10), -RC(5e9)};
    static const int big_pos[] = {1, 9, 30, 31, 47, 150, 164, 198, 199};
    int is_big[N] = {0};
    memcpy(tn, t, sizeof t);
    memcpy(tcl, t, sizeof t);
    for (int q = 0; q < 9; q++) {
        tn[big_pos[q]] = big_t[q];
        tcl[big_pos[q]] = big_t[q] > 0 ? 1 : 0;
        is_big[big_pos[q]] = 1;
    }
    R *go2[2] = {got[2], got[3]};
    TH_OK(API(eval_reference)(m, tn, ch[0], got[0], N));
    TH_OK(API(eval)(m, tn, ch[0], got[1], N));
    TH_OK(API(eval_batched)(m, tn, ch, go2, 2, N));
    TH_OK(API(eval_lut)(lut, tn, ch[0], got[4], N));
    R lclamp[N];
    TH_OK(API(eval_lut)(lut, tcl, ch[0], lclamp, N));
    for (int p = 0; p < 5; p++)
        for (int i = 0; i < N; i++) {
            if (p == 4)
                TH_SAME(&got[4][i], &lclamp[i], 1, "table at t=%a vs the clamped t", (double)tn[i]);
            else if (!is_big[i])
                TH_SAME(&got[p][i], &clean[p][i], 1, "huge t, %s: out[%d] changed", pname[p], i);
        }
    for (int i = 0; i < N; i++)
        if (!is_big[i]) TH_SAME(&lclamp[i], &clean[4][i], 1, "table: the clamped run changed out[%d]", i);

    /* Infinite and huge knots: any value there, no crash, no effect elsewhere. */
    const R big_k[] = {(R)INFINITY, (R)-INFINITY, R_MAX, -R_MAX};
    memcpy(kn, k[0], sizeof kn);
    int is_bigk[N] = {0};
    for (int j = 0; j < 4; j++)
        for (int q = 0; q < 4; q++) {
            const int pos = 3 + 48 * q + j;
            kn[j][pos] = big_k[(q + j) % 4];
            is_bigk[pos] = 1;
        }
    TH_OK(API(eval_reference)(m, t, chn[0], got[0], N));
    TH_OK(API(eval)(m, t, chn[0], got[1], N));
    TH_OK(API(eval_batched)(m, t, chn, go2, 2, N));
    TH_OK(API(eval_lut)(lut, t, chn[0], got[4], N));
    for (int p = 0; p < 5; p++)
        for (int i = 0; i < N; i++)
            if (p == 3 || !is_bigk[i])
                TH_SAME(&got[p][i], &clean[p][i], 1, "infinite knots, %s: out[%d] changed", pname[p], i);
    tmk_lut_destroy(lut);
}

#undef R_UNIT
#undef R_MAG
#undef R_SUBNORMAL
#undef R_MAX
#undef R_EMIN
#undef R_TINY_T
#undef R_DENORM_T
#include "elem_end.h"
