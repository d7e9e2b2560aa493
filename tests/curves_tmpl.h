/* curves_tmpl.h -- curves.c's checks written once over the element type, included for float and for double (TH_F64 0 and 1). */
/* Every value is judged by contract.h (tc_point on the path it comes from); f64 values only where
 * tc_ld_resolves says long double can resolve their bound (not under valgrind). */
#include "elem_tmpl.h"

/* A random R with every mantissa bit random: +-(1+u) 2^e, e in [lo, hi]. */
static R F(rnd)(th_rng *r, int lo, int hi) { return (R)th_mag64(r, lo, hi); }
static R F(unit)(th_rng *r) { return (R)th_unit64(r); }
static R F(subnormal)(th_rng *r) { return (R)(R_TRUE_MIN * (double)(1 + th_below(r, 1u << 20))) * (th_below(r, 2) ? 1 : -1); }

/* ---- direct, batched, table, reference ---------------------------------------------------- */

#define D_NCH 5
typedef struct F(dcase) {
    size_t n;
    R *t, *k[D_NCH][4];
} F(dcase);

/* Samples from several generators: unit t, special t, t outside [0,1], mixed and denormal knots. */
static void F(dcase_fill)(F(dcase) *d, th_rng *r, size_t n)
{
    d->n = n;
    d->t = th_calloc(n, sizeof(R));
    for (int c = 0; c < D_NCH; c++)
        for (int j = 0; j < 4; j++) d->k[c][j] = th_calloc(n, sizeof(R));
    const R special[] = {0, (R)-0.0, 1, (R)0.5, (R)(1.0 / 3.0), R_TRUE_MIN, -R_TRUE_MIN, (R)0x1p-30,
                         (R)(1.0 - 0x1p-24), (R)(1.0 + 0x1p-23), (R)0x1.fffffffffffffp-1, (R)0x1.0000000000001p+0};
    for (size_t i = 0; i < n; i++) {
        const int g = (int)(i * 5 / n);
        R t;
        switch (g) {
        case 0: t = F(unit)(r); break;
        case 1: t = special[i % (sizeof special / sizeof special[0])]; break;
        case 2: t = th_below(r, 2) ? (R)(-3.0 + 7.0 * (double)F(unit)(r)) : F(rnd)(r, 0, 9); break;
        default: t = F(unit)(r); break;
        }
        d->t[i] = t;
        for (int c = 0; c < D_NCH; c++)
            for (int j = 0; j < 4; j++)
                d->k[c][j][i] = g == 3   ? F(rnd)(r, -40, 40)
                                : g == 4 ? (th_below(r, 2) ? F(subnormal)(r) : F(rnd)(r, -2, 2))
                                         : F(rnd)(r, -8, 8);
    }
}

static void F(dcase_free)(F(dcase) *d)
{
    free(d->t);
    for (int c = 0; c < D_NCH; c++)
        for (int j = 0; j < 4; j++) free(d->k[c][j]);
}

static RK F(kn)(const F(dcase) *d, int c, size_t off)
{
    RK k;
    for (int j = 0; j < 4; j++) k.k[j] = d->k[c][j] + off;
    return k;
}

/* What contract.h requires of every sample of one dcase under one basis and table: worked out once
 * (it is long double, software on AArch64) and shared by both direct_suite calls, specialisation off
 * and on. Per t one tc_points_ex over the D_NCH channels, then the reference and the table (at the
 * clamped t), channel 0. */
typedef struct F(dexp) {
    tc_expect *dir[D_NCH], *ref, *tab;
} F(dexp);

static void F(dexp_init)(F(dexp) *x, const tmk_basis *m, const F(dcase) *d, const tmk_lut *lut)
{
    const size_t n = d->n;
    const double E = tmk_lut_weight_error(lut);
    for (int c = 0; c < D_NCH; c++) x->dir[c] = th_calloc(n, sizeof(tc_expect));
    x->ref = th_calloc(n, sizeof(tc_expect));
    x->tab = th_calloc(n, sizeof(tc_expect));
    for (size_t i = 0; i < n; i++) {
        long double k[D_NCH][4];
        tc_expect y[D_NCH];
        for (int c = 0; c < D_NCH; c++)
            for (int j = 0; j < 4; j++) k[c][j] = d->k[c][j][i];
        const long double t = d->t[i];
        tc_points_ex(R_PREC, TC_DIRECT, m, t, D_NCH, (const long double(*)[4])k, NULL, 0, y);
        for (int c = 0; c < D_NCH; c++) x->dir[c][i] = y[c];
        x->ref[i] = tc_point(R_PREC, TC_REFERENCE, m, t, k[0], 0);
        x->tab[i] = tc_point(R_PREC, TC_TABLE, m, tc_table_t(t), k[0], E);
    }
}

