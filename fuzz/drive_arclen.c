/* drive_arclen.c -- the fuzz driver of the arc-length calls: tmk_curve_length, tmk_curve_length_at_f32/_f64, tmk_curve_u_at_length_f32/_f64 and tmk_curve_sample_by_length_f32/_f64 on curves of either precision created with and without TMK_CURVE_ARC_LENGTH, on guarded, in-place and overlapping arrays. */
/*
 * A case is one create (curve_create.c, as the curve driver's, with the flag mostly set) and one
 * call. The status must be tmk.h's in its order of checks (n or nout 0, NULL pointers, a curve
 * without the flag, nderiv and out_stride, NULL out[o], sizes and nout == 1, overlaps -- found by
 * marking every element, s and u the same array exactly being allowed); a refused call must write
 * nothing, and no call may write outside its outputs (padding, gaps, the input, guards). Results
 * are checked against tests/contract.h's arc-length bounds on arclen_model.c's exact arc length
 * (a long double quadrature of the exact coefficients' speed, not the library's tables), where
 * tmk_curve_eval's conditions hold: tmk_curve_length (tc_arclen_length); length_at (tc_arclen_at;
 * s need not grow with u: tmk.h does not promise it, and at a joint it may fall by an ulp);
 * u_at_length (tc_arclen_u at the exact arc length of the u
 * returned), and, for s made by length_at from u, the arc length at the u returned within both
 * bounds of the arc length at u; sample_by_length's positions (tc_arclen_sample, at the exact u*
 * of each target length) and derivatives (within tmk_curve_eval's bound of the range the exact
 * derivative takes over the u whose arc length is within that bound of the target). NaN in gives
 * NaN out; the ISAs of one fusedness agree bit for bit.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "curve.h"

enum { AL_AT, AL_U, AL_SAMPLE };

/* One signature for the calls: at and u take (in, out, n); sample (n = nout, nderiv, out,
 * out_stride). */
static tmk_status call(int kind, const fz_prec *p, const tmk_curve *cv, const void *in, void *out,
                       size_t n, int nderiv, void *const *outs, size_t out_stride)
{
    const int f32 = p->esz == 4;
    switch (kind) {
    case AL_AT:
        return f32 ? tmk_curve_length_at_f32(cv, in, out, n) : tmk_curve_length_at_f64(cv, in, out, n);
    case AL_U:
        return f32 ? tmk_curve_u_at_length_f32(cv, in, out, n) : tmk_curve_u_at_length_f64(cv, in, out, n);
    default:
        return f32 ? tmk_curve_sample_by_length_f32(cv, n, nderiv, (float *const *)outs, out_stride)
                   : tmk_curve_sample_by_length_f64(cv, n, nderiv, (double *const *)outs, out_stride);
    }
}

/* The order is the seeds' (fuzz_eval.c): append, never reorder. */
static const fz_entry al_entries[] = {
    {"tmk_curve_length_at_f32", &fz_f32, AL_AT, 0, NULL},
    {"tmk_curve_length_at_f64", &fz_f64, AL_AT, 0, NULL},
    {"tmk_curve_u_at_length_f32", &fz_f32, AL_U, 0, NULL},
    {"tmk_curve_u_at_length_f64", &fz_f64, AL_U, 0, NULL},
    {"tmk_curve_sample_by_length_f32", &fz_f32, AL_SAMPLE, 0, NULL},
    {"tmk_curve_sample_by_length_f64", &fz_f64, AL_SAMPLE, 0, NULL},
};

enum { NUL_NONE, NUL_CURVE, NUL_IN, NUL_OUT, NUL_ORDER };
#define AL_MAX_N 1024 /* the most inputs (at, u) or points x orders x dim (sample) a case checks */

typedef struct al_case {
    const fz_prec *cp; /* the create's precision */
    cc_create cr;
    int nderiv, nout, nul, nul_o, smode;
    size_t out_stride, n_claim;
    int lay, perm, gaps[3], mv_from, mv_to;
    long mv_shift;
    int umode;
} al_case;

static al_case *ext(const fz_case *c) { return c->ext; }

