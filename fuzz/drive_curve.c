/* drive_curve.c -- the fuzz driver of curve objects: tmk_curve_create_f32/_f64 (valid and refused specs; non-finite, coincident, huge and tiny points) and tmk_curve_eval_f32/_f64 of curves of either precision, on guarded, interleaved and overlapping arrays. */
/*
 * A case is one create and one evaluation. create must return the status curve_model.c derives
 * from tmk.h's checks in their order, set *curve to NULL when it fails, leave its points alone and
 * keep a copy of them (they are scrubbed and freed before the evaluation); tmk_curve_segments and
 * tmk_curve_dim must report the shape. The evaluation runs on every available ISA and aborts when
 * its status is not tmk.h's (n == 0, NULL pointers, nderiv and out_stride, NULL out[o], sizes,
 * overlaps -- found by marking every element the call may touch, not by the library's
 * arithmetic), a refused call writes anything, a result leaves tests/contract.h's tc_curve /
 * tc_curve_basis bound on the model's exact coefficients where tmk.h's conditions hold, NaN u
 * does not give NaN in every coordinate of every order, any element that is not an output's
 * (padding d >= dim, gaps between interleaved orders, u, guards) changes, or two ISAs of one
 * fusedness differ in a bit.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "curve.h"

typedef tmk_status (*cv_create_fn)(const tmk_curve_spec *spec, const void *points, size_t npoints,
                                   size_t stride, tmk_curve **curve);
typedef tmk_status (*cv_eval_fn)(const tmk_curve *curve, const void *u, size_t n, int nderiv,
                                 void *const *out, size_t out_stride);

/* An entry: the create of the curve's precision cp, then the evaluation of the entry's. */
typedef struct cv_fns {
    const fz_prec *cp;
    cv_create_fn create;
    cv_eval_fn eval;
} cv_fns;

/* ---- Entries -------------------------------------------------------------------------------- */

static tmk_status ad_create_f32(const tmk_curve_spec *spec, const void *points, size_t npoints,
                                size_t stride, tmk_curve **curve)
{
    return tmk_curve_create_f32(spec, points, npoints, stride, curve);
}

static tmk_status ad_create_f64(const tmk_curve_spec *spec, const void *points, size_t npoints,
                                size_t stride, tmk_curve **curve)
{
    return tmk_curve_create_f64(spec, points, npoints, stride, curve);
}

static tmk_status ad_eval_f32(const tmk_curve *curve, const void *u, size_t n, int nderiv,
                              void *const *out, size_t out_stride)
{
    return tmk_curve_eval_f32(curve, u, n, nderiv, (float *const *)out, out_stride);
}

static tmk_status ad_eval_f64(const tmk_curve *curve, const void *u, size_t n, int nderiv,
                              void *const *out, size_t out_stride)
{
    return tmk_curve_eval_f64(curve, u, n, nderiv, (double *const *)out, out_stride);
}

static const cv_fns f32_f32 = {&fz_f32, ad_create_f32, ad_eval_f32},
                    f64_f64 = {&fz_f64, ad_create_f64, ad_eval_f64},
                    f32_f64 = {&fz_f64, ad_create_f64, ad_eval_f32},
                    f64_f32 = {&fz_f32, ad_create_f32, ad_eval_f64};

/* The order is the seeds' (fuzz_eval.c): append, never reorder. */
static const fz_entry cv_entries[] = {
    {"tmk_curve_eval_f32", &fz_f32, 0, 0, &f32_f32},
    {"tmk_curve_eval_f64", &fz_f64, 0, 0, &f64_f64},
    {"tmk_curve_eval_f32 of a tmk_curve_create_f64 curve", &fz_f32, 0, 0, &f32_f64},
    {"tmk_curve_eval_f64 of a tmk_curve_create_f32 curve", &fz_f64, 0, 0, &f64_f32},
};

static const cv_fns *fns(const fz_case *c) { return c->e->fns; }

/* ---- The case ------------------------------------------------------------------------------- */

/* The NULL pointer a case passes to the evaluation, if any. */
enum { NUL_NONE, NUL_CURVE, NUL_U, NUL_OUT, NUL_ORDER };

#define CV_MAX_EXPECT 49152            /* the most outputs a case checks: n*(nderiv+1)*dim */

