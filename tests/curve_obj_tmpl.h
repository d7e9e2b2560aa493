/* curve_obj_tmpl.h -- create and evaluate a tmk_curve in one element type (elem_tmpl.h's TH_F64), checked against curve_ref.h within contract.h's curve bound; included twice by curve_obj.c. */
#include "elem_tmpl.h"

/* Creates cf's curve from src (double points, packed) in element type R, the points at stride
 * cf->stride in a buffer that ends at a guard page, padding elements NaN; fills the model from
 * the R values. Afterwards the points are overwritten (create must have copied them). */
static tmk_curve *F(create)(const config *cf, const double *src, cr_curve *model)
{
    const size_t N = cf->N, dim = cf->spec.dim, stride = cf->stride, len = (N - 1) * stride + dim;
    R *pts = (R *)th_guard_tail(&g_pts, len * sizeof(R));
    long double *ld = th_calloc(N * stride, sizeof *ld);
    for (size_t i = 0; i < len; i++) pts[i] = (R)NAN;
    for (size_t i = 0; i < N; i++)
        for (size_t d = 0; d < dim; d++) {
            pts[i * stride + d] = (R)src[i * dim + d];
            ld[i * stride + d] = (long double)pts[i * stride + d];
        }
    th_set_case("%s create_" R_STR, cf->name);
    tmk_curve *c = (tmk_curve *)&g_pts; /* must become NULL or a curve */
    const tmk_status st = API(curve_create)(&cf->spec, pts, N, stride, &c);
    if (!TH_CHECK(st == TMK_OK && c, "status %d (%s), curve %p", (int)st, tmk_status_string(st), (void *)c)) {
        free(ld);
        return NULL;
    }
    if (cr_build(model, &cf->spec, ld, N, stride) != TMK_OK) TH_FATAL("the model refuses a curve tmk_curve_create made");
    free(ld);
    TH_CHECK(tmk_curve_segments(c) == model->nseg && tmk_curve_dim(c) == dim, "%zu segments, dim %zu; want %zu, %zu",
             tmk_curve_segments(c), tmk_curve_dim(c), model->nseg, dim);
    for (size_t i = 0; i < len; i++) pts[i] = (R)1e30; /* the caller may free or reuse the points */
    return c;
}

/* What parameters usrc[ready .. n) must give, every order and coordinate, into xc: tc_curve
 * (tc_curve_basis) from its parts, the segment's kept in xc->parts, tau's powers (the basis
 * weights) shared by the coordinates. The same expectations serve every call on the same
 * parameters: long double is software on AArch64. */
static void F(expect)(const cr_curve *m, const double *usrc, size_t n, xcache *xc)
{
    for (size_t i = xc->ready; i < n; i++) {
        long double tau;
        const size_t s = tc_spline_segment(m->nseg, (long double)(R)usrc[i], &tau);
        xc->seg[i] = s;
        xc->tau[i] = tau;
        const tc_curve_tau t = tc_curve_tau_of(tau);
        const tc_curve_seg *g = parts_of(xc->parts, R_PREC, s);
        for (int o = 0; o < 3; o++) {
            long double w[4];
            if (m->kind == TMK_CURVE_BASIS) tc_curve_basis_weights(&xc->parts->db[R_PREC][o], &t, w);
            const long double *wt = m->kind == TMK_CURVE_BASIS ? w : t.pw;
            for (size_t d = 0; d < m->dim; d++)
                xc->x[(i * 3 + (size_t)o) * m->dim + d] = tc_curve_at(&g[(size_t)o * m->dim + d], wt, &t);
        }
    }
    if (n > xc->ready) xc->ready = n;
}

/* Evaluates c at the n parameters usrc (rounded to R; named which) with nderiv and layout;
 * checks the status, every written element against the model, that nothing else in or around
 * the outputs changed, and records a fingerprint of the bits for the fusedness group. */
static void F(eval)(const tmk_curve *c, const cr_curve *m, const double *usrc, size_t n, int nderiv, int layout,
                    const char *key, const char *which, xcache *xc)
{
    const size_t dim = m->dim, no = (size_t)nderiv + 1, gap = 3;
    size_t stride = dim, off[3] = {0, 0, 0};
    switch (layout) {
    case L_SEPARATE:
    case L_SEPARATE_PADDED:
        stride = layout == L_SEPARATE ? dim : dim + 1 + dim % 3;
        for (size_t o = 0; o < no; o++) off[o] = o * (n * stride + gap);
        break;
    case L_INTERLEAVED:
        stride = no * dim;
        for (size_t o = 0; o < no; o++) off[o] = o * dim;
        break;
    default:
        stride = no * dim + 2;
        for (size_t o = 0; o < no; o++) off[o] = (no - 1 - o) * dim;
        break;
    }
    size_t span = 0;
    for (size_t o = 0; o < no; o++)
        if (n && off[o] + (n - 1) * stride + dim > span) span = off[o] + (n - 1) * stride + dim;
    const size_t margin = 16, total = margin + span;
    R *buf = (R *)th_guard_tail(&g_out, total * sizeof(R));
    unsigned char *mark = th_calloc(total, 1);
    th_canary_fill(buf, total * sizeof(R));
    R *out[3] = {buf + margin + off[0], buf + margin + off[1], buf + margin + off[2]};
    for (size_t o = 0; o < no; o++)
        for (size_t i = 0; i < n; i++)
            for (size_t d = 0; d < dim; d++) mark[margin + off[o] + i * stride + d] = 1;
    R *u = (R *)th_guard_tail(&g_u, (n ? n : 1) * sizeof(R)) + (n ? 0 : 1);
    for (size_t i = 0; i < n; i++) u[i] = (R)usrc[i];

    th_set_case("%s eval_" R_STR " %s n %zu nderiv %d layout %d", key, which, n, nderiv, layout);
    if (!TH_OK(API(curve_eval)(c, u, n, nderiv, out, stride))) {
        free(mark);
        return;
    }
    TH_CANARY_MASK(buf, total * sizeof(R), mark, sizeof(R), margin + off[0], "around the outputs");
    size_t changed = n;
    for (size_t i = 0; i < n && changed == n; i++)
        if (!(u[i] == (R)usrc[i] || (u[i] != u[i] && usrc[i] != usrc[i]))) changed = i;
    TH_CHECK(changed == n, "u[%zu] changed", changed);
    uint64_t h = TH_HASH_INIT;
    F(expect)(m, usrc, n, xc);
    for (size_t i = 0; i < n; i++)
        for (size_t o = 0; o < no; o++)
            for (size_t d = 0; d < dim; d++) {
                static const R nan_bits = (R)NAN; /* tmk.h: NaN sign and payload aside */
                const R got = out[o][i * stride + d];
                h = got == got ? th_hash(h, &got, sizeof got) : th_hash(h, &nan_bits, sizeof nan_bits);
                TH_VALUE(&stats[m->kind][o][R_PREC], R_PREC, got, &xc->x[(i * 3 + o) * dim + d],
                         "u[%zu] = %a (segment %zu, tau %La) order %zu coord %zu", i, (double)u[i], xc->seg[i],
                         xc->tau[i], o, d);
            }
    char k2[256];
    snprintf(k2, sizeof k2, "%s eval_" R_STR " %s n%zu d%d l%d", key, which, n, nderiv, layout);
    th_group_record(k2, &h, sizeof h);
    free(mark);
}

#include "elem_end.h"
