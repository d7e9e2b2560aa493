/* drive_eval.c -- the fuzz driver of the segment entry points: tmk_eval_reference, tmk_eval, tmk_eval_batched and tmk_eval_lut (f32, f64), on guarded arrays, in place and overlapping. */
/*
 * A case runs on every available ISA (the reference, not dispatched, once) and aborts when a
 * status is not the one tmk.h prescribes, a result leaves the contract, an input other than an
 * in-place output changes, a refused call writes, an output is left unwritten, or when batched
 * differs from direct on the same ISA (same kernel kind), a quadratic or linear kind from the
 * general kernel (finite t), or two ISAs of one fusedness from each other (bit for bit).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"

enum { EV_REFERENCE, EV_DIRECT, EV_BATCHED, EV_TABLE };

typedef tmk_status (*fz_batched_fn)(const tmk_basis *m, const void *t,
                                    const void *const (*k)[4], void *const *out, size_t nch,
                                    size_t n);

/* An entry's functions; EV_BATCHED's single is its direct twin (bit for bit, same kernel kind). */
typedef struct ev_fns {
    fz_direct_fn single; /* head: the basis, or (EV_TABLE) the table */
    fz_batched_fn batched;
} ev_fns;

static const ev_fns *fns(const fz_case *c) { return c->e->fns; }

/* ---- Entries -------------------------------------------------------------------------------- */

static tmk_knots_f32 knots_f32(const void *const k[4])
{
    tmk_knots_f32 kn = {{k[0], k[1], k[2], k[3]}};
    return kn;
}

static tmk_status ad_reference_f32(const void *head, const void *t, const void *const k[4],
                                   void *out, size_t n)
{
    return tmk_eval_reference_f32(head, t, knots_f32(k), out, n);
}

tmk_status fz_direct_f32(const void *head, const void *t, const void *const k[4], void *out,
                         size_t n)
{
    return tmk_eval_f32(head, t, knots_f32(k), out, n);
}

static tmk_status ad_lut_f32(const void *head, const void *t, const void *const k[4], void *out,
                             size_t n)
{
    return tmk_eval_lut_f32(head, t, knots_f32(k), out, n);
}

static tmk_status ad_batched_f32(const tmk_basis *m, const void *t, const void *const (*k)[4],
                                 void *const *out, size_t nch, size_t n)
{
    tmk_knots_f32 ch[FZ_MAX_CH];
    float *o[FZ_MAX_CH];
    if (!k || !out || nch > FZ_MAX_CH) return tmk_eval_batched_f32(m, t, NULL, NULL, nch, n);
    for (size_t c = 0; c < nch; c++) {
        ch[c] = knots_f32(k[c]);
        o[c] = out[c];
    }
    return tmk_eval_batched_f32(m, t, ch, o, nch, n);
}

static tmk_knots_f64 knots_f64(const void *const k[4])
{
    tmk_knots_f64 kn = {{k[0], k[1], k[2], k[3]}};
    return kn;
}

static tmk_status ad_reference_f64(const void *head, const void *t, const void *const k[4],
                                   void *out, size_t n)
{
    return tmk_eval_reference_f64(head, t, knots_f64(k), out, n);
}

tmk_status fz_direct_f64(const void *head, const void *t, const void *const k[4], void *out,
                         size_t n)
{
    return tmk_eval_f64(head, t, knots_f64(k), out, n);
}

static tmk_status ad_lut_f64(const void *head, const void *t, const void *const k[4], void *out,
                             size_t n)
{
    return tmk_eval_lut_f64(head, t, knots_f64(k), out, n);
}

static tmk_status ad_batched_f64(const tmk_basis *m, const void *t, const void *const (*k)[4],
                                 void *const *out, size_t nch, size_t n)
{
    tmk_knots_f64 ch[FZ_MAX_CH];
    double *o[FZ_MAX_CH];
    if (!k || !out || nch > FZ_MAX_CH) return tmk_eval_batched_f64(m, t, NULL, NULL, nch, n);
    for (size_t c = 0; c < nch; c++) {
        ch[c] = knots_f64(k[c]);
        o[c] = out[c];
    }
    return tmk_eval_batched_f64(m, t, ch, o, nch, n);
}

static const ev_fns ref_f32 = {ad_reference_f32, NULL}, direct_f32 = {fz_direct_f32, NULL},
                    batched_f32 = {fz_direct_f32, ad_batched_f32}, lut_f32 = {ad_lut_f32, NULL};