static void F(dexp_free)(F(dexp) *x)
{
    for (int c = 0; c < D_NCH; c++) free(x->dir[c]);
    free(x->ref);
    free(x->tab);
}

/* Channel c's sample i of d on path (at the table's clamped t for the table) against the contract. */
static tc_expect F(expect)(const tmk_basis *m, const F(dcase) *d, int c, size_t i, tc_path path, double E)
{
    const long double k[4] = {d->k[c][0][i], d->k[c][1][i], d->k[c][2][i], d->k[c][3][i]};
    const long double t = path == TC_TABLE ? tc_table_t(d->t[i]) : (long double)d->t[i];
    return tc_point(R_PREC, path, m, t, k, E);
}

/* Every strategy on the active ISA, checked against the contract (x, from dexp_init for m, d and
 * lut), recorded for the other ISAs of this fusedness group; returns the direct results (channel 0)
 * in dir0. */
static void F(direct_suite)(const tmk_basis *m, const F(dcase) *d, const F(dexp) *x, tmk_lut *lut, int spec,
                            const char *key, R *dir0, th_stat *st)
{
    const size_t n = d->n;
    R *o = th_calloc(n, sizeof(R)), *dir[D_NCH], *bat[D_NCH];
    for (int c = 0; c < D_NCH; c++) {
        dir[c] = th_calloc(n, sizeof(R));
        bat[c] = th_calloc(n, sizeof(R));
    }
    char what[160];
    TH_OK(API(eval_reference)(m, d->t, F(kn)(d, 0, 0), o, n));
    for (size_t i = 0; i < n; i++)
        TH_VALUE(st, R_PREC, o[i], &x->ref[i], "%s reference [%zu] t=%a", key, i, (double)d->t[i]);
    for (int c = 0; c < D_NCH; c++) {
        TH_OK(API(eval)(m, d->t, F(kn)(d, c, 0), dir[c], n));
        for (size_t i = 0; i < n; i++)
            TH_VALUE(st, R_PREC, dir[c][i], &x->dir[c][i], "%s direct ch%d spec=%d [%zu] t=%a", key, c, spec, i,
                     (double)d->t[i]);
    }
    snprintf(what, sizeof what, "%s direct spec=%d", key, spec);
    th_group_record(what, dir[0], n * sizeof(R));
    /* batched with 1, 3 and 5 channels: bit for bit the direct results (n >= TMK_SPECIALIZE_MIN_N) */
    static const size_t nchs[] = {1, 3, D_NCH};
    RK ch[D_NCH];
    for (int c = 0; c < D_NCH; c++) ch[c] = F(kn)(d, c, 0);
    /* tmk.h: batched calls of two or more channels share the weights, so they take the general
     * kernel (coefficient-form kinds) or the quadratic one (equal to general for finite t): their
     * bits are the general direct ones; a single channel takes the direct call's kind. */
    R *gen[D_NCH];
    for (int c = 0; c < D_NCH; c++) {
        gen[c] = dir[c];
        if (!spec) continue;
        gen[c] = th_calloc(n, sizeof(R));
        const int before = tmk_specialize(0);
        TH_OK(API(eval)(m, d->t, F(kn)(d, c, 0), gen[c], n));
        tmk_specialize(before);
    }
    for (size_t q = 0; q < 3; q++) {
        TH_OK(API(eval_batched)(m, d->t, ch, bat, nchs[q], n));
        for (size_t c = 0; c < nchs[q]; c++)
            TH_SAME(bat[c], nchs[q] > 1 ? gen[c] : dir[c], n, "%s batched %zu channels: channel %zu vs direct%s (spec=%d)",
                    key, nchs[q], c, nchs[q] > 1 ? " (general)" : "", spec);
    }
    for (int c = 0; c < D_NCH; c++)
        if (gen[c] != dir[c]) free(gen[c]);
    /* table: t clamped */
    TH_OK(API(eval_lut)(lut, d->t, F(kn)(d, 0, 0), o, n));
    for (size_t i = 0; i < n; i++) TH_VALUE(st, R_PREC, o[i], &x->tab[i], "%s table [%zu] t=%a", key, i, (double)d->t[i]);
    snprintf(what, sizeof what, "%s table", key);
    th_group_record(what, o, n * sizeof(R));
    memcpy(dir0, dir[0], n * sizeof(R));
    free(o);
    for (int c = 0; c < D_NCH; c++) {
        free(dir[c]);
        free(bat[c]);
    }
}

