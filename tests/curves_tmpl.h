/* curves_tmpl.h -- curves.c's checks written once over the element type, included for float and for double. */
/*
 * Parameters (defined by curves.c before each inclusion):
 *   R        float or double            SFX   f32 or f64 (entry-point suffix)
 *   RK       tmk_knots_f32 / _f64       R_EPS 0x1p-20L / 0x1p-49L (the segment contract)
 *   R_LUT    0x1p-19L / 0x1p-48L        R_SMP 0x1p-21L / 0x1p-50L (sampling's extra term)
 *   R_UND    0x1p-140L / 0x1p-1060L     R_MINSUB the smallest subnormal R
 *   R_VALUES whether long double resolves this type's bound (values compared with the exact ones)
 */
#define C_CAT_(a, b) a##_##b
#define C_CAT(a, b) C_CAT_(a, b)
#define F(name) C_CAT(name, SFX)          /* a function of this file, e.g. F(spline) */
#define API(name) C_CAT(tmk_##name, SFX)  /* a tmk entry point, e.g. API(eval) */

static int F(same)(const R *a, const R *b, size_t n) { return n == 0 || memcmp(a, b, n * sizeof(R)) == 0; }

/* A random R with every mantissa bit random: +-(1+u) 2^e, e in [lo, hi]. */
static R F(rnd)(tt_rng *r, int lo, int hi)
{
    const double u = (double)(tt_next(r) >> 11) * 0x1p-53;
    const int e = lo + (int)tt_below(r, (uint32_t)(hi - lo + 1));
    return (R)(((tt_next(r) >> 63) ? -1.0 : 1.0) * ldexp(1.0 + u, e));
}
static R F(unit)(tt_rng *r) { return (R)((double)(tt_next(r) >> 11) * 0x1p-53); }
static R F(subnormal)(tt_rng *r) { return (R)(R_MINSUB * (double)(1 + tt_below(r, 1u << 20))) * (tt_below(r, 2) ? 1 : -1); }

/* The contract's bound for one segment at t with knots k: 2^-E S + U (+ slack for long double). */
static long double F(bound)(const tmk_basis *m, long double t, const long double k[4], long double *exact,
                            long double *slack)
{
    long double w[4], s[4];
    weights_ld(m, t, w, s);
    long double e = 0, S = 0, K = 0, A = 0;
    for (int j = 0; j < 4; j++) {
        e += k[j] * w[j];
        S += fabsl(k[j]) * s[j];
        K += fabsl(k[j]);
        A += fabsl(k[j]) * colabs(m, j);
    }
    const long double u = 1.0L + fabsl(t);
    *exact = e;
    *slack = ld_slack * (S + A);
    return R_EPS * S + R_UND * u * u * u * (1.0L + K + A);
}

static void F(check)(const char *what, size_t i, R got, long double exact, long double bound, long double slack,
                     double *worst)
{
    const long double err = fabsl((long double)got - exact);
    if (!R_VALUES) return;
    if (!(err <= bound + slack)) {
        fail("%s [%zu]: got %a exact %La |err| %Lg bound %Lg", what, i, (double)got, exact, err, bound);
        return;
    }
    if (bound > 0 && (double)(err / bound) > *worst) *worst = (double)(err / bound);
}

/* ---- direct, batched, table, reference ---------------------------------------------------- */

#define D_NCH 5
typedef struct F(dcase) {
    size_t n;
    R *t, *k[D_NCH][4];
} F(dcase);

