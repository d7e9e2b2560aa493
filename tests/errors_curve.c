/* errors_curve.c -- errors' curve cases: every bad input of tmk_curve_create and tmk_curve_eval in tmk.h's order of checks, that refusals write nothing, the overlap rule element by element, TMK_ERR_UNSUPPORTED. */
/*
 * Run by errors (its rows join docs/bad-inputs.md) and by `errors --curve-unsupported` with
 * TMK_ISA naming an ISA that cannot run (meson sets TMK_ISA=bogus): create works, eval's earlier
 * checks keep their statuses, a valid eval is TMK_ERR_UNSUPPORTED and writes nothing, until
 * tmk_isa_select succeeds.
 * Each rule has a case of its own and, where two rules meet, a case with both broken, which
 * must get the earlier rule's status. Every create and eval runs in f32 and f64. The points
 * end at a guard page, so a create that reads them before refusing a size faults; a refused
 * eval must leave the whole arena (u, outputs, everything around) as it was and a refused
 * create must set *curve = NULL. The overlap rule (no output element may share a byte with u
 * or another output element; padding d >= dim and orders past nderiv do not count) is checked
 * on fixed cases and on random layouts against a byte-interval model; the legal ones must give
 * the same bits as separate arrays and touch nothing else.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <unistd.h>
#include "curve_ref.h" /* before errors.h: its N is errors' sample count */
#include "errors.h"
#undef N /* here N is a curve's point count */

/* ---- points at the end of a guard page; errors' arena, element i in precision p ------------- */
static th_guard pts_guard;
static size_t guard_body;
static void *at_guard(size_t bytes) /* bytes <= guard_body */
{
    return pts_guard.end - bytes;
}
static void guard_init(void)
{
    guard_body = 16 * (size_t)sysconf(_SC_PAGESIZE);
    th_guard_init(&pts_guard, guard_body);
}

/* Element i of the arena in precision p (0 f32, 1 f64), plus bytes; and where its snapshot is. */
static void *el(int p, size_t i, size_t bytes)
{
    return (p ? (unsigned char *)arena64 : (unsigned char *)arena) + (p ? 8 : 4) * i + bytes;
}
static unsigned char *snap_of(int p, const unsigned char *e)
{
    return (p ? (unsigned char *)snapshot64 : (unsigned char *)snapshot) + (e - (p ? (unsigned char *)arena64 : (unsigned char *)arena));
}
/* The arena as it is now is what must stay (after writing a call's parameters into it). */
static void resnap(void)
{
    memcpy(snapshot, arena, sizeof arena);
    memcpy(snapshot64, arena64, sizeof arena64);
}

/* ---- one entry point per precision ------------------------------------------------------------ */
static tmk_curve *const JUNK = (tmk_curve *)(uintptr_t)0x10;
static const char *const cname[2] = {"tmk_curve_create_f32", "tmk_curve_create_f64"};
static const char *const ename[2] = {"tmk_curve_eval_f32", "tmk_curve_eval_f64"};
static const char *const kname[] = {"catmull-rom", "bspline", "bezier", "hermite", "basis"};
static const char *const endname[] = {"open", "through", "closed"};

/* Points (packed double values) copied at stride into the guard region in precision p, the rest
 * of each point NaN (never read). NULL for N*stride too large for the region: then the last
 * element, at the guard, stands for all. */
static const void *place(int p, const double *src, size_t N, size_t dim, size_t stride)
{
    const size_t es = p ? 8 : 4, len = N ? (N - 1) * stride + dim : dim;
    if (len * es > guard_body) return at_guard(es);
    unsigned char *b = at_guard(len * es);
    for (size_t i = 0; i < len; i++) {
        const size_t pt = i / stride, d = i % stride;
        const double v = d < dim && pt < N ? src[pt * dim + d] : NAN;
        if (p) memcpy(b + i * 8, &v, 8);
        else {
            const float f = (float)v;
            memcpy(b + i * 4, &f, 4);
        }
    }
    return b;
}

