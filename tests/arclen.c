/* arclen.c -- arc length and constant-speed sampling on every ISA and both precisions, against an independent long double quadrature and root finder. */
/*
 * Usage: arclen [--isa NAME] [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE, TMK_TEST_GUARD)
 * With --isa, that ISA runs, then the other available ISAs of its fusedness group, whose results
 * must agree bit for bit; exit 0 pass, 1 fail, 77 when the named ISA cannot run here.
 *
 * Curves of every kind and end, dims 1 to 16, from float and from double points (jagged random
 * points, random walks, smooth paths, a cusp, isolated zero speed in one dimension, a segment
 * that stands still, all points equal, one long curve), each in both precisions: tmk_curve_length,
 * length_at and u_at_length on parameters at the ends, joints, outside, infinite, NaN and at
 * random (sorted and not), in place too, on arrays that end at a guard page; sample_by_length for
 * several sizes, orders and layouts, bit for bit tmk_curve_eval at u_at_length's u for the
 * kernel's targets, and within the bound of the exact curve at the exact root, padding untouched.
 * Every bound is contract.h's; the exact values are arclen_ref.h's, which never calls tmk. Bad
 * inputs give their status in tmk.h's order and write nothing.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <signal.h>
#include <sys/mman.h>
#define TT_WANT_FAIL
#include "testutil.h"
#include "contract.h"
#include "arclen_ref.h"

static tmk_isa run[TMK_ISA_COUNT];
static int nrun, guard_on = 1;
static double worst[2][TC_NPATHS];
static long checked[2][TC_NPATHS];

static void check_ok(const char *what, tmk_status st)
{
    if (st != TMK_OK) fail("%s: a call returned %s", what, tmk_status_string(st));
}

static int same_bits(const void *a, const void *b, size_t n) { return n == 0 || memcmp(a, b, n) == 0; }

static void select_isa(tmk_isa isa)
{
    if (tmk_isa_select(isa) != TMK_OK) fail("tmk_isa_select(%s) failed", tmk_isa_name(isa));
    cur_isa = tmk_isa_name(isa);
}

/* One result against the contract: NaN rules always, values where long double resolves them. */
static void note(tc_prec p, tc_path path, const char *what, size_t i, long double in, long double got,
                 const tc_expect *e)
{
    static const char *const names[TC_NPATHS] = {[TC_ARCLEN_LENGTH] = "length", [TC_ARCLEN_AT] = "length_at",
                                                 [TC_ARCLEN_U] = "u_at_length", [TC_ARCLEN_SAMPLE] = "sample_by_length"};
    if (!e->nan && !tc_ld_resolves(p)) return;
    checked[p][path]++;
    if (!tc_ok(got, e)) {
        fail("%s %s %s [%zu] in %La: got %La, exact %La, |err| %Lg, bound %Lg", what, p == TC_F32 ? "f32" : "f64",
             names[path], i, in, got, e->exact, fabsl(got - e->exact), e->bound);
        return;
    }
    if (e->applies && !e->nan && e->bound > e->slack) { /* (length 0: the slack is all there is) */
        const double r = (double)tc_ratio(got, e);
        if (r > worst[p][path]) worst[p][path] = r;
    }
}

/* Memory whose end touches an inaccessible page (or plain memory with TMK_TEST_GUARD=0). */
static size_t page_size(void) { return (size_t)sysconf(_SC_PAGESIZE); }
static void *guard_alloc(size_t bytes)
{
    if (!guard_on) return calloc(1, bytes);
    const size_t pg = page_size(), np = (bytes + pg - 1) / pg + 1;
    char *m = mmap(NULL, np * pg, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED || mprotect(m + (np - 1) * pg, pg, PROT_NONE)) abort();
    return m + (np - 1) * pg - bytes;
}
static void guard_free(void *p, size_t bytes)
{
    if (!guard_on) {
        free(p);
        return;
    }
    const size_t pg = page_size(), np = (bytes + pg - 1) / pg + 1;
    char *end = (char *)p + bytes;
    munmap(end - (np - 1) * pg, np * pg);
}

#define R float
#define SFX f32
#define PREC TC_F32
#include "arclen_tmpl.h"
#undef R
#undef SFX
#undef PREC
#define R double
#define SFX f64
#define PREC TC_F64
#include "arclen_tmpl.h"
#undef R
#undef SFX
#undef PREC

/* ---- the curves -------------------------------------------------------------------------------- */

typedef enum { G_IID, G_WALK, G_SMOOTH, G_EQUAL, G_STILL, G_FIXED } gen;
typedef struct acase {
    const char *name;
    tmk_curve_kind kind;
    tmk_curve_ends ends;
    double alpha;
    size_t dim, n, step;
    gen g;
    const double *fixed; /* G_FIXED: n * dim coordinates */
} acase;