static const tmk_basis nan_basis = {{{NAN, NAN, NAN, NAN}, {NAN, NAN, NAN, NAN},
                                     {NAN, NAN, NAN, NAN}, {NAN, NAN, NAN, NAN}}};

typedef struct cv_case {
    tmk_curve_spec spec;    /* basis resolved: &c->m, NULL, or nan_basis (kinds that ignore it) */
    int null_create;        /* 0, or 1 spec / 2 points / 3 curve passed as NULL */
    size_t npoints, stride; /* as passed */
    size_t avail;           /* point elements allocated: all (N-1)*stride + dim, or a few */
    int pmode, inject;
    /* evaluation */
    int nderiv, nul, nul_o, nptrs, nout; /* nout: output regions laid out (nderiv + 1 in 1..3) */
    size_t out_stride, n_claim;          /* n_claim: the n passed; c->n elements of u exist */
    int lay, perm, gaps[3], mv_from, mv_to;
    long mv_shift;
    int umode;
    int held;            /* every point element exists (avail = (N-1)*stride + dim) */
    cm_verdict verdict;  /* the model's create status and nseg */
} cv_case;

static cv_case *ext(const fz_case *c) { return c->ext; }

/* dim for sizes and layouts when the spec's is out of range (the call refuses it first). */
static size_t dim_of(const cv_case *x) { return x->spec.dim >= 1 && x->spec.dim <= TMK_CURVE_MAX_DIM ? x->spec.dim : 1; }

/* ---- Decoding ------------------------------------------------------------------------------- */

/* npoints for nseg segments of the spec's kind and ends (any npoints for kinds outside the enum). */
static size_t points_for(const tmk_curve_spec *sp, size_t nseg)
{
    const int closed = sp->ends == TMK_ENDS_CLOSED;
    const size_t step = sp->step >= 1 && sp->step <= 16 ? sp->step : 1;
    switch ((unsigned)sp->kind) {
    case TMK_CURVE_CATMULL_ROM:
        return sp->ends == TMK_ENDS_OPEN ? nseg + 3 : closed ? (nseg < 3 ? 3 : nseg) : nseg + 1;
    case TMK_CURVE_BSPLINE: return closed ? (nseg < 3 ? 3 : nseg) : nseg + 3;
    case TMK_CURVE_BEZIER: return closed ? 3 * nseg : 3 * nseg + 1;
    case TMK_CURVE_HERMITE: return closed ? 2 * (nseg < 2 ? 2 : nseg) : 2 * nseg + 2;
    case TMK_CURVE_BASIS:
        if (!closed) return 4 + (nseg - 1) * step;
        return nseg * step < 4 ? (4 + step - 1) / step * step : nseg * step;
    default: return nseg + 3;
    }
}