static const ev_fns ref_f64 = {ad_reference_f64, NULL}, direct_f64 = {fz_direct_f64, NULL},
                    batched_f64 = {fz_direct_f64, ad_batched_f64}, lut_f64 = {ad_lut_f64, NULL};

/* The order is the seeds' (fuzz_eval.c): append, never reorder. */
static const fz_entry ev_entries[] = {
    {"tmk_eval_reference_f32", &fz_f32, EV_REFERENCE, 0, &ref_f32},
    {"tmk_eval_f32", &fz_f32, EV_DIRECT, FZ_F_STREAM, &direct_f32},
    {"tmk_eval_batched_f32", &fz_f32, EV_BATCHED, FZ_F_CHANNELS | FZ_F_STREAM_CH, &batched_f32},
    {"tmk_eval_lut_f32", &fz_f32, EV_TABLE, 0, &lut_f32},
    {"tmk_eval_reference_f64", &fz_f64, EV_REFERENCE, 0, &ref_f64},
    {"tmk_eval_f64", &fz_f64, EV_DIRECT, FZ_F_STREAM, &direct_f64},
    {"tmk_eval_batched_f64", &fz_f64, EV_BATCHED, FZ_F_CHANNELS | FZ_F_STREAM_CH, &batched_f64},
    {"tmk_eval_lut_f64", &fz_f64, EV_TABLE, 0, &lut_f64},
};

/* ---- Decoding ------------------------------------------------------------------------------- */

static void ev_decode(fz_src *r, fz_case *c)
{
    fz_decode_layout(r, c);
    for (size_t ch = 0; ch < c->nch; ch++)
        if (c->e->kind == EV_BATCHED && c->inplace[ch] == 0) c->inplace[ch] = -1; /* t: refused */
    fz_decode_t(r, c);
    for (size_t ch = 0; ch < c->nch; ch++)
        for (int j = 0; j < 4; j++)
            c->k[ch][j] = fz_draw(r, c->e->prec, &c->st_k[ch][j], c->period, c->n);
}

static void ev_explain(const fz_case *c, size_t ch, size_t i)
{
    const fz_prec *p = c->e->prec;
    fprintf(stderr, "  t %La k %La %La %La %La\n", p->get(c->t, i), p->get(c->k[ch][0], i),
            p->get(c->k[ch][1], i), p->get(c->k[ch][2], i), p->get(c->k[ch][3], i));
}

/* ---- Calls ---------------------------------------------------------------------------------- */

/* Every array of one call, laid out afresh. */
typedef struct fz_layout {
    gbuf t, k[FZ_MAX_CH][4], out[FZ_MAX_CH];
    const void *tp, *kp[FZ_MAX_CH][4];
    void *op[FZ_MAX_CH];
    int own_out[FZ_MAX_CH]; /* out[ch] lives in its own gbuf */
} fz_layout;

static void lay_out(const fz_case *c, fz_layout *L, const fz_target *tg)
{
    const fz_prec *p = c->e->prec;
    const size_t n = c->n;
    size_t spare = tg->what == TG_T ? n : 0;
    L->tp = gbuf_make(&L->t, p->esz, c->off_t + spare, n, spare, c->t, NULL);
    for (size_t ch = 0; ch < c->nch; ch++) {
        for (int j = 0; j < 4; j++) {
            spare = tg->what == TG_KNOT && tg->ch == ch && tg->j == j ? n : 0;
            L->kp[ch][j] = gbuf_make(&L->k[ch][j], p->esz, c->off_k[ch][j] + spare, n, spare,
                                     c->k[ch][j], NULL);
        }
        const int in = tg->what != TG_NONE ? -1 : c->inplace[ch];
        L->own_out[ch] = in < 0;
        if (in < 0) {
            spare = tg->what == TG_OUT && tg->ch == ch ? n : 0;
            L->op[ch] = gbuf_make(&L->out[ch], p->esz, c->off_out[ch] + spare, n, spare, NULL,
                                  p->canary);
        } else {
            L->op[ch] = in == 0 ? (void *)L->tp : (void *)L->kp[ch][in - 1];
        }
    }
}

/* Every input came back unchanged unless it is an output too (in place). */
static void check_inputs(const fz_case *c, const fz_layout *L)
{
    const size_t bytes = c->n * c->e->prec->esz;
    int t_out = 0;
    for (size_t ch = 0; ch < c->nch; ch++) t_out |= L->op[ch] == L->tp;
    if (!t_out && memcmp(L->tp, c->t, bytes)) fz_fail("t was written");
    for (size_t ch = 0; ch < c->nch; ch++)
        for (int j = 0; j < 4; j++)
            if (L->op[ch] != L->kp[ch][j] && memcmp(L->kp[ch][j], c->k[ch][j], bytes))
                fz_fail("channel %zu knot %d was written", ch, j);
}

