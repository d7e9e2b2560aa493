/* arclen_tmpl.h -- arclen.c's checks of one curve in one precision, written once and included for float and for double. */
/* Parameters (defined by arclen.c before each inclusion): R (float or double), SFX (f32 or f64),
 * PREC (TC_F32 or TC_F64). In arclen.c's scope: plan (the ISAs of the fusedness group, the first
 * active), the guarded regions g_u and g_s, stats[][] (the oracle's counts per precision and path),
 * check_step and check_start() (which results are compared with the reference). */
#define C_CAT_(a, b) a##_##b
#define C_CAT(a, b) C_CAT_(a, b)
#define F(name) C_CAT(name, SFX)
#define API(name) C_CAT(tmk_curve_##name, SFX)
#define PNAME (PREC == TC_F32 ? "f32" : "f64")

/* u clamped as tmk_curve_eval clamps it (NaN stays NaN). */
static long double F(clamp)(long double x, long double hi) { return x != x ? x : x < 0 ? 0 : x > hi ? hi : x; }

/* Parameters that probe the ends, the joints, outside, infinities, NaN and the inside at random. */
static size_t F(params)(R *u, size_t cap, R hi, size_t nseg, th_rng *r, int sorted)
{
    size_t n = 0;
    const R sp[] = {0, (R)-0.0, hi, (R)(hi * (R)0.5), (R)-1, (R)(hi + 1), (R)INFINITY, (R)-INFINITY, (R)NAN,
                    (R)1e30, nextafter((R)hi, 0), (R)(hi * (1 + 1e-6))};
    for (size_t i = 0; i < sizeof sp / sizeof sp[0] && n < cap; i++) u[n++] = sp[i];
    for (size_t k = 1; k < nseg && k <= 6 && n < cap; k++) u[n++] = (R)k;
    while (n < cap) u[n++] = (R)((long double)hi * th_unit64(r));
    if (sorted)
        for (size_t i = 1; i < n; i++) /* insertion sort of the finite tail (the specials stay first) */
            for (size_t j = i; j > 12 && u[j - 1] > u[j]; j--) {
                const R t = u[j];
                u[j] = u[j - 1], u[j - 1] = t;
            }
    return n;
}

/* One array call (length_at or u_at_length: the same signature) into out, then in place, then on
 * the other ISAs of the group: every one the same bits. */
static void F(array_call)(const char *what, const char *name,
                          tmk_status (*fn)(const tmk_curve *, const R *, R *, size_t), const tmk_curve *c,
                          const R *in, R *out, size_t n)
{
    enum { N = 96 };
    R w[N];
    TH_CHECK(fn(c, in, out, n) == TMK_OK, "%s: %s", what, name);
    memcpy(w, in, n * sizeof(R));
    TH_CHECK(fn(c, w, w, n) == TMK_OK, "%s: %s in place", what, name);
    TH_SAME(w, out, n, "%s: %s in place", what, name);
    for (int q = 1; q < plan.n; q++) {
        th_select(plan.isa[q]);
        TH_CHECK(fn(c, in, w, n) == TMK_OK, "%s: %s", what, name);
        th_select(plan.isa[0]);
        TH_SAME(w, out, n, "%s: %s on %s against %s", what, name, tmk_isa_name(plan.isa[q]), tmk_isa_name(plan.isa[0]));
    }
}

