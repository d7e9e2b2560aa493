/* curve_obj.c -- tmk_curve objects on every ISA: every kind x ends x dim x nderiv x precision against the long double model of curve_ref.h, guard pages and canaries on every output, bits within fusedness groups. */
/*
 * Usage: curve_obj [--isa NAME] [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE, TMK_TEST_GUARD)
 * With --isa, that ISA runs, followed by the other available ISAs of its fusedness group, whose
 * results must agree bit for bit (tmk.h: scalar = sse2, avx2 = avx512 = neon, whatever the dim;
 * NaN payloads aside); without it every available ISA runs. Exit 0 pass, 1 fail, 77 when the
 * named ISA cannot run here.
 *
 * Curves: Catmull-Rom (alpha 0, 0.5, 1, 0.3) open, through and closed; B-spline open, clamped
 * and closed; Bezier and Hermite open and closed; the basis kind (Bezier step 3, a random matrix
 * step 2, B-spline step 1) open and closed; each at dim 1, 2, 3, 4, 7, 16 (some at 5 and 13 too:
 * a last quad of one coordinate, a fourth quad), with uneven keys, at
 * the minimal point count of its row for some dims and a few thousand points for some kinds,
 * with coordinates near 1, 2^-60 and 2^60 (and 2^-400, 2^400 for double only: tmk.h's
 * conditions hold the coefficients, and |P_{i+1} - P_i|^2, normal and finite in the precision
 * evaluated). Points are read at a stride past dim (padding NaN) from a buffer that ends at a
 * guard page, and overwritten after create. Each curve made by create_f32 and create_f64 is
 * evaluated by eval_f32 (u in float) and eval_f64, nderiv 0, 1, 2, in four layouts (separate
 * arrays, padded, orders interleaved in one array of structs, interleaved in reverse order with
 * padding), at u random, sorted, at every joint and one ulp either side, 0, nseg, outside [0,
 * nseg], huge, NaN and +-Inf; and at every n from 0 to 67 (past every vector width and unroll)
 * and 1029. Every written element must meet contract.h's tc_curve (tc_curve_basis for the basis
 * kind) at the segment and tau of the clamping rule (tc_spline_segment), NaN u NaN in every
 * order and coordinate; every element of the output buffer that is not an output (padding d >=
 * dim, gaps, 16 elements before) must keep its canary, and the last output ends at a guard page.
 * Everything is reported and counted by the harness (values by TH_VALUE against contract.h; the
 * group comparison on a 64-bit fingerprint of each call's outputs, NaNs alike).
 */
#include "harness.h"
#include "curve_ref.h"

/* Reusable guarded regions: points, outputs and parameters end at a guard page (th_guard_tail). */
static th_guard g_pts, g_out, g_u;

/* ---- the curves ----------------------------------------------------------------------------- */

typedef struct config {
    char name[128];
    tmk_curve_spec spec;
    tmk_basis basis;
    size_t N, stride;
    int scale; /* binary exponent of the coordinates */
} config;

enum { MAXCONF = 400 };
static config confs[MAXCONF];
static int nconf;

/* The point count of the row for nseg segments (nseg = 0: the row's minimum). */
static size_t count_for(const tmk_curve_spec *sp, size_t nseg)
{
    const int open = sp->ends == TMK_ENDS_OPEN, closed = sp->ends == TMK_ENDS_CLOSED;
    switch (sp->kind) {
    case TMK_CURVE_CATMULL_ROM: return nseg ? (open ? nseg + 3 : closed ? nseg : nseg + 1) : (open ? 4 : closed ? 3 : 2);
    case TMK_CURVE_BSPLINE: return nseg ? (closed ? nseg : nseg + 3) : (closed ? 3 : 4);
    case TMK_CURVE_BEZIER: return nseg ? (open ? 3 * nseg + 1 : 3 * nseg) : (open ? 4 : 3);
    case TMK_CURVE_HERMITE: return nseg ? (open ? 2 * nseg + 2 : 2 * nseg) : 4;
    default: {
        const size_t st = sp->step;
        if (open) return nseg ? (nseg - 1) * st + 4 : 4;
        size_t k = nseg ? nseg : 1;
        while (k * st < 4) k++;
        return k * st;
    }
    }
}

