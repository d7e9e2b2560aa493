/* check_memory_tmpl.h -- check's memory checks for one element type: every length, offset and guard-page placement, in place, canaries, and the large-n streaming paths. */
/* Included by check_prec.c after check_values_tmpl.h, whose cases and checked outputs these
 * sub-arrays must reproduce bit for bit. */
#include "elem_tmpl.h"

#define PAD 24 /* canary elements before and after each output */
#define MAXLEN (TMK_SPECIALIZE_MIN_N + 67)
#define CBUF (2 * PAD + 4 + MAXLEN)
#define NB 3 /* batched channels in the lengths test */

/* The output at buf + PAD + off: n elements that must equal want[0..n) bit for bit, canaries around. */
static void F(check_canaried)(const char *what, const R *buf, size_t off, const R *want, size_t n)
{
    TH_SAME(buf + PAD + off, want, n, "%s (a result depends on its position)", what);
    TH_CANARY(buf, CBUF * sizeof(R), (PAD + off) * sizeof(R), (PAD + off + n) * sizeof(R), sizeof(R), "%s", what);
}

/* What a call of n samples (batched: n per channel) must reproduce from the pool: the kernel kind
 * depends on the call's size, so below TMK_SPECIALIZE_MIN_N (channel-)samples the general kernel's
 * results (pool[0]), else those of the pool evaluated with specialisation on (pool[spec]); the
 * general batched kernel equals the general direct one bit for bit. */
static const R *F(want_direct)(F(outs) *const pool[2], int spec, size_t n, int c)
{
    return pool[spec && n >= TMK_SPECIALIZE_MIN_N]->dir[c];
}
static const R *F(want_batched)(F(outs) *const pool[2], int spec, size_t n, int c)
{
    return spec && n * NB >= TMK_SPECIALIZE_MIN_N ? pool[1]->bat[2][c] : pool[0]->dir[c];
}

static int F(lengths_n)(size_t q, size_t *n)
{
    /* 0..67, then 67 lengths from the specialisation threshold up. */
    if (q <= 67) *n = q;
    else if (q <= 67 + 68) *n = TMK_SPECIALIZE_MIN_N + (q - 68);
    else return 0;
    return 1;
}

