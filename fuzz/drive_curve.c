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

typedef tmk_status (*cv_eval_fn)(const tmk_curve *curve, const void *u, size_t n, int nderiv,
                                 void *const *out, size_t out_stride);

/* An entry: the create of the curve's precision cp, then the evaluation of the entry's. */
typedef struct cv_fns {
    const fz_prec *cp;
    cc_create_fn create;
    cv_eval_fn eval;
} cv_fns;

/* ---- Entries -------------------------------------------------------------------------------- */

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

static const cv_fns f32_f32 = {&fz_f32, cc_create_f32, ad_eval_f32},
                    f64_f64 = {&fz_f64, cc_create_f64, ad_eval_f64},
                    f32_f64 = {&fz_f64, cc_create_f64, ad_eval_f32},
                    f64_f32 = {&fz_f32, cc_create_f32, ad_eval_f64};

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

typedef struct cv_case {
    cc_create cr;
    /* evaluation */
    int nderiv, nul, nul_o, nptrs, nout; /* nout: output regions laid out (nderiv + 1 in 1..3) */
    size_t out_stride, n_claim;          /* n_claim: the n passed; c->n elements of u exist */
    int lay, perm, gaps[3], mv_from, mv_to;
    long mv_shift;
    int umode;
} cv_case;

static cv_case *ext(const fz_case *c) { return c->ext; }


/* The evaluation's fields; n (c->n, decoded by fz_decode_layout) is capped to keep cases cheap. */
static void decode_eval(fz_src *r, fz_case *c, cv_case *x)
{
    const fz_prec *ep = c->e->prec;
    const size_t dim = cc_dim(&x->cr), lim = PTRDIFF_MAX / ep->esz;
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
    x->mv_shift = cl_shift(shb, c->ov_shift, x->out_stride, dim);
    x->umode = src_u8(r) % 6;
}


static void cv_decode(fz_src *r, fz_case *c)
{
    fz_decode_layout(r, c);
    cv_case *x = calloc(1, sizeof *x);
    if (!x) fz_fail("out of memory");
    c->ext = x;
    cc_decode_spec(r, c, fns(c)->cp, &x->cr);
    decode_eval(r, c, x);
    cc_decode_rest(r, c, fns(c)->cp, &x->cr, x->umode);
}

static void cv_describe(const fz_case *c)
{
    const cv_case *x = ext(c);
    cc_describe(c, fns(c)->cp, &x->cr);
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
    const size_t dim = x->cr.spec.dim, no = (size_t)x->nderiv + 1;
    const size_t i = idx / (no * dim), o = idx / dim % no, d = idx % dim;
    long double tau;
    const long double u = c->e->prec->get(c->t, i);
    const size_t s = tc_spline_segment(x->cr.verdict.nseg, u, &tau);
    const cm_call k = cc_model_call(c, fns(c)->cp, &x->cr);
    cm_segment g;
    cm_segment_of(&k, x->cr.verdict.nseg, s, c->e->prec, &g);
    fprintf(stderr, "  point %zu order %zu coordinate %zu: u %La segment %zu tau %La (bound %s)\n"
            "  coefficients a0..a3 %La %La %La %La\n  points %La %La %La %La\n", i, o, d, u, s,
            tau, g.applies[o] ? "applies" : "does not apply", g.a[d][0], g.a[d][1], g.a[d][2],
            g.a[d][3], g.k[d][0], g.k[d][1], g.k[d][2], g.k[d][3]);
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
    const size_t dim = x->cr.spec.dim;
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
    const size_t dim = x->cr.spec.dim, no = (size_t)x->nderiv + 1, nseg = x->cr.verdict.nseg;
    const cm_call k = cc_model_call(c, fns(c)->cp, &x->cr);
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
                ex[(i * no + o) * dim + d] = cm_expect(seg[s], &x->cr.spec, ep, (int)o, d, tau);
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
    const size_t dim = reaches ? x->cr.spec.dim : cc_dim(&x->cr);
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
        cl_gather(ep, &sh, &M, g);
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
    tmk_curve *curve = cc_run_create(c, fns(c)->cp, fns(c)->create, &x->cr);
    run_eval(c, x, curve);
    tmk_curve_destroy(curve);
}

const fz_driver fz_curve_driver = {
    "curve", cv_entries, sizeof cv_entries / sizeof cv_entries[0], cv_decode, cv_run,
    cv_describe, cv_explain,
};
