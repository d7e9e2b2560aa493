/* check.c -- checkasm-style test: every strategy on every available ISA against exact long double values. */
/*
 * Usage: check [--isa NAME] [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE, TMK_TEST_GUARD)
 * Without --isa every available ISA runs. Exit 0 pass, 1 fail, 77 when the named ISA cannot run
 * here (never for scalar, and never when this CPU has the ISA but tmk says it is unavailable).
 *
 * Each case is one basis with thousands of samples from several input generators, evaluated by the
 * reference, direct, batched (1,2,3,4,5,8 channels) and table (several entry counts) paths. Every
 * value is checked against the exact value for the float inputs and double basis, computed in long
 * double, with tmk.h's accuracy contract as the tolerance (plus the long double's own rounding,
 * 2^-57 relative on x86, far below the contract's 2^-20). Everything runs twice, with
 * tmk_specialize(0) (general kernels) and tmk_specialize(1) (the basis's own kind). As tmk.h
 * documents, batched must equal direct bit for bit when both take the same kind (every case is past
 * TMK_SPECIALIZE_MIN_N; the lengths test picks the expected kind per call size), the quadratic and
 * linear kinds must equal the general kernel, and ISAs of one fusedness must agree bit for bit.
 * Sub-arrays at every length 0..67 and 128..195, offset and guard-page placement must reproduce
 * the full-array results, writing nothing outside the output (canaries) and reading nothing
 * outside the inputs (guard pages; TMK_TEST_GUARD=0 turns them off for emulators).
 *
 * The contract's absolute (underflow) term is tmk.h's 2^-140 (1 + |t|)^3 (1 + sum_j |k_j| (1 +
 * sum_r |M_rj|)): a subnormal intermediate carries an absolute rounding error up to 2^-150 that
 * the knots then multiply (cardinal(0.3), t = 0x1p-149, k = (0x1.234567p30, 0, 0, 0) misses a
 * plain 2^-140 4e5-fold on every ISA and in the reference), and that the coefficient-form kernels
 * multiply by powers of t outside [0,1]. The table holds its bound where every
 * |k_j| sum_r |M_rj| < FLT_MAX/64, as tmk.h says.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <signal.h>
#include <stdarg.h>
#include <sys/mman.h>
#include "testutil.h"

#ifndef TMK_TEST_BUILT
#if defined(__x86_64__) || defined(__i386__)
#define TMK_TEST_BUILT "scalar,sse2,avx2,avx512"
#elif defined(__aarch64__)
#define TMK_TEST_BUILT "scalar,neon"
#else
#define TMK_TEST_BUILT "scalar"
#endif
#endif

#define MAXCH 8
#define NCHSETS 6
static const size_t chsets[NCHSETS] = {1, 2, 3, 4, 5, 8};
#define NENT 6
static const size_t lut_sizes[NENT] = {2, 3, 16, 1000, 4096, (size_t)1 << 20};
enum { E_4096 = 4, E_BIG = 5 }; /* entries 0..3 for every basis; 4096 and 2^20 for some */

/* ---- failures ------------------------------------------------------------------------------- */

static long failures;
static const char *cur_isa = "-";
static const char *cur_basis = "-";

static void fail(const char *fmt, ...)
{
    failures++;
    if (failures > 30) return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL [%s, %s] ", cur_isa, cur_basis);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* A kernel that touches a guard page faults: say where, not just "Segmentation fault". */
static const char *cur_test = "-";
static void on_fault(int sig)
{
    static const char msg[] = "FAIL: fault (signal ";
    char d[4] = {(char)('0' + sig / 10), (char)('0' + sig % 10), ')', ' '};
    if (write(2, msg, sizeof msg - 1) < 0 || write(2, d, 4) < 0) _exit(1);
    const char *parts[] = {"in ", cur_test, " on ", cur_isa, ", basis ", cur_basis,
                           ": an access outside the arrays (guard page)\n"};
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        if (write(2, parts[i], strlen(parts[i])) < 0) break;
    _exit(1);
}

#define EXPECT_OK(call)                                                              \
    do {                                                                             \
        tmk_status s_ = (call);                                                      \
        if (s_ != TMK_OK) fail("%s:%d: %s returned %d (%s)", __FILE__, __LINE__, #call, \
                               (int)s_, tmk_status_string(s_));                      \
    } while (0)

/* ---- bases ---------------------------------------------------------------------------------- */

typedef struct basis_case {
    char name[40];
    tmk_basis b;
    int lut_4096, lut_big; /* whether this basis also gets the 4096 and 2^20 entry tables */
} basis_case;

#define MAXB 40
static basis_case bases[MAXB];
static int nbases;

static void add_basis(const char *name, tmk_basis b)
{
    basis_case *c = &bases[nbases++];
    snprintf(c->name, sizeof c->name, "%s", name);
    c->b = b;
}

/* A random double: 1/4 zero, else +-(1+u)*2^e with 53 random bits, so few are floats. */
static double rand_entry(tt_rng *r, int lo, int hi)
{
    if (tt_below(r, 4) == 0) return 0.0;
    double u = (double)(tt_next(r) >> 11) * 0x1p-53;
    int e = lo + (int)tt_below(r, (uint32_t)(hi - lo + 1));
    return ((tt_next(r) >> 63) ? -1.0 : 1.0) * ldexp(1.0 + u, e);
}

static void make_bases(tt_rng *r)
{
    static const double cards[] = {0.0, 0.25, -0.5, 1.75};
    char name[40];
    add_basis("bezier", tmk_basis_bezier());
    add_basis("catmull_rom", tmk_basis_catmull_rom());
    for (size_t i = 0; i < sizeof cards / sizeof cards[0]; i++) {
        snprintf(name, sizeof name, "cardinal(%g)", cards[i]);
        add_basis(name, tmk_basis_cardinal(cards[i]));
    }
    add_basis("bspline", tmk_basis_bspline());
    add_basis("hermite", tmk_basis_hermite());
    const int nnamed = nbases;
    for (int i = 0; i < nnamed; i++) {
        tmk_basis d = tmk_basis_derivative(&bases[i].b);
        snprintf(name, sizeof name, "d/%s", bases[i].name);
        add_basis(name, d);
    }
    tmk_basis b2 = tmk_basis_bspline();
    b2 = tmk_basis_derivative(&b2);
    b2 = tmk_basis_derivative(&b2);
    add_basis("d2/bspline", b2);
    tmk_basis h3 = tmk_basis_hermite();
    for (int i = 0; i < 3; i++) h3 = tmk_basis_derivative(&h3);
    add_basis("d3/hermite", h3); /* constant weights: the table's interpolation error is 0 */
    for (int k = 0; k < 5; k++) {
        tmk_basis m;
        const int wide = k == 4; /* entries over 2^-20 .. 2^20 */
        for (int rr = 0; rr < 4; rr++)
            for (int j = 0; j < 4; j++) m.m[rr][j] = rand_entry(r, wide ? -20 : -3, wide ? 20 : 3);
        if (k == 3)
            for (int rr = 0; rr < 4; rr++) m.m[rr][2] = 0.0; /* one all-zero column */
        m.m[3][k % 4] = m.m[3][k % 4] == 0.0 ? 0.5 : m.m[3][k % 4];
        snprintf(name, sizeof name, "random%d%s", k, wide ? "(wide)" : "");
        add_basis(name, m);
    }
    tmk_basis dr = tmk_basis_derivative(&bases[nbases - 5].b);
    add_basis("d/random0", dr);
    for (int i = 0; i < nbases; i++) {
        bases[i].lut_4096 = i % 2 == 0;
        bases[i].lut_big = strcmp(bases[i].name, "catmull_rom") == 0 ||
                           strcmp(bases[i].name, "random0") == 0;
    }
}

/* ---- exact values ----------------------------------------------------------------------------- */

/* w_j(t) = sum_r t^(3-r) M_rj and s_j = sum_r |t|^(3-r) |M_rj| in long double. */
static void weights_ld(const tmk_basis *m, long double t, long double w[4], long double s[4])
{
    const long double a = fabsl(t);
    const long double p[4] = {t * t * t, t * t, t, 1.0L}, q[4] = {a * a * a, a * a, a, 1.0L};
    for (int j = 0; j < 4; j++) {
        w[j] = 0.0L;
        s[j] = 0.0L;
        for (int r = 0; r < 4; r++) {
            w[j] += p[r] * (long double)m->m[r][j];
            s[j] += q[r] * fabsl((long double)m->m[r][j]);
        }
    }
}

static long double colabs(const tmk_basis *m, int j)
{
    long double s = 0.0L;
    for (int r = 0; r < 4; r++) s += fabsl((long double)m->m[r][j]);
    return s;
}

static float clamp01(float t) { return t < 0.0f ? 0.0f : t > 1.0f ? 1.0f : t; }

#define TERM_LIMIT ((long double)FLT_MAX / 64.0L)
/* The long double's own rounding in exact and bound, as a multiple of the sum of |terms|. */
static long double ld_slack = 64.0L * LDBL_EPSILON;
#define LD_SLACK ld_slack
/* The contract's absolute term (see the top of this file): K = sum_j |k_j|,
 * A = sum_j |k_j| sum_r |M_rj|. */
static long double under_term(long double t, long double K, long double A)
{
    const long double u = 1.0L + fabsl(t);
    return 0x1p-140L * u * u * u * (1.0L + K + A);
}

/* Halve k until every term |t|^(3-r) |M_rj| |k| is below FLT_MAX/64: keeps inputs in the contract. */
static float limit_knot(const tmk_basis *m, float t, int j, float k)
{
    const long double a = fabsl((long double)t), p[4] = {a * a * a, a * a, a, 1.0L};
    long double mx = 0.0L;
    for (int r = 0; r < 4; r++) mx = fmaxl(mx, p[r] * fabsl((long double)m->m[r][j]));
    while (fabsl((long double)k) * mx >= TERM_LIMIT) k *= 0.5f;
    return k;
}

/* ---- cases ---------------------------------------------------------------------------------- */

enum { G_UNIT, G_MIXED, G_CANCEL, G_SPECIAL, G_OUTSIDE, G_DENORM, G_HUGE, G_ONEHOT, NGEN };
/* Extra samples of the last generator, so that no case is a multiple of any vector width. */
#define CASE_TAIL 13
static const char *const gen_names[NGEN] = {"unit", "mixed", "cancel", "special-t",
                                            "outside-[0,1]", "denormal-knots", "huge", "one-hot"};

typedef struct case_t {
    size_t n, per_gen;
    float *t, *tc;             /* t, and t clamped to [0,1] */
    float *k[MAXCH][4];        /* knot j of channel c */
    long double *ex[MAXCH];    /* exact direct value per channel */
    long double *bd[MAXCH];    /* the contract's bound */
    long double *sl[MAXCH];    /* slack for long double rounding */
    long double *lex, *lK, *lA; /* table, channel 0: exact at clamp(t), sum |k|, sum_j |k_j| colabs_j */
    unsigned char *ldom;       /* table, channel 0: every |k_j| colabs_j < FLT_MAX/64 */
} case_t;

static int gen_of(const case_t *cs, size_t i)
{
    const size_t g = i / cs->per_gen;
    return g < NGEN ? (int)g : NGEN - 1;
}

static void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (!p) {
        fprintf(stderr, "check: out of memory\n");
        exit(1);
    }
    return p;
}