#define D_CANARY 24
/* Sub-arrays at every length, four offsets, inputs ending at a guard page, outputs between
 * canaries; in place over t and each knot. want[spec] are the full-array results. */
static void F(direct_lengths)(const tmk_basis *m, const F(dcase) *d, R *const want[2], int spec, const char *key)
{
    th_guard gin[5];
    for (int a = 0; a < 5; a++) th_guard_init(&gin[a], 512 * sizeof(R) + 8192);
    const size_t nbuf = 2 * D_CANARY + 300;
    R *buf = th_calloc(nbuf, sizeof(R)), *ip = th_calloc(300, sizeof(R));
    for (size_t n = 0; n <= TMK_SPECIALIZE_MIN_N + 40; n = n == 40 ? TMK_SPECIALIZE_MIN_N - 2 : n + 1) {
        const R *w = want[spec && n >= TMK_SPECIALIZE_MIN_N];
        for (size_t off = 0; off < 4; off++) {
            const size_t s = (n * 7 + off) % (d->n - 200);
            R *in[5];
            for (int a = 0; a < 5; a++) {
                in[a] = (R *)(void *)(th_guard_on() ? gin[a].end : gin[a].begin + 1024) - n - (off & 1);
                memcpy(in[a], (a == 0 ? d->t : d->k[0][a - 1]) + s, n * sizeof(R));
            }
            th_canary_fill(buf, nbuf * sizeof(R));
            RK k = {{in[1], in[2], in[3], in[4]}};
            R *out = buf + D_CANARY + off;
            TH_OK(API(eval)(m, in[0], k, out, n));
            TH_SAME(out, w + s, n, "%s direct n=%zu off=%zu spec=%d: a result depends on its position", key, n, off, spec);
            TH_CANARY(buf, nbuf * sizeof(R), (D_CANARY + off) * sizeof(R), (D_CANARY + off + n) * sizeof(R), sizeof(R),
                      "%s direct n=%zu off=%zu", key, n, off);
        }
        if (n % 5 == 0 || n >= TMK_SPECIALIZE_MIN_N) /* in place */
            for (int which = -1; which < 4; which++) {
                const size_t s = n % 11;
                RK k = F(kn)(d, 0, s);
                memcpy(ip, which < 0 ? d->t + s : k.k[which], n * sizeof(R));
                if (which >= 0) k.k[which] = ip;
                TH_OK(API(eval)(m, which < 0 ? ip : d->t + s, k, ip, n));
                TH_SAME(ip, w + s, n, "%s direct in place n=%zu over %d spec=%d", key, n, which, spec);
            }
    }
    free(buf);
    free(ip);
    for (int a = 0; a < 5; a++) th_guard_free(&gin[a]);
}

/* NaN t gives NaN; NaN in a knot whose column is not all zero gives NaN (contract.h says which);
 * Inf never crashes or touches other samples. */
