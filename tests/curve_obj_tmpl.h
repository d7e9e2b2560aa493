/* curve_obj_tmpl.h -- create and evaluate a tmk_curve in one element type (E, SFX, PREC), checked against curve_ref.h within contract.h's curve bound; included twice by curve_obj.c. */
#define CO_CAT2(a, b) a##_##b
#define CO_CAT(a, b) CO_CAT2(a, b)
#define FN(name) CO_CAT(name, SFX)

/* The canary of unwritten elements: a NaN payload no arithmetic produces, as bytes (copied with
 * memcpy: a float assignment may quiet a signalling NaN, as the sanitizer build does). */
static void FN(canary)(unsigned char c[sizeof(E)])
{
    if (sizeof(E) == 4) {
        const uint32_t b = 0x7fa5a5a5u;
        memcpy(c, &b, sizeof b);
    } else {
        const uint64_t b = 0x7ff4a5a5a5a5a5a5ull;
        memcpy(c, &b, sizeof b);
    }
}

/* Creates cf's curve from src (double points, packed) in element type E, the points at stride
 * cf->stride in a buffer that ends at a guard page, padding elements NaN; fills the model from
 * the E values. Afterwards the points are overwritten (create must have copied them). */
static tmk_curve *FN(create)(const config *cf, const double *src, cr_curve *model)
{
    const size_t N = cf->N, dim = cf->spec.dim, stride = cf->stride, len = (N - 1) * stride + dim;
    E *pts = (E *)guard_at_end(&g_pts, len * sizeof(E));
    long double *ld = xcalloc(N * stride, sizeof *ld);
    for (size_t i = 0; i < len; i++) pts[i] = (E)NAN;
    for (size_t i = 0; i < N; i++)
        for (size_t d = 0; d < dim; d++) {
            pts[i * stride + d] = (E)src[i * dim + d];
            ld[i * stride + d] = (long double)pts[i * stride + d];
        }
    tmk_curve *c = (tmk_curve *)&g_pts; /* must become NULL or a curve */
    const tmk_status st = FN(tmk_curve_create)(&cf->spec, pts, N, stride, &c);
    if (st != TMK_OK || !c) {
        fail("%s create_" STR(SFX) ": status %d (%s)", cf->name, (int)st, tmk_status_string(st));
        free(ld);
        return NULL;
    }
    if (cr_build(model, &cf->spec, ld, N, stride) != TMK_OK) abort();
    free(ld);
    if (tmk_curve_segments(c) != model->nseg || tmk_curve_dim(c) != dim)
        fail("%s create_" STR(SFX) ": %zu segments, dim %zu; want %zu, %zu", cf->name, tmk_curve_segments(c),
             tmk_curve_dim(c), model->nseg, dim);
    for (size_t i = 0; i < len; i++) pts[i] = (E)1e30; /* the caller may free or reuse the points */
    return c;
}

/* What parameters usrc[ready .. n) must give, every order and coordinate, into xc (the same
 * expectations serve every call on the same parameters: long double is software on AArch64). */
static void FN(expect)(const cr_curve *m, const double *usrc, size_t n, xcache *xc)
{
    for (size_t i = xc->ready; i < n; i++) {
        long double tau;
        const size_t s = tc_spline_segment(m->nseg, (long double)(E)usrc[i], &tau);
        for (int o = 0; o < 3; o++)
            for (size_t d = 0; d < m->dim; d++) {
                tc_expect *x = &xc->x[(i * 3 + (size_t)o) * m->dim + d];
                if (m->kind == TMK_CURVE_BASIS) {
                    const long double k[4] = {m->P[s][0][d], m->P[s][1][d], m->P[s][2][d], m->P[s][3][d]};
                    *x = tc_curve_basis(PREC, o, &m->basis, k, tau);
                } else {
                    *x = tc_curve(PREC, o, m->a[s][d], tau);
                }
            }
    }
    if (n > xc->ready) xc->ready = n;
}