static void decode_spec(fz_src *r, fz_case *c, cv_case *x)
{
    const fz_prec *cp = fns(c)->cp;
    tmk_curve_spec *sp = &x->spec;
    const uint8_t kb = src_u8(r), eb = src_u8(r), ab = src_u8(r), db = src_u8(r), fb = src_u8(r);
    const uint8_t stb = src_u8(r), bb = src_u8(r), nulb = src_u8(r);
    static const unsigned odd_kind[] = {5, UINT_MAX, 1u << 30}, odd_ends[] = {3, UINT_MAX, 255};
    sp->kind = (tmk_curve_kind)(kb < 248 ? kb % 5u : odd_kind[kb % 3]);
    sp->ends = (tmk_curve_ends)(eb < 248 ? eb % 3u : odd_ends[eb % 3]);
    /* alpha: the named ones, any in [0, 1] and its edges, and what Catmull-Rom refuses (the other
     * kinds must not read it) */
    static const double odd_alpha[] = {-0.0, DBL_TRUE_MIN, 1.0 - DBL_EPSILON / 2, 1e-300,
                                       NAN, -DBL_TRUE_MIN, 1.0 + DBL_EPSILON, -INFINITY};
    const uint32_t au = src_u32(r);
    switch (ab % 8) {
    case 0: sp->alpha = 0.0; break;
    case 1: case 2: sp->alpha = 0.5; break;
    case 3: sp->alpha = 1.0; break;
    case 4: case 5: sp->alpha = (double)au * 0x1p-32; break;
    case 6: sp->alpha = odd_alpha[(ab / 8) % 8]; break;
    default: sp->alpha = ab >= 128 ? 0.0 : 0.5; break;
    }
    static const size_t odd_dim[] = {0, TMK_CURVE_MAX_DIM + 1, SIZE_MAX, (size_t)1 << 32};
    static const size_t dims[8] = {1, 1, 2, 3, 3, 4, 16, 0};
    sp->dim = db >= 248 ? odd_dim[db % 4] : dims[db % 8] ? dims[db % 8] : 1 + (db / 8u) % 16;
    static const unsigned odd_flags[] = {2u, 3u, 0x80000000u, ~0u};
    sp->flags = fb < 224 ? 0u : fb < 240 ? TMK_CURVE_ARC_LENGTH : odd_flags[fb % 4];
    static const size_t odd_step[] = {0, 5, 7, SIZE_MAX};
    sp->step = sp->kind != TMK_CURVE_BASIS ? src_u64(r) /* not read */
               : stb < 240 ? 1 + stb % 4u : odd_step[stb % 4];
    if (sp->kind == TMK_CURVE_BASIS) sp->basis = bb < 248 ? &c->m : NULL;
    else sp->basis = bb % 3 == 0 ? &c->m : bb % 3 == 1 ? NULL : &nan_basis; /* not read */
    x->null_create = nulb < 250 ? 0 : 1 + nulb % 3;

    /* The point count: from a segment count (mostly a few), then counts that must be refused,
     * up to nseg = 2^31, and one valid but too large to hold (not called). */
    const uint8_t nb = src_u8(r), ob = src_u8(r), sb = src_u8(r);
    size_t nseg = nb < 216 ? 1 + nb % 12u : nb < 252 ? 1 + src_u16(r) % 300 : 1 + src_u16(r) % 3000;
    size_t N = points_for(sp, nseg);
    if (ob >= 236) {
        switch (ob % 6) {
        case 0: N = ob % 4; break;
        case 1: N += 1; break;
        case 2: N -= 1; break;
        case 3: N = points_for(sp, (size_t)1 << 31); break;
        case 4: N = points_for(sp, ((size_t)1 << 31) - 1); break;
        default: N = SIZE_MAX; break;
        }
    }
    x->npoints = N;
    /* stride: dim, a padded struct, and what create must refuse (below dim, (N-1)*stride + dim past
     * PTRDIFF_MAX elements) or cannot be held (just inside that limit). */
    const size_t dim = dim_of(x), lim = PTRDIFF_MAX / cp->esz;
    x->stride = dim + (sb % 8 < 5 ? 0 : sb % 8u - 4);
    if (sb >= 240) {
        const size_t edge = N >= 2 ? (lim - dim) / (N - 1) : SIZE_MAX;
        const size_t odd[8] = {dim - 1, 0, SIZE_MAX, edge == SIZE_MAX ? edge : edge + 1, edge, 1024,
                               dim + 4 + sb % 4u, lim};
        x->stride = odd[sb % 8];
    }
    const unsigned __int128 need = N >= 1 ? (unsigned __int128)(N - 1) * x->stride + dim : 0;
    x->held = N >= 1 && N <= CL_MAX_ELEMS && need <= CL_MAX_ELEMS;
    x->avail = x->held ? (size_t)need : 8;
}