/* create in precision p; checks *curve = NULL on failure (and destroys a success). */
static tmk_status create(int p, const tmk_curve_spec *sp, const void *pts, size_t N, size_t stride, int null_curve)
{
    tmk_curve *c = JUNK;
    const tmk_status st = p ? tmk_curve_create_f64(sp, pts, N, stride, null_curve ? NULL : &c)
                            : tmk_curve_create_f32(sp, pts, N, stride, null_curve ? NULL : &c);
    if (null_curve) return st;
    if (st != TMK_OK) TH_CHECK(c == NULL, "%s refused (%s) but *curve = %p", cname[p], status_names[st], (void *)c);
    else TH_CHECK(c != NULL && c != JUNK, "%s succeeded without a curve", cname[p]);
    if (st == TMK_OK) tmk_curve_destroy(c);
    return st;
}

static tmk_status eval(int p, const tmk_curve *c, const void *u, size_t n, int nd, void *const *out, size_t stride)
{
    return p ? tmk_curve_eval_f64(c, u, n, nd, (double *const *)out, stride)
             : tmk_curve_eval_f32(c, u, n, nd, (float *const *)out, stride);
}

/* ---- create ------------------------------------------------------------------------------------- */

/* Distinct points: a spiral, so no two points coincide in any dim. */
static double pts[64 * CR_DIM];
static void make_points(void)
{
    for (int i = 0; i < 64; i++)
        for (int d = 0; d < CR_DIM; d++) pts[i * CR_DIM + d] = (1.0 + 0.1 * i) * cos(0.7 * i + d) + 0.01 * d;
}
static tmk_curve_spec spec(tmk_curve_kind k, tmk_curve_ends e, double alpha, size_t dim)
{
    tmk_curve_spec s = {k, e, alpha, NULL, 0, dim, 0};
    return s;
}