/* length_at and u_at_length on n parameters, on every ISA of the group, in place too. */
static void F(arrays)(const char *what, const tmk_curve *c, const ar_curve *ref, th_rng *r)
{
    enum { N = 96 };
    const size_t nseg = tmk_curve_segments(c);
    const long double length = ref->prefix[nseg];
    R *u = th_guard_tail(&g_u, N * sizeof(R)), *s = th_guard_tail(&g_s, N * sizeof(R));
    for (int sorted = 0; sorted < 2; sorted++) {
        const size_t n = F(params)(u, N, (R)nseg, nseg, r, sorted);
        F(array_call)(what, "length_at", API(length_at), c, u, s, n);
        for (size_t i = check_start(); i < n; i += check_step) {
            const long double uc = F(clamp)(u[i], (long double)nseg);
            const tc_expect e = tc_arclen_at(PREC, uc != uc ? 0 : ar_length_at(ref, uc), length, ref->mag, s[i], uc != uc);
            TH_VALUE(stat_for(PREC, TC_ARCLEN_AT, &e), PREC, s[i], &e, "%s %s length_at [%zu] at %a", what, PNAME, i, (double)u[i]);
        }
        /* u_at_length on arc lengths of the same spread */
        const size_t m = F(params)(s, N, (R)length, nseg, r, sorted);
        for (size_t k = 1; k < nseg && k <= 4; k++) s[12 + k] = (R)ref->prefix[k]; /* joints */
        F(array_call)(what, "u_at_length", API(u_at_length), c, s, u, m);
        for (size_t i = check_start(); i < m; i += check_step) {
            const long double t = F(clamp)(s[i], length);
            if (!TH_CHECK(t != t || (u[i] >= 0 && u[i] <= (R)nseg), "%s: u_at_length(%a) = %a is inside [0, nseg]",
                          what, (double)s[i], (double)u[i]))
                continue;
            const long double ul = tc_ulp(PREC, u[i]);
            const tc_expect e = tc_arclen_u(PREC, t, length, ref->mag, u[i], t != t ? 0 : ar_speed_near(ref, u[i], ul), t != t);
            TH_VALUE(stat_for(PREC, TC_ARCLEN_U, &e), PREC, t != t ? (long double)u[i] : ar_length_at(ref, u[i]), &e,
                     "%s %s u_at_length [%zu] at %a (L(u))", what, PNAME, i, (double)s[i]);
        }
    }
}

/* sample_by_length: nout points, orders 0..nd; each layout (one array per order with padding,
 * or the orders interleaved in an array of structs) equals tmk_curve_eval at u_at_length's u for
 * the targets the kernel computes, bit for bit, and the values are within tc_arclen_sample's
 * bound of the exact curve at the exact root; padding and the element after stay untouched. */
/* Buffers for one layout: nd + 1 arrays of padded points, or one array of structs. */
static void F(layout)(R *buf[3], R *o[3], size_t total, size_t dim, int aos)
{
    for (int k = 0; k < 3; k++) {
        buf[k] = th_calloc(total, sizeof(R));
        for (size_t i = 0; i < total; i++) buf[k][i] = (R)-777.0;
        o[k] = aos ? buf[0] + (size_t)k * dim : buf[k];
    }
}

static int F(same_layout)(R *const a[3], R *const b[3], size_t total)
{
    for (int k = 0; k < 3; k++)
        if (th_differences(a[k], b[k], total, sizeof(R))) return 0;
    return 1;
}