/* Samples from several generators: unit t, special t, t outside [0,1], mixed and denormal knots. */
static void F(dcase_fill)(F(dcase) *d, tt_rng *r, size_t n)
{
    d->n = n;
    d->t = xcalloc(n, sizeof(R));
    for (int c = 0; c < D_NCH; c++)
        for (int j = 0; j < 4; j++) d->k[c][j] = xcalloc(n, sizeof(R));
    const R special[] = {0, (R)-0.0, 1, (R)0.5, (R)(1.0 / 3.0), (R)R_MINSUB, -(R)R_MINSUB, (R)0x1p-30,
                         (R)(1.0 - 0x1p-24), (R)(1.0 + 0x1p-23), (R)0x1.fffffffffffffp-1, (R)0x1.0000000000001p+0};
    for (size_t i = 0; i < n; i++) {
        const int g = (int)(i * 5 / n);
        R t;
        switch (g) {
        case 0: t = F(unit)(r); break;
        case 1: t = special[i % (sizeof special / sizeof special[0])]; break;
        case 2: t = tt_below(r, 2) ? (R)(-3.0 + 7.0 * (double)F(unit)(r)) : F(rnd)(r, 0, 9); break;
        default: t = F(unit)(r); break;
        }
        d->t[i] = t;
        for (int c = 0; c < D_NCH; c++)
            for (int j = 0; j < 4; j++)
                d->k[c][j][i] = g == 3   ? F(rnd)(r, -40, 40)
                                : g == 4 ? (tt_below(r, 2) ? F(subnormal)(r) : F(rnd)(r, -2, 2))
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

/* Every strategy on the active ISA, checked against long double, recorded for the other ISAs of
 * this fusedness group; returns the direct results (channel 0) in dir0. */
static void F(direct_suite)(const tmk_basis *m, const F(dcase) *d, tmk_lut *lut, int spec, const char *key,
                            R *dir0, double *worst)
{
    const size_t n = d->n;
    R *o = xcalloc(n, sizeof(R)), *dir[D_NCH], *bat[D_NCH];
    for (int c = 0; c < D_NCH; c++) {
        dir[c] = xcalloc(n, sizeof(R));
        bat[c] = xcalloc(n, sizeof(R));
    }
    char what[160];
    long double k[4], ex, sl;
    /* reference */
    EXPECT_OK(API(eval_reference)(m, d->t, F(kn)(d, 0, 0), o, n));
    snprintf(what, sizeof what, "%s reference", key);
    for (size_t i = 0; i < n; i++) {
        for (int j = 0; j < 4; j++) k[j] = d->k[0][j][i];
        const long double b = F(bound)(m, d->t[i], k, &ex, &sl);
        F(check)(what, i, o[i], ex, b, sl, worst);
    }
    /* direct, every channel */
    for (int c = 0; c < D_NCH; c++) {
        EXPECT_OK(API(eval)(m, d->t, F(kn)(d, c, 0), dir[c], n));
        snprintf(what, sizeof what, "%s direct ch%d spec=%d", key, c, spec);
        for (size_t i = 0; i < n; i++) {
            for (int j = 0; j < 4; j++) k[j] = d->k[c][j][i];
            const long double b = F(bound)(m, d->t[i], k, &ex, &sl);
            F(check)(what, i, dir[c][i], ex, b, sl, worst);
        }
    }
    snprintf(what, sizeof what, "%s direct spec=%d", key, spec);
    group_record(what, dir[0], n * sizeof(R));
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
        gen[c] = xcalloc(n, sizeof(R));
        const int before = tmk_specialize(0);
        EXPECT_OK(API(eval)(m, d->t, F(kn)(d, c, 0), gen[c], n));
        tmk_specialize(before);
    }
    for (size_t q = 0; q < 3; q++) {
        EXPECT_OK(API(eval_batched)(m, d->t, ch, bat, nchs[q], n));
        for (size_t c = 0; c < nchs[q]; c++)
            if (!F(same)(bat[c], nchs[q] > 1 ? gen[c] : dir[c], n))
                fail("%s batched %zu channels: channel %zu differs from direct%s (spec=%d)", key, nchs[q], c,
                     nchs[q] > 1 ? " (general)" : "", spec);
    }
    for (int c = 0; c < D_NCH; c++)
        if (gen[c] != dir[c]) free(gen[c]);
    /* table: t clamped, E * K + 2^-19 (2^-48) A + U */
    EXPECT_OK(API(eval_lut)(lut, d->t, F(kn)(d, 0, 0), o, n));
    const long double E = tmk_lut_weight_error(lut);
    snprintf(what, sizeof what, "%s table", key);
    for (size_t i = 0; i < n; i++) {
        const long double tc = d->t[i] < 0 ? 0.0L : d->t[i] > 1 ? 1.0L : (long double)d->t[i];
        long double w[4], s[4], e = 0, K = 0, A = 0;
        weights_ld(m, tc, w, s);
        for (int j = 0; j < 4; j++) {
            const long double kk = d->k[0][j][i];
            e += kk * w[j];
            K += fabsl(kk);
            A += fabsl(kk) * colabs(m, j);
        }
        const long double b = E * K + R_LUT * A + R_UND * 8.0L * (1.0L + K + A);
        F(check)(what, i, o[i], e, b, ld_slack * (A + E * K), worst);
    }
    group_record(what, o, n * sizeof(R));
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
    guard_t gin[5];
    for (int a = 0; a < 5; a++) guard_init(&gin[a], 512 * sizeof(R));
    R *buf = xcalloc(2 * D_CANARY + 300, sizeof(R)), *ip = xcalloc(300, sizeof(R));
    for (size_t n = 0; n <= TMK_SPECIALIZE_MIN_N + 40; n = n == 40 ? TMK_SPECIALIZE_MIN_N - 2 : n + 1) {
        const R *w = want[spec && n >= TMK_SPECIALIZE_MIN_N];
        for (size_t off = 0; off < 4; off++) {
            const size_t s = (n * 7 + off) % (d->n - 200);
            R *in[5];
            for (int a = 0; a < 5; a++) {
                in[a] = (R *)(void *)(guard_on ? gin[a].end : gin[a].begin + 1024) - n - (off & 1);
                memcpy(in[a], (a == 0 ? d->t : d->k[0][a - 1]) + s, n * sizeof(R));
            }
            memset(buf, 0x5a, sizeof(R) * (2 * D_CANARY + 300));
            RK k = {{in[1], in[2], in[3], in[4]}};
            R *out = buf + D_CANARY + off;
            EXPECT_OK(API(eval)(m, in[0], k, out, n));
            if (!F(same)(out, w + s, n)) fail("%s direct n=%zu off=%zu spec=%d: result depends on position", key, n, off, spec);
            for (size_t i = 0; i < 2 * D_CANARY + 300; i++) {
                const unsigned char *p = (const unsigned char *)(buf + i);
                const int inside = i >= D_CANARY + off && i < D_CANARY + off + n;
                if (!inside)
                    for (size_t b = 0; b < sizeof(R); b++)
                        if (p[b] != 0x5a) {
                            fail("%s direct n=%zu off=%zu: wrote element %td relative to out", key, n, off,
                                 (ptrdiff_t)i - (ptrdiff_t)(D_CANARY + off));
                            i = 2 * D_CANARY + 300;
                            break;
                        }
            }
        }
        if (n % 5 == 0 || n >= TMK_SPECIALIZE_MIN_N) /* in place */
            for (int which = -1; which < 4; which++) {
                const size_t s = n % 11;
                RK k = F(kn)(d, 0, s);
                memcpy(ip, which < 0 ? d->t + s : k.k[which], n * sizeof(R));
                if (which >= 0) k.k[which] = ip;
                EXPECT_OK(API(eval)(m, which < 0 ? ip : d->t + s, k, ip, n));
                if (!F(same)(ip, w + s, n)) fail("%s direct in place n=%zu over %d spec=%d", key, n, which, spec);
            }
    }
    free(buf);
    free(ip);
    for (int a = 0; a < 5; a++) guard_free(&gin[a]);
}

/* NaN t gives NaN; NaN in a knot whose column is not all zero gives NaN; Inf never crashes or
 * touches other samples. */
static void F(direct_nan)(const tmk_basis *m, const F(dcase) *d, tmk_lut *lut, const R *clean, const char *key)
{
    const size_t n = d->n;
    R *t = xcalloc(n, sizeof(R)), *k[4], *o = xcalloc(n, sizeof(R)), *b2[2] = {xcalloc(n, sizeof(R)), xcalloc(n, sizeof(R))};
    unsigned char *nan = xcalloc(n, 1);
    memcpy(t, d->t, n * sizeof(R));
    for (int j = 0; j < 4; j++) {
        k[j] = xcalloc(n, sizeof(R));
        memcpy(k[j], d->k[0][j], n * sizeof(R));
    }
    for (size_t i = 0; i < n; i += 37) {
        t[i] = (R)NAN;
        nan[i] = 1;
    }
    for (int j = 0; j < 4; j++) {
        int nz = 0;
        for (int r = 0; r < 4; r++) nz |= m->m[r][j] != 0.0;
        for (size_t i = 5 + (size_t)j; nz && i < n; i += 41) {
            k[j][i] = (R)-NAN;
            nan[i] = 1;
        }
    }
    for (size_t i = 3; i < n; i += 53)
        if (!nan[i]) {
            t[i] = (i / 53) % 2 ? (R)INFINITY : (R)-INFINITY;
            nan[i] = 2;
        }
    RK kk = {{k[0], k[1], k[2], k[3]}}, ch[2] = {kk, kk};
    for (int p = 0; p < 4; p++) {
        switch (p) {
        case 0: EXPECT_OK(API(eval_reference)(m, t, kk, o, n)); break;
        case 1: EXPECT_OK(API(eval)(m, t, kk, o, n)); break;
        case 2: EXPECT_OK(API(eval_batched)(m, t, ch, b2, 2, n)); memcpy(o, b2[1], n * sizeof(R)); break;
        default: EXPECT_OK(API(eval_lut)(lut, t, kk, o, n)); break;
        }
        for (size_t i = 0; i < n; i++) {
            if (nan[i] == 1 && !isnan(o[i])) fail("%s NaN input, path %d: out[%zu] = %a, want NaN", key, p, i, (double)o[i]);
            if (p == 1 && !nan[i] && !F(same)(o + i, clean + i, 1)) fail("%s NaN/Inf elsewhere changed out[%zu]", key, i);
        }
    }
    free(t);
    free(o);
    free(nan);
    free(b2[0]);
    free(b2[1]);
    for (int j = 0; j < 4; j++) free(k[j]);
}

/* A basis one ulp off a built-in in one entry (each entry in turn; for float only nonzero entries,
 * since the f32 contract needs nonzero entries of at least 2^-100) must take the general kernel:
 * equal bits with specialisation on and off, and within the bound. */
static void F(near_miss)(const tmk_basis *base, const char *name, tt_rng *r, double *worst)
{
    F(dcase) d;
    F(dcase_fill)(&d, r, TMK_SPECIALIZE_MIN_N + 72);
    R *w[2] = {xcalloc(d.n, sizeof(R)), xcalloc(d.n, sizeof(R))};
    for (int e = 0; e < 16; e++) {
        tmk_basis m = *base;
        double *x = &m.m[e / 4][e % 4];
        if (sizeof(R) == sizeof(float) && *x == 0.0) continue;
        *x = nextafter(*x, e % 2 ? INFINITY : -INFINITY);
        if (tmk_basis_kind(&m) == tmk_basis_kind(base)) fail("%s entry %d one ulp off: still kind %s", name, e, tmk_kind_name(tmk_basis_kind(&m)));
        tmk_lut *lut = NULL;
        EXPECT_OK(tmk_lut_create(&m, 1000, &lut));
        char key[120];
        snprintf(key, sizeof key, "%s entry %d one ulp off", name, e);
        const int before = tmk_specialize(0);
        F(direct_suite)(&m, &d, lut, 0, key, w[0], worst);
        tmk_specialize(1);
        F(direct_suite)(&m, &d, lut, 1, key, w[1], worst);
        tmk_specialize(before);
        if (!F(same)(w[0], w[1], d.n)) fail("%s: specialised call differs from the general kernel", key);
        tmk_lut_destroy(lut);
    }
    free(w[0]);
    free(w[1]);
    F(dcase_free)(&d);
}

/* ---- whole splines ------------------------------------------------------------------------ */

/* The exact spline value at u, independently: clamp u to [0, nseg], s = min(floor(u), nseg-1),
 * t = u - s, the segment's knots points[s*step + j]. Returns the bound; NaN u gives exact NaN. */
static long double F(spline_exact)(const tmk_basis *m, size_t step, const R *pts, size_t nseg, R u,
                                   long double *exact, long double *slack)
{
    if (isnan(u)) {
        *exact = NAN;
        *slack = 0;
        return 0;
    }
    long double v = u < 0 ? 0.0L : u > (R)nseg ? (long double)nseg : (long double)u;
    long double s = floorl(v);
    if (s > (long double)(nseg - 1)) s = (long double)(nseg - 1);
    const size_t si = (size_t)s;
    long double k[4];
    for (int j = 0; j < 4; j++) k[j] = pts[si * step + (size_t)j];
    return F(bound)(m, v - s, k, exact, slack);
}

/* u values on every edge of a spline with nseg segments, then random ones (unsorted), then a
 * sorted run. */
static void F(fill_u)(tt_rng *r, R *u, size_t n, size_t nseg)
{
    size_t i = 0;
    const R fixed[] = {0, (R)-0.0, -1, (R)-0.5, (R)INFINITY, (R)-INFINITY, (R)nseg, (R)nseg + 1, (R)nseg * 4,
                       (R)1e30, (R)-1e30, (R)NAN, (R)R_MINSUB, (R)-R_MINSUB};
    for (size_t q = 0; q < sizeof fixed / sizeof fixed[0] && i < n; q++) u[i++] = fixed[q];
    for (size_t s = 0; s <= nseg && i + 3 <= n; s += 1 + nseg / 16) {
        u[i++] = (R)s;
        u[i++] = s ? C_NEXT((R)s, (R)0) : (R)0;
        u[i++] = C_NEXT((R)s, (R)INFINITY);
    }
    const size_t unsorted = i + (n - i) / 2;
    for (; i < unsorted; i++) u[i] = (R)((double)F(unit)(r) * (double)(nseg + 2) - 1.0);
    const size_t start = i;
    for (; i < n; i++) u[i] = (R)((double)(i - start) * (double)nseg / (double)(n - start));
}

/* One spline (random points, its own exactly sized heap array) at n parameters on the active ISA:
 * single-channel checked against the exact value, batched with 1..3 channels bit for bit the
 * single-channel call, in place over u. */
static void F(spline_suite)(const tmk_basis *m, size_t step, size_t npoints, tt_rng *r, size_t n, int spec,
                            const char *key, double *worst)
{
    const size_t nseg = (npoints - 4) / step + 1;
    R *pts[3], *u = xcalloc(n, sizeof(R)), *o = xcalloc(n, sizeof(R)), *bo[3];
    for (int c = 0; c < 3; c++) {
        pts[c] = malloc(npoints * sizeof(R)); /* exactly sized: ASan sees any read past it */
        if (!pts[c]) exit(1);
        for (size_t i = 0; i < npoints; i++) pts[c][i] = F(rnd)(r, -6, 6);
        bo[c] = xcalloc(n, sizeof(R));
    }
    F(fill_u)(r, u, n, nseg);
    char what[160];
    snprintf(what, sizeof what, "%s spline npoints=%zu step=%zu spec=%d", key, npoints, step, spec);
    EXPECT_OK(API(spline_eval)(m, step, pts[0], npoints, u, o, n));
    for (size_t i = 0; i < n; i++) {
        long double ex, sl;
        const long double b = F(spline_exact)(m, step, pts[0], nseg, u[i], &ex, &sl);
        if (isnan(ex)) {
            if (!isnan(o[i])) fail("%s: u=NaN gave %a", what, (double)o[i]);
        } else {
            if (!R_VALUES) continue;
            if (!(fabsl((long double)o[i] - ex) <= b + sl))
                fail("%s: u=%a out=%a exact=%La |err|=%Lg bound=%Lg", what, (double)u[i], (double)o[i], ex,
                     fabsl((long double)o[i] - ex), b);
            else if (b > 0 && (double)(fabsl((long double)o[i] - ex) / b) > *worst)
                *worst = (double)(fabsl((long double)o[i] - ex) / b);
        }
    }
    group_record(what, o, n * sizeof(R));
    const R *cp[3] = {pts[0], pts[1], pts[2]};
    /* One channel: the single-channel call's kind; more: the general kernel's bits (tmk.h). */
    for (size_t nch = 1; nch <= 3; nch++) {
        EXPECT_OK(API(spline_eval_batched)(m, step, cp, npoints, u, bo, nch, n));
        if (nch == 1 && !F(same)(bo[0], o, n)) fail("%s: batched 1 channel != single-channel", what);
        for (size_t c = 0; nch > 1 && c < nch; c++) {
            R *oc = xcalloc(n, sizeof(R));
            const int before = tmk_specialize(0);
            EXPECT_OK(API(spline_eval)(m, step, pts[c], npoints, u, oc, n));
            tmk_specialize(before);
            if (!F(same)(bo[c], oc, n)) fail("%s: batched %zu channels, channel %zu != single-channel (general)", what, nch, c);
            free(oc);
        }
    }
    R *ip = xcalloc(n, sizeof(R));
    memcpy(ip, u, n * sizeof(R));
    EXPECT_OK(API(spline_eval)(m, step, pts[0], npoints, ip, ip, n));
    if (!F(same)(ip, o, n)) fail("%s: in place (out == u) differs", what);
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
static void F(spline_lengths)(const tmk_basis *m, size_t step, tt_rng *r, int spec, const char *key)
{
    const size_t npoints = 4 + 6 * step, nseg = 7, P = 400;
    guard_t gp[2];
    guard_init(&gp[0], npoints * sizeof(R));
    guard_init(&gp[1], npoints * sizeof(R));
    R src[4 + 6 * 3];
    for (size_t i = 0; i < npoints; i++) src[i] = F(rnd)(r, -4, 4);
    R *u = xcalloc(P, sizeof(R)), *want[2], *buf = xcalloc(P + 2 * D_CANARY, sizeof(R)), *b2 = xcalloc(P + 2 * D_CANARY, sizeof(R));
    F(fill_u)(r, u, P, nseg);
    for (size_t i = 0; i < P; i += 13) u[(i * 7) % P] = u[i]; /* repeats, out of order */
    const int before = tmk_specialize(0);
    for (int sp = 0; sp < 2; sp++) {
        tmk_specialize(sp);
        want[sp] = xcalloc(P, sizeof(R));
        EXPECT_OK(API(spline_eval)(m, step, src, npoints, u, want[sp], P));
    }
    tmk_specialize(spec);
    for (int place = 0; place < 2; place++) {
        R *pts = place ? (R *)(void *)gp[1].begin : (R *)(void *)gp[1].end - npoints;
        if (!guard_on) pts = (R *)(void *)(gp[1].begin + 64);
        memcpy(pts, src, npoints * sizeof(R));
        for (size_t n = 0; n <= TMK_SPECIALIZE_MIN_N + 20; n = n == 40 ? TMK_SPECIALIZE_MIN_N - 2 : n + 1)
            for (size_t off = 0; off < 3; off++) {
                const size_t s = (n * 5 + off) % (P - 170);
                memset(buf, 0x5a, (P + 2 * D_CANARY) * sizeof(R));
                memset(b2, 0x5a, (P + 2 * D_CANARY) * sizeof(R));
                R *out = buf + D_CANARY + off, *outs[2] = {out, b2 + D_CANARY + off};
                EXPECT_OK(API(spline_eval)(m, step, pts, npoints, u + s, out, n));
                if (!F(same)(out, want[spec && n >= TMK_SPECIALIZE_MIN_N] + s, n))
                    fail("%s spline n=%zu off=%zu place=%d spec=%d: result depends on position", key, n, off, place, spec);
                const R *pp[2] = {pts, pts};
                EXPECT_OK(API(spline_eval_batched)(m, step, pp, npoints, u + s, outs, 2, n));
                if (!F(same)(outs[1], want[0] + s, n)) /* two channels: general bits */
                    fail("%s spline batched n=%zu off=%zu place=%d spec=%d differs", key, n, off, place, spec);
                for (int q = 0; q < 2; q++) {
                    const unsigned char *p = (const unsigned char *)(q ? b2 : buf);
                    for (size_t b = 0; b < (P + 2 * D_CANARY) * sizeof(R); b++) {
                        const size_t i = b / sizeof(R);
                        if ((i < D_CANARY + off || i >= D_CANARY + off + n) && p[b] != 0x5a) {
                            fail("%s spline n=%zu off=%zu: wrote element %td relative to out", key, n, off,
                                 (ptrdiff_t)i - (ptrdiff_t)(D_CANARY + off));
                            break;
                        }
                    }
                }
            }
    }
    tmk_specialize(before);
    free(u);
    free(buf);
    free(b2);
    free(want[0]);
    free(want[1]);
    guard_free(&gp[0]);
    guard_free(&gp[1]);
}

/* Sampling at per_segment samples a segment: each output against the exact value at the real
 * t = j/per_segment, within the segment contract plus 2^-21 (2^-50) sum_j |k_j| sum_r |M_rj|;
 * the last output is the curve's end (u = nseg); nothing written past nout. */
static void F(sample_suite)(const tmk_basis *m, size_t step, size_t nseg, size_t per, tt_rng *r, const char *key,
                            double *worst)
{
    const size_t npoints = 4 + (nseg - 1) * step, nout = nseg * per + 1;
    R *pts = malloc(npoints * sizeof(R)), *o = malloc((nout + 8) * sizeof(R));
    if (!pts || !o) exit(1);
    for (size_t i = 0; i < npoints; i++) pts[i] = F(rnd)(r, -6, 6);
    memset(o, 0x5a, (nout + 8) * sizeof(R));
    char what[160];
    snprintf(what, sizeof what, "%s sample step=%zu nseg=%zu per_segment=%zu", key, step, nseg, per);
    EXPECT_OK(API(spline_sample)(m, step, pts, npoints, per, o, nout));
    long double ca[4];
    for (int j = 0; j < 4; j++) ca[j] = colabs(m, j);
    for (size_t i = 0; i < nout; i++) {
        const size_t s = i == nout - 1 ? nseg - 1 : i / per;
        const long double t = i == nout - 1 ? 1.0L : (long double)(i % per) / (long double)per;
        long double k[4], ex, sl, A = 0;
        for (int j = 0; j < 4; j++) {
            k[j] = pts[s * step + (size_t)j];
            A += fabsl(k[j]) * ca[j];
        }
        const long double b = F(bound)(m, t, k, &ex, &sl) + R_SMP * A;
        const long double err = fabsl((long double)o[i] - ex);
        if (!R_VALUES) continue;
        if (!(err <= b + sl)) {
            fail("%s: out[%zu] (segment %zu, t=%Lg) = %a exact %La |err| %Lg bound %Lg", what, i, s, t, (double)o[i], ex, err, b);
            break;
        }
        if ((double)(err / b) > *worst) *worst = (double)(err / b);
    }
    const unsigned char *p = (const unsigned char *)(o + nout);
    for (size_t b = 0; b < 8 * sizeof(R); b++)
        if (p[b] != 0x5a) {
            fail("%s: wrote past out[nout)", what);
            break;
        }
    group_record(what, o, nout * sizeof(R));
    free(pts);
    free(o);
}

#undef F
#undef API
#undef C_CAT
#undef C_CAT_