static void add_conf(th_rng *r, const char *fam, tmk_curve_spec sp, const tmk_basis *b, size_t dim, size_t nseg)
{
    if (nconf == MAXCONF) abort();
    config *c = &confs[nconf];
    static const int scales[] = {0, -60, 0, 60, 0, -400, 0, 400, 0};
    c->spec = sp;
    c->spec.dim = dim;
    if (b) {
        c->basis = *b;
        c->spec.basis = &c->basis;
    }
    c->N = count_for(&c->spec, nseg);
    c->stride = dim + (nconf % 3 == 0 ? 0 : 1 + (size_t)nconf % 4);
    c->scale = scales[th_below(r, sizeof scales / sizeof scales[0])];
    snprintf(c->name, sizeof c->name, "%.47s dim %zu N %zu stride %zu scale 2^%d", fam, dim, c->N, c->stride, c->scale);
    nconf++;
}

static void make_confs(th_rng *r)
{
    static const size_t dims[] = {1, 2, 3, 4, 7, 16};
    static const char *const ends_name[] = {"open", "through", "closed"};
    static const double alphas[] = {0.0, 0.5, 1.0, 0.3};
    tmk_basis rm;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rm.m[i][j] = th_below(r, 5) ? ldexp(th_unit64(r) - 0.5, 3) : 0.0;
    const tmk_basis bz = tmk_basis_bezier(), bs = tmk_basis_bspline();
    const struct { const tmk_basis *m; size_t step; const char *name; } bases[] = {{&bz, 3, "bezier"}, {&rm, 2, "random"}, {&bs, 1, "bspline"}};
    for (int kind = 0; kind <= TMK_CURVE_BASIS; kind++)
        for (int e = 0; e < 3; e++) {
            if (e == TMK_ENDS_THROUGH && kind >= TMK_CURVE_BEZIER) continue;
            const int nvar = kind == TMK_CURVE_CATMULL_ROM ? 4 : kind == TMK_CURVE_BASIS ? 3 : 1;
            for (int v = 0; v < nvar; v++) {
                tmk_curve_spec sp = {(tmk_curve_kind)kind, (tmk_curve_ends)e, 0.0, NULL, 0, 1, 0};
                const tmk_basis *b = NULL;
                char fam[48];
                static const char *const kinds[] = {"catmull-rom", "bspline", "bezier", "hermite", "basis"};
                if (kind == TMK_CURVE_CATMULL_ROM) {
                    sp.alpha = alphas[v];
                    snprintf(fam, sizeof fam, "%s %s alpha %g", kinds[kind], ends_name[e], alphas[v]);
                } else if (kind == TMK_CURVE_BASIS) {
                    b = bases[v].m;
                    sp.step = bases[v].step;
                    snprintf(fam, sizeof fam, "basis %s step %zu %s", bases[v].name, bases[v].step, ends_name[e]);
                } else {
                    snprintf(fam, sizeof fam, "%s %s", kinds[kind], ends_name[e]);
                }
                for (size_t q = 0; q < sizeof dims / sizeof dims[0]; q++) {
                    add_conf(r, fam, sp, b, dims[q], 3 + th_below(r, 10));
                    if (dims[q] == 2 || dims[q] == 7) add_conf(r, fam, sp, b, dims[q], 0);
                }
                if (v == 0 || (kind == TMK_CURVE_CATMULL_ROM && v == 1)) add_conf(r, fam, sp, b, 3, 2000 + th_below(r, 50));
                if (v == 0) { /* a last quad of one or two coordinates, and a fourth quad */
                    add_conf(r, fam, sp, b, 5, 3 + th_below(r, 10));
                    add_conf(r, fam, sp, b, 13, 3 + th_below(r, 10));
                }
            }
        }
}

/* Points: a random walk with steps of 2^-5 .. 2^5 (uneven keys) times 2^scale, full double
 * mantissas; where coincident points are allowed (not Catmull-Rom with alpha > 0), sometimes a
 * point repeats its predecessor. */