/* The evaluation's fields; n (c->n, decoded by fz_decode_layout) is capped to keep cases cheap. */
static void decode_eval(fz_src *r, fz_case *c, cv_case *x)
{
    const fz_prec *ep = c->e->prec;
    const size_t dim = dim_of(x), lim = PTRDIFF_MAX / ep->esz;
    const uint8_t ndb = src_u8(r), lb = src_u8(r), pb = src_u8(r), osb = src_u8(r), nub = src_u8(r);
    const uint8_t ncb = src_u8(r), mb = src_u8(r), shb = src_u8(r);
    static const int odd_nd[] = {-1, 3, INT_MIN, INT_MAX};
    x->nderiv = ndb < 244 ? ndb % 3 : odd_nd[ndb % 4];
    x->nout = x->nderiv < 0 ? 1 : x->nderiv > 2 ? 3 : x->nderiv + 1;
    x->lay = c->overlap ? LAY_MOVED : lb % 8 < 4 ? LAY_SEPARATE : lb % 8 < 6 ? LAY_INTERLEAVED
             : lb % 8 == 6 ? LAY_U_BESIDE : LAY_MOVED;
    x->perm = pb % 6;
    int gsum = 0;
    for (int k = 0; k < 3; k++) gsum += x->gaps[k] = (pb >> (2 + 2 * k)) % 4 == 3 ? 1 + k : 0;
    /* out_stride: a point's orders side by side when interleaved, else dim, plus padding; and the
     * strides eval must refuse or can take only with n = 1. */
    const size_t base = x->lay == LAY_INTERLEAVED ? (size_t)x->nout * dim + (size_t)gsum : dim;
    x->out_stride = base + (osb % 8 < 5 ? 0 : osb % 8u - 4);
    if (osb >= 244) {
        const size_t odd[4] = {dim - 1, 0, SIZE_MAX, lim};
        x->out_stride = odd[osb % 4];
        if (osb & 4) c->n = 1;
    }
    /* n: huge claims that must be refused by size on a few elements of u */
    x->n_claim = c->n;
    if (ncb >= 248 && c->n) {
        c->n = c->n < 4 ? c->n : 4;
        const size_t os = x->out_stride ? x->out_stride : 1;
        x->n_claim = ncb & 1 ? SIZE_MAX : (lim - dim) / os + 2;
    } else if (c->n * (size_t)x->nout * dim > CV_MAX_EXPECT) {
        x->n_claim = c->n = CV_MAX_EXPECT / ((size_t)x->nout * dim);
    }
    x->nul = nub < 240 ? NUL_NONE : 1 + nub % 4;
    x->nul_o = (nub / 4) % x->nout;
    x->nptrs = mb >= 224 ? 3 : x->nout; /* extra entries past nderiv hold NULL: never read */
    x->mv_from = mb % (x->nout + 1);
    if (x->mv_from == x->nout) x->mv_from = CL_U;
    x->mv_to = (mb / 8) % (x->nout + 1);
    if (x->mv_to == x->nout) x->mv_to = CL_U;
    if (x->mv_to == x->mv_from) x->mv_to = x->mv_from == CL_U ? 0 : CL_U;
    /* The shift of a moved region: exact, within a point, whole points, whole points plus dim
     * (interleaving, valid), the common decoding's, or just past the target (valid). */
    const long k = 1 + (long)(c->ov_shift < 0 ? -c->ov_shift : c->ov_shift) % 4, sg = shb & 8 ? -1 : 1;
    const long os = x->out_stride <= 64 ? (long)x->out_stride : 64;
    switch (shb % 6) {
    case 0: x->mv_shift = 0; break;
    case 1: x->mv_shift = sg * (1 + (long)((shb >> 4) % (dim > 1 ? dim - 1 : 1))); break;
    case 2: x->mv_shift = sg * k * os; break;
    case 3: x->mv_shift = sg * k * os + (long)dim; break;
    case 4: x->mv_shift = c->ov_shift; break;
    default: x->mv_shift = LONG_MIN; break; /* resolved against the footprints */
    }
    x->umode = src_u8(r) % 6;
}

/* u in the spline driver's modes: the style's values, or uniform over [-0.5, nseg + 0.5],
 * integers, the float just below an integer, a sorted grid, a mixture. */
static void decode_u(fz_src *r, fz_case *c, const cv_case *x, size_t nseg)
{
    const fz_prec *p = c->e->prec;
    const long double ns = (long double)nseg;
    for (size_t i = 0; i < c->n; i++) {
        const int mode = x->umode == 5 ? 1 + src_u8(r) % 4 : x->umode;
        switch (mode) {
        case 1: p->put(c->t, i, (long double)src_u32(r) * 0x1p-32L * (ns + 1.0L) - 0.5L, 0); break;
        case 2: p->put(c->t, i, (long double)(src_u16(r) % (nseg + 1)), 0); break;
        case 3: p->put(c->t, i, (long double)(1 + src_u16(r) % nseg), 1); break;
        case 4: p->put(c->t, i, c->n > 1 ? ns * (long double)i / (long double)(c->n - 1) : 0.0L, 0); break;
        default: break;
        }
    }
}

