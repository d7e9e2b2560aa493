/* curve_obj.c -- tmk_curve objects on every ISA: every kind x ends x dim x nderiv x precision against the long double model of curve_ref.h, guard pages and canaries on every output, bits within fusedness groups. */
/*
 * Usage: curve_obj [--isa NAME] [--seed N]     (env: TMK_SEED, TMK_TEST_SCALE)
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
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <signal.h>
#include <stdarg.h>
#include <sys/mman.h>
#include "testutil.h"
#include "contract.h"
#include "curve_ref.h"

#define STR2(x) #x
#define STR(x) STR2(x)

static long failures;
static const char *cur_isa = "-";

static void fail(const char *fmt, ...)
{
    failures++;
    if (failures > 40) return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL [%s] ", cur_isa);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void on_fault(int sig)
{
    static const char msg[] = "FAIL: fault (an access past a guard page) on ";
    (void)sig;
    if (write(2, msg, sizeof msg - 1) < 0 || write(2, cur_isa, strlen(cur_isa)) < 0 || write(2, "\n", 1) < 0) _exit(1);
    _exit(1);
}

static void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size);
    if (!p) {
        fprintf(stderr, "curve_obj: out of memory\n");
        exit(1);
    }
    return p;
}

/* A reusable region whose end is an inaccessible page (and whose start follows one). */
typedef struct guard_t { char *map; size_t len, body; } guard_t;
static guard_t g_pts, g_out, g_u;
static void *guard_at_end(guard_t *g, size_t bytes)
{
    const size_t page = (size_t)sysconf(_SC_PAGESIZE);
    if (!g->map || g->body < bytes) {
        if (g->map) munmap(g->map, g->len);
        g->body = (bytes + page - 1) / page * page + page;
        g->len = g->body + 2 * page;
        g->map = mmap(NULL, g->len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (g->map == MAP_FAILED || mprotect(g->map, page, PROT_NONE) || mprotect(g->map + page + g->body, page, PROT_NONE)) {
            perror("curve_obj: mmap");
            exit(1);
        }
    }
    return g->map + page + g->body - bytes;
}

/* FNV-1a over an element's bits; every NaN hashes alike (tmk.h: NaN sign and payload aside). */
static uint64_t hash_elem(uint64_t h, const void *p, size_t size, int is_nan)
{
    static const unsigned char nan_bytes[8] = {0x4e, 0x61, 0x4e, 0, 0, 0, 0, 0};
    const unsigned char *b = is_nan ? nan_bytes : (const unsigned char *)p;
    for (size_t i = 0; i < size; i++) h = (h ^ b[i]) * 0x100000001b3ull;
    return h;
}

/* Bit-for-bit agreement within a fusedness group: the first ISA of a group records each call's
 * hash in order; the others, running the same calls in the same order, must match. */
typedef struct rec_t { uint64_t key, data; } rec_t;
static rec_t *grp[2];
static size_t grp_n[2], grp_cap[2], grp_pos;
static int cur_fused;
static unsigned long long group_compared;
static void group_record(const char *key, uint64_t data)
{
    const uint64_t k = hash_elem(0xcbf29ce484222325ull, key, strlen(key), 0);
    const int f = cur_fused;
    if (grp_pos < grp_n[f]) {
        if (grp[f][grp_pos].key != k) fail("%s: the calls ran in another order than on the group's first ISA", key);
        else if (grp[f][grp_pos].data != data) fail("%s: differs from the other %s ISA's bits", key, f ? "fused" : "unfused");
        else group_compared++;
    } else {
        if (grp_n[f] == grp_cap[f]) {
            grp_cap[f] = grp_cap[f] ? 2 * grp_cap[f] : 1024;
            grp[f] = realloc(grp[f], grp_cap[f] * sizeof *grp[f]);
            if (!grp[f]) exit(1);
        }
        grp[f][grp_n[f]++] = (rec_t){k, data};
    }
    grp_pos++;
}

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

static void add_conf(tt_rng *r, const char *fam, tmk_curve_spec sp, const tmk_basis *b, size_t dim, size_t nseg)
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
    c->scale = scales[tt_below(r, sizeof scales / sizeof scales[0])];
    snprintf(c->name, sizeof c->name, "%.47s dim %zu N %zu stride %zu scale 2^%d", fam, dim, c->N, c->stride, c->scale);
    nconf++;
}

static void make_confs(tt_rng *r)
{
    static const size_t dims[] = {1, 2, 3, 4, 7, 16};
    static const char *const ends_name[] = {"open", "through", "closed"};
    static const double alphas[] = {0.0, 0.5, 1.0, 0.3};
    tmk_basis rm;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rm.m[i][j] = tt_below(r, 5) ? ldexp((double)(tt_next(r) >> 11) * 0x1p-53 - 0.5, 3) : 0.0;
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
                    add_conf(r, fam, sp, b, dims[q], 3 + tt_below(r, 10));
                    if (dims[q] == 2 || dims[q] == 7) add_conf(r, fam, sp, b, dims[q], 0);
                }
                if (v == 0 || (kind == TMK_CURVE_CATMULL_ROM && v == 1)) add_conf(r, fam, sp, b, 3, 2000 + tt_below(r, 50));
                if (v == 0) { /* a last quad of one or two coordinates, and a fourth quad */
                    add_conf(r, fam, sp, b, 5, 3 + tt_below(r, 10));
                    add_conf(r, fam, sp, b, 13, 3 + tt_below(r, 10));
                }
            }
        }
}

