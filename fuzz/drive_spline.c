/* drive_spline.c -- the fuzz driver of whole splines: tmk_spline_eval, tmk_spline_eval_batched and tmk_spline_sample (f32, f64), valid and refused shapes, on guarded arrays. */
/*
 * A case adds to the common fields the step, the segment count (and shapes that must be refused,
 * up to nseg = 2^31 with a few points actually allocated, so a missed check reads out of bounds),
 * u on segment boundaries, just below them, sorted or anywhere, and per_segment / nout for
 * sampling. Besides the contract (segment s at t = u - s; samples at the real t = j/per_segment)
 * it aborts when a spline result differs from the direct kernel on the gathered segment, a
 * batched channel from the single-channel call (bit for bit, same kernel kind), or two ISAs of
 * one fusedness from each other; when a refused call writes, or an input changes.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"

enum { SP_EVAL, SP_BATCHED, SP_SAMPLE };

typedef tmk_status (*fz_spline_fn)(const tmk_basis *m, size_t step, const void *points,
                                   size_t npoints, const void *u, void *out, size_t n);
typedef tmk_status (*fz_spline_batched_fn)(const tmk_basis *m, size_t step,
                                           const void *const *points, size_t npoints,
                                           const void *u, void *const *out, size_t nch, size_t n);
typedef tmk_status (*fz_sample_fn)(const tmk_basis *m, size_t step, const void *points,
                                   size_t npoints, size_t per_segment, void *out, size_t nout);

/* An entry's functions: direct is the segment kernel's entry of the same precision, which a
 * spline result must equal on its gathered segment; SP_BATCHED's spline is its single-channel
 * twin. */
typedef struct sp_fns {
    fz_direct_fn direct;
    fz_spline_fn spline;
    fz_spline_batched_fn spline_batched;
    fz_sample_fn sample;
} sp_fns;

static const sp_fns *fns(const fz_case *c) { return c->e->fns; }

/* ---- Entries -------------------------------------------------------------------------------- */

static tmk_status ad_spline_f32(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, const void *u, void *out, size_t n)
{
    return tmk_spline_eval_f32(m, step, points, npoints, u, out, n);
}

static tmk_status ad_spline_f64(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, const void *u, void *out, size_t n)
{
    return tmk_spline_eval_f64(m, step, points, npoints, u, out, n);
}

static tmk_status ad_spline_batched_f32(const tmk_basis *m, size_t step, const void *const *points,
                                        size_t npoints, const void *u, void *const *out,
                                        size_t nch, size_t n)
{
    return tmk_spline_eval_batched_f32(m, step, (const float *const *)points, npoints, u,
                                       (float *const *)out, nch, n);
}

static tmk_status ad_spline_batched_f64(const tmk_basis *m, size_t step, const void *const *points,
                                        size_t npoints, const void *u, void *const *out,
                                        size_t nch, size_t n)
{
    return tmk_spline_eval_batched_f64(m, step, (const double *const *)points, npoints, u,
                                       (double *const *)out, nch, n);
}

static tmk_status ad_sample_f32(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, size_t per, void *out, size_t nout)
{
    return tmk_spline_sample_f32(m, step, points, npoints, per, out, nout);
}

static tmk_status ad_sample_f64(const tmk_basis *m, size_t step, const void *points,
                                size_t npoints, size_t per, void *out, size_t nout)
{
    return tmk_spline_sample_f64(m, step, points, npoints, per, out, nout);
}

static const sp_fns spline_f32 = {fz_direct_f32, ad_spline_f32, NULL, NULL},
                    batched_f32 = {fz_direct_f32, ad_spline_f32, ad_spline_batched_f32, NULL},
                    sample_f32 = {NULL, NULL, NULL, ad_sample_f32};
static const sp_fns spline_f64 = {fz_direct_f64, ad_spline_f64, NULL, NULL},
                    batched_f64 = {fz_direct_f64, ad_spline_f64, ad_spline_batched_f64, NULL},
                    sample_f64 = {NULL, NULL, NULL, ad_sample_f64};