/* Every length, offset and guard layout of the reference, direct, batched and table calls. */
static void F(lengths_layouts)(const tmk_basis *m, const F(case) *cs, F(outs) *const pool[2], tmk_lut *lut, int spec)
{
    /* 1 t + 4 knots x NB channels in guarded pages, NB guarded outputs, NB canaried outputs. */
    th_guard gin[1 + 4 * NB], gout[NB];
    for (int i = 0; i < 1 + 4 * NB; i++) th_guard_init(&gin[i], 1024 * sizeof(R));
    for (int i = 0; i < NB; i++) th_guard_init(&gout[i], 1024 * sizeof(R));
    R *cbuf[NB];
    for (int i = 0; i < NB; i++) cbuf[i] = th_calloc(CBUF, sizeof(R));
    const int guard = th_guard_on();
    size_t n;
    for (size_t q = 0; F(lengths_n)(q, &n); q++) {
        for (size_t off = 0; off < 4; off++) {
            const size_t s = (n * 7 + off) % (cs->n - MAXLEN); /* first pool sample used */
            for (int layout = 0; layout < 2; layout++) {
                /* layout 0: inputs end at a guard page (no read past n), outputs canaried at
                 * offset off; layout 1: inputs start at a guard page + off (no read before
                 * them), outputs end at a guard page (no write past n). */
                R *in[1 + 4 * NB];
                for (int a = 0; a < 1 + 4 * NB; a++) {
                    R *b = (R *)(void *)gin[a].begin, *e = (R *)(void *)gin[a].end;
                    in[a] = layout == 0 ? (guard ? e : b + 512) - n : b + off + (guard ? 0 : 64);
                    const R *src = a == 0 ? cs->t : cs->k[(a - 1) / 4][(a - 1) % 4];
                    if (n) memcpy(in[a], src + s, n * sizeof(R));
                }
                RK ch[NB];
                for (size_t c = 0; c < NB; c++)
                    for (int j = 0; j < 4; j++) ch[c].k[j] = in[1 + 4 * c + (size_t)j];
                R *out[NB];
                for (int c = 0; c < NB; c++) {
                    if (layout == 0) {
                        th_canary_fill(cbuf[c], CBUF * sizeof(R));
                        out[c] = cbuf[c] + PAD + off;
                    } else {
                        R *b = (R *)(void *)gout[c].begin, *e = (R *)(void *)gout[c].end;
                        out[c] = (guard ? e : b + 512) - n;
                    }
                }
                for (int path = 0; path < 4; path++) {
                    static const char *const pn[4] = {"reference", "direct", "batched", "table"};
                    const R *want[NB];
                    size_t nout = 1;
                    switch (path) {
                    case 0:
                        TH_OK(API(eval_reference)(m, in[0], ch[0], out[0], n));
                        want[0] = pool[0]->ref + s;
                        break;
                    case 1:
                        TH_OK(API(eval)(m, in[0], ch[0], out[0], n));
                        want[0] = F(want_direct)(pool, spec, n, 0) + s;
                        break;
                    case 2:
                        TH_OK(API(eval_batched)(m, in[0], ch, out, NB, n));
                        for (int c = 0; c < NB; c++) want[c] = F(want_batched)(pool, spec, n, c) + s;
                        nout = NB;
                        break;
                    default:
                        TH_OK(API(eval_lut)(lut, in[0], ch[0], out[0], n));
                        want[0] = pool[0]->lut[E_1000] + s;
                        break;
                    }
                    char what[128];
                    snprintf(what, sizeof what, "%s n=%zu offset=%zu layout=%d specialize=%d", pn[path], n, off, layout,
                             spec);
                    for (size_t c = 0; c < nout; c++) {
                        if (layout == 0) {
                            F(check_canaried)(what, cbuf[c], off, want[c], n);
                            th_canary_fill(cbuf[c], CBUF * sizeof(R));
                        } else {
                            TH_SAME(out[c], want[c], n, "%s", what);
                        }
                    }
                }
            }
        }
    }
    for (int c = 0; c < NB; c++) {
        free(cbuf[c]);
        th_guard_free(&gout[c]);
    }
    for (int i = 0; i < 1 + 4 * NB; i++) th_guard_free(&gin[i]);
}