static const double cusp_pts[] = {0, 0, 2, 2, 0, 2, 2, 0};       /* C'(1/2) = 0: a cusp */
static const double zero1d_pts[] = {-1, 1, -1, 1};             /* (2t - 1)^3: v = 6 (2t - 1)^2 */
static const double kink1d_pts[] = {0, 1, 1, 0};               /* 3t (1 - t): v = |3 - 6t| */
static tmk_basis rand_basis;

static const acase cases[] = {
    {"catmull-rom a=0.5 open walk dim 3", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, 3, 40, 1, G_WALK, NULL},
    {"catmull-rom a=0.5 closed iid dim 2", TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 0.5, 2, 12, 1, G_IID, NULL},
    {"catmull-rom a=1 through iid dim 3", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 1.0, 3, 9, 1, G_IID, NULL},
    {"catmull-rom a=0 open iid dim 1", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.0, 1, 10, 1, G_IID, NULL},
    {"catmull-rom a=0 through walk dim 4", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 0.0, 4, 7, 1, G_WALK, NULL},
    {"catmull-rom a=0.5 open iid dim 7", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, 7, 8, 1, G_IID, NULL},
    {"catmull-rom a=0.25 closed walk dim 16", TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 0.25, 16, 6, 1, G_WALK, NULL},
    {"catmull-rom a=0.5 through smooth dim 3", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 0.5, 3, 30, 1, G_SMOOTH, NULL},
    {"catmull-rom a=0.5 through 2 points", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 0.5, 3, 2, 1, G_IID, NULL},
    {"bezier open iid dim 2", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 2, 10, 1, G_IID, NULL},
    {"bezier closed iid dim 3", TMK_CURVE_BEZIER, TMK_ENDS_CLOSED, 0, 3, 9, 1, G_IID, NULL},
    {"bezier cusp dim 2", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 2, 4, 1, G_FIXED, cusp_pts},
    {"bezier isolated zero speed dim 1", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 1, 4, 1, G_FIXED, zero1d_pts},
    {"bezier reversal dim 1", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 1, 4, 1, G_FIXED, kink1d_pts},
    {"hermite open iid dim 3", TMK_CURVE_HERMITE, TMK_ENDS_OPEN, 0, 3, 8, 1, G_IID, NULL},
    {"hermite closed iid dim 2", TMK_CURVE_HERMITE, TMK_ENDS_CLOSED, 0, 2, 6, 1, G_IID, NULL},
    {"bspline open iid dim 3", TMK_CURVE_BSPLINE, TMK_ENDS_OPEN, 0, 3, 10, 1, G_IID, NULL},
    {"bspline through walk dim 2", TMK_CURVE_BSPLINE, TMK_ENDS_THROUGH, 0, 2, 9, 1, G_WALK, NULL},
    {"bspline closed iid dim 3", TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 0, 3, 7, 1, G_IID, NULL},
    {"bspline with a still segment dim 3", TMK_CURVE_BSPLINE, TMK_ENDS_OPEN, 0, 3, 12, 1, G_STILL, NULL},
    {"basis step 2 open dim 3", TMK_CURVE_BASIS, TMK_ENDS_OPEN, 0, 3, 10, 2, G_IID, NULL},
    {"basis step 1 closed dim 2", TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 0, 2, 6, 1, G_IID, NULL},
    {"catmull-rom a=0 all points equal", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.0, 3, 6, 1, G_EQUAL, NULL},
    {"bspline all points equal", TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 0, 2, 5, 1, G_EQUAL, NULL},
};

static void make_points(const acase *k, size_t n, double *p, size_t stride, tt_rng *r)
{
    double x[TMK_CURVE_MAX_DIM] = {0};
    for (size_t i = 0; i < n; i++)
        for (size_t d = 0; d < k->dim; d++) {
            const double u = 2.0 * tt_unit(r) - 1.0;
            double v;
            switch (k->g) {
            case G_IID: v = u; break;
            case G_WALK: v = x[d] += u; break;
            case G_SMOOTH: v = (d == 0 ? cos(0.2 * (double)i) : d == 1 ? sin(0.2 * (double)i) : 0.05 * (double)i) + 0.01 * u; break;
            case G_EQUAL: v = 0.25 + 0.5 * (double)d; break;
            case G_STILL: v = i >= 4 && i < 8 ? 1.5 : u; break;
            default: v = k->fixed[i * k->dim + d]; break;
            }
            p[i * stride + d] = (float)v; /* float values, so the f32 and f64 curves are one curve */
        }
}