static double *make_points(th_rng *r, const config *c)
{
    const size_t N = c->N, dim = c->spec.dim;
    double *p = th_calloc(N * dim, sizeof *p);
    const int repeats = !(c->spec.kind == TMK_CURVE_CATMULL_ROM && c->spec.alpha > 0.0);
    const double sc = ldexp(1.0, c->scale);
    for (size_t d = 0; d < dim; d++) p[d] = sc * (2.0 * th_unit64(r) - 1.0);
    for (size_t i = 1; i < N; i++) {
        const int rep = repeats && th_below(r, 7) == 0;
        const double len = ldexp(1.0 + th_unit(r), (int)th_below(r, 11) - 5 + c->scale);
        for (size_t d = 0; d < dim; d++)
            p[i * dim + d] = rep ? p[(i - 1) * dim + d] : p[(i - 1) * dim + d] + len * (th_unit64(r) - 0.5);
    }
    return p;
}

/* Parameters: a sorted run, then every joint (the first and last 12 of long curves) with one
 * float ulp either side, the ends, values outside [0, nseg], huge, +-0, NaN and +-Inf, then
 * random ones; all exact in float except the random ones (the f32 call rounds those). lens: the
 * same values shuffled, for the calls of every length. */
static size_t make_params(th_rng *r, size_t nseg, size_t n, double *u, double *lens)
{
    size_t k = 0;
    const double ns = (double)nseg;
    for (size_t i = 0; i < n / 4; i++) u[k++] = th_unit64(r) * (ns + 0.5) - 0.25;
    for (size_t i = 1; i < k; i++) /* insertion sort: a sorted run */
        for (size_t j = i; j > 0 && u[j - 1] > u[j]; j--) {
            const double t = u[j];
            u[j] = u[j - 1], u[j - 1] = t;
        }
    for (size_t j = 0; j <= nseg && k + 3 < n; j++) {
        if (j == 12 && nseg > 24) j = nseg - 12;
        const float f = (float)j;
        u[k++] = f;
        u[k++] = nextafterf(f, -INFINITY);
        u[k++] = nextafterf(f, INFINITY);
    }
    const double specials[] = {0.0, -0.0, ns, -0x1p-130, -0.5, -1.0, -3e30, ns + 0.5, 2.0 * ns + 3.0, 1e30, FLT_MAX, -FLT_MAX,
                               NAN, -NAN, INFINITY, -INFINITY, 0.5, ns - 0.5};
    for (size_t i = 0; i < sizeof specials / sizeof specials[0] && k < n; i++) u[k++] = specials[i];
    while (k < n) u[k++] = th_unit64(r) * (ns + 1.0) - 0.5;
    for (size_t i = 0; i < n; i++) lens[i] = u[i];
    for (size_t i = n; i > 1; i--) {
        const size_t j = th_below(r, (uint32_t)i);
        const double t = lens[i - 1];
        lens[i - 1] = lens[j], lens[j] = t;
    }
    return k;
}

/* Output layouts: separate arrays (out_stride dim, or padded), orders interleaved in one array
 * of structs (out[o] = out[0] + o dim), and interleaved in reverse order with padding. */
enum { L_SEPARATE, L_SEPARATE_PADDED, L_INTERLEAVED, L_INTERLEAVED_REVERSED, L_COUNT };
/* What the expectations of one curve share across parameters (contract.h's curve bounds in
 * parts; long double is software on AArch64, and most of the work does not depend on tau): per
 * segment and eval precision, tc_curve_prep's (tc_curve_basis_prep's) part of every order and
 * coordinate, made when a parameter first falls in the segment; M^(o) per precision and order. */