/* Frees the layout, checking the inputs and every guard. */
static void tear_down(const fz_case *c, fz_layout *L)
{
    check_inputs(c, L);
    gbuf_free(&L->t, "t");
    for (size_t ch = 0; ch < c->nch; ch++) {
        for (int j = 0; j < 4; j++) gbuf_free(&L->k[ch][j], "knot");
        if (L->own_out[ch]) gbuf_free(&L->out[ch], "out");
    }
}

static tmk_status invoke(const fz_case *c, const void *head, fz_layout *L)
{
    if (c->e->kind == EV_BATCHED)
        return fns(c)->batched(head, L->tp, (const void *const(*)[4])L->kp, L->op, c->nch, c->n);
    return fns(c)->single(head, L->tp, L->kp[0], L->op[0], c->n);
}

/* Makes a reused layout fresh: canaries in every output, the pristine values in every input. */
FZ_HOT static void refresh(const fz_case *c, fz_layout *L)
{
    const size_t bytes = c->n * c->e->prec->esz;
    memcpy((void *)L->tp, c->t, bytes);
    for (size_t ch = 0; ch < c->nch; ch++) {
        for (int j = 0; j < 4; j++) memcpy((void *)L->kp[ch][j], c->k[ch][j], bytes);
        if (L->own_out[ch]) fz_fill_canary(c->e->prec, L->op[ch], c->n);
    }
}

/* A valid call on a layout (NULL: a fresh one): status TMK_OK, inputs other than an in-place
 * output unchanged, results copied to res[ch]. Reusing one layout across ISAs keeps the big
 * (streaming) cases from paying for fresh pages on every call. */
static void run_valid(const fz_case *c, const void *head, fz_layout *reuse, void *const *res)
{
    static const fz_target none = {TG_NONE, 0, 0};
    fz_layout own, *L = reuse ? reuse : &own;
    if (reuse)
        refresh(c, L);
    else
        lay_out(c, L, &none);
    const tmk_status s = invoke(c, head, L);
    if (s != TMK_OK) fz_fail("a valid call returned %d (%s)", (int)s, tmk_status_string(s));
    for (size_t ch = 0; ch < c->nch; ch++) memcpy(res[ch], L->op[ch], c->n * c->e->prec->esz);
    if (reuse)
        check_inputs(c, L);
    else
        tear_down(c, L);
}

/* Channel ch of a batched case as a call of its direct twin on the same arrays. */
static void run_twin(const fz_case *c, const void *head, size_t ch, void *res)
{
    fz_entry twin = *c->e;
    twin.kind = EV_DIRECT;
    fz_case d = *c;
    d.e = &twin;
    d.nch = 1;
    d.inplace[0] = c->inplace[ch];
    d.off_out[0] = c->off_out[ch];
    for (int j = 0; j < 4; j++) {
        d.k[0][j] = c->k[ch][j];
        d.off_k[0][j] = c->off_k[ch][j];
    }
    run_valid(&d, head, NULL, &res);
}

/* An overlap the entry must refuse with TMK_ERR_OVERLAP, writing nothing. out[v] is moved onto
 * a target array, shifted by a partial amount (0 < |shift| < n) or exactly (shift 0).
 *   single:  1 partially over t;  2 partially over a knot.
 *   batched: 1 partially over its own knot;  2 exactly t;  3 partially over t;
 *            4 exactly another channel's knot;  5 partially over it;
 *            6 exactly another channel's output;  7 partially over it. */