static void test_create(int p)
{
    const char *nm = cname[p];
    const tmk_basis bz = tmk_basis_bezier();
    tmk_curve_spec s = spec(TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, 3);
    /* The points are placed again for every call: place() reuses the one guard region. */
#define P place(p, pts, 6, 3, 4)
    EXPECT(create(p, &s, P, 6, 4, 0), TMK_OK, "%s valid (catmull-rom open, alpha 0.5, dim 3, stride 4, 6 points)", nm);
    /* 1. NULL */
    EXPECT(create(p, NULL, P, 6, 4, 0), TMK_ERR_NULL, "%s NULL spec", nm);
    EXPECT(create(p, &s, NULL, 6, 4, 0), TMK_ERR_NULL, "%s NULL points", nm);
    EXPECT(create(p, &s, P, 6, 4, 1), TMK_ERR_NULL, "%s NULL curve", nm);
    EXPECT(create(p, &s, NULL, 0, 0, 0), TMK_ERR_NULL, "%s NULL points, 0 points and stride 0", nm);
    tmk_curve_spec bad = s;
    bad.kind = (tmk_curve_kind)77;
    EXPECT(create(p, &bad, NULL, 6, 4, 0), TMK_ERR_NULL, "%s NULL points and kind 77", nm);
    EXPECT(create(p, &bad, P, 6, 4, 1), TMK_ERR_NULL, "%s NULL curve and kind 77", nm);
    /* 2. kind, ends */
    static const int bad_kinds[] = {TMK_CURVE_BASIS + 1, -1, 1000, INT_MIN};
    for (size_t q = 0; q < sizeof bad_kinds / sizeof bad_kinds[0]; q++) {
        bad = s;
        bad.kind = (tmk_curve_kind)bad_kinds[q];
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_ERR_INVALID, "%s kind %d", nm, bad_kinds[q]);
        bad.ends = (tmk_curve_ends)3;
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_ERR_INVALID, "%s kind %d and ends 3", nm, bad_kinds[q]);
    }
    static const int bad_ends[] = {TMK_ENDS_CLOSED + 1, -1, INT_MAX};
    for (size_t q = 0; q < sizeof bad_ends / sizeof bad_ends[0]; q++) {
        bad = s;
        bad.ends = (tmk_curve_ends)bad_ends[q];
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_ERR_INVALID, "%s ends %d", nm, bad_ends[q]);
        bad.kind = TMK_CURVE_BASIS;
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_ERR_INVALID, "%s ends %d, basis kind with NULL basis", nm, bad_ends[q]);
    }
    bad = s;
    bad.kind = (tmk_curve_kind)5;
    bad.dim = 0;
    EXPECT(create(p, &bad, P, 0, 0, 0), TMK_ERR_INVALID, "%s kind 5, dim 0 and 0 points", nm);
    /* 3. the basis kind's basis */
    tmk_curve_spec bs = spec(TMK_CURVE_BASIS, TMK_ENDS_OPEN, NAN, 3);
    bs.step = 1;
    EXPECT(create(p, &bs, P, 6, 4, 0), TMK_ERR_NULL, "%s basis kind, NULL basis", nm);
    bs.dim = 0;
    bs.ends = TMK_ENDS_THROUGH;
    EXPECT(create(p, &bs, P, 6, 4, 0), TMK_ERR_NULL, "%s basis kind, NULL basis, dim 0 and THROUGH", nm);
    bs = spec(TMK_CURVE_BASIS, TMK_ENDS_OPEN, NAN, 3);
    bs.basis = &bz;
    bs.step = 1;
    EXPECT(create(p, &bs, P, 6, 4, 0), TMK_OK, "%s basis kind, alpha NaN (not read)", nm);
    /* Fields other kinds do not read: a basis pointer at a guard page, NaN alpha, step 0. */
    const tmk_basis *unreadable = (const tmk_basis *)((char *)at_guard(0) + 64);
    for (int k = TMK_CURVE_BSPLINE; k <= TMK_CURVE_HERMITE; k++) {
        tmk_curve_spec o = spec((tmk_curve_kind)k, TMK_ENDS_OPEN, NAN, 3);
        o.basis = unreadable;
        o.step = 0;
        const size_t N = k == TMK_CURVE_HERMITE ? 6 : 7;
        EXPECT(create(p, &o, place(p, pts, N, 3, 3), N, 3, 0), TMK_OK, "%s %s, alpha NaN, step 0, basis unreadable (none read)", nm, kname[k]);
    }
    s.basis = unreadable;
    EXPECT(create(p, &s, P, 6, 4, 0), TMK_OK, "%s catmull-rom, basis unreadable (not read)", nm);
    s.basis = NULL;
    /* 4. INVALID: dim, stride, flags, alpha, THROUGH where it does not exist */
    static const size_t bad_dims[] = {0, TMK_CURVE_MAX_DIM + 1, SIZE_MAX};
    for (size_t q = 0; q < 3; q++) {
        bad = s;
        bad.dim = bad_dims[q];
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_ERR_INVALID, "%s dim %zu", nm, bad_dims[q]);
        EXPECT(create(p, &bad, P, 0, 4, 0), TMK_ERR_INVALID, "%s dim %zu and 0 points", nm, bad_dims[q]);
    }
    bad = s;
    bad.dim = TMK_CURVE_MAX_DIM;
    EXPECT(create(p, &bad, place(p, pts, 6, 16, 16), 6, 16, 0), TMK_OK, "%s dim 16", nm);
    EXPECT(create(p, &s, P, 6, 2, 0), TMK_ERR_INVALID, "%s stride = dim - 1", nm);
    EXPECT(create(p, &s, P, 6, 0, 0), TMK_ERR_INVALID, "%s stride 0", nm);
    EXPECT(create(p, &s, P, 3, 2, 0), TMK_ERR_INVALID, "%s stride < dim and too few points", nm);
    static const unsigned bad_flags[] = {2u, 3u, 0x80000000u, ~0u};
    for (size_t q = 0; q < 4; q++) {
        bad = s;
        bad.flags = bad_flags[q];
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_ERR_INVALID, "%s flags %#x", nm, bad_flags[q]);
    }
    bad = s;
    bad.flags = TMK_CURVE_ARC_LENGTH;
    EXPECT(create(p, &bad, P, 6, 4, 0), TMK_OK, "%s flags TMK_CURVE_ARC_LENGTH", nm);
    static const double bad_alpha[] = {NAN, -NAN, -0.25, -0x1p-1074, 0x1.0000000000001p0, 2.0, INFINITY, -INFINITY};
    for (size_t q = 0; q < sizeof bad_alpha / sizeof bad_alpha[0]; q++) {
        bad = s;
        bad.alpha = bad_alpha[q];
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_ERR_INVALID, "%s catmull-rom alpha %a", nm, bad_alpha[q]);
    }
    static const double good_alpha[] = {0.0, -0.0, 0x1p-1074, 0.3, 1.0};
    for (size_t q = 0; q < sizeof good_alpha / sizeof good_alpha[0]; q++) {
        bad = s;
        bad.alpha = good_alpha[q];
        EXPECT(create(p, &bad, P, 6, 4, 0), TMK_OK, "%s catmull-rom alpha %a", nm, good_alpha[q]);
    }
    for (int k = TMK_CURVE_BEZIER; k <= TMK_CURVE_BASIS; k++) {
        bad = spec((tmk_curve_kind)k, TMK_ENDS_THROUGH, 0.0, 3);
        bad.basis = &bz;
        bad.step = 3;
        EXPECT(create(p, &bad, place(p, pts, 7, 3, 4), 7, 4, 0), TMK_ERR_INVALID, "%s %s THROUGH", nm, kname[k]);
        EXPECT(create(p, &bad, place(p, pts, 5, 3, 4), 5, 4, 0), TMK_ERR_INVALID, "%s %s THROUGH and a count no row takes", nm, kname[k]);
    }
    /* 5. SIZE: every row's counts (the model's table) at stride dim, step 0, nseg >= 2^31, overflow */
    for (int k = 0; k <= TMK_CURVE_BASIS; k++)
        for (int e = 0; e < 3; e++)
            for (size_t step = k == TMK_CURVE_BASIS ? 0 : 1; step <= (k == TMK_CURVE_BASIS ? 4u : 1u); step++) {
                tmk_curve_spec r = spec((tmk_curve_kind)k, (tmk_curve_ends)e, 0.5, 2);
                r.basis = &bz;
                r.step = step;
                record_on = 0; /* one row for the table below */
                for (size_t N = 0; N <= 14; N++) {
                    size_t ns;
                    const tmk_status want = cr_shape(r.kind, r.ends, N, step, &ns);
                    EXPECT(create(p, &r, place(p, pts, N, 2, 2), N, 2, 0), want, "%s %s %s step %zu, %zu points", nm, kname[k], endname[e], step, N);
                }
                record_on = 1;
            }
    row_add(p ? "tmk_curve_create_f64 every kind and ends, step 0..4, 0..14 points: a count that does not fit its row"
              : "tmk_curve_create_f32 every kind and ends, step 0..4, 0..14 points: a count that does not fit its row",
            status_names[TMK_ERR_SIZE]);
    const size_t two31 = (size_t)1 << 31;
    static const struct { int k, e; size_t step, add, mul; } huge[] = {
        {TMK_CURVE_CATMULL_ROM, TMK_ENDS_CLOSED, 0, 0, 1}, {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0, 3, 1},
        {TMK_CURVE_CATMULL_ROM, TMK_ENDS_THROUGH, 0, 1, 1}, {TMK_CURVE_BSPLINE, TMK_ENDS_THROUGH, 0, 3, 1},
        {TMK_CURVE_BEZIER, TMK_ENDS_OPEN, 0, 1, 3}, {TMK_CURVE_HERMITE, TMK_ENDS_CLOSED, 0, 0, 2},
        {TMK_CURVE_BASIS, TMK_ENDS_OPEN, 2, 2, 2}, {TMK_CURVE_BASIS, TMK_ENDS_CLOSED, 1, 0, 1}};
    for (size_t q = 0; q < sizeof huge / sizeof huge[0]; q++) {
        tmk_curve_spec r = spec((tmk_curve_kind)huge[q].k, (tmk_curve_ends)huge[q].e, 0.5, 1);
        r.basis = &bz;
        r.step = huge[q].step;
        const size_t N = two31 * huge[q].mul + huge[q].add; /* nseg = 2^31: refused before a point is read */
        EXPECT(create(p, &r, at_guard(8), N, 1, 0), TMK_ERR_SIZE, "%s %s %s: nseg = 2^31 (the points are not read)", nm, kname[huge[q].k], endname[huge[q].e]);
    }
    bs = spec(TMK_CURVE_BASIS, TMK_ENDS_OPEN, 0.0, 3);
    bs.basis = &bz;
    EXPECT(create(p, &bs, P, 6, 4, 0), TMK_ERR_SIZE, "%s basis kind, step 0", nm);
    bs.ends = TMK_ENDS_CLOSED;
    EXPECT(create(p, &bs, P, 4, 4, 0), TMK_ERR_SIZE, "%s basis kind closed, step 0", nm);
    EXPECT(create(p, &s, at_guard(8), 4, SIZE_MAX / 3, 0), TMK_ERR_SIZE, "%s (N-1)*stride + dim overflowing (N 4, stride SIZE_MAX/3)", nm);
    EXPECT(create(p, &s, at_guard(8), 2, SIZE_MAX - 1, 0), TMK_ERR_SIZE, "%s (N-1)*stride + dim overflowing (N 2, stride SIZE_MAX-1)", nm);
    EXPECT(create(p, &s, at_guard(8), 5, SIZE_MAX / 2, 0), TMK_ERR_SIZE, "%s (N-1)*stride overflowing (N 5, stride SIZE_MAX/2)", nm);
    /* 6. DOMAIN, and its order against SIZE and coincident points */
    double q[8 * 3];
    static const double nonfinite[] = {NAN, INFINITY, -INFINITY};
    static const size_t where[] = {0, 1, 10, 23};
    for (size_t a = 0; a < 3; a++)
        for (size_t w = 0; w < 4; w++) {
            memcpy(q, pts, sizeof q);
            q[where[w]] = nonfinite[a];
            EXPECT(create(p, &s, place(p, q, 8, 3, 3), 8, 3, 0), TMK_ERR_DOMAIN, "%s points[%zu] = %g", nm, where[w], nonfinite[a]);
            EXPECT(create(p, &s, place(p, q, 8, 3, 3), 3, 3, 0), TMK_ERR_SIZE, "%s points[%zu] = %g and too few points", nm, where[w], nonfinite[a]);
            memcpy(&q[5 * 3], &q[4 * 3], 3 * sizeof q[0]);
            EXPECT(create(p, &s, place(p, q, 8, 3, 3), 8, 3, 0), TMK_ERR_DOMAIN, "%s points[%zu] = %g and p4 = p5 (alpha 0.5)", nm, where[w], nonfinite[a]);
        }
    EXPECT(create(p, &s, P, 6, 4, 0), TMK_OK, "%s NaN in every padding element d >= dim (not read)", nm);
    bs = spec(TMK_CURVE_BASIS, TMK_ENDS_OPEN, 0.0, 3);
    tmk_basis nb = bz;
    bs.basis = &nb;
    bs.step = 1;
    for (int a = 0; a < 3; a++) {
        nb = bz;
        nb.m[a][3 - a] = nonfinite[a];
        EXPECT(create(p, &bs, P, 6, 4, 0), TMK_ERR_DOMAIN, "%s basis entry m[%d][%d] = %g", nm, a, 3 - a, nonfinite[a]);
        EXPECT(create(p, &bs, P, 3, 4, 0), TMK_ERR_SIZE, "%s basis entry m[%d][%d] = %g and 3 points", nm, a, 3 - a, nonfinite[a]);
    }
    /* 7. coincident consecutive points with alpha > 0: INVALID; alpha 0 or other kinds: fine */
    for (int e = 0; e < 3; e++)
        for (int c = 0; c < 6; c++) {
            if (c == 5 && e != TMK_ENDS_THROUGH) continue;
            const size_t N = c == 5 ? 2 : 7;
            memcpy(q, pts, sizeof q);
            size_t i = c == 0 ? 0 : c == 1 ? N - 2 : c == 2 ? 3 : c == 3 ? N - 1 : c == 4 ? 2 : 0;
            int want_bad = 1;
            if (c == 3) { /* p_{N-1} = p_0: a pair only when closed */
                memcpy(&q[(N - 1) * 3], q, 3 * sizeof q[0]);
                want_bad = e == 2;
            } else if (c == 4) { /* p_2 = p_0: never a consecutive pair */
                memcpy(&q[2 * 3], q, 3 * sizeof q[0]);
                want_bad = 0;
            } else {
                memcpy(&q[(i + 1) * 3], &q[i * 3], 3 * sizeof q[0]);
                if (c == 2) q[i * 3] = 0.0, q[(i + 1) * 3] = -0.0; /* -0 = +0 */
            }
            tmk_curve_spec r = spec(TMK_CURVE_CATMULL_ROM, (tmk_curve_ends)e, 0.3, 3);
            EXPECT(create(p, &r, place(p, q, N, 3, 5), N, 5, 0), want_bad ? TMK_ERR_INVALID : TMK_OK,
                   "%s catmull-rom %s alpha 0.3, %s", nm, endname[e],
                   c == 0 ? "p_0 = p_1" : c == 1 ? "p_{N-2} = p_{N-1}" : c == 2 ? "p_3 = p_4 (+0 and -0)" : c == 3 ? "p_{N-1} = p_0"
                   : c == 4 ? "p_2 = p_0" : "2 points, equal");
            r.alpha = 0.0;
            EXPECT(create(p, &r, place(p, q, N, 3, 5), N, 5, 0), TMK_OK, "%s catmull-rom %s alpha 0, coincident points", nm, endname[e]);
            r.kind = TMK_CURVE_BSPLINE;
            r.alpha = 0.5;
            EXPECT(create(p, &r, place(p, q, N < 4 ? 4 : N, 3, 5), N < 4 ? 4 : N, 5, 0), TMK_OK, "%s bspline, coincident points (alpha not read)", nm);
        }