/* The order is the seeds' (fuzz_eval.c): append, never reorder. */
static const fz_entry sp_entries[] = {
    {"tmk_spline_eval_f32", &fz_f32, SP_EVAL, 0, &spline_f32},
    {"tmk_spline_eval_batched_f32", &fz_f32, SP_BATCHED, FZ_F_CHANNELS, &batched_f32},
    {"tmk_spline_sample_f32", &fz_f32, SP_SAMPLE, 0, &sample_f32},
    {"tmk_spline_eval_f64", &fz_f64, SP_EVAL, 0, &spline_f64},
    {"tmk_spline_eval_batched_f64", &fz_f64, SP_BATCHED, FZ_F_CHANNELS, &batched_f64},
    {"tmk_spline_sample_f64", &fz_f64, SP_SAMPLE, 0, &sample_f64},
};

/* ---- Decoding ------------------------------------------------------------------------------- */

/* Shape of a spline case (decoded before its u values). */
static void decode_spline(fz_src *r, fz_case *c)
{
    const fz_prec *p = c->e->prec;
    const uint8_t sb = src_u8(r), nb = src_u8(r), ob = src_u8(r);
    static const size_t odd_steps[] = {0, 4, 7, SIZE_MAX};
    c->step = sb < 240 ? 1 + sb % 3 : odd_steps[sb % 4];
    c->nseg = nb < 200 ? 1 + nb % 64 : 1 + src_u16(r) % 5000;
    const size_t st = c->step >= 1 && c->step <= 7 ? c->step : 1;
    c->npoints = 4 + (c->nseg - 1) * st;
    if (ob >= 236) { /* shapes that must be refused, and a few odd valid ones */
        switch (ob % 5) {
        case 0: c->npoints = ob % 4; break;                               /* fewer than 4 */
        case 1: c->npoints += 1; break;                                   /* off the step grid */
        case 2: c->npoints = 4 + ((size_t)1 << 31) * st; break;           /* nseg = 2^31 + 1 */
        case 3: c->npoints = 4 + (((size_t)1 << 31) - 2) * st; break;     /* nseg = 2^31 - 1 */
        default: c->npoints = SIZE_MAX; break;
        }
    }
    /* tmk.h: npoints >= 4, step >= 1, (npoints - 4) a multiple of step, nseg < 2^31. */
    c->shape_ok = c->npoints >= 4 && c->step >= 1 && (c->npoints - 4) % c->step == 0 &&
                  (c->npoints - 4) / c->step + 1 < ((size_t)1 << 31);
    if (c->shape_ok) c->nseg = (c->npoints - 4) / c->step + 1;
    /* A valid shape gets exactly its points; a refused one a few (it must read none of them),
     * and so does a valid one too large to hold, which then only runs its empty call. */
    c->npts = c->shape_ok && c->npoints <= 4 + 5000 * 7 ? c->npoints : 8;

    c->want = c->shape_ok ? TMK_OK : TMK_ERR_SIZE;
    if (c->e->kind == SP_SAMPLE) {
        const uint8_t pb = src_u8(r), nb2 = src_u8(r);
        const size_t odd_per[] = {0, p->max_per, p->max_per + 1, SIZE_MAX};
        c->per = pb < 240 ? 1 + src_u16(r) % 512 : odd_per[pb % 4];
        int exact = 0;
        size_t right = 0;
        if (c->shape_ok && c->per && c->nseg <= (SIZE_MAX - 1) / c->per) {
            right = c->nseg * c->per + 1;
            exact = 1;
        }
        c->nout = right;
        if (nb2 >= 230) c->nout = nb2 & 1 ? right + 1 : right - 1; /* one off: refused */
        if (nb2 == 255 || (exact && right > ((size_t)1 << 17))) c->nout = nb2 & 1 ? 0 : right - 1;
        if (!exact) c->nout = nb2 & 1 ? 0 : 1 + nb2;
        const int per_ok = c->per >= 1 && c->per <= p->max_per;
        c->want = c->nout == 0 ? TMK_OK
                  : !c->shape_ok || !per_ok || !exact || c->nout != right ? TMK_ERR_SIZE
                                                                        : TMK_OK;
        /* The outputs held and checked: all of them for a valid call, a few for a refused one
         * (which must write none). */
        c->n = c->want == TMK_OK || c->nout < 256 ? c->nout : 256;
    }
    if (c->npts != c->npoints && c->want == TMK_OK) c->n = 0, c->nout = 0; /* too large to hold */
    c->umode = src_u8(r) % 6;
}