static void run_overlap(const fz_case *c, const void *head)
{
    const int batched = c->e->kind == EV_BATCHED;
    const size_t v = batched ? (size_t)c->ov_c : 0, w = (size_t)c->ov_d;
    const int j = c->ov_j % 4;
    int shape = c->overlap;
    long shift = c->ov_shift;
    fz_target tg = {TG_T, 0, 0};
    if (!batched) {
        if (shape % 2) tg = (fz_target){TG_KNOT, 0, j};
    } else {
        if (c->nch < 2 && shape >= 4) shape = 1 + shape % 3;
        switch (shape) {
        case 1: tg = (fz_target){TG_KNOT, v, j}; break;
        case 2: shift = 0; break;
        case 3: break;
        case 4: shift = 0; /* fall through */
        case 5: tg = (fz_target){TG_KNOT, w, j}; break;
        case 6: shift = 0; /* fall through */
        default: tg = (fz_target){TG_OUT, w, 0}; break;
        }
    }
    fz_layout L;
    lay_out(c, &L, &tg);
    const unsigned char *target = tg.what == TG_T      ? L.tp
                                  : tg.what == TG_KNOT ? L.kp[tg.ch][tg.j]
                                                       : L.op[tg.ch];
    void *own = L.op[v];
    L.op[v] = (void *)(target + shift * (long)c->e->prec->esz);
    const tmk_status s = invoke(c, head, &L);
    L.op[v] = own;
    if (s != TMK_ERR_OVERLAP)
        fz_fail("overlap shape %d (target %d, shift %ld) returned %d (%s), not TMK_ERR_OVERLAP",
                shape, tg.what, shift, (int)s, tmk_status_string(s));
    fz_check_unwritten(c, L.op, c->nch, c->n, "a refused call");
    tear_down(c, &L);
}

/* ---- One case ------------------------------------------------------------------------------- */

/* An input holds the canary's bits, so an output equal to it may have been written. */
FZ_HOT static int input_has_canary(const fz_case *c)
{
    const fz_prec *p = c->e->prec;
    const uint64_t cb = fz_bits(p, p->canary, 0);
    for (size_t i = 0; i < c->n; i++) {
        if (fz_bits(p, c->t, i) == cb) return 1;
        for (size_t ch = 0; ch < c->nch; ch++)
            for (int j = 0; j < 4; j++)
                if (fz_bits(p, c->k[ch][j], i) == cb) return 1;
    }
    return 0;
}

/* Zero samples: TMK_OK whatever the pointers. */
static void check_empty(const fz_case *c)
{
    const void *const nk[4] = {NULL, NULL, NULL, NULL};
    tmk_status s;
    if (c->e->kind == EV_BATCHED) {
        s = fns(c)->batched(NULL, NULL, NULL, NULL, c->nch, 0);
        if (s == TMK_OK) s = fns(c)->batched(NULL, NULL, NULL, NULL, 0, 1);
    } else {
        s = fns(c)->single(NULL, NULL, nk, NULL, 0);
    }
    if (s != TMK_OK) fz_fail("an empty call returned %d", (int)s);
}

/* The table, when the entry needs one: its status is fixed by the size and the basis. NULL when
 * it is refused (as it must be). */
static tmk_lut *make_table(const fz_case *c)
{
    int finite = 1;
    for (int i = 0; i < 16; i++) finite &= isfinite(c->m.m[i / 4][i % 4]) != 0;
    const tmk_status want = (c->entries < 2 || c->entries > TMK_LUT_MAX_ENTRIES) ? TMK_ERR_SIZE
                            : finite ? TMK_OK : TMK_ERR_DOMAIN;
    tmk_lut *lut = (tmk_lut *)(uintptr_t)1;
    const tmk_status s = tmk_lut_create(&c->m, c->entries, &lut);
    if (s != want || (s == TMK_OK) != (lut != NULL))
        fz_fail("tmk_lut_create(%zu entries) returned %d, want %d (lut %p)", c->entries, (int)s,
                (int)want, (void *)lut);
    if (lut && tmk_lut_entries(lut) != c->entries) fz_fail("tmk_lut_entries disagrees");
    return lut;
}

static const tc_path paths[] = {[EV_REFERENCE] = TC_REFERENCE, [EV_DIRECT] = TC_DIRECT,
                                [EV_BATCHED] = TC_BATCHED, [EV_TABLE] = TC_TABLE};

/* One ISA's valid run: results into res, checked against ex, and against the batched case's
 * direct twin and the general kernel where tmk.h promises the same bits. */