/* The points (when all of them are held): each coordinate in its own style (four styles, so
 * coordinates differ in size), as drawn or as a walk, NaN and Inf in the padding d >= dim (never
 * read), then one injection: a non-finite coordinate, coincident points (also +0 against -0),
 * all points equal, a straight line, one coordinate near the top of the range, all near the
 * bottom. */
static void decode_points(fz_src *r, fz_case *c, cv_case *x)
{
    const fz_prec *p = fns(c)->cp;
    const size_t N = x->npoints, dim = dim_of(x), S = x->stride, A = x->avail;
    c->pts[0] = malloc(A * p->esz);
    c->off_pts[0] = src_u8(r) & 15;
    const uint8_t pm = src_u8(r), ib = src_u8(r);
    const size_t ii = src_u16(r), id = src_u8(r);
    x->pmode = pm % 3;
    x->inject = ib < 176 ? -1 : ib % 8;
    if (!x->held) {
        p->gen(r, &c->st_k[0][0], c->pts[0], A);
        return;
    }
    void *col = malloc(N * p->esz);
    for (size_t d = 0; d < S; d++) {
        if (d >= dim) {
            for (size_t i = 0; i + 1 < N; i++) p->put(c->pts[0], i * S + d, i & 1 ? INFINITY : NAN, 0);
            continue;
        }
        p->gen(r, &c->st_k[0][d % 4], col, N);
        long double sum = 0.0L;
        for (size_t i = 0; i < N; i++) {
            long double v = p->get(col, i);
            if (x->pmode == 2) v = sum += v;
            p->put(c->pts[0], i * S + d, v, 0);
        }
    }
    free(col);
    const size_t i = ii % N, j = (i + 1) % N, d = id % dim;
    const int e = (int)(id % 16);
    const long double big = p->esz == 4 ? FLT_MAX : DBL_MAX, tiny = p->esz == 4 ? FLT_MIN : DBL_MIN;
    for (size_t q = 0; q < dim; q++) {
        const long double pi = p->get(c->pts[0], i * S + q);
        switch (x->inject) {
        case 0: if (q == d) p->put(c->pts[0], i * S + q, NAN, 0); break;
        case 1: if (q == d) p->put(c->pts[0], i * S + q, ii & 1 ? -INFINITY : INFINITY, 0); break;
        case 2: p->put(c->pts[0], j * S + q, pi, 0); break;
        case 3:
            for (size_t k = 0; k < N; k++) p->put(c->pts[0], k * S + q, p->get(c->pts[0], q), 0);
            break;
        case 4:
            p->put(c->pts[0], j * S + q, q == 0 ? -0.0L : pi, 0);
            if (q == 0) p->put(c->pts[0], i * S, 0.0L, 0);
            break;
        case 5: {
            const long double p0 = p->get(c->pts[0], q), dl = p->get(c->pts[0], S + q) - p0;
            for (size_t k = 0; k < N; k++) p->put(c->pts[0], k * S + q, p0 + (long double)k * dl, 0);
            break;
        }
        case 6: if (q == d) p->put(c->pts[0], i * S + q, ldexpl(pi == 0 ? 1.0L : pi, e) * big / 65536.0L, 0); break;
        default:
            for (size_t k = 0; k < N; k++)
                p->put(c->pts[0], k * S + q, p->get(c->pts[0], k * S + q) * tiny * ldexpl(1.0L, e), 0);
            break;
        }
    }
}

/* The model's view of the create call (on the pristine points). */
static cm_call model_call(const fz_case *c, const cv_case *x)
{
    const cm_call k = {x->null_create == 1 ? NULL : &x->spec, fns(c)->cp,
                       x->null_create == 2 ? NULL : c->pts[0], x->npoints, x->stride, x->avail,
                       x->null_create == 3};
    return k;
}

static void cv_decode(fz_src *r, fz_case *c)
{
    fz_decode_layout(r, c);
    cv_case *x = calloc(1, sizeof *x);
    if (!x) fz_fail("out of memory");
    c->ext = x;
    decode_spec(r, c, x);
    decode_eval(r, c, x);
    decode_points(r, c, x);
    const cm_call k = model_call(c, x);
    x->verdict = cm_create_status(&k);
    fz_decode_t(r, c);
    decode_u(r, c, x, x->verdict.nseg ? x->verdict.nseg : 1);
    c->period = c->n;
}