/* ---- Decoding ------------------------------------------------------------------------------- */

static void decode_call(fz_src *r, fz_case *c, al_case *x)
{
    const int kind = c->e->kind;
    const size_t dim = cc_dim(&x->cr), lim = PTRDIFF_MAX / c->e->prec->esz;
    const uint8_t ndb = src_u8(r), lb = src_u8(r), pb = src_u8(r), osb = src_u8(r), nub = src_u8(r);
    const uint8_t ncb = src_u8(r), mb = src_u8(r), shb = src_u8(r);
    x->smode = src_u8(r) % 5;
    static const int odd_nd[] = {-1, 3, INT_MIN, INT_MAX};
    x->nderiv = kind != AL_SAMPLE ? 0 : ndb < 244 ? ndb % 3 : odd_nd[ndb % 4];
    x->nout = x->nderiv < 0 ? 1 : x->nderiv > 2 ? 3 : x->nderiv + 1;
    /* at and u: one output of n elements beside the input (dim 1 of stride 1), in place, or over it */
    const size_t d1 = kind == AL_SAMPLE ? dim : 1;
    x->lay = c->overlap ? LAY_MOVED : lb % 8 < 4 ? LAY_SEPARATE : lb % 8 < 6 ? LAY_INTERLEAVED
             : lb % 8 == 6 ? LAY_U_BESIDE : LAY_MOVED;
    if (kind == AL_SAMPLE && x->lay == LAY_U_BESIDE) x->lay = LAY_SEPARATE; /* no input */
    x->perm = pb % 6;
    int gsum = 0;
    for (int k = 0; k < 3; k++) gsum += x->gaps[k] = (pb >> (2 + 2 * k)) % 4 == 3 ? 1 + k : 0;
    const size_t base = x->lay == LAY_INTERLEAVED && kind == AL_SAMPLE ? (size_t)x->nout * dim + (size_t)gsum : d1;
    x->out_stride = kind != AL_SAMPLE ? 1 : base + (osb % 8 < 5 ? 0 : osb % 8u - 4);
    if (kind == AL_SAMPLE && osb >= 244) {
        const size_t odd[4] = {dim - 1, 0, SIZE_MAX, lim};
        x->out_stride = odd[osb % 4];
        if (osb & 4) c->n = 2;
    }
    if (kind == AL_SAMPLE && ncb >= 232) c->n = ncb % 3; /* nout 0, 1 (refused), 2 */
    const size_t per = kind == AL_SAMPLE ? (size_t)x->nout * dim : 1;
    if (c->n * per > AL_MAX_N) c->n = AL_MAX_N / per;
    x->n_claim = c->n;
    if (ncb >= 248 && c->n >= 2) { /* sizes that must be refused on a few elements */
        c->n = c->n < 4 ? c->n : 4;
        const size_t os = x->out_stride ? x->out_stride : 1;
        x->n_claim = ncb & 1 ? SIZE_MAX : (lim - d1) / os + 2;
    }
    x->nul = nub < 240 ? NUL_NONE : 1 + nub % 4;
    if (x->nul == NUL_ORDER && kind != AL_SAMPLE) x->nul = NUL_OUT;
    if (x->nul == NUL_IN && kind == AL_SAMPLE) x->nul = NUL_ORDER; /* sampling has no input */
    x->nul_o = (nub / 4) % x->nout;
    /* the regions: outputs 0..nout-1 and (at, u) the input, CL_U */
    const int nreg = kind == AL_SAMPLE ? x->nout : x->nout + 1;
    x->mv_from = mb % nreg, x->mv_to = (mb / 8) % nreg;
    if (x->mv_from == x->nout) x->mv_from = CL_U;
    if (x->mv_to == x->nout) x->mv_to = CL_U;
    if (x->mv_to == x->mv_from) x->mv_to = x->mv_from == CL_U ? 0 : kind == AL_SAMPLE ? (x->mv_from + 1) % x->nout : CL_U;
    if (x->mv_to == x->mv_from) x->lay = LAY_SEPARATE; /* one output and no input */
    x->mv_shift = cl_shift(shb, c->ov_shift, x->out_stride, d1); /* at and u: 0 is in place */
    x->umode = src_u8(r) % 6;
}