/* u (once generated in the style of t) and the points of a spline case. */
static void decode_spline_values(fz_src *r, fz_case *c)
{
    const fz_prec *p = c->e->prec;
    /* u: the style's values, or uniform over [-0.5, nseg + 0.5], integers, the float just below
     * an integer, a sorted grid, or a mixture. */
    const int um = c->umode;
    const size_t n = c->e->kind == SP_SAMPLE ? 0 : c->n;
    for (size_t i = 0; i < n; i++) {
        int mode = um == 5 ? 1 + src_u8(r) % 4 : um;
        const long double ns = (long double)c->nseg;
        switch (mode) {
        case 1: p->put(c->t, i, (long double)src_u32(r) * 0x1p-32L * (ns + 1.0L) - 0.5L, 0); break;
        case 2: p->put(c->t, i, (long double)(src_u16(r) % (c->nseg + 1)), 0); break;
        case 3: p->put(c->t, i, (long double)(1 + src_u16(r) % c->nseg), 1); break;
        case 4: p->put(c->t, i, n > 1 ? ns * (long double)i / (long double)(n - 1) : 0.0L, 0); break;
        default: break;
        }
    }
    c->off_t = c->off_t & 15;
    for (size_t ch = 0; ch < c->nch; ch++) {
        c->off_pts[ch] = src_u8(r) & 15;
        c->pts[ch] = malloc(c->npts * p->esz);
        p->gen(r, &c->st_k[ch][0], c->pts[ch], c->npts);
    }
    c->period = c->n; /* no tiling here */
    if (c->n == 0) c->want = TMK_OK; /* tmk.h step 1: nothing to do is never an error */
    if (c->e->kind != SP_EVAL || c->inplace[0] != 0) c->inplace[0] = -1; /* only out == u */
    for (size_t ch = 1; ch < c->nch; ch++) c->inplace[ch] = -1;
    if (c->want != TMK_OK || c->n < 2) c->overlap = 0;
}

static void sp_decode(fz_src *r, fz_case *c)
{
    fz_decode_layout(r, c);
    decode_spline(r, c); /* may change n (samples: nout) */
    fz_decode_t(r, c);
    decode_spline_values(r, c);
}

static void sp_describe(const fz_case *c)
{
    fprintf(stderr, "  spline: step %zu, npoints %zu, nseg %zu, per_segment %zu, nout %zu, "
            "u mode %d, want status %d\n", c->step, c->npoints, c->nseg, c->per, c->nout,
            c->umode, (int)c->want);
}

/* ---- Expected values ------------------------------------------------------------------------ */

/* The segment and t of output i: samples at the real t = j/per_segment (the last at t = 1),
 * spline eval where u puts it. */
static size_t locate(const fz_case *c, size_t i, long double *t)
{
    if (c->e->kind == SP_SAMPLE) {
        const size_t s = i == c->nseg * c->per ? c->nseg - 1 : i / c->per;
        *t = tc_sample_t(i - s * c->per, c->per);
        return s;
    }
    return tc_spline_segment(c->nseg, c->e->prec->get(c->t, i), t);
}

static void segment_points(const fz_case *c, size_t ch, size_t s, long double k[4])
{
    for (int j = 0; j < 4; j++) k[j] = c->e->prec->get(c->pts[ch], s * c->step + (size_t)j);
}

static tc_expect expect_spline(const fz_case *c, size_t ch, size_t i)
{
    long double t, k[4];
    const size_t s = locate(c, i, &t);
    segment_points(c, ch, s, k);
    return fz_expect(c, c->e->kind == SP_SAMPLE ? TC_SPLINE_SAMPLE : TC_SPLINE_EVAL, t, k, 0.0);
}