static void cv_describe(const fz_case *c)
{
    const cv_case *x = ext(c);
    const tmk_curve_spec *sp = &x->spec;
    fprintf(stderr, "  curve: kind %u ends %u alpha %a dim %zu flags %#x step %zu basis %s; npoints %zu "
            "stride %zu (%zu held) null %d, points mode %d inject %d, want %d (or %d), nseg %zu\n",
            (unsigned)sp->kind, (unsigned)sp->ends, sp->alpha, sp->dim, sp->flags, sp->step,
            sp->basis == NULL ? "NULL" : sp->basis == &nan_basis ? "NaN" : "case", x->npoints,
            x->stride, x->avail, x->null_create, x->pmode, x->inject, (int)x->verdict.want,
            x->verdict.alt, x->verdict.nseg);
    fprintf(stderr, "  eval: n %zu (%zu held) nderiv %d out_stride %zu null %d (order %d) pointers %d, "
            "layout %d perm %d gaps %d %d %d, moved %d onto %d by %ld, u mode %d\n", x->n_claim, c->n,
            x->nderiv, x->out_stride, x->nul, x->nul_o, x->nptrs, x->lay, x->perm, x->gaps[0],
            x->gaps[1], x->gaps[2], x->mv_from, x->mv_to, x->mv_shift, x->umode);
}

/* Output idx of the gathered results ((i * (nderiv + 1) + o) * dim + d): its u, segment, tau,
 * and the model's coefficients and points there. */
static void cv_explain(const fz_case *c, size_t ch, size_t idx)
{
    (void)ch;
    const cv_case *x = ext(c);
    const size_t dim = x->spec.dim, no = (size_t)x->nderiv + 1;
    const size_t i = idx / (no * dim), o = idx / dim % no, d = idx % dim;
    long double tau;
    const long double u = c->e->prec->get(c->t, i);
    const size_t s = tc_spline_segment(x->verdict.nseg, u, &tau);
    const cm_call k = model_call(c, x);
    cm_segment g;
    cm_segment_of(&k, x->verdict.nseg, s, c->e->prec, &g);
    fprintf(stderr, "  point %zu order %zu coordinate %zu: u %La segment %zu tau %La (bound %s)\n"
            "  coefficients a0..a3 %La %La %La %La\n  points %La %La %La %La\n", i, o, d, u, s,
            tau, g.applies[o] ? "applies" : "does not apply", g.a[d][0], g.a[d][1], g.a[d][2],
            g.a[d][3], g.k[d][0], g.k[d][1], g.k[d][2], g.k[d][3]);
}

/* ---- Create --------------------------------------------------------------------------------- */

/* The create call on guarded points: the model's status, *curve NULL on failure, the points
 * unchanged, then scrubbed and freed (the curve must hold a copy), and the shape reported. */
static tmk_curve *run_create(const fz_case *c, const cv_case *x)
{
    const fz_prec *cp = fns(c)->cp;
    const cm_verdict *v = &x->verdict;
    if (!v->readable) return NULL; /* a valid shape too large to hold */
    gbuf g;
    void *pts = gbuf_make(&g, cp->esz, c->off_pts[0], x->avail, 0, c->pts[0], NULL);
    tmk_curve *curve = (tmk_curve *)(uintptr_t)64; /* not NULL: a failed create must clear it */
    const tmk_status s = fns(c)->create(x->null_create == 1 ? NULL : &x->spec,
                                        x->null_create == 2 ? NULL : pts, x->npoints, x->stride,
                                        x->null_create == 3 ? NULL : &curve);
    if (s != v->want && (int)s != v->alt)
        fz_fail("curve create returned %d (%s), want %d", (int)s, tmk_status_string(s), (int)v->want);
    if (x->null_create == 3) curve = NULL;
    else if (s == TMK_OK ? curve == NULL : curve != NULL)
        fz_fail("curve create returned %d with *curve = %p", (int)s, (void *)curve);
    if (memcmp(pts, c->pts[0], x->avail * cp->esz)) fz_fail("curve create wrote its points");
    fz_fill_canary(cp, pts, x->avail);
    gbuf_free(&g, "points");
    if (curve && (tmk_curve_segments(curve) != v->nseg || tmk_curve_dim(curve) != x->spec.dim))
        fz_fail("the curve reports %zu segments of dim %zu, want %zu of dim %zu",
                tmk_curve_segments(curve), tmk_curve_dim(curve), v->nseg, x->spec.dim);
    return curve;
}