static void al_decode(fz_src *r, fz_case *c)
{
    fz_decode_layout(r, c);
    al_case *x = calloc(1, sizeof *x);
    if (!x) fz_fail("out of memory");
    c->ext = x;
    const uint8_t cb = src_u8(r), fb = src_u8(r);
    x->cp = cb & 1 ? &fz_f64 : &fz_f32;
    cc_decode_spec(r, c, x->cp, &x->cr);
    /* mostly with the tables; without them (TMK_ERR_INVALID, NaN) and odd flags (create refuses) */
    x->cr.spec.flags = fb < 208 ? TMK_CURVE_ARC_LENGTH : fb < 248 ? 0u : fb & 1 ? 3u : 2u;
    decode_call(r, c, x);
    cc_decode_rest(r, c, x->cp, &x->cr, x->umode);
}

static void al_describe(const fz_case *c)
{
    const al_case *x = ext(c);
    cc_describe(c, x->cp, &x->cr);
    fprintf(stderr, "  call: n %zu (%zu held) nderiv %d out_stride %zu null %d (order %d), layout %d "
            "perm %d, moved %d onto %d by %ld, u mode %d, s mode %d\n", x->n_claim, c->n, x->nderiv,
            x->out_stride, x->nul, x->nul_o, x->lay, x->perm, x->mv_from, x->mv_to, x->mv_shift,
            x->umode, x->smode);
}

/* ---- The status ------------------------------------------------------------------------------ */

/* tmk.h's status up to the overlap check; *reaches: the call gets there. */
static tmk_status want_of(const fz_case *c, const al_case *x, const tmk_curve *cv, int *reaches)
{
    const int kind = c->e->kind;
    *reaches = 0;
    if (x->n_claim == 0) return TMK_OK;
    if (!cv || x->nul == NUL_CURVE || x->nul == NUL_IN || x->nul == NUL_OUT) return TMK_ERR_NULL;
    if (!(x->cr.spec.flags & TMK_CURVE_ARC_LENGTH)) return TMK_ERR_INVALID;
    const size_t dim = kind == AL_SAMPLE ? x->cr.spec.dim : 1;
    if (kind == AL_SAMPLE) {
        if (x->nderiv < 0 || x->nderiv > 2 || x->out_stride < dim) return TMK_ERR_INVALID;
        if (x->nul == NUL_ORDER) return TMK_ERR_NULL;
        if (x->n_claim == 1) return TMK_ERR_SIZE;
    }
    const unsigned __int128 span = (unsigned __int128)(x->n_claim - 1) * x->out_stride + dim;
    if (span > (unsigned __int128)(PTRDIFF_MAX / c->e->prec->esz)) return TMK_ERR_SIZE;
    *reaches = 1;
    return TMK_OK;
}

/* ---- Results --------------------------------------------------------------------------------- */

static void check_u_result(const fz_case *c, const al_case *x, const am_curve *m, const void *in,
                           const void *res, const uint64_t canary)
{
    const fz_prec *p = c->e->prec;
    for (size_t i = 0; i < c->n; i++) {
        const long double got = p->get(res, i), sv = p->get(in, i);
        if (fz_bits(p, res, i) == canary && fz_bits(p, in, i) != canary)
            fz_fail("u_at_length: output %zu was never written", i);
        if (sv != sv) {
            if (got == got) fz_fail("u_at_length: s[%zu] NaN gave u = %La", i, got);
            continue;
        }
        if (m->applies && !(got >= 0.0L && got <= (long double)m->nseg))
            fz_fail("u_at_length: s[%zu] = %La gave u = %La outside [0, %zu]", i, sv, got, m->nseg);
        const long double target = fminl(fmaxl(sv, 0.0L), m->length), Lg = am_length_at(m, got);
        const long double v = am_speed_near(m, got, tc_ulp(p->tc, got));
        tc_expect e = tc_arclen_u(p->tc, target, m->length, m->mag, got, v, 0);
        if (!m->applies || Lg != Lg) e.applies = 0; /* NaN: the model's quadrature gave up */
        if (!tc_ok(Lg, &e))
            fz_fail("u_at_length: s[%zu] = %La (target %La) gave u = %La, whose arc length %La is off "
                    "by %La > %La (+ %La); length %La", i, sv, target, got, Lg, fabsl(Lg - target),
                    e.bound, e.slack, m->length);
        if (x->smode != 3 || !e.applies) continue;
        /* s = length_at(u): the round trip lands within both bounds of u's arc length */
        const long double u0 = p->get(c->t, i), L0 = am_length_at(m, u0);
        const tc_expect a = tc_arclen_at(p->tc, L0, m->length, m->mag, sv, 0);
        if (!(fabsl(Lg - L0) <= e.bound + e.slack + a.bound + a.slack))
            fz_fail("u_at_length(length_at(%La)) = %La: arc lengths %La and %La differ by more than "
                    "%La", u0, got, L0, Lg, e.bound + a.bound);
    }
}