static void F(direct_nan)(const tmk_basis *m, const F(dcase) *d, tmk_lut *lut, const R *clean, const char *key)
{
    const size_t n = d->n;
    F(dcase) v = *d; /* the same case with NaN and Inf planted in channel 0 */
    R *o = th_calloc(n, sizeof(R)), *b2[2] = {th_calloc(n, sizeof(R)), th_calloc(n, sizeof(R))};
    unsigned char *mark = th_calloc(n, 1);
    v.t = th_calloc(n, sizeof(R));
    memcpy(v.t, d->t, n * sizeof(R));
    for (int j = 0; j < 4; j++) {
        v.k[0][j] = th_calloc(n, sizeof(R));
        memcpy(v.k[0][j], d->k[0][j], n * sizeof(R));
    }
    for (size_t i = 0; i < n; i += 37) {
        v.t[i] = (R)NAN;
        mark[i] = 1;
    }
    for (int j = 0; j < 4; j++) {
        int nz = 0;
        for (int r = 0; r < 4; r++) nz |= m->m[r][j] != 0.0;
        for (size_t i = 5 + (size_t)j; nz && i < n; i += 41) {
            v.k[0][j][i] = (R)-NAN;
            mark[i] = 1;
        }
    }
    for (size_t i = 3; i < n; i += 53)
        if (!mark[i]) {
            v.t[i] = (i / 53) % 2 ? (R)INFINITY : (R)-INFINITY;
            mark[i] = 2;
        }
    const RK kk = F(kn)(&v, 0, 0), ch[2] = {kk, kk};
    const double E = tmk_lut_weight_error(lut);
    static const tc_path paths[4] = {TC_REFERENCE, TC_DIRECT, TC_BATCHED, TC_TABLE};
    for (int p = 0; p < 4; p++) {
        switch (p) {
        case 0: TH_OK(API(eval_reference)(m, v.t, kk, o, n)); break;
        case 1: TH_OK(API(eval)(m, v.t, kk, o, n)); break;
        case 2: TH_OK(API(eval_batched)(m, v.t, ch, b2, 2, n)); memcpy(o, b2[1], n * sizeof(R)); break;
        default: TH_OK(API(eval_lut)(lut, v.t, kk, o, n)); break;
        }
        int nans = 0;
        for (size_t i = 0; i < n; i++) {
            if (mark[i] == 1) {
                const tc_expect x = F(expect)(m, &v, 0, i, paths[p], E);
                nans += x.nan;
                TH_VALUE(NULL, R_PREC, o[i], &x, "%s NaN input, path %d: out[%zu]", key, p, i);
            }
            if (p == 1 && !mark[i]) TH_SAME(o + i, clean + i, 1, "%s NaN/Inf elsewhere changed out[%zu]", key, i);
        }
        TH_CHECK(nans > 0, "%s path %d: no NaN input the contract holds to NaN", key, p);
    }
    free(v.t);
    for (int j = 0; j < 4; j++) free(v.k[0][j]);
    free(o);
    free(mark);
    free(b2[0]);
    free(b2[1]);
}

/* A basis one ulp off a built-in in one entry (each entry in turn; for float only nonzero entries,
 * since the f32 contract needs nonzero entries of at least 2^-100) must take the general kernel:
 * equal bits with specialisation on and off, and within the bound. */
static void F(near_miss)(const tmk_basis *base, const char *name, th_rng *r, th_stat *st)
{
    F(dcase) d;
    F(dcase_fill)(&d, r, TMK_SPECIALIZE_MIN_N + 72);
    R *w[2] = {th_calloc(d.n, sizeof(R)), th_calloc(d.n, sizeof(R))};
    for (int e = 0; e < 16; e++) {
        tmk_basis m = *base;
        double *x = &m.m[e / 4][e % 4];
        if (sizeof(R) == sizeof(float) && *x == 0.0) continue;
        *x = nextafter(*x, e % 2 ? INFINITY : -INFINITY);
        TH_CHECK(tmk_basis_kind(&m) != tmk_basis_kind(base), "%s entry %d one ulp off: still kind %s", name, e,
                 tmk_kind_name(tmk_basis_kind(&m)));
        tmk_lut *lut = NULL;
        TH_OK(tmk_lut_create(&m, 1000, &lut));
        char key[120];
        snprintf(key, sizeof key, "%s entry %d one ulp off", name, e);
        F(dexp) xs;
        F(dexp_init)(&xs, &m, &d, lut);
        const int before = tmk_specialize(0);
        F(direct_suite)(&m, &d, &xs, lut, 0, key, w[0], st);
        tmk_specialize(1);
        F(direct_suite)(&m, &d, &xs, lut, 1, key, w[1], st);
        tmk_specialize(before);
        TH_SAME(w[1], w[0], d.n, "%s: the specialised call vs the general kernel", key);
        F(dexp_free)(&xs);
        tmk_lut_destroy(lut);
    }
    free(w[0]);
    free(w[1]);
    F(dcase_free)(&d);
}

/* One basis's direct, batched, table and reference checks, with specialisation off and on, at
 * every length and position, with NaN and Inf inputs. */