static void run_isa(const fz_case *c, const void *head, fz_layout *L, tc_expect *const *ex,
                    int canary_possible, void *const *res)
{
    const fz_prec *p = c->e->prec;
    const size_t bytes = c->n * p->esz, size = c->e->kind == EV_BATCHED ? c->n * c->nch : c->n;
    run_valid(c, head, L, res);
    for (size_t ch = 0; ch < c->nch; ch++) fz_check_results(c, ch, ex[ch], res[ch], canary_possible);
    /* Batched equals direct bit for bit when both calls take the same kernel kind. */
    if (c->e->kind == EV_BATCHED && fz_kind_for(c, size, c->nch) == fz_kind_for(c, c->n, 1)) {
        void *twin = malloc(bytes);
        for (size_t ch = 0; ch < c->nch; ch++) {
            run_twin(c, head, ch, twin);
            const size_t i = fz_first_difference(p, res[ch], twin, c->n);
            if (i < c->n) {
                ev_explain(c, ch, i);
                fz_fail("batched channel %zu sample %zu = %La, direct gives %La", ch, i,
                        p->get(res[ch], i), p->get(twin, i));
            }
        }
        free(twin);
    }
    /* The quadratic and linear kinds equal the general kernel bit for bit for finite t. */
    const tmk_kind kind = c->e->kind == EV_TABLE ? TMK_KIND_GENERAL : fz_kind_for(c, size, c->nch);
    if (c->e->kind != EV_REFERENCE && c->n <= FZ_MAX_N &&
        (kind == TMK_KIND_QUADRATIC || kind == TMK_KIND_LINEAR)) {
        void *gen[FZ_MAX_CH];
        for (size_t ch = 0; ch < c->nch; ch++) gen[ch] = malloc(bytes);
        tmk_specialize(0);
        run_valid(c, head, L, gen);
        tmk_specialize(1);
        for (size_t ch = 0; ch < c->nch; ch++) {
            const size_t i = fz_first_difference_finite_t(c, res[ch], gen[ch]);
            if (i < c->n)
                fz_fail("%s kind gives %La at channel %zu sample %zu, general %La",
                        tmk_kind_name(kind), p->get(res[ch], i), ch, i, p->get(gen[ch], i));
            free(gen[ch]);
        }
    }
}

/* A valid case with samples: expectations once, then every ISA. */
static void run_case(const fz_case *c, const void *head, const tmk_lut *lut)
{
    const fz_prec *p = c->e->prec;
    /* What every channel's samples must give, computed once (the table's at the clamped t). */
    const double E = lut ? tmk_lut_weight_error(lut) : 0.0;
    if (lut) fz_check_table_error(c, E);
    const tc_path path = paths[c->e->kind];
    tc_expect *ex[FZ_MAX_CH];
    for (size_t ch = 0; ch < c->nch; ch++) {
        ex[ch] = malloc(c->period * sizeof(tc_expect));
        for (size_t i = 0; i < c->period; i++) {
            long double k[4], t = p->get(c->t, i);
            for (int j = 0; j < 4; j++) k[j] = p->get(c->k[ch][j], i);
            ex[ch][i] = fz_expect(c, path, lut ? tc_table_t(t) : t, k, E);
        }
    }

    const int canary_possible = input_has_canary(c);
    void *res[TMK_ISA_COUNT][FZ_MAX_CH] = {{0}};
    fz_groups groups;
    fz_groups_init(&groups);
    static const fz_target none = {TG_NONE, 0, 0};
    fz_layout L;
    lay_out(c, &L, &none);
    for (int a = 0; a < fz_nisas; a++) {
        const int isa = fz_isas[a];
        /* The streaming sizes cost seconds a run: spend them on the ISAs that stream (the
         * scalar kernels have no streaming path; sse2 runs the same operations). */
        if (c->n > FZ_MAX_N && isa == TMK_ISA_SCALAR && fz_nisas > 1) continue;
        if (c->e->kind != EV_REFERENCE) fz_select(isa);
        for (size_t ch = 0; ch < c->nch; ch++) res[isa][ch] = malloc(c->n * p->esz);
        run_isa(c, head, &L, ex, canary_possible, res[isa]);
        if (c->e->kind == EV_REFERENCE) break; /* not dispatched: one run is all there is */
        fz_groups_check(&groups, c, isa, res);
    }
    tear_down(c, &L);
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        for (size_t ch = 0; ch < c->nch; ch++) free(res[i][ch]);
    for (size_t ch = 0; ch < c->nch; ch++) free(ex[ch]);
}

static void ev_run(fz_case *c)
{
    tmk_lut *lut = NULL;
    const void *head = &c->m;
    if (c->e->kind == EV_TABLE) {
        lut = make_table(c);
        head = lut;
    }
    check_empty(c);
    const int callable = c->n > 0 && (c->e->kind != EV_TABLE || lut);
    if (callable && c->overlap) {
        for (int a = 0; a < fz_nisas; a++) {
            fz_select(fz_isas[a]);
            run_overlap(c, head);
            if (c->e->kind == EV_REFERENCE) break;
        }
    } else if (callable) {
        run_case(c, head, lut);
    }
    tmk_lut_destroy(lut);
}

const fz_driver fz_eval_driver = {
    "eval", ev_entries, sizeof ev_entries / sizeof ev_entries[0], ev_decode, ev_run, NULL, ev_explain,
};