static void check_at_result(const fz_case *c, const am_curve *m, const void *in, const void *res,
                            const uint64_t canary)
{
    const fz_prec *p = c->e->prec;
    for (size_t i = 0; i < c->n; i++) {
        const long double got = p->get(res, i), u = p->get(in, i);
        if (fz_bits(p, res, i) == canary && fz_bits(p, in, i) != canary)
            fz_fail("length_at: output %zu was never written", i);
        tc_expect e = tc_arclen_at(p->tc, am_length_at(m, u), m->length, m->mag, got, u != u);
        if (!m->applies) e.applies = 0;
        if (!tc_ok(got, &e))
            fz_fail("length_at: u[%zu] = %La gave s = %La, exact %La: error %La > %La (+ %La)", i, u,
                    got, e.exact, fabsl(got - e.exact), e.bound, e.slack);
    }
}

/* Sampling: point i against the exact curve at the u* of its target length (position), and each
 * derivative against the range it takes over the u within the u_at_length bound of the target. */
static void check_sample_result(const fz_case *c, const al_case *x, const am_curve *m, const void *res)
{
    const fz_prec *p = c->e->prec;
    const size_t nout = c->n, dim = x->cr.spec.dim, no = (size_t)x->nderiv + 1;
    if (!m->applies || !isfinite(m->length)) return; /* nothing below applies */
    for (size_t i = 0; i < nout; i++) {
        const int end = i == 0 || i + 1 == nout;
        const long double target = m->length * (long double)i / (long double)(nout - 1);
        const long double ustar = i == 0 ? 0.0L : i + 1 == nout ? (long double)m->nseg : am_u_at(m, target, 0);
        const long double v = am_speed_near(m, ustar, tc_ulp(p->tc, ustar));
        const tc_expect w = tc_arclen_sample(p->tc, m->length, m->mag, ustar, v, 0.0L, end);
        const long double B = w.bound + w.slack;
        const long double ulo = end ? ustar : am_u_at(m, fmaxl(0.0L, target - B), 0);
        const long double uhi = end ? ustar : am_u_at(m, fminl(m->length, target + B), 1);
        long double tau, dist = 0.0L, eb = 0.0L;
        const size_t s = tc_spline_segment(m->nseg, ustar, &tau);
        for (size_t o = 0; o < no; o++)
            for (size_t d = 0; d < dim; d++) {
                const long double got = p->get(res, (i * no + o) * dim + d);
                long double lo, hi, b;
                am_range(m, (int)o, d, ulo, uhi, &lo, &hi, &b);
                if (o == 0) {
                    const long double e = got - am_value(m, s, 0, d, tau);
                    dist += e * e, eb += b * b;
                    continue;
                }
                if (!(got >= lo - b && got <= hi + b))
                    fz_fail("sample_by_length: point %zu order %zu coordinate %zu is %La, outside "
                            "[%La, %La] +- %La (u in [%La, %La])", i, o, d, got, lo, hi, b, ulo, uhi);
            }
        const tc_expect e = tc_arclen_sample(p->tc, m->length, m->mag, ustar, v, sqrtl(eb), end);
        if (!tc_ok(sqrtl(dist), &e))
            fz_fail("sample_by_length: point %zu of %zu is %La from the curve at u* = %La (target "
                    "%La of %La) > %La (+ %La)", i, nout, sqrtl(dist), ustar, target, m->length,
                    e.bound, e.slack);
    }
}

