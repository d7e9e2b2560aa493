/* curve_create.c -- the curve drivers' create calls: specs (valid and refused), point counts and strides, the points (styles, walks, injected non-finite, coincident, huge and tiny values), u, and the guarded create call checked against curve_model.c. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "curve.h"

static const tmk_basis nan_basis = {{{NAN, NAN, NAN, NAN}, {NAN, NAN, NAN, NAN},
                                     {NAN, NAN, NAN, NAN}, {NAN, NAN, NAN, NAN}}};


tmk_status cc_create_f32(const tmk_curve_spec *spec, const void *points, size_t npoints,
                               size_t stride, tmk_curve **curve)
{
    return tmk_curve_create_f32(spec, points, npoints, stride, curve);
}

tmk_status cc_create_f64(const tmk_curve_spec *spec, const void *points, size_t npoints,
                               size_t stride, tmk_curve **curve)
{
    return tmk_curve_create_f64(spec, points, npoints, stride, curve);
}

/* dim for sizes and layouts when the spec's is out of range (the call refuses it first). */
size_t cc_dim(const cc_create *x) { return x->spec.dim >= 1 && x->spec.dim <= TMK_CURVE_MAX_DIM ? x->spec.dim : 1; }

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

void cc_decode_spec(fz_src *r, fz_case *c, const fz_prec *cp, cc_create *x)
{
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
    const size_t dim = cc_dim(x), lim = PTRDIFF_MAX / cp->esz;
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

/* u in the spline driver's modes: the style's values, or uniform over [-0.5, nseg + 0.5],
 * integers, the float just below an integer, a sorted grid, a mixture. */
void cc_decode_u(fz_src *r, fz_case *c, int umode, size_t nseg)
{
    const fz_prec *p = c->e->prec;
    const long double ns = (long double)nseg;
    for (size_t i = 0; i < c->n; i++) {
        const int mode = umode == 5 ? 1 + src_u8(r) % 4 : umode;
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
void cc_decode_points(fz_src *r, fz_case *c, const fz_prec *cp, cc_create *x)
{
    const fz_prec *p = cp;
    const size_t N = x->npoints, dim = cc_dim(x), S = x->stride, A = x->avail;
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
    /* (one point has no padding, and its stride may be anything up to SIZE_MAX: only dim) */
    for (size_t d = 0; d < (N > 1 ? S : dim); d++) {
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
            const long double p0 = p->get(c->pts[0], q), dl = N > 1 ? p->get(c->pts[0], S + q) - p0 : 0.0L;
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
cm_call cc_model_call(const fz_case *c, const fz_prec *cp, const cc_create *x)
{
    const cm_call k = {x->null_create == 1 ? NULL : &x->spec, cp,
                       x->null_create == 2 ? NULL : c->pts[0], x->npoints, x->stride, x->avail,
                       x->null_create == 3};
    return k;
}

/* ---- Create --------------------------------------------------------------------------------- */

/* The create call on guarded points: the model's status, *curve NULL on failure, the points
 * unchanged, then scrubbed and freed (the curve must hold a copy), and the shape reported. */
tmk_curve *cc_run_create(const fz_case *c, const fz_prec *cp, cc_create_fn create, const cc_create *x)
{
        const cm_verdict *v = &x->verdict;
    if (!v->readable) return NULL; /* a valid shape too large to hold */
    gbuf g;
    void *pts = gbuf_make(&g, cp->esz, c->off_pts[0], x->avail, 0, c->pts[0], NULL);
    tmk_curve *curve = (tmk_curve *)(uintptr_t)64; /* not NULL: a failed create must clear it */
    const tmk_status s = create(x->null_create == 1 ? NULL : &x->spec,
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

void cc_decode_rest(fz_src *r, fz_case *c, const fz_prec *cp, cc_create *x, int umode)
{
    cc_decode_points(r, c, cp, x);
    const cm_call k = cc_model_call(c, cp, x);
    x->verdict = cm_create_status(&k);
    fz_decode_t(r, c);
    cc_decode_u(r, c, umode, x->verdict.nseg ? x->verdict.nseg : 1);
    c->period = c->n;
}

void cc_describe(const fz_case *c, const fz_prec *cp, const cc_create *x)
{
    const tmk_curve_spec *sp = &x->spec;
    fprintf(stderr, "  curve (%s): kind %u ends %u alpha %a dim %zu flags %#x step %zu basis %s; npoints "
            "%zu stride %zu (%zu held) null %d, points mode %d inject %d, want %d (or %d), nseg %zu\n",
            cp->name, (unsigned)sp->kind, (unsigned)sp->ends, sp->alpha, sp->dim, sp->flags, sp->step,
            sp->basis == NULL ? "NULL" : sp->basis != &c->m ? "NaN" : "case", x->npoints, x->stride,
            x->avail, x->null_create, x->pmode, x->inject, (int)x->verdict.want, x->verdict.alt,
            x->verdict.nseg);
}