static void F(sample)(const char *what, const tmk_curve *c, const ar_curve *ref, size_t nout, int nd, int aos)
{
    const size_t dim = tmk_curve_dim(c), nseg = tmk_curve_segments(c);
    const size_t stride = aos ? (size_t)(nd + 1) * dim : dim + 2;
    const size_t total = (nout - 1) * stride + (aos ? (size_t)(nd + 1) * dim : dim) + 3;
    R *buf[3], *ref_buf[3], *o[3], *e[3];
    F(layout)(buf, o, total, dim, aos);
    F(layout)(ref_buf, e, total, dim, aos);
    TH_OK(API(sample_by_length)(c, nout, nd, o, stride));
    /* The targets as the kernel forms them, in the table's unit (the arc length times a power of
     * 2, so that a short float curve's targets keep their bits: in the caller's unit they can be
     * subnormal), then u at length on them: the active kernels' (what tmk_curve_u_at_length
     * calls) on a copy of the table whose unit is 1, as the sampling kernel takes its targets;
     * the ends exact. */
    C_CAT(tmk_arclen, SFX) tab = *C_CAT(tmk_curve_arclen, SFX)(c);
    tab.unit = tab.unit_inv = 1;
    const R step = tab.length / (R)(nout - 1);
    R *t = th_calloc(nout, sizeof(R)), *uu = th_calloc(nout, sizeof(R));
    for (size_t i = 0; i < nout; i++) t[i] = (R)i * step;
    tmk_active_kernels()->SFX->arclen_u(&tab, t, uu, nout);
    uu[0] = 0, uu[nout - 1] = (R)nseg;
    TH_OK(API(eval)(c, uu, nout, nd, e, stride));
    TH_CHECK(F(same_layout)(buf, ref_buf, total), "%s: sample_by_length(nout %zu, nderiv %d, %s) equals eval at u_at_length's u",
             what, nout, nd, aos ? "interleaved" : "padded");
    for (int q = 1; q < plan.n; q++) {
        R *b2[3], *o2[3];
        F(layout)(b2, o2, total, dim, aos);
        th_select(plan.isa[q]);
        TH_OK(API(sample_by_length)(c, nout, nd, o2, stride));
        th_select(plan.isa[0]);
        TH_CHECK(F(same_layout)(buf, b2, total), "%s: sample_by_length on %s equals %s", what, tmk_isa_name(plan.isa[q]),
                 tmk_isa_name(plan.isa[0]));
        for (int k = 0; k < 3; k++) free(b2[k]);
    }
    /* the positions, against the exact curve at the exact root (once per size: the layouts are
     * the same bits) */
    const long double length = ref->prefix[nseg];
    const size_t cs = nout > 200 && check_step < nout / 97 ? nout / 97 | 1 : check_step; /* about 100 a sampling */
    for (size_t i = 0; i < nout && nd == 0 && !aos; i += i + cs < nout || i + 1 == nout ? cs : nout - 1 - i) {
        const long double target = length * (long double)i / (long double)(nout - 1);
        const int end = i == 0 || i == nout - 1;
        const long double us = i == 0 ? 0 : i == nout - 1 ? (long double)nseg : ar_u_at(ref, target);
        long double cv[TMK_CURVE_MAX_DIM], dist = 0;
        ar_point_at(ref, us, cv);
        for (size_t d = 0; d < dim; d++) {
            const long double df = (long double)o[0][i * stride + d] - cv[d];
            dist += df * df;
        }
        const long double ul = tc_ulp(PREC, us);
        const tc_expect x = tc_arclen_sample(PREC, length, ref->mag, us, ar_speed_near(ref, us, 2 * ul), ar_eval_bound(ref, PREC, us), end);
        TH_VALUE(stat_for(PREC, TC_ARCLEN_SAMPLE, &x), PREC, sqrtl(dist), &x, "%s %s sample_by_length [%zu] at length %La (distance)",
                 what, PNAME, i, target);
    }
    free(t);
    free(uu);
    for (int k = 0; k < 3; k++) free(buf[k]), free(ref_buf[k]);
}

/* One curve in this precision: its length (f64 pass only), the arrays, and sampling. */
static void F(curve)(const char *what, const tmk_curve *c, const ar_curve *ref, th_rng *r, int big)
{
    if (PREC == TC_F64) {
        const tc_expect e = tc_arclen_length(ref->prefix[ref->nseg], ref->mag);
        TH_VALUE(stat_for(TC_F64, TC_ARCLEN_LENGTH, &e), TC_F64, tmk_curve_length(c), &e, "%s tmk_curve_length", what);
    }
    F(arrays)(what, c, ref, r);
    if (big) return;
    static const size_t nouts[] = {2, 3, 17, 70};
    for (size_t k = 0; k < sizeof nouts / sizeof nouts[0]; k++)
        for (int nd = 0; nd <= 2; nd++)
            for (int aos = 0; aos < 2; aos++) F(sample)(what, c, ref, nouts[k], nd, aos);
    /* Dense: 8 or more samples a piece, where the kernels go piece by piece rather than by the
     * grid (the same bits, so the comparison with u_at_length above holds there too); 17 and 70
     * are dense only on the shortest curves. */
    const size_t dense = 8 * tmk_curve_arclen_pieces(c) + 13;
    if (dense <= 6000)
        for (int nd = 0; nd <= 1; nd++) F(sample)(what, c, ref, dense, nd, nd);
}