static void F(direct_block)(const tmk_basis *m, const char *name, tmk_lut *lut, int spec, size_t nd, th_rng *r,
                            th_stat *st)
{
    F(dcase) d;
    F(dcase_fill)(&d, r, nd);
    R *w[2] = {th_calloc(nd, sizeof(R)), th_calloc(nd, sizeof(R))};
    char key[80];
    snprintf(key, sizeof key, R_STR " %.40s p%d", name, spec);
    F(dexp) x;
    F(dexp_init)(&x, m, &d, lut);
    tmk_specialize(0);
    F(direct_suite)(m, &d, &x, lut, 0, key, w[0], st);
    tmk_specialize(1);
    F(direct_suite)(m, &d, &x, lut, 1, key, w[1], st);
    F(dexp_free)(&x);
    tmk_specialize(spec);
    /* tmk.h: the quadratic and linear kinds equal the general kernel; the others restructure the
     * formula, so some of these samples must round differently (else the kind's kernel never ran). */
    const tmk_kind k = tmk_basis_kind(m);
    const int structural = k == TMK_KIND_GENERAL || k == TMK_KIND_QUADRATIC || k == TMK_KIND_LINEAR;
    TH_CHECK(structural == (memcmp(w[0], w[1], nd * sizeof(R)) == 0),
             R_STR " %s (kind %s): specialised direct results %s the general kernel's", name, tmk_kind_name(k),
             structural ? "differ from" : "equal bit for bit");
    F(direct_lengths)(m, &d, w, spec, key);
    F(direct_nan)(m, &d, lut, w[spec], key);
    free(w[0]);
    free(w[1]);
    F(dcase_free)(&d);
}

/* ---- whole splines ------------------------------------------------------------------------ */

/* The contract at u on the spline with nseg segments: contract.h's segment rule (u clamped to
 * [0, nseg], s = min(floor(u), nseg - 1), t = u - s), the segment's knots points[s*step + j]. */
static tc_expect F(spline_expect)(const tmk_basis *m, size_t step, const R *pts, size_t nseg, R u)
{
    long double t;
    const size_t s = tc_spline_segment(nseg, u, &t);
    long double k[4];
    for (int j = 0; j < 4; j++) k[j] = pts[s * step + (size_t)j];
    return tc_point(R_PREC, TC_SPLINE_EVAL, m, t, k, 0);
}

/* u values on every edge of a spline with nseg segments, then random ones (unsorted), then a
 * sorted run. */
static void F(fill_u)(th_rng *r, R *u, size_t n, size_t nseg)
{
    size_t i = 0;
    const R fixed[] = {0, (R)-0.0, -1, (R)-0.5, (R)INFINITY, (R)-INFINITY, (R)nseg, (R)nseg + 1, (R)nseg * 4,
                       (R)1e30, (R)-1e30, (R)NAN, R_TRUE_MIN, -R_TRUE_MIN};
    for (size_t q = 0; q < sizeof fixed / sizeof fixed[0] && i < n; q++) u[i++] = fixed[q];
    for (size_t s = 0; s <= nseg && i + 3 <= n; s += 1 + nseg / 16) {
        u[i++] = (R)s;
        u[i++] = s ? R_NEXT((R)s, (R)0) : (R)0;
        u[i++] = R_NEXT((R)s, (R)INFINITY);
    }
    const size_t unsorted = i + (n - i) / 2;
    for (; i < unsorted; i++) u[i] = (R)((double)F(unit)(r) * (double)(nseg + 2) - 1.0);
    const size_t start = i;
    for (; i < n; i++) u[i] = (R)((double)(i - start) * (double)nseg / (double)(n - start));
}

/* One spline (random points, its own exactly sized heap array) at n parameters on the active ISA:
 * single-channel checked against the contract, batched with 1..3 channels bit for bit the
 * single-channel call, in place over u. */