typedef struct parts {
    const cr_curve *m;
    tc_curve_seg *seg; /* [((s * 2 + p) * 3 + o) * dim + d] */
    unsigned char *ready; /* [s * 2 + p] */
    tc_curve_dbasis db[2][3];
} parts;
static parts parts_new(const cr_curve *m)
{
    parts pc = {0};
    pc.m = m, pc.seg = th_calloc(m->nseg * 6 * m->dim, sizeof(tc_curve_seg)), pc.ready = th_calloc(m->nseg * 2, 1);
    if (m->kind == TMK_CURVE_BASIS)
        for (int p = 0; p < 2; p++)
            for (int o = 0; o < 3; o++) pc.db[p][o] = tc_curve_basis_deriv((tc_prec)p, o, &m->basis);
    return pc;
}
/* Segment s's parts in precision p, 3 orders x dim. */
static const tc_curve_seg *parts_of(parts *pc, tc_prec p, size_t s)
{
    const cr_curve *m = pc->m;
    tc_curve_seg *g = &pc->seg[(s * 2 + (size_t)p) * 3 * m->dim];
    if (pc->ready[s * 2 + (size_t)p]) return g;
    for (int o = 0; o < 3; o++)
        for (size_t d = 0; d < m->dim; d++) {
            if (m->kind == TMK_CURVE_BASIS) {
                const long double k[4] = {m->P[s][0][d], m->P[s][1][d], m->P[s][2][d], m->P[s][3][d]};
                g[(size_t)o * m->dim + d] = tc_curve_basis_prep(&pc->db[p][o], k);
            } else {
                g[(size_t)o * m->dim + d] = tc_curve_prep(p, o, m->a[s][d]);
            }
        }
    pc->ready[s * 2 + (size_t)p] = 1;
    return g;
}
static void parts_free(parts *pc)
{
    free(pc->seg);
    free(pc->ready);
}

/* The expectations of parameters [0, ready) of one array, 3 orders x dim each, and each
 * parameter's segment and tau (for the reports); parts: the curve's. */
typedef struct xcache {
    tc_expect *x;
    size_t *seg;
    long double *tau;
    size_t ready;
    parts *parts;
} xcache;
static xcache xcache_new(size_t n, size_t dim)
{
    xcache xc = {th_calloc(n * 3 * dim, sizeof(tc_expect)), th_calloc(n, sizeof(size_t)), th_calloc(n, sizeof(long double)), 0, NULL};
    return xc;
}
static void xcache_free(xcache *xc)
{
    free(xc->x);
    free(xc->seg);
    free(xc->tau);
}
static th_stat stats[TMK_CURVE_BASIS + 1][3][2]; /* kind, order, eval precision */

#define TH_F64 0
#include "curve_obj_tmpl.h"
#undef TH_F64
#define TH_F64 1
#include "curve_obj_tmpl.h"
#undef TH_F64

static unsigned long long ncalls;

/* One configuration on the active ISA: both creates, both evals, every nderiv and layout, and
 * every length from 0 to 67. */
static void run_conf(const config *c, uint64_t seed, size_t nmain, int all_lengths)
{
    th_rng r;
    th_rng_seed(&r, seed);
    double *pts = make_points(&r, c);
    const int wide = c->scale > 100 || c->scale < -100; /* double only */
    cr_curve m[2];
    tmk_curve *cv[2] = {NULL, NULL};
    if (!wide) cv[0] = create_f32(c, pts, &m[0]);
    cv[1] = create_f64(c, pts, &m[1]);
    /* nbig: one long call a curve (1029 at scale >= 0.5; 261, still many whole vectors, in the
     * scaled emulated and instrumented runs, where this call was most of the program's time). */
    const size_t nseg = cv[1] ? m[1].nseg : 1, nbig = all_lengths ? 1029 : 261, nu = nmain > nbig ? nmain : nbig;
    double *u = th_calloc(nu, sizeof *u), *lens = th_calloc(nu, sizeof *lens);
    make_params(&r, nseg, nmain, u, lens); /* every call sees every kind of parameter */
    make_params(&r, nseg, nu - nmain, u + nmain, lens + nmain);
    xcache xu = xcache_new(nu, c->spec.dim), xl = xcache_new(68, c->spec.dim);
    for (int cp = 0; cp < 2; cp++) {
        if (!cv[cp]) continue;
        parts pc = parts_new(&m[cp]);
        xu.parts = xl.parts = &pc;
        for (int ep = wide ? 1 : 0; ep < 2; ep++) {
            xu.ready = xl.ready = 0;
            char key[192];
            snprintf(key, sizeof key, "%s create_%s", c->name, cp ? "f64" : "f32");
            for (int q = 0; q <= 3 * L_COUNT; q++) { /* every nderiv and layout, then once with many u */
                const int nd = q < 3 * L_COUNT ? q / L_COUNT : 2, l = q < 3 * L_COUNT ? q % L_COUNT : L_INTERLEAVED;
                const size_t n = q < 3 * L_COUNT ? nmain : nbig;
                if (ep) eval_f64(cv[cp], &m[cp], u, n, nd, l, key, "u", &xu);
                else eval_f32(cv[cp], &m[cp], u, n, nd, l, key, "u", &xu);
                ncalls++;
            }
            if (cp != ep) continue;
            for (size_t n = 0; n <= 67; n += all_lengths ? 1 : 5) {
                if (ep) eval_f64(cv[cp], &m[cp], lens, n, (int)(n % 3), (int)(n % L_COUNT), key, "lens", &xl);
                else eval_f32(cv[cp], &m[cp], lens, n, (int)(n % 3), (int)(n % L_COUNT), key, "lens", &xl);
                ncalls++;
            }
        }
        parts_free(&pc);
        tmk_curve_destroy(cv[cp]);
        cr_free(&m[cp]);
    }
    xcache_free(&xu);
    xcache_free(&xl);
    free(u);
    free(lens);
    free(pts);
}