/* Points: a random walk with steps of 2^-5 .. 2^5 (uneven keys) times 2^scale, full double
 * mantissas; where coincident points are allowed (not Catmull-Rom with alpha > 0), sometimes a
 * point repeats its predecessor. */
static double *make_points(tt_rng *r, const config *c)
{
    const size_t N = c->N, dim = c->spec.dim;
    double *p = xcalloc(N * dim, sizeof *p);
    const int repeats = !(c->spec.kind == TMK_CURVE_CATMULL_ROM && c->spec.alpha > 0.0);
    const double sc = ldexp(1.0, c->scale);
    for (size_t d = 0; d < dim; d++) p[d] = sc * ((double)(tt_next(r) >> 11) * 0x1p-52 - 1.0);
    for (size_t i = 1; i < N; i++) {
        const int rep = repeats && tt_below(r, 7) == 0;
        const double len = ldexp(1.0 + tt_unit(r), (int)tt_below(r, 11) - 5 + c->scale);
        for (size_t d = 0; d < dim; d++)
            p[i * dim + d] = rep ? p[(i - 1) * dim + d] : p[(i - 1) * dim + d] + len * ((double)(tt_next(r) >> 11) * 0x1p-53 - 0.5);
    }
    return p;
}

/* Parameters: a sorted run, then every joint (the first and last 12 of long curves) with one
 * float ulp either side, the ends, values outside [0, nseg], huge, +-0, NaN and +-Inf, then
 * random ones; all exact in float except the random ones (the f32 call rounds those). lens: the
 * same values shuffled, for the calls of every length. */
static size_t make_params(tt_rng *r, size_t nseg, size_t n, double *u, double *lens)
{
    size_t k = 0;
    const double ns = (double)nseg;
    for (size_t i = 0; i < n / 4; i++) u[k++] = (double)(tt_next(r) >> 11) * 0x1p-53 * (ns + 0.5) - 0.25;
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
    while (k < n) u[k++] = (double)(tt_next(r) >> 11) * 0x1p-53 * (ns + 1.0) - 0.5;
    for (size_t i = 0; i < n; i++) lens[i] = u[i];
    for (size_t i = n; i > 1; i--) {
        const size_t j = tt_below(r, (uint32_t)i);
        const double t = lens[i - 1];
        lens[i - 1] = lens[j], lens[j] = t;
    }
    return k;
}

/* Output layouts: separate arrays (out_stride dim, or padded), orders interleaved in one array
 * of structs (out[o] = out[0] + o dim), and interleaved in reverse order with padding. */
enum { L_SEPARATE, L_SEPARATE_PADDED, L_INTERLEAVED, L_INTERLEAVED_REVERSED, L_COUNT };
/* The expectations of parameters [0, ready) of one array, 3 orders x dim each. */
typedef struct xcache { tc_expect *x; size_t ready; } xcache;
static double worst_of[TMK_CURVE_BASIS + 1][3][2]; /* kind, order, eval precision: worst |err|/bound */

#define E float
#define SFX f32
#define PREC TC_F32
#include "curve_obj_tmpl.h"
#undef E
#undef SFX
#undef PREC
#define E double
#define SFX f64
#define PREC TC_F64
#include "curve_obj_tmpl.h"
#undef E
#undef SFX
#undef PREC

static unsigned long long ncalls;

/* One configuration on the active ISA: both creates, both evals, every nderiv and layout, and
 * every length from 0 to 67. */