static void F(spline_suite)(const tmk_basis *m, size_t step, size_t npoints, th_rng *r, size_t n, int spec,
                            const char *key, th_stat *st)
{
    const size_t nseg = (npoints - 4) / step + 1;
    R *pts[3], *u = th_calloc(n, sizeof(R)), *o = th_calloc(n, sizeof(R)), *bo[3];
    for (int c = 0; c < 3; c++) {
        pts[c] = malloc(npoints * sizeof(R)); /* exactly sized: ASan sees any read past it */
        if (!pts[c]) TH_FATAL("out of memory");
        for (size_t i = 0; i < npoints; i++) pts[c][i] = F(rnd)(r, -6, 6);
        bo[c] = th_calloc(n, sizeof(R));
    }
    F(fill_u)(r, u, n, nseg);
    char what[160];
    snprintf(what, sizeof what, "%s spline npoints=%zu step=%zu spec=%d", key, npoints, step, spec);
    TH_OK(API(spline_eval)(m, step, pts[0], npoints, u, o, n));
    for (size_t i = 0; i < n; i++) {
        const tc_expect x = F(spline_expect)(m, step, pts[0], nseg, u[i]);
        TH_VALUE(st, R_PREC, o[i], &x, "%s: u=%a", what, (double)u[i]);
    }
    th_group_record(what, o, n * sizeof(R));
    const R *cp[3] = {pts[0], pts[1], pts[2]};
    /* One channel: the single-channel call's kind; more: the general kernel's bits (tmk.h). */
    for (size_t nch = 1; nch <= 3; nch++) {
        TH_OK(API(spline_eval_batched)(m, step, cp, npoints, u, bo, nch, n));
        if (nch == 1) TH_SAME(bo[0], o, n, "%s: batched 1 channel vs single-channel", what);
        for (size_t c = 0; nch > 1 && c < nch; c++) {
            R *oc = th_calloc(n, sizeof(R));
            const int before = tmk_specialize(0);
            TH_OK(API(spline_eval)(m, step, pts[c], npoints, u, oc, n));
            tmk_specialize(before);
            TH_SAME(bo[c], oc, n, "%s: batched %zu channels, channel %zu vs single-channel (general)", what, nch, c);
            free(oc);
        }
    }
    R *ip = th_calloc(n, sizeof(R));
    memcpy(ip, u, n * sizeof(R));
    TH_OK(API(spline_eval)(m, step, pts[0], npoints, ip, ip, n));
    TH_SAME(ip, o, n, "%s: in place (out == u)", what);
    free(ip);
    free(u);
    free(o);
    for (int c = 0; c < 3; c++) {
        free(pts[c]);
        free(bo[c]);
    }
}

/* Lengths 0..40 and past the threshold, offsets, canaries; the points against a guard page at
 * either end (NaN and +-Inf u among the parameters); batched with 2 channels. */
static void F(spline_lengths)(const tmk_basis *m, size_t step, th_rng *r, int spec, const char *key)
{
    const size_t npoints = 4 + 6 * step, nseg = 7, P = 400, nbuf = P + 2 * D_CANARY;
    th_guard gp;
    th_guard_init(&gp, npoints * sizeof(R) + 8192);
    R src[4 + 6 * 3];
    for (size_t i = 0; i < npoints; i++) src[i] = F(rnd)(r, -4, 4);
    R *u = th_calloc(P, sizeof(R)), *want[2], *buf = th_calloc(nbuf, sizeof(R)), *b2 = th_calloc(nbuf, sizeof(R));
    F(fill_u)(r, u, P, nseg);
    for (size_t i = 0; i < P; i += 13) u[(i * 7) % P] = u[i]; /* repeats, out of order */
    const int before = tmk_specialize(0);
    for (int sp = 0; sp < 2; sp++) {
        tmk_specialize(sp);
        want[sp] = th_calloc(P, sizeof(R));
        TH_OK(API(spline_eval)(m, step, src, npoints, u, want[sp], P));
    }
    tmk_specialize(spec);
    for (int place = 0; place < 2; place++) {
        R *pts = place ? (R *)(void *)gp.begin : (R *)(void *)gp.end - npoints;
        if (!th_guard_on()) pts = (R *)(void *)(gp.begin + 64);
        memcpy(pts, src, npoints * sizeof(R));
        for (size_t n = 0; n <= TMK_SPECIALIZE_MIN_N + 20; n = n == 40 ? TMK_SPECIALIZE_MIN_N - 2 : n + 1)
            for (size_t off = 0; off < 3; off++) {
                const size_t s = (n * 5 + off) % (P - 170);
                th_canary_fill(buf, nbuf * sizeof(R));
                th_canary_fill(b2, nbuf * sizeof(R));
                R *out = buf + D_CANARY + off, *outs[2] = {out, b2 + D_CANARY + off};
                TH_OK(API(spline_eval)(m, step, pts, npoints, u + s, out, n));
                TH_SAME(out, want[spec && n >= TMK_SPECIALIZE_MIN_N] + s, n,
                        "%s spline n=%zu off=%zu place=%d spec=%d: a result depends on its position", key, n, off, place,
                        spec);
                const R *pp[2] = {pts, pts};
                TH_OK(API(spline_eval_batched)(m, step, pp, npoints, u + s, outs, 2, n));
                TH_SAME(outs[1], want[0] + s, n, "%s spline batched n=%zu off=%zu place=%d spec=%d (general bits)", key,
                        n, off, place, spec);
                for (int q = 0; q < 2; q++)
                    TH_CANARY(q ? b2 : buf, nbuf * sizeof(R), (D_CANARY + off) * sizeof(R),
                              (D_CANARY + off + n) * sizeof(R), sizeof(R), "%s spline%s n=%zu off=%zu", key,
                              q ? " batched" : "", n, off);
            }
    }
    tmk_specialize(before);
    free(u);
    free(buf);
    free(b2);
    free(want[0]);
    free(want[1]);
    th_guard_free(&gp);
}

