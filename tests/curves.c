/* curves.c -- checkasm-style test of the float64 entry points and of whole splines (f32 and f64) on every ISA against long double. */
/*
 * Usage: curves [--isa NAME] [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE, TMK_TEST_GUARD)
 * With --isa, that ISA runs, followed by the other available ISAs of its fusedness group, whose
 * results must agree bit for bit; without it every available ISA runs. Exit 0 pass, 1 fail, 77
 * when the named ISA cannot run here.
 *
 * The checks are written once in curves_tmpl.h and included for float and for double, each with
 * its contract from tmk.h: 2^-20 / 2^-49 for direct, batched, reference and splines, the table's
 * E * K + 2^-19 / 2^-48 A, sampling's extra 2^-21 / 2^-50 A, and the underflow term U with 2^-140
 * / 2^-1060. Exact values are computed in long double (64 mantissa bits on x86, 113 on aarch64),
 * whose own rounding is allowed as 64 ulps of the sum of |terms|. Spline parameters are checked
 * against an independent evaluation: clamp u to [0, nseg], s = min(floor(u), nseg - 1), t = u - s.
 * Everything runs with tmk_specialize(0) and (1); calls below TMK_SPECIALIZE_MIN_N must equal the
 * general kernel's results, batched ones the single-channel ones bit for bit; past it the basis's
 * own kind must run (cardinal, B-spline, Bezier and Hermite round some of 1000 samples differently
 * from the general kernel; quadratic and linear equal it). Each built-in kind's matrix with one
 * entry moved by one ulp must take the general kernel (equal bits with specialisation on and off)
 * and meet the bound.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <signal.h>
#include <sys/mman.h>
#define TT_WANT_FAIL
#include "testutil.h"

#define EXPECT_OK(call)                                                                      \
    do {                                                                                     \
        tmk_status s_ = (call);                                                              \
        if (s_ != TMK_OK) fail("%s:%d: %s returned %d (%s)", __FILE__, __LINE__, #call, (int)s_, \
                               tmk_status_string(s_));                                       \
    } while (0)

static void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (!p) {
        fprintf(stderr, "curves: out of memory\n");
        exit(1);
    }
    return p;
}

/* w_j(t) = sum_r t^(3-r) M_rj and s_j = sum_r |t|^(3-r) |M_rj| in long double. */
static void weights_ld(const tmk_basis *m, long double t, long double w[4], long double s[4])
{
    const long double a = fabsl(t);
    const long double p[4] = {t * t * t, t * t, t, 1.0L}, q[4] = {a * a * a, a * a, a, 1.0L};
    for (int j = 0; j < 4; j++) {
        w[j] = s[j] = 0.0L;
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
static long double ld_slack;
static int f64_values = 1; /* main clears it where long double cannot resolve the f64 bound */

/* Arrays that end (or start) at an inaccessible page; TMK_TEST_GUARD=0 keeps them away from it. */
typedef struct guard_t { char *map; size_t len; char *begin, *end; } guard_t;
static int guard_on = 1;
static void guard_init(guard_t *g, size_t bytes)
{
    const size_t page = (size_t)sysconf(_SC_PAGESIZE), body = (bytes + 8192 + page - 1) / page * page;
    g->len = body + 2 * page;
    g->map = mmap(NULL, g->len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (g->map == MAP_FAILED || mprotect(g->map, page, PROT_NONE) || mprotect(g->map + page + body, page, PROT_NONE)) {
        perror("curves: mmap");
        exit(1);
    }
    g->begin = g->map + page;
    g->end = g->map + page + body;
}
static void guard_free(guard_t *g) { munmap(g->map, g->len); }

/* Bit-for-bit agreement within a fusedness group: the first ISA of each group to produce a
 * result (by key) stores it, the others must match it. */
typedef struct rec_t { char key[160]; int fused; void *data; size_t bytes; } rec_t;
static rec_t *recs;
static size_t nrecs, caprecs;
static int cur_fused;
static unsigned long long group_compared;
static void group_record(const char *key, const void *data, size_t bytes)
{
    for (size_t i = 0; i < nrecs; i++)
        if (recs[i].fused == cur_fused && strcmp(recs[i].key, key) == 0) {
            if (recs[i].bytes != bytes || memcmp(recs[i].data, data, bytes) != 0)
                fail("%s: differs from the other %s ISA's bits", key, cur_fused ? "fused" : "unfused");
            group_compared += bytes;
            return;
        }
    if (nrecs == caprecs) {
        caprecs = caprecs ? 2 * caprecs : 256;
        recs = realloc(recs, caprecs * sizeof *recs);
        if (!recs) exit(1);
    }
    rec_t *r = &recs[nrecs++];
    snprintf(r->key, sizeof r->key, "%s", key);
    r->fused = cur_fused;
    r->bytes = bytes;
    r->data = xcalloc(bytes, 1);
    memcpy(r->data, data, bytes);
}

#define R float
#define SFX f32
#define RK tmk_knots_f32
#define R_EPS 0x1p-20L
#define R_LUT 0x1p-19L
#define R_SMP 0x1p-21L
#define R_UND 0x1p-140L
#define R_MINSUB 0x1p-149
#define R_VALUES 1 /* any long double (>= 53 bits) resolves 2^-20 */
#define C_NEXT nextafterf
#include "curves_tmpl.h"
#undef R
#undef SFX
#undef RK
#undef R_EPS
#undef R_LUT
#undef R_SMP
#undef R_UND
#undef R_MINSUB
#undef R_VALUES
#undef C_NEXT
#define R double
#define SFX f64
#define RK tmk_knots_f64
#define R_EPS 0x1p-49L
#define R_LUT 0x1p-48L
#define R_SMP 0x1p-50L
#define R_UND 0x1p-1060L
#define R_MINSUB 0x1p-1074
#define R_VALUES f64_values
#define C_NEXT nextafter
#include "curves_tmpl.h"

/* ---- bases: one of each kernel kind, a non-kind cardinal, a near miss, a random matrix -------- */

typedef struct basis_case { char name[40]; tmk_basis b; size_t step; } basis_case;
static basis_case bases[20];
static int nbases;
static void add(const char *name, tmk_basis b, size_t step)
{
    snprintf(bases[nbases].name, sizeof bases[nbases].name, "%s", name);
    bases[nbases].b = b;
    bases[nbases++].step = step;
}
static void make_bases(tt_rng *r)
{
    tmk_basis b = tmk_basis_bezier(), c = tmk_basis_catmull_rom(), s = tmk_basis_bspline();
    add("bezier", b, 3);
    add("catmull_rom", c, 1);
    add("cardinal(0.25)", tmk_basis_cardinal(0.25), 1);
    add("cardinal(-1)", tmk_basis_cardinal(-1.0), 1);
    add("cardinal(1.5)", tmk_basis_cardinal(1.5), 1);
    add("bspline", s, 1);
    add("hermite", tmk_basis_hermite(), 1);
    add("d/catmull_rom", tmk_basis_derivative(&c), 1);
    add("d/bezier", tmk_basis_derivative(&b), 3);
    tmk_basis d2 = tmk_basis_derivative(&s);
    add("d2/bspline", tmk_basis_derivative(&d2), 1);
    tmk_basis near = c;
    near.m[1][2] = nextafter(near.m[1][2], 0.0);
    add("catmull_rom-1ulp", near, 1);
    tmk_basis rm;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rm.m[i][j] = tt_below(r, 5) ? ldexp((double)(tt_next(r) >> 11) * 0x1p-53 - 0.5, 3) : 0.0;
    add("random", rm, 3);
}

int main(int argc, char **argv)
{
    const char *want;
    if (tt_isa_args(argc, argv, "curves", &want, &guard_on)) return 2;
    const uint64_t seed = tt_seed(argc, argv);
    const double scale = tt_scale();
    ld_slack = 64.0L * tt_ld_epsilon();
    printf("curves: seed %llu (repeat with TMK_SEED=%llu), scale %g\n", (unsigned long long)seed,
           (unsigned long long)seed, scale);
    if (tt_ld_epsilon() > 0x1p-60L) {
        /* valgrind runs x87 long double in 64 bits: keep every other check (bits between paths
         * and ISAs, NaN rules, guards, writes, statuses) so memcheck still sees every f64 path. */
        f64_values = 0;
        printf("curves: long double has %d bits here, too few for the f64 bound: f64 values are not "
               "compared with the exact ones in this run\n", -ilogbl(tt_ld_epsilon()) + 1);
    }

    tmk_isa run[TMK_ISA_COUNT];
    int nrun = 0;
    const int st = tt_isa_group("curves", want, run, &nrun);
    if (st >= 0) return st;
    tt_rng rng;
    tt_rng_seed(&rng, seed);
    make_bases(&rng);
    const size_t nd = (size_t)(500 * scale) < 300 ? 300 : (size_t)(500 * scale);
    const size_t nu = (size_t)(400 * scale) < 200 ? 200 : (size_t)(400 * scale);
    static const size_t pers[] = {1, 2, 3, 7, 16, 256, 4096, 65536};
    double w_dir[2] = {0}, w_spl[2] = {0}, w_smp[2] = {0};

    for (int q = 0; q < nrun; q++) {
        const tmk_isa isa = run[q];
        cur_isa = tmk_isa_name(isa);
        cur_fused = tt_isa_fused(isa);
        EXPECT_OK(tmk_isa_select(isa));
        for (int spec = 0; spec < 2; spec++) {
            tmk_specialize(spec);
            for (int b = 0; b < nbases; b++) {
                const basis_case *bc = &bases[b];
                tt_rng r;
                tt_rng_seed(&r, seed ^ ((uint64_t)(b + 1) << 40) ^ (uint64_t)spec << 52);
                tmk_lut *lut = NULL;
                EXPECT_OK(tmk_lut_create(&bc->b, 1000, &lut));
                char key[80];
                /* f32 and f64 direct, batched, table, reference */
                {
                    dcase_f32 d;
                    dcase_fill_f32(&d, &r, nd);
                    float *w[2] = {xcalloc(nd, sizeof(float)), xcalloc(nd, sizeof(float))};
                    snprintf(key, sizeof key, "f32 %.40s p%d", bc->name, spec);
                    tmk_specialize(0);
                    direct_suite_f32(&bc->b, &d, lut, 0, key, w[0], &w_dir[0]);
                    tmk_specialize(1);
                    direct_suite_f32(&bc->b, &d, lut, 1, key, w[1], &w_dir[0]);
                    tmk_specialize(spec);
                    {
                        const tmk_kind k = tmk_basis_kind(&bc->b);
                        const int structural = k == TMK_KIND_GENERAL || k == TMK_KIND_QUADRATIC || k == TMK_KIND_LINEAR;
                        /* tmk.h: the quadratic and linear kinds equal the general kernel; the others
                         * restructure the formula, so some of these samples must round differently
                         * (else the kind's kernel never ran). */
                        if (structural != same_f32(w[0], w[1], nd))
                            fail("f32 %s (kind %s): specialised direct results %s the general kernel's", bc->name,
                                 tmk_kind_name(k), structural ? "differ from" : "equal bit for bit");
                    }
                    direct_lengths_f32(&bc->b, &d, w, spec, key);
                    direct_nan_f32(&bc->b, &d, lut, w[spec], key);
                    free(w[0]);
                    free(w[1]);
                    dcase_free_f32(&d);
                }
                {
                    dcase_f64 d;
                    dcase_fill_f64(&d, &r, nd);
                    double *w[2] = {xcalloc(nd, sizeof(double)), xcalloc(nd, sizeof(double))};
                    snprintf(key, sizeof key, "f64 %.40s p%d", bc->name, spec);
                    tmk_specialize(0);
                    direct_suite_f64(&bc->b, &d, lut, 0, key, w[0], &w_dir[1]);
                    tmk_specialize(1);
                    direct_suite_f64(&bc->b, &d, lut, 1, key, w[1], &w_dir[1]);
                    tmk_specialize(spec);
                    {
                        const tmk_kind k = tmk_basis_kind(&bc->b);
                        const int structural = k == TMK_KIND_GENERAL || k == TMK_KIND_QUADRATIC || k == TMK_KIND_LINEAR;
                        /* tmk.h: the quadratic and linear kinds equal the general kernel; the others
                         * restructure the formula, so some of these samples must round differently
                         * (else the kind's kernel never ran). */
                        if (structural != same_f64(w[0], w[1], nd))
                            fail("f64 %s (kind %s): specialised direct results %s the general kernel's", bc->name,
                                 tmk_kind_name(k), structural ? "differ from" : "equal bit for bit");
                    }
                    direct_lengths_f64(&bc->b, &d, w, spec, key);
                    direct_nan_f64(&bc->b, &d, lut, w[spec], key);
                    free(w[0]);
                    free(w[1]);
                    dcase_free_f64(&d);
                }
                tmk_lut_destroy(lut);
                /* splines: step 1 for every basis, the basis's own step too (3 for Bezier chains) */
                for (int st = 0; st < 2; st++) {
                    const size_t step = st ? bc->step : 1;
                    if (st && step == 1) continue;
                    snprintf(key, sizeof key, "f32 %.40s p%d", bc->name, spec);
                    spline_suite_f32(&bc->b, step, 4 + 9 * step, &r, nu, spec, key, &w_spl[0]);
                    spline_suite_f32(&bc->b, step, 4 + 1 * step, &r, nu, spec, key, &w_spl[0]);
                    spline_lengths_f32(&bc->b, step, &r, spec, key);
                    snprintf(key, sizeof key, "f64 %.40s p%d", bc->name, spec);
                    spline_suite_f64(&bc->b, step, 4 + 9 * step, &r, nu, spec, key, &w_spl[1]);
                    spline_suite_f64(&bc->b, step, 4 + 1 * step, &r, nu, spec, key, &w_spl[1]);
                    spline_lengths_f64(&bc->b, step, &r, spec, key);
                    /* sampling has no kinds: once, with specialisation on; the largest counts for a few bases */
                    if (spec == 0) continue;
                    for (size_t p = 0; p < sizeof pers / sizeof pers[0]; p++) {
                        const size_t per = pers[p];
                        if ((per >= 4096 && !(b == 0 || b == 1 || b == nbases - 1)) || (per >= 65536 && b != 1)) continue;
                        const size_t nseg = per >= 65536 ? 2 : per >= 4096 ? 3 : 9;
                        snprintf(key, sizeof key, "f32 %.40s p%d", bc->name, spec);
                        sample_suite_f32(&bc->b, step, nseg, per, &r, key, &w_smp[0]);
                        snprintf(key, sizeof key, "f64 %.40s p%d", bc->name, spec);
                        sample_suite_f64(&bc->b, step, nseg, per, &r, key, &w_smp[1]);
                    }
                }
            }
            if (spec == 1)
                for (int b = 0; b < nbases; b++) {
                    const tmk_kind k = tmk_basis_kind(&bases[b].b);
                    if (k == TMK_KIND_GENERAL || k == TMK_KIND_QUADRATIC || k == TMK_KIND_LINEAR) continue;
                    tt_rng r;
                    tt_rng_seed(&r, seed ^ ((uint64_t)(b + 1) << 44));
                    char key[80];
                    snprintf(key, sizeof key, "f32 %.40s", bases[b].name);
                    near_miss_f32(&bases[b].b, key, &r, &w_dir[0]);
                    snprintf(key, sizeof key, "f64 %.40s", bases[b].name);
                    near_miss_f64(&bases[b].b, key, &r, &w_dir[1]);
                }
            /* Long splines: 2^16 + 1 segments (a float u resolves 2^-8 there; the exact value is
             * taken at the float u given) and 2^17 + 1 for f64. */
            tt_rng r;
            tt_rng_seed(&r, seed ^ 0xabcdefull ^ (uint64_t)spec << 52);
            spline_suite_f32(&bases[1].b, 1, ((size_t)1 << 16) + 4, &r, 4 * nu, spec, "f32 long catmull_rom", &w_spl[0]);
            spline_suite_f32(&bases[0].b, 3, 3 * ((size_t)1 << 16) + 4, &r, 4 * nu, spec, "f32 long bezier", &w_spl[0]);
            spline_suite_f64(&bases[1].b, 1, ((size_t)1 << 17) + 4, &r, 4 * nu, spec, "f64 long catmull_rom", &w_spl[1]);
        }
        tmk_specialize(1);
    }
    printf("curves: %d bases on", nbases);
    for (int q = 0; q < nrun; q++) printf(" %s", tmk_isa_name(run[q]));
    printf("; worst |err|/bound f32/f64: direct+batched+table %.3f/%.3f, spline %.3f/%.3f, sample %.3f/%.3f;"
           " %llu bytes compared within fusedness groups\n",
           w_dir[0], w_dir[1], w_spl[0], w_spl[1], w_smp[0], w_smp[1], group_compared);
    if (failures) {
        printf("curves: %ld failures (seed %llu)\n", failures, (unsigned long long)seed);
        return 1;
    }
    printf("curves: ok\n");
    return 0;
}