/* One case: the curve from float points and from double points (stride dim + 1 for the latter),
 * each checked in both precisions against the reference from the same points. */
static void run_case(const acase *k, size_t n, int big, tt_rng *r)
{
    tmk_curve_spec sp = {k->kind, k->ends, k->alpha, &rand_basis, k->step, k->dim, TMK_CURVE_ARC_LENGTH};
    const size_t stride = k->dim + 1;
    double *pd = calloc(n * stride, sizeof *pd);
    float *pf = calloc(n * k->dim, sizeof *pf);
    make_points(k, n, pd, stride, r);
    for (size_t i = 0; i < n; i++)
        for (size_t d = 0; d < k->dim; d++) pf[i * k->dim + d] = (float)pd[i * stride + d];
    for (int from = 0; from < 2; from++) {
        char what[160];
        snprintf(what, sizeof what, "%s (n %zu, %s points)", k->name, n, from ? "double" : "float");
        tmk_curve *c = NULL, *plain = NULL;
        const tmk_status st = from ? tmk_curve_create_f64(&sp, pd, n, stride, &c) : tmk_curve_create_f32(&sp, pf, n, k->dim, &c);
        ar_curve ref;
        if (st != TMK_OK || !ar_build(&ref, &sp, from ? NULL : pf, from ? pd : NULL, n, from ? stride : k->dim)) {
            fail("%s: create returned %s", what, tmk_status_string(st));
            tmk_curve_destroy(c);
            continue;
        }
        curve_f32(what, c, &ref, r, big);
        curve_f64(what, c, &ref, r, big);
        if (!big && from == 0) {
            sp.flags = 0;
            if (tmk_curve_create_f32(&sp, pf, n, k->dim, &plain) != TMK_OK) fail("%s: plain create", what);
            sp.flags = TMK_CURVE_ARC_LENGTH;
            if (!isnan(tmk_curve_length(plain)) || !isnan(tmk_curve_length(NULL))) fail("tmk_curve_length: NaN expected");
            bad_f32(c, plain);
            bad_f64(c, plain);
            tmk_curve_destroy(plain);
        }
        ar_free(&ref);
        tmk_curve_destroy(c);
    }
    free(pd);
    free(pf);
}

int main(int argc, char **argv)
{
    const char *want;
    if (tt_isa_args(argc, argv, "arclen", &want, &guard_on)) return 2;
    const uint64_t seed = tt_seed(argc, argv);
    const double scale = tt_scale();
    printf("arclen: seed %llu (repeat with TMK_SEED=%llu), scale %g\n", (unsigned long long)seed,
           (unsigned long long)seed, scale);
    const int st = tt_isa_group("arclen", want, run, &nrun);
    if (st >= 0) return st;
    select_isa(run[0]);
    tt_rng rng;
    tt_rng_seed(&rng, seed);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rand_basis.m[i][j] = 2.0 * tt_unit(&rng) - 1.0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) run_case(&cases[k], cases[k].n, 0, &rng);
    /* One long curve: the compensated sums and the search over many pieces. Long double is
     * emulated (and slow) where it has 113 bits. */
    const size_t nbig = (size_t)((LDBL_MANT_DIG > 64 ? 2000 : 20000) * scale);
    run_case(&cases[0], nbig < 500 ? 500 : nbig, 1, &rng);
    printf("arclen: %zu curves on", sizeof cases / sizeof cases[0] + 1);
    for (int q = 0; q < nrun; q++) printf(" %s", tmk_isa_name(run[q]));
    printf("; worst |err|/bound f32/f64: length -/%.3g, length_at %.3g/%.3g, u_at_length %.3g/%.3g, "
           "sample_by_length %.3g/%.3g\n",
           worst[1][TC_ARCLEN_LENGTH], worst[0][TC_ARCLEN_AT], worst[1][TC_ARCLEN_AT], worst[0][TC_ARCLEN_U],
           worst[1][TC_ARCLEN_U], worst[0][TC_ARCLEN_SAMPLE], worst[1][TC_ARCLEN_SAMPLE]);
    for (int p = TC_ARCLEN_LENGTH; p <= TC_ARCLEN_SAMPLE; p++)
        for (int q = p == TC_ARCLEN_LENGTH; q < 2; q++)
            if (tc_ld_resolves((tc_prec)q) && checked[q][p] == 0) fail("path %d (%s) never checked", p, q ? "f64" : "f32");
    if (failures) {
        printf("arclen: %ld failures (seed %llu)\n", failures, (unsigned long long)seed);
        return 1;
    }
    printf("arclen: ok\n");
    return 0;
}