static void run_conf(const config *c, uint64_t seed, size_t nmain, int all_lengths)
{
    tt_rng r;
    tt_rng_seed(&r, seed);
    double *pts = make_points(&r, c);
    const int wide = c->scale > 100 || c->scale < -100; /* double only */
    cr_curve m[2];
    tmk_curve *cv[2] = {NULL, NULL};
    if (!wide) cv[0] = create_f32(c, pts, &m[0]);
    cv[1] = create_f64(c, pts, &m[1]);
    const size_t nseg = cv[1] ? m[1].nseg : 1, nbig = 1029, nu = nmain > nbig ? nmain : nbig;
    double *u = xcalloc(nu, sizeof *u), *lens = xcalloc(nu, sizeof *lens);
    make_params(&r, nseg, nmain, u, lens); /* every call sees every kind of parameter */
    make_params(&r, nseg, nu - nmain, u + nmain, lens + nmain);
    xcache xu = {xcalloc(nu * 3 * c->spec.dim, sizeof(tc_expect)), 0}, xl = {xcalloc(68 * 3 * c->spec.dim, sizeof(tc_expect)), 0};
    for (int cp = 0; cp < 2; cp++) {
        if (!cv[cp]) continue;
        for (int ep = wide ? 1 : 0; ep < 2; ep++) {
            xu.ready = xl.ready = 0;
            char key[192];
            snprintf(key, sizeof key, "%s create_%s", c->name, cp ? "f64" : "f32");
            for (int q = 0; q <= 3 * L_COUNT; q++) { /* every nderiv and layout, then once with many u */
                const int nd = q < 3 * L_COUNT ? q / L_COUNT : 2, l = q < 3 * L_COUNT ? q % L_COUNT : L_INTERLEAVED;
                const size_t n = q < 3 * L_COUNT ? nmain : nbig;
                if (ep) eval_f64(cv[cp], &m[cp], u, n, nd, l, key, &xu);
                else eval_f32(cv[cp], &m[cp], u, n, nd, l, key, &xu);
                ncalls++;
            }
            if (cp != ep) continue;
            for (size_t n = 0; n <= 67; n += all_lengths ? 1 : 5) {
                if (ep) eval_f64(cv[cp], &m[cp], lens, n, (int)(n % 3), (int)(n % L_COUNT), key, &xl);
                else eval_f32(cv[cp], &m[cp], lens, n, (int)(n % 3), (int)(n % L_COUNT), key, &xl);
                ncalls++;
            }
        }
        tmk_curve_destroy(cv[cp]);
        cr_free(&m[cp]);
    }
    free(xu.x);
    free(xl.x);
    free(u);
    free(lens);
    free(pts);
}

int main(int argc, char **argv)
{
    const char *want = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--isa") == 0 && i + 1 < argc) want = argv[++i];
        else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) i++;
        else {
            fprintf(stderr, "usage: curve_obj [--isa scalar|sse2|avx2|avx512|neon] [--seed N]\n");
            return 2;
        }
    }
    const uint64_t seed = tt_seed(argc, argv);
    const double scale = tt_scale();
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fault;
    sigaction(SIGSEGV, &sa, NULL);
    sigaction(SIGBUS, &sa, NULL);
    printf("curve_obj: seed %llu (repeat with TMK_SEED=%llu), scale %g\n", (unsigned long long)seed,
           (unsigned long long)seed, scale);
    if (!tc_ld_resolves(TC_F64))
        printf("curve_obj: long double cannot resolve the f64 bound here: f64 values are not compared with the exact ones\n");
    tmk_isa run[TMK_ISA_COUNT];
    int nrun = 0;
    if (want) {
        const tmk_isa isa = tt_isa_parse(want);
        if (isa == TMK_ISA_COUNT) {
            fprintf(stderr, "curve_obj: unknown ISA '%s'\n", want);
            return 2;
        }
        if (!tmk_isa_available(isa)) {
            if (isa == TMK_ISA_SCALAR) return 1;
            printf("curve_obj: %s cannot run on this machine: SKIP\n", want);
            return 77;
        }
        run[nrun++] = isa;
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (i != (int)isa && tmk_isa_available((tmk_isa)i) && tt_isa_fused((tmk_isa)i) == tt_isa_fused(isa))
                run[nrun++] = (tmk_isa)i;
    } else {
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (tmk_isa_available((tmk_isa)i)) run[nrun++] = (tmk_isa)i;
    }
    tt_rng rng;
    tt_rng_seed(&rng, seed);
    make_confs(&rng);
    const size_t nmain = (size_t)(100 * scale) < 60 ? 60 : (size_t)(100 * scale) > 1000 ? 1000 : (size_t)(100 * scale);
    for (int q = 0; q < nrun; q++) {
        cur_isa = tmk_isa_name(run[q]);
        cur_fused = tt_isa_fused(run[q]);
        grp_pos = 0;
        if (tmk_isa_select(run[q]) != TMK_OK) fail("tmk_isa_select(%s)", cur_isa);
        for (int i = 0; i < nconf; i++) run_conf(&confs[i], seed ^ ((uint64_t)(i + 1) << 36), nmain, scale >= 0.5);
    }
    printf("curve_obj: %d curves on", nconf);
    for (int q = 0; q < nrun; q++) printf(" %s", tmk_isa_name(run[q]));
    printf("; %llu eval calls, %llu compared bit for bit within fusedness groups\n", ncalls, group_compared);
    static const char *const kinds[] = {"catmull-rom", "bspline", "bezier", "hermite", "basis"};
    printf("curve_obj: worst |err|/bound, orders 0 1 2, f32 | f64:");
    for (int k = 0; k <= TMK_CURVE_BASIS; k++)
        printf("%s %s %.3f %.3f %.3f | %.3f %.3f %.3f", k ? ";" : "", kinds[k], worst_of[k][0][0], worst_of[k][1][0],
               worst_of[k][2][0], worst_of[k][0][1], worst_of[k][1][1], worst_of[k][2][1]);
    printf("\n");
    if (failures) {
        printf("curve_obj: %ld failures (seed %llu)\n", failures, (unsigned long long)seed);
        return 1;
    }
    printf("curve_obj: ok\n");
    return 0;
}