/* One basis's spline checks at one step: a long and a one-segment spline, lengths and guards. */
static void F(spline_block)(const tmk_basis *m, const char *name, size_t step, th_rng *r, size_t nu, int spec,
                            th_stat *st)
{
    char key[80];
    snprintf(key, sizeof key, R_STR " %.40s p%d", name, spec);
    F(spline_suite)(m, step, 4 + 9 * step, r, nu, spec, key, st);
    F(spline_suite)(m, step, 4 + 1 * step, r, nu, spec, key, st);
    F(spline_lengths)(m, step, r, spec, key);
}

/* Sampling at per_segment samples a segment: each output against contract.h's sampling bound at
 * the real t = j/per_segment; the last output is the curve's end (u = nseg); nothing written past
 * nout. */
static void F(sample_suite)(const tmk_basis *m, const char *name, int spec, size_t step, size_t nseg, size_t per,
                            th_rng *r, th_stat *st)
{
    const size_t npoints = 4 + (nseg - 1) * step, nout = nseg * per + 1;
    R *pts = malloc(npoints * sizeof(R)), *o = malloc((nout + 8) * sizeof(R));
    if (!pts || !o) TH_FATAL("out of memory");
    for (size_t i = 0; i < npoints; i++) pts[i] = F(rnd)(r, -6, 6);
    th_canary_fill(o, (nout + 8) * sizeof(R));
    char what[160];
    snprintf(what, sizeof what, R_STR " %.40s p%d sample step=%zu nseg=%zu per_segment=%zu", name, spec, step, nseg, per);
    TH_OK(API(spline_sample)(m, step, pts, npoints, per, o, nout));
    /* The contract at every output first: t = j/per_segment is every segment's, so one tc_points_ex
     * per j over the nseg segments' knots (the per-t part is most of its long double work). */
    tc_expect *x = th_calloc(nout, sizeof(tc_expect)), *y = th_calloc(nseg, sizeof(tc_expect));
    long double(*k)[4] = th_calloc(nseg, sizeof *k);
    for (size_t s = 0; s < nseg; s++)
        for (int q = 0; q < 4; q++) k[s][q] = pts[s * step + (size_t)q];
    for (size_t j = 0; j < per; j++) {
        tc_points_ex(R_PREC, TC_SPLINE_SAMPLE, m, tc_sample_t(j, per), nseg, (const long double(*)[4])k, NULL, 0, y);
        for (size_t s = 0; s < nseg; s++) x[s * per + j] = y[s];
    }
    x[nout - 1] = tc_point(R_PREC, TC_SPLINE_SAMPLE, m, tc_sample_t(per, per), k[nseg - 1], 0);
    for (size_t i = 0; i < nout; i++) {
        const size_t s = i == nout - 1 ? nseg - 1 : i / per, j = i == nout - 1 ? per : i % per;
        if (!TH_VALUE(st, R_PREC, o[i], &x[i], "%s: out[%zu] (segment %zu, j=%zu)", what, i, s, j)) break;
    }
    free(x);
    free(y);
    free(k);
    TH_CANARY(o, (nout + 8) * sizeof(R), 0, nout * sizeof(R), sizeof(R), "%s", what);
    th_group_record(what, o, nout * sizeof(R));
    free(pts);
    free(o);
}

#include "elem_end.h"