static void case_alloc(case_t *cs, size_t per_gen)
{
    memset(cs, 0, sizeof *cs);
    cs->per_gen = per_gen;
    cs->n = per_gen * NGEN + CASE_TAIL;
    const size_t n = cs->n;
    cs->t = xcalloc(n, sizeof(float));
    cs->tc = xcalloc(n, sizeof(float));
    for (int c = 0; c < MAXCH; c++) {
        for (int j = 0; j < 4; j++) cs->k[c][j] = xcalloc(n, sizeof(float));
        cs->ex[c] = xcalloc(n, sizeof(long double));
        cs->bd[c] = xcalloc(n, sizeof(long double));
        cs->sl[c] = xcalloc(n, sizeof(long double));
    }
    cs->ldom = xcalloc(n, 1);
    cs->lex = xcalloc(n, sizeof(long double));
    cs->lK = xcalloc(n, sizeof(long double));
    cs->lA = xcalloc(n, sizeof(long double));
}

static void case_free(case_t *cs)
{
    free(cs->t);
    free(cs->tc);
    for (int c = 0; c < MAXCH; c++) {
        for (int j = 0; j < 4; j++) free(cs->k[c][j]);
        free(cs->ex[c]);
        free(cs->bd[c]);
        free(cs->sl[c]);
    }
    free(cs->ldom);
    free(cs->lex);
    free(cs->lK);
    free(cs->lA);
}

/* Values of t that sit on edges: the ends, an ulp inside and outside them, tiny and subnormal
 * values, table grid points and their neighbours (filled in per sample below). */
static float special_t(tt_rng *r, size_t i)
{
    static const float fixed[] = {
        0.0f, -0.0f, 1.0f, 0x1.fffffep-1f, 0x1.000002p+0f, 0.5f, 0.25f, 0.75f, 1.0f / 3.0f,
        2.0f / 3.0f, FLT_MIN, 0x1p-149f, 1e-40f, 1e-30f, 1e-10f, 1e-7f, 0x1p-24f, FLT_EPSILON,
        0.999f, 1e-3f, -1e-40f, -FLT_MIN, -1e-7f, 0x1.fffffep-2f, 0x1.000002p-1f, 0x1p-126f,
        1.0f - 0x1p-12f, 0x1.8p-1f};
    const size_t nfixed = sizeof fixed / sizeof fixed[0];
    if (i < nfixed) return fixed[i];
    if (tt_below(r, 4) == 0) /* tiny and subnormal t, where weights underflow */
        return tt_below(r, 2) ? tt_subnormal(r) : tt_mag(r, -140, -100);
    static const size_t grids[] = {3, 16, 1000, 4096, (size_t)1 << 20};
    const size_t e = grids[tt_below(r, 5)];
    const uint32_t idx = tt_below(r, (uint32_t)e);
    const float g = (float)((double)idx / (double)(e - 1));
    switch (tt_below(r, 3)) {
    case 0: return g;
    case 1: return g > 0.0f ? nextafterf(g, 0.0f) : g;
    default: return g < 1.0f ? nextafterf(g, 1.0f) : g;
    }
}