/* ---- Evaluation ----------------------------------------------------------------------------- */

/* The call, with the out array in a guarded block of its own (exactly nptrs entries: reading one
 * past nderiv's is out of bounds unless the extra entries are there, holding NULL). */
static tmk_status invoke(const fz_case *c, const cv_case *x, const tmk_curve *curve, const cl_mem *M)
{
    void *arr[3] = {NULL, NULL, NULL};
    for (int o = 0; o < x->nout; o++) arr[o] = M->ptr[o];
    if (x->nul == NUL_ORDER) arr[x->nul_o] = NULL;
    gbuf pg;
    void *const *out = gbuf_make(&pg, sizeof(void *), 1, (size_t)x->nptrs, 0, arr, NULL);
    const tmk_status s = fns(c)->eval(x->nul == NUL_CURVE ? NULL : curve,
                                      x->nul == NUL_U ? NULL : M->ptr[CL_U], x->n_claim, x->nderiv,
                                      x->nul == NUL_OUT ? NULL : out, x->out_stride);
    if (memcmp(out, arr, (size_t)x->nptrs * sizeof(void *))) fz_fail("curve eval wrote its out array");
    gbuf_free(&pg, "out[]");
    return s;
}

/* tmk.h's status for the evaluation up to its overlap check; *reaches: the call gets there (then
 * TMK_ERR_OVERLAP or TMK_OK, by the marking). */
static tmk_status eval_want(const fz_case *c, const cv_case *x, const tmk_curve *curve, int *reaches)
{
    *reaches = 0;
    if (x->n_claim == 0) return TMK_OK;
    if (!curve || x->nul == NUL_CURVE || x->nul == NUL_U || x->nul == NUL_OUT) return TMK_ERR_NULL;
    const size_t dim = x->spec.dim;
    if (x->nderiv < 0 || x->nderiv > 2 || x->out_stride < dim) return TMK_ERR_INVALID;
    if (x->nul == NUL_ORDER) return TMK_ERR_NULL;
    const unsigned __int128 span = (unsigned __int128)(x->n_claim - 1) * x->out_stride + dim;
    if (span > (unsigned __int128)(PTRDIFF_MAX / c->e->prec->esz)) return TMK_ERR_SIZE;
    *reaches = 1;
    return TMK_OK;
}

/* What every output must be: tc_curve (built-in kinds) or tc_curve_basis on the model's exact
 * segment at the point's tau, for orders 0..nderiv, coordinates 0..dim-1. */
static tc_expect *expectations(const fz_case *c, const cv_case *x)
{
    const fz_prec *ep = c->e->prec;
    const size_t dim = x->spec.dim, no = (size_t)x->nderiv + 1, nseg = x->verdict.nseg;
    const cm_call k = model_call(c, x);
    tc_expect *ex = malloc(c->n * no * dim * sizeof *ex);
    cm_segment **seg = calloc(nseg, sizeof *seg);
    for (size_t i = 0; i < c->n; i++) {
        long double tau;
        const size_t s = tc_spline_segment(nseg, ep->get(c->t, i), &tau);
        if (!seg[s]) {
            seg[s] = malloc(sizeof **seg);
            cm_segment_of(&k, nseg, s, ep, seg[s]);
        }
        for (size_t o = 0; o < no; o++)
            for (size_t d = 0; d < dim; d++) {
                tc_expect e = x->spec.kind == TMK_CURVE_BASIS
                                  ? tc_curve_basis(ep->tc, (int)o, x->spec.basis, seg[s]->k[d], tau)
                                  : tc_curve(ep->tc, (int)o, seg[s]->a[d], tau);
                if (!seg[s]->applies[o]) e.applies = 0;
                for (size_t r = o; r < 4; r++) /* the model's own error, times d^o tau^r / dtau^o */
                    e.slack += (long double)(o == 0 ? 1 : o == 1 ? r : r * (r - 1)) * seg[s]->err[d][r];
                ex[(i * no + o) * dim + d] = e;
            }
    }
    for (size_t s = 0; s < nseg; s++) free(seg[s]);
    free(seg);
    return ex;
}