/* ---- The call -------------------------------------------------------------------------------- */

/* The input of at (u) and u (s, by smode: as drawn, fractions of the exact length, the joints'
 * lengths, length_at of the drawn u, the ends and their neighbours). */
static void make_input(const fz_case *c, const al_case *x, const tmk_curve *cv, const am_curve *m,
                       void *in)
{
    const fz_prec *p = c->e->prec;
    memcpy(in, c->t, c->n * p->esz);
    if (c->e->kind != AL_U || !m) return;
    const long double ns = (long double)m->nseg;
    for (size_t i = 0; i < c->n; i++) {
        const long double u = p->get(c->t, i);
        if (u != u) continue;
        const long double f = fminl(fmaxl(u, -1.0L), ns + 1.0L);
        switch (x->smode) {
        case 1: p->put(in, i, f / ns * m->length, 0); break;
        case 2: p->put(in, i, m->prefix[(size_t)fminl(fmaxl(f, 0.0L), ns)], i & 1); break;
        case 4: p->put(in, i, i % 3 == 0 ? 0.0L : m->length, i % 3 == 2); break;
        default: break;
        }
    }
    if (x->smode == 3 && call(AL_AT, p, cv, c->t, in, c->n, 0, NULL, 0) != TMK_OK)
        fz_fail("length_at for the round trip failed");
}

static void run_call(const fz_case *c, const al_case *x, const tmk_curve *cv, const am_curve *m)
{
    const fz_prec *ep = c->e->prec;
    const int kind = c->e->kind;
    int reaches;
    tmk_status want = want_of(c, x, cv, &reaches);
    if (reaches && x->n_claim != c->n) return; /* a valid size too large to hold */
    const size_t dim = kind == AL_SAMPLE ? (reaches ? x->cr.spec.dim : cc_dim(&x->cr)) : 1;
    const cl_shape sh = {c->n, dim, x->out_stride, x->nout, x->lay, x->perm,
                         {x->gaps[0], x->gaps[1], x->gaps[2]}, x->mv_from, x->mv_to, x->mv_shift,
                         c->off_t, c->off_out[0]};
    cl_lay L;
    if (!cl_lay_out(&sh, reaches, &L)) return;
    uint8_t *own[CL_NREG] = {NULL, NULL, NULL, NULL};
    const int inplace = kind != AL_SAMPLE && L.blk[0] == L.blk[CL_U] && L.pos[0] == L.pos[CL_U];
    if (reaches && inplace) { /* s and u the same array: allowed; the output owns it */
        for (int b = 0; b < CL_NREG; b++) own[b] = L.used[b] ? calloc(L.blen[b] + 1, 1) : NULL;
        memset(own[L.blk[0]] + L.pos[0], 1, c->n);
    } else if (reaches && cl_mark(&sh, &L, own) && kind != AL_SAMPLE) {
        want = TMK_ERR_OVERLAP;
    }
    if (reaches && kind == AL_SAMPLE) { /* the input block is no argument: only outputs overlap */
        cl_shape so = sh;
        cl_lay L2 = L;
        L2.blk[CL_U] = -1;
        for (int b = 0; b < CL_NREG; b++) free(own[b]), own[b] = NULL;
        const int twice = cl_mark(&so, &L2, own);
        if (twice) want = TMK_ERR_OVERLAP;
        if (L.used[L.blk[CL_U]] && !own[L.blk[CL_U]]) own[L.blk[CL_U]] = calloc(L.blen[L.blk[CL_U]] + 1, 1);
    }
    const int valid = want == TMK_OK && reaches; /* then m was built: a curve with the tables */
    void *in = malloc(c->n * ep->esz + 1);
    fz_select(fz_isas[0]);
    make_input(c, x, cv, valid ? m : NULL, in);
    const size_t no = (size_t)x->nout, total = !valid ? 0 : kind == AL_SAMPLE ? c->n * no * dim : c->n;
    fz_case flat = *c;
    flat.n = flat.period = total, flat.nch = 1;
    const uint64_t canary = fz_bits(ep, ep->canary, 0);
    void *res[TMK_ISA_COUNT][FZ_MAX_CH] = {{0}};
    fz_groups groups;
    fz_groups_init(&groups);
    for (int a = 0; a < fz_nisas; a++) {
        const int isa = fz_isas[a];
        fz_select(isa);
        cl_mem M;
        cl_mem_make(ep, &sh, &L, in, &M);
        void *arr[3] = {M.ptr[0], M.ptr[1], M.ptr[2]};
        if (x->nul == NUL_ORDER) arr[x->nul_o] = NULL;
        const tmk_status s = call(kind, ep, x->nul == NUL_CURVE ? NULL : cv, x->nul == NUL_IN ? NULL : M.ptr[CL_U],
                                  x->nul == NUL_OUT ? NULL : M.ptr[0], x->n_claim, x->nderiv,
                                  x->nul == NUL_OUT ? NULL : arr, x->out_stride);
        if (s != want) fz_fail("%s returned %d (%s), want %d", c->e->name, (int)s, tmk_status_string(s), (int)want);
        if (!valid) {
            cl_mem_check(ep, &L, &M, NULL, "a refused (or empty) arc-length call");
            cl_mem_free(&L, &M);
            continue;
        }
        cl_mem_check(ep, &L, &M, own, c->e->name);
        unsigned char *g = res[isa][0] = malloc(total * ep->esz + 1);
        cl_gather(ep, &sh, &M, g);
        cl_mem_free(&L, &M);
        if (kind == AL_AT) check_at_result(c, m, in, g, canary);
        else if (kind == AL_U) check_u_result(c, x, m, in, g, canary);
        else check_sample_result(c, x, m, g);
        fz_groups_check(&groups, &flat, isa, res);
    }
    for (int i = 0; i < TMK_ISA_COUNT; i++) free(res[i][0]);
    for (int b = 0; b < CL_NREG; b++) free(own[b]);
    free(in);
}