static void sp_explain(const fz_case *c, size_t ch, size_t i)
{
    long double t, k[4];
    const size_t s = locate(c, i, &t);
    segment_points(c, ch, s, k);
    if (c->e->kind == SP_SAMPLE)
        fprintf(stderr, "  sample %zu: segment %zu, j %zu", i, s, i - s * c->per);
    else
        fprintf(stderr, "  u %La: segment %zu", c->e->prec->get(c->t, i), s);
    fprintf(stderr, " t %La (step %zu, nseg %zu, per %zu), points %La %La %La %La\n", t, c->step,
            c->nseg, c->per, k[0], k[1], k[2], k[3]);
}

/* ---- Calls ---------------------------------------------------------------------------------- */

typedef struct sp_layout {
    gbuf u, pts[FZ_MAX_CH], out[FZ_MAX_CH];
    const void *up, *pp[FZ_MAX_CH];
    void *op[FZ_MAX_CH];
    int own_out[FZ_MAX_CH];
} sp_layout;

static void sp_lay_out(const fz_case *c, sp_layout *L, const fz_target *tg)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->e->kind == SP_SAMPLE ? 0 : c->n, nout = c->n;
    size_t spare = tg->what == TG_T ? n : 0;
    L->up = gbuf_make(&L->u, p->esz, c->off_t + spare, n, spare, c->t, NULL);
    for (size_t ch = 0; ch < c->nch; ch++) {
        spare = tg->what == TG_KNOT && tg->ch == ch ? c->npts : 0;
        L->pp[ch] = gbuf_make(&L->pts[ch], p->esz, c->off_pts[ch] + spare, c->npts, spare,
                              c->pts[ch], NULL);
        L->own_out[ch] = tg->what != TG_NONE || c->inplace[ch] != 0;
        if (L->own_out[ch]) {
            spare = tg->what == TG_OUT && tg->ch == ch ? nout : 0;
            L->op[ch] = gbuf_make(&L->out[ch], p->esz, c->off_out[ch] + spare, nout, spare, NULL,
                                  p->canary);
        } else {
            L->op[ch] = (void *)L->up;
        }
    }
}

static void sp_tear_down(const fz_case *c, sp_layout *L)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->e->kind == SP_SAMPLE ? 0 : c->n;
    if (L->op[0] != L->up && memcmp(L->up, c->t, n * p->esz)) fz_fail("u was written");
    gbuf_free(&L->u, "u");
    for (size_t ch = 0; ch < c->nch; ch++) {
        if (memcmp(L->pp[ch], c->pts[ch], c->npts * p->esz)) fz_fail("points %zu were written", ch);
        gbuf_free(&L->pts[ch], "points");
        if (L->own_out[ch]) gbuf_free(&L->out[ch], "out");
    }
}

static tmk_status sp_invoke(const fz_case *c, const sp_layout *L)
{
    const sp_fns *f = fns(c);
    if (c->e->kind == SP_SAMPLE)
        return f->sample(&c->m, c->step, L->pp[0], c->npoints, c->per, L->op[0], c->nout);
    if (c->e->kind == SP_EVAL)
        return f->spline(&c->m, c->step, L->pp[0], c->npoints, L->up, L->op[0], c->n);
    return f->spline_batched(&c->m, c->step, L->pp, c->npoints, L->up, L->op, c->nch, c->n);
}

/* One spline call on fresh arrays, res[ch] (when not NULL) getting the outputs: checks the
 * status, the guards, the inputs, and (when refused) that nothing was written. */
static void sp_run(const fz_case *c, void *const *res)
{
    static const fz_target none = {TG_NONE, 0, 0};
    sp_layout L;
    sp_lay_out(c, &L, &none);
    const tmk_status s = sp_invoke(c, &L);
    if (s != c->want)
        fz_fail("%s (step %zu, npoints %zu, per %zu, n %zu) returned %d, want %d", c->e->name,
                c->step, c->npoints, c->per, c->n, (int)s, (int)c->want);
    for (size_t ch = 0; ch < c->nch; ch++) {
        if (s != TMK_OK && L.own_out[ch]) fz_check_unwritten(c, &L.op[ch], 1, c->n, "a refused spline call");
        if (res) memcpy(res[ch], L.op[ch], c->n * c->e->prec->esz);
    }
    sp_tear_down(c, &L);
}