/* In place: out is exactly t or a knot array (batched: one of the channel's own knots). */
static void F(lengths_in_place)(const tmk_basis *m, const F(case) *cs, F(outs) *const pool[2], tmk_lut *lut, int spec)
{
    static const size_t inplace_n[] = {1, 3, 8, 17, 31, 67, TMK_SPECIALIZE_MIN_N + 5, 200};
    R *buf[NB];
    for (int c = 0; c < NB; c++) buf[c] = th_calloc(MAXLEN + 16, sizeof(R));
    for (size_t q = 0; q < sizeof inplace_n / sizeof inplace_n[0]; q++) {
        const size_t n = inplace_n[q], s = q;
        const R *t = cs->t + s;
        RK k0;
        for (int j = 0; j < 4; j++) k0.k[j] = cs->k[0][j] + s;
        for (int path = 0; path < 3; path++) {
            static const char *const pn[3] = {"reference", "direct", "table"};
            const R *want = path == 0   ? pool[0]->ref + s
                            : path == 1 ? F(want_direct)(pool, spec, n, 0) + s
                                        : pool[0]->lut[E_1000] + s;
            for (int which = -1; which < 4; which++) { /* -1: out == t, else out == knot j */
                RK k = k0;
                memcpy(buf[0], which < 0 ? t : k0.k[which], n * sizeof(R));
                const R *tt = which < 0 ? buf[0] : t;
                if (which >= 0) k.k[which] = buf[0];
                const tmk_status st = path == 0   ? API(eval_reference)(m, tt, k, buf[0], n)
                                      : path == 1 ? API(eval)(m, tt, k, buf[0], n)
                                                  : API(eval_lut)(lut, tt, k, buf[0], n);
                TH_CHECK(st == TMK_OK, "in place %s n=%zu out==%s%d: status %d", pn[path], n, which < 0 ? "t" : "k",
                         which, (int)st);
                TH_SAME(buf[0], want, n, "in place %s n=%zu out==%s%d specialize=%d", pn[path], n, which < 0 ? "t" : "k",
                        which, spec);
            }
        }
        for (int shift = 0; shift < 4; shift++) { /* batched: out[c] == channel c's knot (c+shift)%4 */
            RK ch[NB];
            R *out[NB];
            for (size_t c = 0; c < NB; c++) {
                for (int j = 0; j < 4; j++) ch[c].k[j] = cs->k[c][j] + s;
                const int j = (int)(c + (size_t)shift) % 4;
                memcpy(buf[c], ch[c].k[j], n * sizeof(R));
                ch[c].k[j] = buf[c];
                out[c] = buf[c];
            }
            TH_OK(API(eval_batched)(m, t, ch, out, NB, n));
            for (int c = 0; c < NB; c++)
                TH_SAME(out[c], F(want_batched)(pool, spec, n, c) + s, n,
                        "in place batched n=%zu shift=%d channel %d specialize=%d", n, shift, c, spec);
        }
    }
    for (int c = 0; c < NB; c++) free(buf[c]);
}

/* One case of 256 samples (every generator) whose outputs on this ISA were checked against the
 * contract, with specialisation off and on; sub-arrays of it at every length, alignment and
 * guard-page placement must reproduce them bit for bit without touching anything outside. */
static void F(test_lengths)(tmk_isa isa, const basis_case *bc, th_rng *r)
{
    th_set_case(R_STR " %s, the lengths/alignment/in-place test", bc->name);
    F(case) *cs = F(case_new)(&bc->b, r, 32);
    F(outs) o0, o1;
    F(outs_alloc)(&o0, cs->n);
    F(outs_alloc)(&o1, cs->n);
    F(outs) *const pool[2] = {&o0, &o1};
    tmk_lut *luts[NENT] = {NULL};
    TH_OK(tmk_lut_create(&bc->b, lut_sizes[E_1000], &luts[E_1000]));
    F(case_tables)(cs, &bc->b, luts);
    const int spec_before = tmk_specialize(0);
    for (int spec = 0; spec < 2; spec++) {
        tmk_specialize(spec);
        F(eval_all)(&bc->b, cs, luts, pool[spec]);
        F(check_outputs)(isa, spec, cs, luts, pool[spec], pool[0]);
    }
    for (int spec = 0; spec < 2; spec++) {
        tmk_specialize(spec);
        F(lengths_layouts)(&bc->b, cs, pool, luts[E_1000], spec);
        F(lengths_in_place)(&bc->b, cs, pool, luts[E_1000], spec);
    }
    tmk_specialize(spec_before);
    tmk_lut_destroy(luts[E_1000]);
    F(outs_free)(&o0);
    F(outs_free)(&o1);
    F(case_free)(cs);
}

/* ---- large n: the streaming-store paths ------------------------------------------------------- */

/* A large output in its canary-filled buffer of len elements: buf[at, at + n) must repeat
 * want[0, np) bit for bit, and every other element keep its canary. */
static void F(check_tiled)(const char *what, const R *buf, size_t len, size_t at, size_t n, const R *want, size_t np)
{
    for (size_t i = 0; i < n; i += np)
        if (!TH_SAME(buf + at + i, want, n - i < np ? n - i : np, "%s: elements from %zu", what, i)) break;
    TH_CANARY(buf, len * sizeof(R), at * sizeof(R), (at + n) * sizeof(R), sizeof(R), "%s", what);
}