/* Fills sample i of every channel with generator g (t is shared by the channels). */
static void gen_sample(tt_rng *r, const tmk_basis *m, case_t *cs, size_t i, int g)
{
    const size_t local = i - (size_t)g * cs->per_gen;
    float t;
    switch (g) {
    case G_SPECIAL: t = special_t(r, local); break;
    case G_OUTSIDE:
        t = tt_below(r, 2) ? -3.0f + 7.0f * tt_unit(r) : tt_mag(r, 0, 9); /* |t| < 1024 */
        break;
    case G_DENORM: /* t in [0,1], on edges, or far outside (where coefficients get multiplied by |t|^3) */
        t = local < 8            ? tt_mag(r, 3, 9)
            : tt_below(r, 2)     ? tt_unit(r)
            : tt_below(r, 2)     ? special_t(r, tt_below(r, 40))
                                 : tt_mag(r, 0, 9);
        break;
    case G_HUGE: t = tt_below(r, 4) ? tt_unit(r) : tt_mag(r, -3, 6); break;
    case G_ONEHOT: t = tt_below(r, 2) ? tt_unit(r) : special_t(r, tt_below(r, 200)); break;
    default: t = tt_unit(r); break;
    }
    if (g == G_UNIT && local == 0) t = 0.0f;
    if (g == G_UNIT && local == 1) t = 1.0f;
    cs->t[i] = t;
    cs->tc[i] = clamp01(t);

    long double w[4], s[4];
    weights_ld(m, t, w, s);
    for (int c = 0; c < MAXCH; c++) {
        float k[4];
        for (int j = 0; j < 4; j++) {
            switch (g) {
            case G_UNIT: k[j] = 2.0f * tt_unit(r) - 1.0f; break;
            case G_MIXED: k[j] = tt_mag(r, -40, 40); break;
            case G_SPECIAL: k[j] = tt_mag(r, -30, 30); break;
            case G_OUTSIDE: k[j] = tt_mag(r, -20, 20); break;
            case G_CANCEL: k[j] = tt_mag(r, -10, 10); break;
            case G_DENORM: {
                const uint32_t kind = tt_below(r, 8);
                k[j] = kind < 4   ? tt_subnormal(r)
                       : kind < 6 ? tt_mag(r, -126, -100)
                       : kind < 7 ? 0.0f
                                  : tt_mag(r, -2, 2);
                break;
            }
            case G_HUGE: {
                const long double a = fabsl((long double)t), p[4] = {a * a * a, a * a, a, 1.0L};
                long double mx = 0.0L;
                for (int rr = 0; rr < 4; rr++) mx = fmaxl(mx, p[rr] * fabsl((long double)m->m[rr][j]));
                long double lim = mx > 0.0L ? TERM_LIMIT / (2.0L * mx) : TERM_LIMIT;
                if (lim > TERM_LIMIT) lim = TERM_LIMIT;
                k[j] = tt_sign(r) * (float)(lim * (0.5L + 0.5L * (long double)tt_unit(r)));
                break;
            }
            default: /* one-hot: 1 (the table's weights themselves) or one big knot alone */
                k[j] = (j == (int)((i + (size_t)c) % 4)) ? (local % 2 ? tt_mag(r, 0, 40) : 1.0f) : 0.0f;
                break;
            }
        }
        if (g == G_DENORM && local < 8) {
            /* One small subnormal knot alone, far outside [0,1]: a kernel that multiplies knots by
             * basis constants before the powers of t turns their rounding (2^-150) into an error
             * of 2^-150 |t|^3, past the contract. */
            uint32_t bits = (1u + tt_below(r, 4095u)) | ((uint32_t)(tt_next(r) >> 63) << 31);
            for (int j = 0; j < 4; j++) k[j] = 0.0f;
            k[(local + (size_t)c) % 4] = tt_from_bits(bits);
        }
        if (g == G_CANCEL) {
            /* Make the result nearly cancel: solve for the knot with the largest weight, or (a
             * third of the time) make all knots almost equal, which cancels for derivative bases
             * and for every column-sum-zero part. */
            if (tt_below(r, 3) == 0) {
                const float base = tt_mag(r, -10, 10);
                for (int j = 0; j < 4; j++) k[j] = base * (1.0f + (float)(j - 1) * 0x1p-20f);
            } else {
                int jm = 0;
                for (int j = 1; j < 4; j++)
                    if (fabsl(w[j]) > fabsl(w[jm])) jm = j;
                if (w[jm] != 0.0L) {
                    long double rest = 0.0L;
                    for (int j = 0; j < 4; j++)
                        if (j != jm) rest += w[j] * (long double)k[j];
                    k[jm] = (float)(-rest / w[jm]);
                }
            }
        }
        for (int j = 0; j < 4; j++) cs->k[c][j][i] = limit_knot(m, t, j, k[j]);
    }
}

/* Generates every sample and its exact values. */
static void case_fill(tt_rng *r, const tmk_basis *m, case_t *cs)
{
    long double ca[4];
    for (int j = 0; j < 4; j++) ca[j] = colabs(m, j);
    for (size_t i = 0; i < cs->n; i++) {
        gen_sample(r, m, cs, i, gen_of(cs, i));
        long double w[4], s[4], wc[4], sc[4];
        weights_ld(m, cs->t[i], w, s);
        weights_ld(m, cs->tc[i], wc, sc);
        for (int c = 0; c < MAXCH; c++) {
            long double e = 0.0L, S = 0.0L, K = 0.0L, A = 0.0L;
            for (int j = 0; j < 4; j++) {
                const long double k = cs->k[c][j][i];
                e += k * w[j];
                S += fabsl(k) * s[j];
                K += fabsl(k);
                A += fabsl(k) * ca[j];
            }
            cs->ex[c][i] = e;
            cs->bd[c][i] = 0x1p-20L * S + under_term(cs->t[i], K, A);
            cs->sl[c][i] = LD_SLACK * S;
        }
        long double e = 0.0L, K = 0.0L, A = 0.0L;
        int dom = 1;
        for (int j = 0; j < 4; j++) {
            const long double k = cs->k[0][j][i];
            e += k * wc[j];
            K += fabsl(k);
            A += fabsl(k) * ca[j];
            dom &= fabsl(k) * ca[j] < TERM_LIMIT;
        }
        cs->lex[i] = e;
        cs->lK[i] = K;
        cs->lA[i] = A;
        cs->ldom[i] = (unsigned char)dom;
    }
}

/* ---- evaluation on one ISA -------------------------------------------------------------------- */

typedef struct outs_t {
    float *ref, *dir[MAXCH], *bat[NCHSETS][MAXCH], *lut[NENT], *lutc[NENT];
} outs_t;

static void outs_alloc(outs_t *o, size_t n)
{
    o->ref = xcalloc(n, sizeof(float));
    for (int c = 0; c < MAXCH; c++) o->dir[c] = xcalloc(n, sizeof(float));
    for (int s = 0; s < NCHSETS; s++)
        for (int c = 0; c < MAXCH; c++) o->bat[s][c] = xcalloc(n, sizeof(float));
    for (int e = 0; e < NENT; e++) {
        o->lut[e] = xcalloc(n, sizeof(float));
        o->lutc[e] = xcalloc(n, sizeof(float));
    }
}

static void outs_free(outs_t *o)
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

static tmk_knots_f32 knots_of(const case_t *cs, int c)
{
    tmk_knots_f32 k;
    for (int j = 0; j < 4; j++) k.k[j] = cs->k[c][j];
    return k;
}

/* Every path on the active ISA. */
static void eval_all(const tmk_basis *m, const case_t *cs, tmk_lut *const luts[NENT], outs_t *o)
{
    const size_t n = cs->n;
    EXPECT_OK(tmk_eval_reference_f32(m, cs->t, knots_of(cs, 0), o->ref, n));
    for (int c = 0; c < MAXCH; c++) EXPECT_OK(tmk_eval_f32(m, cs->t, knots_of(cs, c), o->dir[c], n));
    tmk_knots_f32 ch[MAXCH];
    for (int c = 0; c < MAXCH; c++) ch[c] = knots_of(cs, c);
    for (int s = 0; s < NCHSETS; s++)
        EXPECT_OK(tmk_eval_batched_f32(m, cs->t, ch, o->bat[s], chsets[s], n));
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        EXPECT_OK(tmk_eval_lut_f32(luts[e], cs->t, knots_of(cs, 0), o->lut[e], n));
        EXPECT_OK(tmk_eval_lut_f32(luts[e], cs->tc, knots_of(cs, 0), o->lutc[e], n));
    }
}

/* ---- statistics ----------------------------------------------------------------------------- */

enum { S_REF, S_DIRECT, S_BATCHED, S_TABLE, NSTRAT };
static const char *const strat_names[NSTRAT] = {"reference", "direct", "batched", "table"};
/* max_ratio: the largest |err| / bound. */
typedef struct stat_t { double max_ratio; unsigned long long count; } stat_t;
static stat_t stats[TMK_ISA_COUNT][2][NSTRAT]; /* [isa][specialisation off/on][strategy] */
static stat_t tstats[TMK_ISA_COUNT][NENT]; /* the table, per entry count */
static unsigned long long bitwise_compared[TMK_ISA_COUNT];

static void describe(const case_t *cs, int c, size_t i, char *buf, size_t len)
{
    snprintf(buf, len, "%s sample %zu: t=%a k=(%a, %a, %a, %a)", gen_names[gen_of(cs, i)], i,
             (double)cs->t[i], (double)cs->k[c][0][i], (double)cs->k[c][1][i],
             (double)cs->k[c][2][i], (double)cs->k[c][3][i]);
}

static void check_value(stat_t *st, const char *what, const case_t *cs, int c, size_t i, float out,
                        long double exact, long double bound, long double slack)
{
    const long double err = fabsl((long double)out - exact);
    st->count++;
    if (!(err <= bound + slack)) {
        char d[200];
        describe(cs, c, i, d, sizeof d);
        fail("%s: %s: out=%a exact=%La |err|=%Lg bound=%Lg (%.3Lg x bound)", what, d, (double)out,
             exact, err, bound, err / bound);
        return;
    }
    const double ratio = (double)(err / bound);
    if (ratio > st->max_ratio) st->max_ratio = ratio;
}