/* Overlaps a spline call must refuse: out over u (partial; batched: exact too), out over points
 * (exact or partial), batched out over another channel's output. */
static void sp_run_overlap(const fz_case *c)
{
    const int batched = c->e->kind == SP_BATCHED;
    const size_t v = batched ? (size_t)c->ov_c : 0, w = (size_t)c->ov_d;
    int shape = c->overlap % (batched && c->nch > 1 ? 4 : 2);
    long shift = c->ov_shift;
    fz_target tg = {TG_T, 0, 0};
    if (c->e->kind == SP_SAMPLE) shape = 1;
    switch (shape) {
    case 0: if (batched && (c->ov_j & 1)) shift = 0; break;         /* u */
    case 1: tg = (fz_target){TG_KNOT, batched ? w : 0, 0};          /* points */
            if (c->ov_j & 1) shift = 0;
            break;
    case 2: tg = (fz_target){TG_OUT, w, 0}; shift = 0; break;       /* out[w] exactly */
    default: tg = (fz_target){TG_OUT, w, 0}; break;                 /* out[w] partially */
    }
    /* ov_shift was drawn against the n decoded before decode_spline, which may shrink n (a sample
     * call's n is its nout): keep |shift| below both the output's and the target's length, or the
     * "overlap" misses and the accepted call writes into the guard region before the target. */
    const long lim = (long)(tg.what == TG_KNOT && c->npts < c->n ? c->npts : c->n);
    if (shift >= lim) shift = lim - 1;
    if (-shift >= lim) shift = 1 - lim;
    sp_layout L;
    sp_lay_out(c, &L, &tg);
    const unsigned char *target = tg.what == TG_T      ? L.up
                                  : tg.what == TG_KNOT ? L.pp[tg.ch]
                                                       : L.op[tg.ch];
    void *own = L.op[v];
    L.op[v] = (void *)(target + shift * (long)c->e->prec->esz);
    const tmk_status s = sp_invoke(c, &L);
    L.op[v] = own;
    if (s != TMK_ERR_OVERLAP)
        fz_fail("spline overlap shape %d (target %d, shift %ld) returned %d, not TMK_ERR_OVERLAP",
                shape, tg.what, shift, (int)s);
    fz_check_unwritten(c, L.op, c->nch, c->n, "a refused spline call");
    sp_tear_down(c, &L);
}

/* The direct twin of channel ch: t = u - s and the segment's points gathered, through the
 * entry's direct function on the same ISA; tmk.h promises the same bits (same kernel kind). NaN u
 * gives segment 0 and t NaN (tc_spline_segment), as the library does. */
static void sp_twin(const fz_case *c, size_t ch, void *res)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->n;
    void *t = malloc(n * p->esz), *k[4];
    for (int j = 0; j < 4; j++) k[j] = malloc(n * p->esz);
    for (size_t i = 0; i < n; i++) {
        long double tt;
        const size_t s = tc_spline_segment(c->nseg, p->get(c->t, i), &tt);
        p->put(t, i, tt, 0);
        for (int j = 0; j < 4; j++)
            memcpy((unsigned char *)k[j] + i * p->esz,
                   (const unsigned char *)c->pts[ch] + (s * c->step + (size_t)j) * p->esz, p->esz);
    }
    const void *const kc[4] = {k[0], k[1], k[2], k[3]};
    const tmk_status st = fns(c)->direct(&c->m, t, kc, res, n);
    if (st != TMK_OK) fz_fail("the direct twin returned %d", (int)st);
    free(t);
    for (int j = 0; j < 4; j++) free(k[j]);
}

/* Channel ch of a batched case as a single-channel spline call: the same bits when the kernel
 * kinds agree. */