/* u holds the canary's bits, so an output equal to it (NaN passed through) may have been written. */
static int u_has_canary(const fz_case *c)
{
    const fz_prec *p = c->e->prec;
    for (size_t i = 0; i < c->n; i++)
        if (fz_bits(p, c->t, i) == fz_bits(p, p->canary, 0)) return 1;
    return 0;
}

static void run_eval(const fz_case *c, const cv_case *x, const tmk_curve *curve)
{
    const fz_prec *ep = c->e->prec;
    int reaches;
    tmk_status want = eval_want(c, x, curve, &reaches);
    if (reaches && x->n_claim != c->n) return; /* a valid size too large to hold */
    const size_t dim = reaches ? x->spec.dim : dim_of(x);
    const cl_shape sh = {c->n, dim, x->out_stride, x->nout, x->lay, x->perm,
                         {x->gaps[0], x->gaps[1], x->gaps[2]}, x->mv_from, x->mv_to, x->mv_shift,
                         c->off_t, c->off_out[0]};
    cl_lay L;
    if (!cl_lay_out(&sh, reaches, &L)) return;
    uint8_t *own[CL_NREG] = {NULL, NULL, NULL, NULL};
    if (reaches && cl_mark(&sh, &L, own)) want = TMK_ERR_OVERLAP;
    const int valid = want == TMK_OK && reaches;
    const size_t no = (size_t)x->nout, total = valid ? c->n * no * dim : 0;
    tc_expect *ex = valid ? expectations(c, x) : NULL;
    fz_case flat = *c; /* the results gathered into one array, as the checks take them */
    flat.n = flat.period = total;
    flat.nch = 1;
    const int canary_possible = u_has_canary(c);
    void *res[TMK_ISA_COUNT][FZ_MAX_CH] = {{0}};
    fz_groups groups;
    fz_groups_init(&groups);
    for (int a = 0; a < fz_nisas; a++) {
        const int isa = fz_isas[a];
        fz_select(isa);
        cl_mem M;
        cl_mem_make(ep, &sh, &L, c->t, &M);
        const tmk_status s = invoke(c, x, curve, &M);
        if (s != want)
            fz_fail("curve eval returned %d (%s), want %d", (int)s, tmk_status_string(s), (int)want);
        if (!valid) {
            cl_mem_check(ep, &L, &M, NULL, "a refused (or empty) curve eval");
            cl_mem_free(&L, &M);
            continue;
        }
        cl_mem_check(ep, &L, &M, own, "curve eval");
        unsigned char *g = res[isa][0] = malloc(total * ep->esz);
        for (size_t i = 0; i < c->n; i++)
            for (size_t o = 0; o < no; o++)
                memcpy(g + (i * no + o) * dim * ep->esz,
                       (unsigned char *)M.ptr[o] + i * x->out_stride * ep->esz, dim * ep->esz);
        cl_mem_free(&L, &M);
        fz_check_results(&flat, 0, ex, g, canary_possible);
        fz_groups_check(&groups, &flat, isa, res);
    }
    for (int i = 0; i < TMK_ISA_COUNT; i++) free(res[i][0]);
    for (int b = 0; b < CL_NREG; b++) free(own[b]);
    free(ex);
}

static void cv_run(fz_case *c)
{
    /* Zero points: TMK_OK whatever else; NULL is no curve. */
    if (fns(c)->eval(NULL, NULL, 0, -1, NULL, 0) != TMK_OK) fz_fail("an empty curve eval failed");
    if (tmk_curve_segments(NULL) != 0 || tmk_curve_dim(NULL) != 0) fz_fail("a NULL curve has a shape");
    tmk_curve_destroy(NULL);
    const cv_case *x = ext(c);
    tmk_curve *curve = run_create(c, x);
    run_eval(c, x, curve);
    tmk_curve_destroy(curve);
}

const fz_driver fz_curve_driver = {
    "curve", cv_entries, sizeof cv_entries / sizeof cv_entries[0], cv_decode, cv_run,
    cv_describe, cv_explain,
};