static void same_bits(const char *what, const case_t *cs, int c, const float *a, const float *b,
                      size_t n, tmk_isa isa_for_count)
{
    for (size_t i = 0; i < n; i++) {
        if (tt_bits(a[i]) != tt_bits(b[i])) {
            char d[200];
            describe(cs, c, i, d, sizeof d);
            fail("%s: %s: %a != %a", what, d, (double)a[i], (double)b[i]);
            return;
        }
    }
    if ((unsigned)isa_for_count < TMK_ISA_COUNT) bitwise_compared[isa_for_count] += n;
}

/* general: the same case evaluated with specialisation off (NULL: not at hand). Batched calls with
 * two or more channels share weights, so with specialisation on they take the general kernel
 * for the coefficient-form kinds (tmk.h, TMK_SPECIALIZE_MIN_N): their bits are the general
 * direct ones (quadratic and linear equal general for finite t), single-channel ones the
 * specialised direct ones. */
static void check_outputs(tmk_isa isa, int spec, const case_t *cs, tmk_lut *const luts[NENT],
                          const outs_t *o, const outs_t *general)
{
    const size_t n = cs->n;
    stat_t *st = stats[isa][spec];
    const char *const dname = spec ? "direct (specialised)" : "direct (general)";
    const char *const bname = spec ? "batched (specialised)" : "batched (general)";
    for (size_t i = 0; i < n; i++)
        check_value(&st[S_REF], "reference", cs, 0, i, o->ref[i], cs->ex[0][i], cs->bd[0][i],
                    cs->sl[0][i]);
    for (int c = 0; c < MAXCH; c++)
        for (size_t i = 0; i < n; i++)
            check_value(&st[S_DIRECT], dname, cs, c, i, o->dir[c][i], cs->ex[c][i], cs->bd[c][i],
                        cs->sl[c][i]);
    for (int s = 0; s < NCHSETS; s++) {
        for (size_t c = 0; c < chsets[s]; c++) {
            char what[128];
            const float *want = spec && chsets[s] > 1 ? (general ? general->dir[c] : NULL) : o->dir[c];
            snprintf(what, sizeof what, "batched %zu channels, channel %zu vs direct%s", chsets[s], c,
                     want && want != o->dir[c] ? " (general)" : "");
            if (want) same_bits(what, cs, (int)c, o->bat[s][c], want, n, TMK_ISA_COUNT);
            for (size_t i = 0; i < n; i++)
                check_value(&st[S_BATCHED], bname, cs, (int)c, i, o->bat[s][c][i], cs->ex[c][i],
                            cs->bd[c][i], cs->sl[c][i]);
        }
    }
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        const long double E = tmk_lut_weight_error(luts[e]);
        char what[128];
        snprintf(what, sizeof what, "table %zu entries", lut_sizes[e]);
        for (size_t i = 0; i < n; i++) {
            if (!cs->ldom[i]) continue;
            const long double bound = E * cs->lK[i] + 0x1p-19L * cs->lA[i] +
                                      under_term(cs->tc[i], cs->lK[i], cs->lA[i]);
            const long double slack = LD_SLACK * (cs->lA[i] + E * cs->lK[i]);
            check_value(&st[S_TABLE], what, cs, 0, i, o->lut[e][i], cs->lex[i], bound, slack);
            check_value(&tstats[isa][e], what, cs, 0, i, o->lut[e][i], cs->lex[i], bound, slack);
        }
        snprintf(what, sizeof what, "table %zu entries: t vs t clamped to [0,1]", lut_sizes[e]);
        same_bits(what, cs, 0, o->lut[e], o->lutc[e], n, TMK_ISA_COUNT);
    }
}

static void compare_outs(tmk_isa x, tmk_isa y, const case_t *cs, const outs_t *a, const outs_t *b,
                         tmk_lut *const luts[NENT])
{
    char what[128];
    const size_t n = cs->n;
    snprintf(what, sizeof what, "direct %s vs %s", tmk_isa_name(x), tmk_isa_name(y));
    for (int c = 0; c < MAXCH; c++) same_bits(what, cs, c, a->dir[c], b->dir[c], n, x);
    snprintf(what, sizeof what, "batched %s vs %s", tmk_isa_name(x), tmk_isa_name(y));
    for (int s = 0; s < NCHSETS; s++)
        for (size_t c = 0; c < chsets[s]; c++)
            same_bits(what, cs, (int)c, a->bat[s][c], b->bat[s][c], n, x);
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        snprintf(what, sizeof what, "table %zu entries %s vs %s", lut_sizes[e], tmk_isa_name(x),
                 tmk_isa_name(y));
        same_bits(what, cs, 0, a->lut[e], b->lut[e], n, x);
    }
}

/* ---- guarded memory: arrays that end (or start) at an inaccessible page --------------------- */

typedef struct guard_t { char *map; size_t page; float *begin, *end; } guard_t;