static void check_single_channel(const fz_case *c, size_t ch, const void *res, void *twin)
{
    const fz_prec *p = c->e->prec;
    fz_case d = *c;
    d.nch = 1;
    d.pts[0] = c->pts[ch];
    d.off_pts[0] = c->off_pts[ch];
    d.off_out[0] = c->off_out[ch];
    fz_entry single = *c->e;
    single.kind = SP_EVAL;
    d.e = &single;
    sp_run(&d, &twin);
    const size_t i = fz_first_difference(p, res, twin, c->n);
    if (i < c->n)
        fz_fail("batched spline channel %zu sample %zu = %La, single-channel %La", ch, i,
                p->get(res, i), p->get(twin, i));
}

/* A valid case with samples: expectations once, then every ISA. */
static void run_case(const fz_case *c)
{
    const fz_prec *p = c->e->prec;
    tc_expect *ex[FZ_MAX_CH];
    for (size_t ch = 0; ch < c->nch; ch++) {
        ex[ch] = malloc(c->n * sizeof(tc_expect));
        for (size_t i = 0; i < c->n; i++) ex[ch][i] = expect_spline(c, ch, i);
    }
    const size_t bytes = c->n * p->esz;
    void *res[TMK_ISA_COUNT][FZ_MAX_CH] = {{0}};
    void *twin = malloc(bytes);
    fz_groups groups;
    fz_groups_init(&groups);
    const int batched = c->e->kind == SP_BATCHED;
    const size_t size = batched ? c->n * c->nch : c->n;
    const int same_kind = fz_kind_for(c, size, c->nch) == fz_kind_for(c, c->n, 1);
    for (int a = 0; a < fz_nisas; a++) {
        const int isa = fz_isas[a];
        fz_select(isa);
        for (size_t ch = 0; ch < c->nch; ch++) res[isa][ch] = malloc(bytes);
        sp_run(c, res[isa]);
        for (size_t ch = 0; ch < c->nch; ch++) {
            fz_check_results(c, ch, ex[ch], res[isa][ch], 1);
            if (c->e->kind == SP_SAMPLE || !same_kind) continue;
            /* Batched channel = single-channel spline call; spline = direct on the gathered
             * segments: bit for bit, when the kernel kinds agree. */
            if (batched) check_single_channel(c, ch, res[isa][ch], twin);
            sp_twin(c, ch, twin);
            const size_t i = fz_first_difference(p, res[isa][ch], twin, c->n);
            if (i < c->n) {
                sp_explain(c, ch, i);
                fz_fail("spline channel %zu sample %zu = %La, direct on its segment %La", ch, i,
                        p->get(res[isa][ch], i), p->get(twin, i));
            }
        }
        fz_groups_check(&groups, c, isa, res);
    }
    free(twin);
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        for (size_t ch = 0; ch < c->nch; ch++) free(res[i][ch]);
    for (size_t ch = 0; ch < c->nch; ch++) free(ex[ch]);
}

/* Zero samples: TMK_OK whatever the pointers. */
static void check_empty(const fz_case *c)
{
    tmk_status s;
    if (c->e->kind == SP_BATCHED) {
        s = fns(c)->spline_batched(NULL, 1, NULL, 4, NULL, NULL, c->nch, 0);
        if (s == TMK_OK) s = fns(c)->spline_batched(NULL, 1, NULL, 4, NULL, NULL, 0, 1);
    } else if (c->e->kind == SP_EVAL) {
        s = fns(c)->spline(NULL, 1, NULL, 4, NULL, NULL, 0);
    } else {
        s = fns(c)->sample(NULL, 1, NULL, 4, 1, NULL, 0);
    }
    if (s != TMK_OK) fz_fail("an empty call returned %d", (int)s);
}

static void sp_run_case(fz_case *c)
{
    check_empty(c);
    if (c->n && c->want == TMK_OK && !c->overlap) {
        run_case(c);
        return;
    }
    /* Empty, refused or overlapping: the same on every ISA, so once each. */
    for (int a = 0; a < fz_nisas; a++) {
        fz_select(fz_isas[a]);
        if (c->overlap)
            sp_run_overlap(c);
        else
            sp_run(c, NULL);
    }
}

const fz_driver fz_spline_driver = {
    "spline", sp_entries, sizeof sp_entries / sizeof sp_entries[0], sp_decode, sp_run_case,
    sp_describe, sp_explain,
};