int main(int argc, char **argv)
{
    th_start("curve_obj");
    const char *want;
    if (th_args(argc, argv, &want)) return 2;
    const uint64_t seed = th_seed(argc, argv);
    const double scale = th_scale();
    printf("curve_obj: scale %g\n", scale);
    if (!tc_ld_resolves(TC_F64))
        printf("curve_obj: long double cannot resolve the f64 bound here: f64 values are not compared with the exact ones\n");
    th_isas plan;
    const int rc = th_isa_plan(want, 1, &plan);
    if (rc) return rc;
    th_rng rng;
    th_rng_seed(&rng, seed);
    make_confs(&rng);
    /* 100 parameters a call at scale 1; never fewer than 32, which still holds every special u and
     * some random ones (the emulated, instrumented runs take scale 0.25). */
    const size_t nmain = (size_t)(100 * scale) < 32 ? 32 : (size_t)(100 * scale) > 1000 ? 1000 : (size_t)(100 * scale);
    for (int q = 0; q < plan.n; q++) {
        th_select(plan.isa[q]);
        for (int i = 0; i < nconf; i++) run_conf(&confs[i], seed ^ ((uint64_t)(i + 1) << 36), nmain, scale >= 0.5);
    }
    th_set_isa("-");
    th_set_case("-");
    printf("curve_obj: %d curves on", nconf);
    for (int q = 0; q < plan.n; q++) printf(" %s", tmk_isa_name(plan.isa[q]));
    printf("; %llu eval calls, %llu compared bit for bit within fusedness groups\n", ncalls,
           th_group_compared() / sizeof(uint64_t));
    static const char *const kinds[] = {"catmull-rom", "bspline", "bezier", "hermite", "basis"};
    th_stat all[2] = {{0}};
    printf("curve_obj: worst |err|/bound, orders 0 1 2, f32 | f64:");
    for (int k = 0; k <= TMK_CURVE_BASIS; k++) {
        printf("%s %s %.3f %.3f %.3f | %.3f %.3f %.3f", k ? ";" : "", kinds[k], stats[k][0][0].worst, stats[k][1][0].worst,
               stats[k][2][0].worst, stats[k][0][1].worst, stats[k][1][1].worst, stats[k][2][1].worst);
        for (int o = 0; o < 3; o++)
            for (int p = 0; p < 2; p++) th_stat_add(&all[p], &stats[k][o][p]);
    }
    printf("\ncurve_obj: values held to the bound f32/f64: %llu/%llu (outside the contract's domain %llu/%llu, "
           "unresolved here %llu/%llu)\n",
           all[0].held, all[1].held, all[0].outside, all[1].outside, all[0].unresolved, all[1].unresolved);
    return th_finish();
}