static void guard_init(guard_t *g)
{
    g->page = (size_t)sysconf(_SC_PAGESIZE);
    g->map = mmap(NULL, 3 * g->page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (g->map == MAP_FAILED) {
        perror("mmap");
        exit(1);
    }
    if (mprotect(g->map, g->page, PROT_NONE) || mprotect(g->map + 2 * g->page, g->page, PROT_NONE)) {
        perror("mprotect");
        exit(1);
    }
    g->begin = (float *)(void *)(g->map + g->page);
    g->end = (float *)(void *)(g->map + 2 * g->page);
}

static void guard_free(guard_t *g) { munmap(g->map, 3 * g->page); }

/* ---- lengths, alignment, canaries -------------------------------------------------------------- */

#define CANARY 0x7fa5c3e1u /* a NaN no kernel produces */
#define PAD 24             /* canary floats before and after each output */
#define MAXLEN (TMK_SPECIALIZE_MIN_N + 67)
#define CBUF (2 * PAD + 4 + MAXLEN)
#define NB 3 /* batched channels in the lengths test */

static void fill_canary(float *p, size_t n)
{
    for (size_t i = 0; i < n; i++) p[i] = tt_from_bits(CANARY ^ (uint32_t)i);
}

/* The output at buf + PAD + off: n floats that must equal want[0..n) bit for bit, canaries around. */
static void check_canaried(const char *what, const float *buf, size_t off, const float *want,
                           size_t n)
{
    for (size_t i = 0; i < CBUF; i++) {
        const int inside = i >= PAD + off && i < PAD + off + n;
        if (inside) {
            const size_t k = i - PAD - off;
            if (tt_bits(buf[i]) != tt_bits(want[k])) {
                fail("%s: out[%zu] = %a, want %a (a result depends on its position)", what, k,
                     (double)buf[i], (double)want[k]);
                return;
            }
        } else if (tt_bits(buf[i]) != (CANARY ^ (uint32_t)i)) {
            fail("%s: wrote outside out[0..%zu): float %td relative to out", what, n,
                 (ptrdiff_t)i - (ptrdiff_t)(PAD + off));
            return;
        }
    }
}

/* What a call of n samples (batched: n per channel) must reproduce from the pool: the kernel kind
 * depends on the call's size, so below TMK_SPECIALIZE_MIN_N (channel-)samples the general kernel's
 * results (pool[0]), else those of the pool evaluated with specialisation on (pool[spec]); the
 * general batched kernel equals the general direct one bit for bit. */
static const float *want_direct(outs_t *const pool[2], int spec, size_t n, int c)
{
    return pool[spec && n >= TMK_SPECIALIZE_MIN_N]->dir[c];
}
static const float *want_batched(outs_t *const pool[2], int spec, size_t n, int c)
{
    return spec && n * NB >= TMK_SPECIALIZE_MIN_N ? pool[1]->bat[2][c] : pool[0]->dir[c];
}

static int lengths_n(size_t q, size_t *n)
{
    /* 0..67, then 67 lengths from the specialisation threshold up. */
    if (q <= 67) *n = q;
    else if (q <= 67 + 68) *n = TMK_SPECIALIZE_MIN_N + (q - 68);
    else return 0;
    return 1;
}

/* One case of 256 samples (every generator) whose outputs on this ISA were checked against the
 * exact values, with specialisation off and on; sub-arrays of it at every length, alignment and
 * guard-page placement must reproduce them bit for bit without touching anything outside. */
static void test_lengths(tmk_isa isa, const basis_case *bc, tt_rng *r)
{
    cur_basis = bc->name;
    cur_test = "the lengths/alignment/in-place test";
    case_t cs;
    case_alloc(&cs, 32);
    case_fill(r, &bc->b, &cs);
    outs_t o0, o1;
    outs_alloc(&o0, cs.n);
    outs_alloc(&o1, cs.n);
    outs_t *const pool[2] = {&o0, &o1};
    tmk_lut *luts[NENT] = {NULL};
    if (tmk_lut_create(&bc->b, 1000, &luts[3]) != TMK_OK) fail("tmk_lut_create(1000) failed");
    const int spec_before = tmk_specialize(0);
    for (int spec = 0; spec < 2; spec++) {
        tmk_specialize(spec);
        eval_all(&bc->b, &cs, luts, pool[spec]);
        check_outputs(isa, spec, &cs, luts, pool[spec], pool[0]);
    }

    /* 1 t + 4 knots x NB channels in guarded pages, NB guarded outputs, NB canaried outputs. */
    guard_t gin[1 + 4 * NB], gout[NB];
    for (int i = 0; i < 1 + 4 * NB; i++) guard_init(&gin[i]);
    for (int i = 0; i < NB; i++) guard_init(&gout[i]);
    float *cbuf[NB];
    for (int i = 0; i < NB; i++) cbuf[i] = xcalloc(CBUF, sizeof(float));

    /* TMK_TEST_GUARD=0 keeps arrays away from the guard pages (canaries still watch the outputs):
     * qemu 7.2 faults on masked-off lanes of vmaskmovps at a page end, where hardware does not. */
    const char *ge = getenv("TMK_TEST_GUARD");
    const int guard = !(ge && strcmp(ge, "0") == 0);
    size_t n;
    for (int spec = 0; spec < 2; spec++) {
        tmk_specialize(spec);
        for (size_t q = 0; lengths_n(q, &n); q++) {
            for (size_t off = 0; off < 4; off++) {
                const size_t s = (n * 7 + off) % (cs.n - MAXLEN); /* first pool sample used */
                for (int layout = 0; layout < 2; layout++) {
                    /* layout 0: inputs end at a guard page (no read past n), outputs canaried at
                     * offset off; layout 1: inputs start at a guard page + off (no read before
                     * them), outputs end at a guard page (no write past n). */
                    float *in[1 + 4 * NB];
                    for (int a = 0; a < 1 + 4 * NB; a++) {
                        in[a] = layout == 0 ? (guard ? gin[a].end : gin[a].begin + 512) - n : gin[a].begin + off + (guard ? 0 : 64);
                        const float *src = a == 0 ? cs.t : cs.k[(a - 1) / 4][(a - 1) % 4];
                        if (n) memcpy(in[a], src + s, n * sizeof(float));
                    }
                    tmk_knots_f32 ch[NB];
                    for (size_t c = 0; c < NB; c++)
                        for (int j = 0; j < 4; j++) ch[c].k[j] = in[1 + 4 * c + (size_t)j];
                    float *out[NB];
                    for (int c = 0; c < NB; c++) {
                        if (layout == 0) {
                            fill_canary(cbuf[c], CBUF);
                            out[c] = cbuf[c] + PAD + off;
                        } else {
                            out[c] = (guard ? gout[c].end : gout[c].begin + 512) - n;
                        }
                    }
                    for (int path = 0; path < 4; path++) {
                        static const char *const pn[4] = {"reference", "direct", "batched", "table"};
                        const float *want[NB];
                        size_t nout = 1;
                        switch (path) {
                        case 0:
                            EXPECT_OK(tmk_eval_reference_f32(&bc->b, in[0], ch[0], out[0], n));
                            want[0] = o0.ref + s;
                            break;
                        case 1:
                            EXPECT_OK(tmk_eval_f32(&bc->b, in[0], ch[0], out[0], n));
                            want[0] = want_direct(pool, spec, n, 0) + s;
                            break;
                        case 2:
                            EXPECT_OK(tmk_eval_batched_f32(&bc->b, in[0], ch, out, NB, n));
                            for (int c = 0; c < NB; c++) want[c] = want_batched(pool, spec, n, c) + s;
                            nout = NB;
                            break;
                        default:
                            EXPECT_OK(tmk_eval_lut_f32(luts[3], in[0], ch[0], out[0], n));
                            want[0] = o0.lut[3] + s;
                            break;
                        }
                        char what[128];
                        snprintf(what, sizeof what, "%s n=%zu offset=%zu layout=%d specialize=%d",
                                 pn[path], n, off, layout, spec);
                        for (size_t c = 0; c < nout; c++) {
                            if (layout == 0) {
                                check_canaried(what, cbuf[c], off, want[c], n);
                                fill_canary(cbuf[c], CBUF);
                            } else {
                                for (size_t i = 0; i < n; i++)
                                    if (tt_bits(out[c][i]) != tt_bits(want[c][i])) {
                                        fail("%s: out[%zu] = %a, want %a", what, i, (double)out[c][i],
                                             (double)want[c][i]);
                                        break;
                                    }
                            }
                        }
                    }
                }
            }
        }

        /* In place: out is exactly t or a knot array (batched: one of the channel's own knots). */
        static const size_t inplace_n[] = {1, 3, 8, 17, 31, 67, TMK_SPECIALIZE_MIN_N + 5, 200};
        float *buf[NB];
        for (int c = 0; c < NB; c++) buf[c] = xcalloc(MAXLEN + 16, sizeof(float));
        for (size_t q = 0; q < sizeof inplace_n / sizeof inplace_n[0]; q++) {
            n = inplace_n[q];
            const size_t s = q;
            const float *t = cs.t + s;
            tmk_knots_f32 k0;
            for (int j = 0; j < 4; j++) k0.k[j] = cs.k[0][j] + s;
            for (int path = 0; path < 3; path++) {
                static const char *const pn[3] = {"reference", "direct", "table"};
                const float *want = path == 0 ? o0.ref + s : path == 1 ? want_direct(pool, spec, n, 0) + s : o0.lut[3] + s;
                for (int which = -1; which < 4; which++) { /* -1: out == t, else out == knot j */
                    tmk_knots_f32 k = k0;
                    memcpy(buf[0], which < 0 ? t : k0.k[which], n * sizeof(float));
                    const float *tt = which < 0 ? buf[0] : t;
                    if (which >= 0) k.k[which] = buf[0];
                    tmk_status st = path == 0   ? tmk_eval_reference_f32(&bc->b, tt, k, buf[0], n)
                                    : path == 1 ? tmk_eval_f32(&bc->b, tt, k, buf[0], n)
                                                : tmk_eval_lut_f32(luts[3], tt, k, buf[0], n);
                    if (st != TMK_OK) fail("in place %s n=%zu out==%s%d: status %d", pn[path], n,
                                           which < 0 ? "t" : "k", which, (int)st);
                    for (size_t i = 0; i < n; i++)
                        if (tt_bits(buf[0][i]) != tt_bits(want[i])) {
                            fail("in place %s n=%zu out==%s%d specialize=%d: out[%zu]=%a want %a", pn[path],
                                 n, which < 0 ? "t" : "k", which, spec, i, (double)buf[0][i], (double)want[i]);
                            break;
                        }
                }
            }
            for (int shift = 0; shift < 4; shift++) { /* batched: out[c] == channel c's knot (c+shift)%4 */
                tmk_knots_f32 ch[NB];
                float *out[NB];
                for (size_t c = 0; c < NB; c++) {
                    for (int j = 0; j < 4; j++) ch[c].k[j] = cs.k[c][j] + s;
                    const int j = (int)(c + (size_t)shift) % 4;
                    memcpy(buf[c], ch[c].k[j], n * sizeof(float));
                    ch[c].k[j] = buf[c];
                    out[c] = buf[c];
                }
                EXPECT_OK(tmk_eval_batched_f32(&bc->b, t, ch, out, NB, n));
                for (int c = 0; c < NB; c++) {
                    const float *want = want_batched(pool, spec, n, c) + s;
                    for (size_t i = 0; i < n; i++)
                        if (tt_bits(out[c][i]) != tt_bits(want[i])) {
                            fail("in place batched n=%zu shift=%d channel %d specialize=%d: out[%zu]=%a want %a",
                                 n, shift, c, spec, i, (double)out[c][i], (double)want[i]);
                            break;
                        }
                }
            }
        }
        for (int c = 0; c < NB; c++) free(buf[c]);
    }
    tmk_specialize(spec_before);
    for (int c = 0; c < NB; c++) {
        free(cbuf[c]);
        guard_free(&gout[c]);
    }
    for (int i = 0; i < 1 + 4 * NB; i++) guard_free(&gin[i]);
    tmk_lut_destroy(luts[3]);
    outs_free(&o0);
    outs_free(&o1);
    case_free(&cs);
}

/* ---- NaN and infinity ---------------------------------------------------------------------- */

static void test_nonfinite(const basis_case *bc, tt_rng *r, int spec)
{
    cur_basis = bc->name;
    cur_test = "the NaN/Inf test";
    /* Past TMK_SPECIALIZE_MIN_N, so that with specialisation on the basis's own kernels run. */
    enum { N = 200 };
    float t[N], tn[N], tcl[N], k[2][4][N], kn[4][N];
    for (int i = 0; i < N; i++) {
        t[i] = tt_unit(r);
        for (int c = 0; c < 2; c++)
            for (int j = 0; j < 4; j++) k[c][j][i] = tt_mag(r, -8, 8);
    }
    tmk_lut *lut = NULL;
    EXPECT_OK(tmk_lut_create(&bc->b, 1000, &lut));
    if (!lut) return;
    const tmk_basis *m = &bc->b;
    /* Clean results of every path. */
    float clean[5][N], got[5][N];
    tmk_knots_f32 ch[2];
    for (int c = 0; c < 2; c++)
        for (int j = 0; j < 4; j++) ch[c].k[j] = k[c][j];
    float *bo[2] = {clean[2], clean[3]};
    EXPECT_OK(tmk_eval_reference_f32(m, t, ch[0], clean[0], N));
    EXPECT_OK(tmk_eval_f32(m, t, ch[0], clean[1], N));
    EXPECT_OK(tmk_eval_batched_f32(m, t, ch, bo, 2, N));
    EXPECT_OK(tmk_eval_lut_f32(lut, t, ch[0], clean[4], N));
    static const char *const pname[5] = {"reference", "direct", "batched ch0", "batched ch1", "table"};

    /* NaN t at a few positions (head, main loop, tail), NaN knot j elsewhere when M's column j is
     * not all zero: those outputs NaN, all others unchanged bit for bit. */
    static const int nan_t[] = {0, 17, 48, 66, 131, 190, 199};
    int is_nan_pos[N] = {0}, is_nan_ch0[N] = {0};
    memcpy(tn, t, sizeof t);
    memcpy(kn, k[0], sizeof kn);
    for (size_t q = 0; q < sizeof nan_t / sizeof nan_t[0]; q++) {
        tn[nan_t[q]] = NAN;
        is_nan_pos[nan_t[q]] = 1;
    }
    for (int j = 0; j < 4; j++) {
        int nonzero = 0;
        for (int rr = 0; rr < 4; rr++) nonzero |= m->m[rr][j] != 0.0;
        if (!nonzero) continue;
        const int pos[4] = {2 + j, 24 + j, 60 + j, 194 + j};
        for (int q = 0; q < 4; q++) {
            kn[j][pos[q]] = (q == 1) ? -NAN : NAN;
            is_nan_ch0[pos[q]] = 1;
        }
    }
    tmk_knots_f32 chn[2] = {{{kn[0], kn[1], kn[2], kn[3]}}, ch[1]};
    float *go[2] = {got[2], got[3]};
    EXPECT_OK(tmk_eval_reference_f32(m, tn, chn[0], got[0], N));
    EXPECT_OK(tmk_eval_f32(m, tn, chn[0], got[1], N));
    EXPECT_OK(tmk_eval_batched_f32(m, tn, chn, go, 2, N));
    EXPECT_OK(tmk_eval_lut_f32(lut, tn, chn[0], got[4], N));
    for (int p = 0; p < 5; p++)
        for (int i = 0; i < N; i++) {
            const int want_nan = is_nan_pos[i] || (p != 3 && is_nan_ch0[i]);
            if (want_nan ? !isnan(got[p][i]) : tt_bits(got[p][i]) != tt_bits(clean[p][i]))
                fail("NaN inputs, %s, specialize=%d: out[%d] = %a, want %s", pname[p], spec, i,
                     (double)got[p][i], want_nan ? "NaN" : "the clean result");
        }

    /* Infinite and huge t: any value on the direct paths, but no crash and no effect on other
     * samples; the table clamps them to t = 1 or t = 0, bit for bit. */
    static const float big_t[] = {INFINITY, -INFINITY, FLT_MAX, -FLT_MAX, 1e30f, -1e30f, 3e38f, 1e10f, -5e9f};
    static const int big_pos[] = {1, 9, 30, 31, 47, 150, 164, 198, 199};
    int is_big[N] = {0};
    memcpy(tn, t, sizeof t);
    memcpy(tcl, t, sizeof t);
    for (int q = 0; q < 9; q++) {
        tn[big_pos[q]] = big_t[q];
        tcl[big_pos[q]] = big_t[q] > 0 ? 1.0f : 0.0f;
        is_big[big_pos[q]] = 1;
    }
    float *go2[2] = {got[2], got[3]};
    EXPECT_OK(tmk_eval_reference_f32(m, tn, ch[0], got[0], N));
    EXPECT_OK(tmk_eval_f32(m, tn, ch[0], got[1], N));
    EXPECT_OK(tmk_eval_batched_f32(m, tn, ch, go2, 2, N));
    EXPECT_OK(tmk_eval_lut_f32(lut, tn, ch[0], got[4], N));
    float lclamp[N];
    EXPECT_OK(tmk_eval_lut_f32(lut, tcl, ch[0], lclamp, N));
    for (int p = 0; p < 5; p++)
        for (int i = 0; i < N; i++) {
            if (p == 4) {
                if (tt_bits(got[4][i]) != tt_bits(lclamp[i]))
                    fail("table at t=%a: %a, want the clamped t's %a", (double)tn[i],
                         (double)got[4][i], (double)lclamp[i]);
            } else if (!is_big[i] && tt_bits(got[p][i]) != tt_bits(clean[p][i])) {
                fail("huge t, %s: out[%d] changed", pname[p], i);
            }
        }
    for (int i = 0; i < N; i++)
        if (!is_big[i] && tt_bits(lclamp[i]) != tt_bits(clean[4][i])) fail("table: clamped run changed out[%d]", i);

    /* Infinite and huge knots: any value there, no crash, no effect elsewhere. */
    static const float big_k[] = {INFINITY, -INFINITY, FLT_MAX, -FLT_MAX};
    memcpy(kn, k[0], sizeof kn);
    int is_bigk[N] = {0};
    for (int j = 0; j < 4; j++)
        for (int q = 0; q < 4; q++) {
            const int pos = 3 + 48 * q + j;
            kn[j][pos] = big_k[(q + j) % 4];
            is_bigk[pos] = 1;
        }
    EXPECT_OK(tmk_eval_reference_f32(m, t, chn[0], got[0], N));
    EXPECT_OK(tmk_eval_f32(m, t, chn[0], got[1], N));
    EXPECT_OK(tmk_eval_batched_f32(m, t, chn, go2, 2, N));
    EXPECT_OK(tmk_eval_lut_f32(lut, t, chn[0], got[4], N));
    for (int p = 0; p < 5; p++)
        for (int i = 0; i < N; i++)
            if ((p == 3 || !is_bigk[i]) && tt_bits(got[p][i]) != tt_bits(clean[p][i]))
                fail("infinite knots, %s: out[%d] changed", pname[p], i);
    tmk_lut_destroy(lut);
}

/* ---- large n: the streaming-store path of the direct kernels ---------------------------------- */

/* A large output in its canary-filled buffer of len floats: buf[at, at + n) must repeat want[0, np)
 * bit for bit, and every other float keep its canary. */
static void check_tiled(const char *what, const float *buf, size_t len, size_t at, size_t n, const float *want,
                        size_t np)
{
    for (size_t i = 0; i < len; i++) {
        const int inside = i >= at && i < at + n;
        const float w = inside ? want[(i - at) % np] : tt_from_bits(CANARY ^ (uint32_t)i);
        if (tt_bits(buf[i]) != tt_bits(w)) {
            fail("%s: float %td relative to out is %a, want %a", what, (ptrdiff_t)i - (ptrdiff_t)at,
                 (double)buf[i], (double)w);
            return;
        }
    }
}

static void test_large(tmk_isa isa, const basis_case *bc, tt_rng *r, int spec)
{
    cur_basis = bc->name;
    cur_test = "the large-n test";
    /* Past TMK_STREAM_MIN_N (2^21 in kernels/kernel_abi.h), with an output one float off a 64-byte
     * boundary so the kernels must peel a head before their aligned non-temporal stores. */
    const size_t n = ((size_t)1 << 21) + 37, pat = 1024;
    case_t cs;
    case_alloc(&cs, pat / NGEN);
    case_fill(r, &bc->b, &cs);
    const size_t np = cs.n;
    outs_t o;
    outs_alloc(&o, np);
    tmk_lut *none[NENT] = {NULL};
    eval_all(&bc->b, &cs, none, &o);
    check_outputs(isa, spec, &cs, none, &o, spec ? NULL : &o);
    float *t = xcalloc(n, sizeof(float)), *k[4], *buf = NULL;
    for (int j = 0; j < 4; j++) k[j] = xcalloc(n, sizeof(float));
    for (size_t i = 0; i < n; i++) {
        t[i] = cs.t[i % np];
        for (int j = 0; j < 4; j++) k[j][i] = cs.k[0][j][i % np];
    }
    if (posix_memalign((void **)&buf, 64, (n + 2 * 64) * sizeof(float))) exit(1);
    float *out = buf + 64 + 1;
    fill_canary(buf, n + 2 * 64);
    tmk_knots_f32 kk = {{k[0], k[1], k[2], k[3]}};
    EXPECT_OK(tmk_eval_f32(&bc->b, t, kk, out, n));
    char what[96];
    snprintf(what, sizeof what, "direct n=%zu specialize=%d", n, spec);
    check_tiled(what, buf, n + 2 * 64, 65, n, o.dir[0], np);
    free(buf);
    /* Batched, 4 channels past TMK_STREAM_MIN_N channel-samples: outputs at one common distance
     * from a vector boundary take the streaming passes (after a shared head), outputs at
     * different distances the plain ones; each channel must equal the checked 4-channel result
     * of the pattern (the same kernel kind) bit for bit, and nothing around it may change. */
    const size_t nb = ((size_t)1 << 19) + 37, pad = 64;
    float *kc[4][4], *ob[4];
    for (int c = 0; c < 4; c++) {
        for (int j = 0; j < 4; j++) {
            kc[c][j] = xcalloc(nb, sizeof(float));
            for (size_t i = 0; i < nb; i++) kc[c][j][i] = cs.k[c][j][i % np];
        }
        if (posix_memalign((void **)&ob[c], 64, (nb + 2 * pad) * sizeof(float))) exit(1);
    }
    tmk_knots_f32 chs[4];
    for (int c = 0; c < 4; c++)
        for (int j = 0; j < 4; j++) chs[c].k[j] = kc[c][j];
    for (int layout = 0; layout < 2; layout++) {
        float *outs[4];
        size_t at[4];
        for (int c = 0; c < 4; c++) {
            at[c] = pad + 1 + (layout ? (size_t)c : 0); /* layout 1: four different alignments */
            fill_canary(ob[c], nb + 2 * pad);
            outs[c] = ob[c] + at[c];
        }
        EXPECT_OK(tmk_eval_batched_f32(&bc->b, t, chs, outs, 4, nb));
        for (int c = 0; c < 4; c++) {
            snprintf(what, sizeof what, "batched 4 ch n=%zu layout %d specialize=%d: channel %d", nb, layout, spec, c);
            check_tiled(what, ob[c], nb + 2 * pad, at[c], nb, o.bat[3][c], np);
        }
    }
    for (int c = 0; c < 4; c++) {
        for (int j = 0; j < 4; j++) free(kc[c][j]);
        free(ob[c]);
    }
    free(t);
    for (int j = 0; j < 4; j++) free(k[j]);
    outs_free(&o);
    case_free(&cs);
}

/* ---- the table's interpolation error bound ------------------------------------------------------- */

static double worst_honest[NENT], worst_tight[NENT];

/* max_j |w_j(t) - lerp of the exact rows around t| in long double. */
static long double interp_err(const tmk_basis *m, size_t e, long double t)
{
    size_t i = (size_t)(t * (long double)(e - 1));
    if (i > e - 2) i = e - 2;
    const long double t0 = (long double)i / (long double)(e - 1);
    const long double t1 = (long double)(i + 1) / (long double)(e - 1);
    long double w[4], w0[4], w1[4], s[4];
    weights_ld(m, t, w, s);
    weights_ld(m, t0, w0, s);
    weights_ld(m, t1, w1, s);
    const long double f = (t - t0) / (t1 - t0);
    long double mx = 0.0L;
    for (int j = 0; j < 4; j++) mx = fmaxl(mx, fabsl(w[j] - (w0[j] + f * (w1[j] - w0[j]))));
    return mx;
}

static void test_lut_bound(const basis_case *bc, tmk_lut *const luts[NENT], tt_rng *r, double scale)
{
    cur_basis = bc->name;
    const tmk_basis *m = &bc->b;
    /* w_j'' = 6 M_0j t + 2 M_1j is linear in t, so its largest magnitude on [0,1] is at an end. */
    long double w2 = 0.0L, cmax = 0.0L;
    for (int j = 0; j < 4; j++) {
        w2 = fmaxl(w2, fabsl(2.0L * m->m[1][j]));
        w2 = fmaxl(w2, fabsl(6.0L * m->m[0][j] + 2.0L * m->m[1][j]));
        cmax = fmaxl(cmax, colabs(m, j));
    }
    const int nrand = (int)(256 * scale) + 8;
    for (int e = 0; e < NENT; e++) {
        if (!luts[e]) continue;
        const size_t ent = lut_sizes[e];
        if (tmk_lut_entries(luts[e]) != ent)
            fail("tmk_lut_entries = %zu, want %zu", tmk_lut_entries(luts[e]), ent);
        const long double E = tmk_lut_weight_error(luts[e]);
        const long double h = 1.0L / (long double)(ent - 1);
        const long double classic = h * h / 8.0L * w2;
        if (!(E >= 0.0L) || !isfinite((double)E)) {
            fail("tmk_lut_weight_error(%zu entries) = %Lg", ent, E);
            continue;
        }
        /* Largest interpolation error: midpoints of the end intervals (where |w''| peaks), random
         * points and random midpoints. */
        long double meas = 0.0L;
        for (size_t q = 0; q < 3 && q < ent - 1; q++) {
            meas = fmaxl(meas, interp_err(m, ent, ((long double)q + 0.5L) * h));
            meas = fmaxl(meas, interp_err(m, ent, 1.0L - ((long double)q + 0.5L) * h));
        }
        for (int q = 0; q < nrand; q++) {
            meas = fmaxl(meas, interp_err(m, ent, (long double)tt_unit(r)));
            const size_t iv = tt_below(r, (uint32_t)(ent - 1));
            meas = fmaxl(meas, interp_err(m, ent, ((long double)iv + 0.5L) * h));
        }
        const long double slack = LD_SLACK * cmax;
        if (!(meas <= E + slack))
            fail("table %zu entries: measured interpolation error %Lg > tmk_lut_weight_error %Lg", ent,
                 meas, E);
        if (!(E <= 1.5L * classic))
            fail("table %zu entries: tmk_lut_weight_error %Lg > 1.5 h^2/8 max|w''| = %Lg", ent, E,
                 1.5L * classic);
        if (E > 0.0L) worst_honest[e] = fmax(worst_honest[e], (double)(meas / E));
        if (classic > 0.0L) worst_tight[e] = fmax(worst_tight[e], (double)(E / classic));
    }
}

/* ---- driver ----------------------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    const char *want = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--isa") == 0 && i + 1 < argc) {
            want = argv[++i];
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            i++;
        } else {
            fprintf(stderr, "usage: check [--isa scalar|sse2|avx2|avx512|neon] [--seed N]\n");
            return 2;
        }
    }
    const uint64_t seed = tt_seed(argc, argv);
    const double scale = tt_scale();
    ld_slack = 64.0L * tt_ld_epsilon();
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fault;
    sigaction(SIGSEGV, &sa, NULL);
    sigaction(SIGBUS, &sa, NULL);
    printf("check: seed %llu (repeat with TMK_SEED=%llu or --seed %llu), scale %g\n",
           (unsigned long long)seed, (unsigned long long)seed, (unsigned long long)seed, scale);

    /* tmk's availability against this program's own detection: a wrong "unavailable" must fail,
     * never turn into a skip. */
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        const int expect = tt_in_list(TMK_TEST_BUILT, (tmk_isa)i) && tt_cpu_has((tmk_isa)i);
        if (tmk_isa_available((tmk_isa)i) != expect)
            fail("tmk_isa_available(%s) = %d, but built in (%s) and CPU support give %d",
                 tt_isa_names[i], tmk_isa_available((tmk_isa)i), TMK_TEST_BUILT, expect);
    }
    tmk_isa run[TMK_ISA_COUNT];
    int nrun = 0;
    if (want) {
        const tmk_isa isa = tt_isa_parse(want);
        if (isa == TMK_ISA_COUNT) {
            fprintf(stderr, "check: unknown ISA '%s'\n", want);
            return 2;
        }
        if (!tmk_isa_available(isa)) {
            if (isa == TMK_ISA_SCALAR || failures) {
                fprintf(stderr, "check: %s is not available: FAIL\n", want);
                return 1;
            }
            printf("check: %s cannot run on this machine: SKIP\n", want);
            return 77;
        }
        run[nrun++] = isa;
    } else {
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (tmk_isa_available((tmk_isa)i)) run[nrun++] = (tmk_isa)i;
    }

    tt_rng rng;
    tt_rng_seed(&rng, seed);
    make_bases(&rng);
    const size_t per_gen = (size_t)(256 * scale) < 16 ? 16 : (size_t)(256 * scale);

    for (int b = 0; b < nbases; b++) {
        const basis_case *bc = &bases[b];
        cur_basis = bc->name;
        tt_rng r = rng; /* every basis starts its own stream, so a failure reproduces alone */
        tt_rng_seed(&r, seed ^ ((uint64_t)(b + 1) << 40));
        case_t cs;
        case_alloc(&cs, per_gen);
        case_fill(&r, &bc->b, &cs);
        tmk_lut *luts[NENT] = {NULL};
        for (int e = 0; e < NENT; e++) {
            if ((e == E_4096 && !bc->lut_4096) || (e == E_BIG && !bc->lut_big)) continue;
            if (e == E_BIG && scale < 0.5 && strcmp(bc->name, "catmull_rom") != 0) continue;
            tmk_status s = tmk_lut_create(&bc->b, lut_sizes[e], &luts[e]);
            if (s != TMK_OK) fail("tmk_lut_create(%zu) = %d", lut_sizes[e], (int)s);
        }
        test_lut_bound(bc, luts, &r, scale);
        outs_t o[2], other;
        outs_alloc(&o[0], cs.n);
        outs_alloc(&o[1], cs.n);
        outs_alloc(&other, cs.n);
        const tmk_kind kind = tmk_basis_kind(&bc->b);
        for (int q = 0; q < nrun; q++) {
            const tmk_isa isa = run[q];
            cur_isa = tmk_isa_name(isa);
            EXPECT_OK(tmk_isa_select(isa));
            if (tmk_isa_active() != isa) fail("tmk_isa_active() = %d after selecting %d", (int)tmk_isa_active(), (int)isa);
            /* Everything with the general kernels, then with the basis's own kind (every call
             * here is past TMK_SPECIALIZE_MIN_N). */
            for (int spec = 0; spec < 2; spec++) {
                tmk_specialize(spec);
                cur_test = "the accuracy cases";
                eval_all(&bc->b, &cs, luts, &o[spec]);
                check_outputs(isa, spec, &cs, luts, &o[spec], &o[0]);
                /* The other ISAs of the same fusedness must give the same bits. */
                for (int y = 0; y < TMK_ISA_COUNT; y++) {
                    if (y == (int)isa || !tmk_isa_available((tmk_isa)y) ||
                        tt_isa_fused((tmk_isa)y) != tt_isa_fused(isa))
                        continue;
                    EXPECT_OK(tmk_isa_select((tmk_isa)y));
                    eval_all(&bc->b, &cs, luts, &other);
                    EXPECT_OK(tmk_isa_select(isa));
                    compare_outs(isa, (tmk_isa)y, &cs, &o[spec], &other, luts);
                }
                test_nonfinite(bc, &r, spec);
                if (b == 1) test_large(isa, bc, &r, spec);
            }
            /* tmk.h: the quadratic and linear kinds equal the general kernel bit for bit (finite
             * t); the table has no kinds. */
            if (kind == TMK_KIND_QUADRATIC || kind == TMK_KIND_LINEAR) {
                for (int c = 0; c < MAXCH; c++)
                    same_bits("quadratic/linear kind vs general, direct", &cs, c, o[1].dir[c], o[0].dir[c], cs.n, TMK_ISA_COUNT);
                for (int s2 = 0; s2 < NCHSETS; s2++)
                    for (size_t c = 0; c < chsets[s2]; c++)
                        same_bits("quadratic/linear kind vs general, batched", &cs, (int)c, o[1].bat[s2][c],
                                  o[0].bat[s2][c], cs.n, TMK_ISA_COUNT);
            }
            for (int e = 0; e < NENT; e++)
                if (luts[e]) same_bits("table with specialisation on vs off", &cs, 0, o[1].lut[e], o[0].lut[e], cs.n, TMK_ISA_COUNT);
            if (b == 1 || b == nbases - 6) test_lengths(isa, bc, &r);
            tmk_specialize(1);
            cur_basis = bc->name;
        }
        outs_free(&o[0]);
        outs_free(&o[1]);
        outs_free(&other);
        for (int e = 0; e < NENT; e++) tmk_lut_destroy(luts[e]);
        case_free(&cs);
    }
    cur_isa = "-";
    cur_basis = "-";

    printf("check: %d bases x %zu samples (%zu per generator) x %d knot sets\n", nbases,
           per_gen * NGEN + CASE_TAIL, per_gen, MAXCH);
    for (int q = 0; q < nrun; q++) {
        const tmk_isa isa = run[q];
        printf("  %-7s (%s)\n", tmk_isa_name(isa), tt_isa_fused(isa) ? "fused" : "unfused");
        for (int spec = 0; spec < 2; spec++)
            for (int s = 0; s < NSTRAT; s++) {
                if (spec && (s == S_REF || s == S_TABLE)) continue; /* no kinds */
                const stat_t *st = &stats[isa][spec][s];
                printf("    %-9s %-11s max |err| %.4f of the bound over %llu values", strat_names[s],
                       spec ? "specialised" : "general", st->max_ratio, st->count);
                printf("\n");
            }
        printf("    table per entry count:");
        for (int e = 0; e < NENT; e++)
            printf(" %zu: %.4f%s", lut_sizes[e], tstats[isa][e].max_ratio, e + 1 < NENT ? "," : "\n");
        if (bitwise_compared[isa])
            printf("    %llu values equal bit for bit to the other %s ISAs\n", bitwise_compared[isa],
                   tt_isa_fused(isa) ? "fused" : "unfused");
    }
    printf("  table bound: measured/E and E/(h^2/8 max|w''|), worst over the bases:\n   ");
    for (int e = 0; e < NENT; e++)
        printf(" %zu: %.3f %.3f%s", lut_sizes[e], worst_honest[e], worst_tight[e], e + 1 < NENT ? ";" : "\n");
    if (failures) {
        printf("check: %ld failures (seed %llu)\n", failures, (unsigned long long)seed);
        return 1;
    }
    printf("check: ok\n");
    return 0;
}