/* Bad inputs: each refused call returns its status in tmk.h's order and writes nothing. */
static void F(bad)(const tmk_curve *c, const tmk_curve *plain)
{
    R u[8] = {0, 1, 0.5, 2, 0.25, 3, 0.125, 1.5}, s[8], o[64], o2[64];
    R *outs[3] = {o, o + 3, o + 6};
    const size_t dim = tmk_curve_dim(c);
    for (int i = 0; i < 64; i++) o[i] = o2[i] = (R)-5.0;
    for (int i = 0; i < 8; i++) s[i] = (R)-5.0;
#define BAD(call, want) TH_STATUS(call, want)
    BAD(API(length_at)(NULL, NULL, NULL, 0), TMK_OK);
    BAD(API(length_at)(NULL, u, s, 4), TMK_ERR_NULL);
    BAD(API(length_at)(c, NULL, s, 4), TMK_ERR_NULL);
    BAD(API(length_at)(c, u, NULL, 4), TMK_ERR_NULL);
    BAD(API(length_at)(plain, NULL, s, 4), TMK_ERR_NULL); /* NULL before the flag */
    BAD(API(length_at)(plain, u, s, 4), TMK_ERR_INVALID);
    BAD(API(length_at)(plain, u, u + 1, 4), TMK_ERR_INVALID); /* the flag before the overlap */
    BAD(API(length_at)(c, u, s, SIZE_MAX / 2), TMK_ERR_SIZE);
    BAD(API(length_at)(c, u, u + 1, 4), TMK_ERR_OVERLAP);
    BAD(API(length_at)(c, u + 3, u, 4), TMK_ERR_OVERLAP);
    BAD(API(u_at_length)(NULL, NULL, NULL, 0), TMK_OK);
    BAD(API(u_at_length)(NULL, u, s, 4), TMK_ERR_NULL);
    BAD(API(u_at_length)(c, NULL, s, 4), TMK_ERR_NULL);
    BAD(API(u_at_length)(c, u, NULL, 4), TMK_ERR_NULL);
    BAD(API(u_at_length)(plain, u, s, 4), TMK_ERR_INVALID);
    BAD(API(u_at_length)(c, u, s, SIZE_MAX / 4), TMK_ERR_SIZE);
    BAD(API(u_at_length)(c, u + 1, u, 4), TMK_ERR_OVERLAP);
    BAD(API(sample_by_length)(NULL, 0, 7, NULL, 0), TMK_OK);
    BAD(API(sample_by_length)(NULL, 4, 0, outs, dim), TMK_ERR_NULL);
    BAD(API(sample_by_length)(c, 4, 0, NULL, dim), TMK_ERR_NULL);
    BAD(API(sample_by_length)(plain, 4, 0, NULL, dim), TMK_ERR_NULL);
    BAD(API(sample_by_length)(plain, 4, 0, outs, dim), TMK_ERR_INVALID);
    BAD(API(sample_by_length)(c, 4, 3, outs, dim), TMK_ERR_INVALID);
    BAD(API(sample_by_length)(c, 4, -1, outs, dim), TMK_ERR_INVALID);
    BAD(API(sample_by_length)(c, 4, 0, outs, dim - 1), TMK_ERR_INVALID);
    BAD(API(sample_by_length)(c, 1, 3, outs, dim), TMK_ERR_INVALID); /* INVALID before SIZE */
    R *nul[3] = {o, NULL, NULL};
    BAD(API(sample_by_length)(c, 4, 1, nul, dim), TMK_ERR_NULL);
    BAD(API(sample_by_length)(c, 1, 1, nul, dim), TMK_ERR_NULL); /* NULL before SIZE */
    BAD(API(sample_by_length)(c, 1, 0, outs, dim), TMK_ERR_SIZE);
    BAD(API(sample_by_length)(c, SIZE_MAX / 2, 0, outs, dim), TMK_ERR_SIZE);
    R *same[3] = {o, o, o};
    BAD(API(sample_by_length)(c, 1, 1, same, dim), TMK_ERR_SIZE); /* SIZE before OVERLAP */
    BAD(API(sample_by_length)(c, 4, 1, same, dim), TMK_ERR_OVERLAP);
    R *near[3] = {o, o + dim - 1, NULL};
    BAD(API(sample_by_length)(c, 4, 1, near, 2 * dim), TMK_ERR_OVERLAP);
#undef BAD
    TH_SAME(o, o2, 64, "%s bad input: what refused sample_by_length calls left", PNAME);
    for (int i = 0; i < 8; i++) TH_CHECK(s[i] == (R)-5.0, "%s bad input: refused calls left s[%d]", PNAME, i);
    const R u0[8] = {0, 1, 0.5, 2, 0.25, 3, 0.125, 1.5};
    TH_SAME(u, u0, 8, "%s bad input: what refused calls left of u", PNAME);
}

#undef PNAME
#undef API
#undef F
#undef C_CAT
#undef C_CAT_