/* Evaluates c at the n parameters usrc (rounded to E) with nderiv and layout; checks the status,
 * every written element against the model, that nothing else in or around the outputs changed,
 * and records the bits for the fusedness group (and the worst |err|/bound in worst_of). */
static void FN(eval)(const tmk_curve *c, const cr_curve *m, const double *usrc, size_t n, int nderiv, int layout,
                     const char *key, xcache *xc)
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
    E *buf = (E *)guard_at_end(&g_out, total * sizeof(E));
    unsigned char *mark = xcalloc(total ? total : 1, 1);
    unsigned char can[sizeof(E)];
    FN(canary)(can);
    for (size_t i = 0; i < total; i++) memcpy(&buf[i], can, sizeof can);
    E *out[3] = {buf + margin + off[0], buf + margin + off[1], buf + margin + off[2]};
    for (size_t o = 0; o < no; o++)
        for (size_t i = 0; i < n; i++)
            for (size_t d = 0; d < dim; d++) mark[margin + off[o] + i * stride + d] = (unsigned char)(1 + o);
    E *u = (E *)guard_at_end(&g_u, (n ? n : 1) * sizeof(E)) + (n ? 0 : 1);
    for (size_t i = 0; i < n; i++) u[i] = (E)usrc[i];

    const tmk_status st = FN(tmk_curve_eval)(c, u, n, nderiv, out, stride);
    if (st != TMK_OK) {
        fail("%s eval_" STR(SFX) " n %zu nderiv %d layout %d: status %d (%s)", key, n, nderiv, layout, (int)st,
             tmk_status_string(st));
        free(mark);
        return;
    }
    for (size_t i = 0; i < total; i++)
        if (!mark[i] && memcmp(&buf[i], can, sizeof can) != 0) {
            fail("%s eval_" STR(SFX) " n %zu nderiv %d layout %d: element %td from out[0] (not an output) was written",
                 key, n, nderiv, layout, (ptrdiff_t)i - (ptrdiff_t)(margin + off[0]));
            break;
        }
    for (size_t i = 0; i < n; i++)
        if (!(u[i] == (E)usrc[i] || (u[i] != u[i] && usrc[i] != usrc[i]))) {
            fail("%s eval_" STR(SFX) ": u[%zu] changed", key, i);
            break;
        }
    const tc_prec prec = PREC;
    const int values = prec == TC_F32 || tc_ld_resolves(TC_F64);
    uint64_t h = 0xcbf29ce484222325ull;
    int reported = 0;
    FN(expect)(m, usrc, n, xc);
    for (size_t i = 0; i < n; i++)
        for (size_t o = 0; o < no; o++)
            for (size_t d = 0; d < dim; d++) {
                const E got = out[o][i * stride + d];
                h = hash_elem(h, &got, sizeof got, got != got);
                const tc_expect *x = &xc->x[(i * 3 + o) * dim + d];
                if (!values && !x->nan) continue;
                if (!tc_ok(got, x)) {
                    long double tau;
                    const size_t s = tc_spline_segment(m->nseg, (long double)u[i], &tau);
                    if (reported++ < 3)
                        fail("%s eval_" STR(SFX) " n %zu nderiv %d layout %d: u[%zu] = %.9g (segment %zu, tau %.9Lg) "
                             "order %zu coord %zu: got %.17g, want %.17Lg +- %.3Lg",
                             key, n, nderiv, layout, i, (double)u[i], s, tau, o, d, (double)got, x->exact, x->bound);
                } else if (!x->nan && x->applies) { /* a division only for a new worst */
                    double *w = &worst_of[m->kind][o][prec];
                    if (fabsl((long double)got - x->exact) > (long double)*w * x->bound) *w = (double)tc_ratio(got, x);
                }
            }
    char k2[240];
    snprintf(k2, sizeof k2, "%s eval_" STR(SFX) " n%zu d%d l%d", key, n, nderiv, layout);
    group_record(k2, h);
    free(mark);
}

#undef FN
#undef CO_CAT
#undef CO_CAT2