static void al_run(fz_case *c)
{
    const fz_prec *ep = c->e->prec;
    const int kind = c->e->kind;
    /* n == 0 (nout == 0): TMK_OK whatever else; NULL has no length */
    if (call(kind, ep, NULL, NULL, NULL, 0, -1, NULL, 0) != TMK_OK) fz_fail("an empty arc-length call failed");
    if (!isnan(tmk_curve_length(NULL))) fz_fail("tmk_curve_length(NULL) is not NaN");
    const al_case *x = ext(c);
    tmk_curve *cv = cc_run_create(c, x->cp, x->cp == &fz_f32 ? cc_create_f32 : cc_create_f64, &x->cr);
    const int tables = cv && (x->cr.spec.flags & TMK_CURVE_ARC_LENGTH);
    const double len = tmk_curve_length(cv);
    if (cv && !tables && !isnan(len)) fz_fail("tmk_curve_length of a curve without the tables is %a, not NaN", len);
    am_curve m = {0};
    if (tables) {
        const cm_call k = cc_model_call(c, x->cp, &x->cr);
        am_build(&k, x->cr.verdict.nseg, ep, &m);
        tc_expect e = tc_arclen_length(m.length, m.mag);
        if (!m.applies) e.applies = 0;
        if (!tc_ok((long double)len, &e))
            fz_fail("tmk_curve_length %a, exact %La: relative error %Lg > 1e-11", len, m.length,
                    fabsl((long double)len - m.length) / m.length);
    }
    run_call(c, x, cv, &m);
    if (tables) am_free(&m);
    tmk_curve_destroy(cv);
}

const fz_driver fz_arclen_driver = {
    "arclen", al_entries, sizeof al_entries / sizeof al_entries[0], al_decode, al_run, al_describe, NULL,
};