#undef P
}

/* Out of memory: a child whose address space leaves no room for the curve's coefficients. */
#if ERR_NOMEM_TESTABLE
enum { NOMEM_NP = 200000 };
static int create_nomem(void *points)
{
    tmk_curve_spec s = spec(TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 0.0, 16);
    tmk_curve *c = JUNK;
    const tmk_status st = tmk_curve_create_f64(&s, points, NOMEM_NP, 16, &c);
    return st == TMK_ERR_NOMEM && c == NULL;
}
#endif
static void test_nomem(void)
{
    row_add("tmk_curve_create_f64 200000 points at dim 16 under a small RLIMIT_AS (Linux, not under ASan or qemu)",
            "TMK_ERR_NOMEM, *curve = NULL");
#if ERR_NOMEM_TESTABLE
    /* Mapped, not malloc'ed: the child exits without freeing it, and memcheck counts a heap block
     * the child no longer points to as a leak (exit status 99 instead of the child's verdict). */
    th_guard g;
    th_guard_init(&g, (size_t)NOMEM_NP * 16 * sizeof(double));
    double *big = (double *)(void *)g.begin;
    for (size_t i = 0; i < (size_t)NOMEM_NP * 16; i++) big[i] = (double)(i % 977) + (double)(i / 16) * 1e-3;
    const int st = under_small_rlimit(create_nomem, big);
    if (st == 77) printf("errors: RLIMIT_AS has no effect here: curve out of memory not tested\n");
    else TH_CHECK(st == 0, "create under a small RLIMIT_AS: not TMK_ERR_NOMEM with *curve NULL (child status %d)", st);
    th_guard_free(&g);
#endif
}

#include "errors_curve_eval.h"

void test_curves(uint64_t seed)
{
    guard_init();
    make_points();
    TH_CHECK(tmk_curve_segments(NULL) == 0 && tmk_curve_dim(NULL) == 0, "segments/dim of NULL");
    tmk_curve_destroy(NULL);
    row_add("tmk_curve_segments(NULL), tmk_curve_dim(NULL), tmk_curve_destroy(NULL)", "0, 0, no effect");
    for (int p = 0; p < 2; p++) test_create(p);
    test_nomem();
    th_rng r;
    th_rng_seed(&r, seed);
    for (int p = 0; p < 2; p++) {
        test_eval(p);
        test_overlap_random(p, &r);
    }
    row_add("tmk_curve_eval_* with TMK_ISA naming an unavailable ISA (the meson test errors-curve-unsupported)",
            "earlier checks keep their statuses; a valid call TMK_ERR_UNSUPPORTED, writing nothing, until tmk_isa_select succeeds");
    th_guard_free(&pts_guard);
}
