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
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <time.h>
#include "harness.h"
#include "arclen_ref.h"
#include "testing.h"

static th_isas plan; /* the ISAs to run: the first, then the rest of its fusedness group */
static th_stat stats[2][TC_NPATHS];
/* Where the bound is all slack (length 0) the ratio says nothing: those values count apart. */
static th_stat slack_only[2][TC_NPATHS];
static th_stat *stat_for(tc_prec p, tc_path path, const tc_expect *e)
{
    return e->bound > e->slack ? &stats[p][path] : &slack_only[p][path];
}
/* Reusable guarded regions: the parameter and output arrays end at a guard page. */
static th_guard g_u, g_s;
/* Every check_step-th result is compared with the reference (all of them are computed, guarded and
 * compared across ISAs): 1, but 31 where the cases are scaled below 0.1 (a quick look: the
 * reference's long double quadratures are most of the time; 10-native checks all). Odd, so that
 * the checked results move through every lane of 4- and 8-lane vectors: an even step from an
 * aligned start would check the same lane or two every time. */
static size_t check_step = 1;
/* Where an array's checks start: 0, or with a step, one further each array (mod the step), so
 * that over the arrays of 96 (three or four checks each) every lane of 8 is checked too. */
static size_t check_start(void)
{
    static size_t k;
    return check_step > 1 ? k++ % check_step : 0;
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

typedef enum { G_IID, G_WALK, G_SMOOTH, G_EQUAL, G_ONES, G_STILL, G_FIXED } gen;
typedef struct acase {
    const char *name;
    tmk_curve_kind kind;
    tmk_curve_ends ends;
    double alpha;
    size_t dim, n, step;
    gen g;
    const double *fixed; /* G_FIXED: n * dim coordinates */
    int exp2;            /* the points times 2^exp2 (outside float's range: double points, f64 calls only) */
    const tmk_basis *basis; /* TMK_CURVE_BASIS: NULL for the random one */
    size_t max_pieces;   /* per segment, where create's work must stay bounded (0: not checked) */
} acase;

static const double cusp_pts[] = {0, 0, 2, 2, 0, 2, 2, 0};       /* C'(1/2) = 0: a cusp */
static const double zero1d_pts[] = {-1, 1, -1, 1};             /* (2t - 1)^3: v = 6 (2t - 1)^2 */
static const double kink1d_pts[] = {0, 1, 1, 0};               /* 3t (1 - t): v = |3 - 6t| */
static tmk_basis rand_basis, bspline_basis;

static const acase cases[] = {
    {"catmull-rom a=0.5 open walk dim 3", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, 3, 40, 1, G_WALK, NULL, 0, NULL, 0},
    {"catmull-rom a=0.5 closed iid dim 2", TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 0.5, 2, 12, 1, G_IID, NULL, 0, NULL, 0},
    {"catmull-rom a=1 through iid dim 3", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 1.0, 3, 9, 1, G_IID, NULL, 0, NULL, 0},
    {"catmull-rom a=0 open iid dim 1", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.0, 1, 10, 1, G_IID, NULL, 0, NULL, 0},
    {"catmull-rom a=0 through walk dim 4", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 0.0, 4, 7, 1, G_WALK, NULL, 0, NULL, 0},
    {"catmull-rom a=0.5 open iid dim 7", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, 7, 8, 1, G_IID, NULL, 0, NULL, 0},
    {"catmull-rom a=0.25 closed walk dim 16", TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 0.25, 16, 6, 1, G_WALK, NULL, 0, NULL, 0},
    {"catmull-rom a=0.5 through smooth dim 3", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 0.5, 3, 30, 1, G_SMOOTH, NULL, 0, NULL, 0},
    {"catmull-rom a=0.5 through 2 points", TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 0.5, 3, 2, 1, G_IID, NULL, 0, NULL, 0},
    {"bezier open iid dim 2", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 2, 10, 1, G_IID, NULL, 0, NULL, 0},
    {"bezier closed iid dim 3", TMK_CURVE_BEZIER, TMK_ENDS_CLOSED, 0, 3, 9, 1, G_IID, NULL, 0, NULL, 0},
    {"bezier cusp dim 2", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 2, 4, 1, G_FIXED, cusp_pts, 0, NULL, 0},
    {"bezier isolated zero speed dim 1", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 1, 4, 1, G_FIXED, zero1d_pts, 0, NULL, 0},
    {"bezier reversal dim 1", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 1, 4, 1, G_FIXED, kink1d_pts, 0, NULL, 0},
    {"hermite open iid dim 3", TMK_CURVE_HERMITE, TMK_ENDS_OPEN, 0, 3, 8, 1, G_IID, NULL, 0, NULL, 0},
    {"hermite closed iid dim 2", TMK_CURVE_HERMITE, TMK_ENDS_CLOSED, 0, 2, 6, 1, G_IID, NULL, 0, NULL, 0},
    {"bspline open iid dim 3", TMK_CURVE_BSPLINE, TMK_ENDS_OPEN, 0, 3, 10, 1, G_IID, NULL, 0, NULL, 0},
    {"bspline through walk dim 2", TMK_CURVE_BSPLINE, TMK_ENDS_THROUGH, 0, 2, 9, 1, G_WALK, NULL, 0, NULL, 0},
    {"bspline closed iid dim 3", TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 0, 3, 7, 1, G_IID, NULL, 0, NULL, 0},
    {"bspline with a still segment dim 3", TMK_CURVE_BSPLINE, TMK_ENDS_OPEN, 0, 3, 12, 1, G_STILL, NULL, 0, NULL, 0},
    {"basis step 2 open dim 3", TMK_CURVE_BASIS, TMK_ENDS_OPEN, 0, 3, 10, 2, G_IID, NULL, 0, NULL, 0},
    {"basis step 1 closed dim 2", TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 0, 2, 6, 1, G_IID, NULL, 0, NULL, 0},
    {"catmull-rom a=0 all points equal", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.0, 3, 6, 1, G_EQUAL, NULL, 0, NULL, 0},
    {"bspline all points equal", TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 0, 2, 5, 1, G_EQUAL, NULL, 0, NULL, 0},
    /* The B-spline's rounded entries as a basis: all points equal give C' = 3 a_3 t^2 with a_3 of
     * 2^-55 (their rounding), whose chords vanish at the points' size; create once spent 4097
     * pieces a segment on it (tmk.h: its length is that of the rounded coefficients). */
    {"basis (rounded B-spline) closed, 820 points equal, dim 3", TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 0, 3, 820, 1, G_ONES,
     NULL, 0, &bspline_basis, 32},
    /* Sizes at both ends of double's range: the squared speed would underflow or overflow. */
    /* Float's too: pieces of 2^-128 (2 / P(1) past FLT_MAX) once gave NaN for s = 0. */
    {"catmull-rom a=0.5 open iid dim 2 at 2^-120", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, 2, 16, 1, G_IID, NULL, -120, NULL, 0},
    {"catmull-rom a=0 open walk dim 3 at 2^-970", TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.0, 3, 12, 1, G_WALK, NULL, -970, NULL, 0},
    {"bspline closed iid dim 2 at 2^-1000", TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 0, 2, 7, 1, G_IID, NULL, -1000, NULL, 0},
    {"bezier open iid dim 16 at 2^900", TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 16, 7, 1, G_IID, NULL, 900, NULL, 0},
};

static void make_points(const acase *k, size_t n, double *p, size_t stride, th_rng *r)
{
    double x[TMK_CURVE_MAX_DIM] = {0};
    for (size_t i = 0; i < n; i++)
        for (size_t d = 0; d < k->dim; d++) {
            const double u = 2.0 * th_unit(r) - 1.0;
            double v;
            switch (k->g) {
            case G_IID: v = u; break;
            case G_WALK: v = x[d] += u; break;
            case G_SMOOTH: v = (d == 0 ? cos(0.2 * (double)i) : d == 1 ? sin(0.2 * (double)i) : 0.05 * (double)i) + 0.01 * u; break;
            case G_EQUAL: v = 0.25 + 0.5 * (double)d; break;
            case G_ONES: v = 1.0 + (double)d; break;
            case G_STILL: v = i >= 4 && i < 8 ? 1.5 : u; break;
            default: v = k->fixed[i * k->dim + d]; break;
            }
            p[i * stride + d] = ldexp((float)v, k->exp2); /* float values, so the f32 and f64 curves are one curve */
        }
}

/* One case: the curve from float points and from double points (stride dim + 1 for the latter),
 * each checked in both precisions against the reference from the same points. */
static void run_case(const acase *k, size_t n, int big, th_rng *r)
{
    tmk_curve_spec sp = {k->kind, k->ends, k->alpha, k->basis ? k->basis : &rand_basis, k->step, k->dim, TMK_CURVE_ARC_LENGTH};
    const size_t stride = k->dim + 1;
    double *pd = th_calloc(n * stride, sizeof *pd);
    float *pf = th_calloc(n * k->dim, sizeof *pf);
    make_points(k, n, pd, stride, r);
    for (size_t i = 0; i < n; i++)
        for (size_t d = 0; d < k->dim; d++) pf[i * k->dim + d] = (float)pd[i * stride + d];
    const int in_float = k->exp2 >= -120 && k->exp2 <= 100;
    for (int from = !in_float; from < 2; from++) {
        char what[160];
        snprintf(what, sizeof what, "%s (n %zu, %s points)", k->name, n, from ? "double" : "float");
        th_set_case("%s", what);
        tmk_curve *c = NULL, *plain = NULL;
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        const tmk_status st = from ? tmk_curve_create_f64(&sp, pd, n, stride, &c) : tmk_curve_create_f32(&sp, pf, n, k->dim, &c);
        clock_gettime(CLOCK_MONOTONIC, &t1);
        ar_curve ref;
        if (st != TMK_OK || !ar_build(&ref, &sp, from ? NULL : pf, from ? pd : NULL, n, from ? stride : k->dim)) {
            TH_FAIL("%s: create returned %s", what, tmk_status_string(st));
            tmk_curve_destroy(c);
            continue;
        }
        /* (a reference that overflowed would leave every check outside the contract: none run) */
        TH_CHECK(isfinite(ref.prefix[ref.nseg]), "%s: the reference's length %La is finite", what, ref.prefix[ref.nseg]);
        if (k->max_pieces) {
            const double us = ((double)(t1.tv_sec - t0.tv_sec) * 1e9 + (double)(t1.tv_nsec - t0.tv_nsec)) / 1e3;
            printf("arclen: %s: create %.3g us a point, %zu pieces\n", what, us / (double)n, tmk_curve_arclen_pieces(c));
            TH_CHECK(tmk_curve_arclen_pieces(c) <= k->max_pieces * tmk_curve_segments(c), "%s: %zu pieces for %zu segments",
                     what, tmk_curve_arclen_pieces(c), tmk_curve_segments(c));
        }
        if (in_float) curve_f32(what, c, &ref, r, big); /* (float cannot hold the others) */
        curve_f64(what, c, &ref, r, big);
        if (!big && from == 0) {
            sp.flags = 0;
            TH_OK(tmk_curve_create_f32(&sp, pf, n, k->dim, &plain));
            sp.flags = TMK_CURVE_ARC_LENGTH;
            TH_CHECK(isnan(tmk_curve_length(plain)) && isnan(tmk_curve_length(NULL)), "tmk_curve_length: NaN expected");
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
    th_start("arclen");
    const char *want;
    if (th_args(argc, argv, &want)) return 2;
    const uint64_t seed = th_seed(argc, argv);
    fflush(stdout); /* the seed survives a timeout's kill */
    const double scale = th_scale();
    check_step = scale < 0.1 ? 31 : 1;
    printf("arclen: scale %g, 1 result in %zu against the reference\n", scale, check_step);
    const int rc = th_isa_plan(want, 1, &plan);
    if (rc) return rc;
    th_select(plan.isa[0]);
    th_rng rng;
    th_rng_seed(&rng, seed);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rand_basis.m[i][j] = 2.0 * th_unit(&rng) - 1.0;
    bspline_basis = tmk_basis_bspline();
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) run_case(&cases[k], cases[k].n, 0, &rng);
    /* One long curve: the compensated sums and the search over many pieces. Long double is
     * emulated (and slow) where it has 113 bits. */
    const size_t nbig = (size_t)((LDBL_MANT_DIG > 64 ? 2000 : 20000) * scale);
    run_case(&cases[0], nbig < 500 ? 500 : nbig, 1, &rng);
    th_set_case("-");
    printf("arclen: %zu curves on", sizeof cases / sizeof cases[0] + 1);
    for (int q = 0; q < plan.n; q++) printf(" %s", tmk_isa_name(plan.isa[q]));
    printf("; worst |err|/bound f32/f64: length -/%.3g, length_at %.3g/%.3g, u_at_length %.3g/%.3g, "
           "sample_by_length %.3g/%.3g\n",
           stats[1][TC_ARCLEN_LENGTH].worst, stats[0][TC_ARCLEN_AT].worst, stats[1][TC_ARCLEN_AT].worst,
           stats[0][TC_ARCLEN_U].worst, stats[1][TC_ARCLEN_U].worst, stats[0][TC_ARCLEN_SAMPLE].worst,
           stats[1][TC_ARCLEN_SAMPLE].worst);
    for (int p = TC_ARCLEN_LENGTH; p <= TC_ARCLEN_SAMPLE; p++)
        for (int q = p == TC_ARCLEN_LENGTH; q < 2; q++)
            if (tc_ld_resolves((tc_prec)q)) TH_CHECK(stats[q][p].held + slack_only[q][p].held > 0, "path %d (%s) checked", p, q ? "f64" : "f32");
    return th_finish();
}