static void F(test_large)(tmk_isa isa, const basis_case *bc, th_rng *r, int spec)
{
    th_set_case(R_STR " %s, the large-n test, specialize %d", bc->name, spec);
    /* Past TMK_STREAM_MIN_N, with an output one element off a 64-element boundary so the kernels
     * must peel a head before their aligned non-temporal stores. */
    const size_t n = TMK_STREAM_MIN_N + 37, pat = 1024;
    F(case) *cs = F(case_new)(&bc->b, r, pat / NGEN);
    const size_t np = cs->n;
    F(outs) o;
    F(outs_alloc)(&o, np);
    tmk_lut *none[NENT] = {NULL};
    F(eval_all)(&bc->b, cs, none, &o);
    F(check_outputs)(isa, spec, cs, none, &o, spec ? NULL : &o);
    R *t = th_calloc(n, sizeof(R)), *k[4], *buf = NULL;
    for (int j = 0; j < 4; j++) k[j] = th_calloc(n, sizeof(R));
    for (size_t i = 0; i < n; i++) {
        t[i] = cs->t[i % np];
        for (int j = 0; j < 4; j++) k[j][i] = cs->k[0][j][i % np];
    }
    if (posix_memalign((void **)&buf, 64, (n + 2 * 64) * sizeof(R))) TH_FATAL("out of memory");
    R *out = buf + 64 + 1;
    th_canary_fill(buf, (n + 2 * 64) * sizeof(R));
    RK kk = {{k[0], k[1], k[2], k[3]}};
    TH_OK(API(eval)(&bc->b, t, kk, out, n));
    char what[96];
    snprintf(what, sizeof what, "direct n=%zu specialize=%d", n, spec);
    F(check_tiled)(what, buf, n + 2 * 64, 65, n, o.dir[0], np);
    free(buf);
    /* Batched, 4 channels past TMK_STREAM_MIN_N channel-samples: outputs at one common distance
     * from a vector boundary take the streaming passes (after a shared head), outputs at
     * different distances the plain ones; each channel must equal the checked 4-channel result
     * of the pattern (the same kernel kind) bit for bit, and nothing around it may change. */
    const size_t nb = TMK_STREAM_MIN_N / 4 + 37, pad = 64;
    R *kc[4][4], *ob[4];
    for (int c = 0; c < 4; c++) {
        for (int j = 0; j < 4; j++) {
            kc[c][j] = th_calloc(nb, sizeof(R));
            for (size_t i = 0; i < nb; i++) kc[c][j][i] = cs->k[c][j][i % np];
        }
        if (posix_memalign((void **)&ob[c], 64, (nb + 2 * pad) * sizeof(R))) TH_FATAL("out of memory");
    }
    RK chs[4];
    for (int c = 0; c < 4; c++)
        for (int j = 0; j < 4; j++) chs[c].k[j] = kc[c][j];
    for (int layout = 0; layout < 2; layout++) {
        R *outs[4];
        size_t at[4];
        for (int c = 0; c < 4; c++) {
            at[c] = pad + 1 + (layout ? (size_t)c : 0); /* layout 1: four different alignments */
            th_canary_fill(ob[c], (nb + 2 * pad) * sizeof(R));
            outs[c] = ob[c] + at[c];
        }
        TH_OK(API(eval_batched)(&bc->b, t, chs, outs, 4, nb));
        for (int c = 0; c < 4; c++) {
            snprintf(what, sizeof what, "batched 4 ch n=%zu layout %d specialize=%d: channel %d", nb, layout, spec, c);
            F(check_tiled)(what, ob[c], nb + 2 * pad, at[c], nb, o.bat[3][c], np);
        }
    }
    for (int c = 0; c < 4; c++) {
        for (int j = 0; j < 4; j++) free(kc[c][j]);
        free(ob[c]);
    }
    free(t);
    for (int j = 0; j < 4; j++) free(k[j]);
    F(outs_free)(&o);
    F(case_free)(cs);
}

#undef PAD
#undef MAXLEN
#undef CBUF
#undef NB
#include "elem_end.h"
