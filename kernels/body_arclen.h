/* body_arclen.h -- the arc-length kernels (length at u, u at length, constant-speed sampling); body_tmpl.h includes it once per element type, after body_curve.h. */
/* In body_tmpl.h's scope (T_S, T_V, T_O, T_L, T_FN, spline_t, load_u) and body_curve.h's curve
 * kernel. The tables are kernel_abi.h's (TMK_ARCLEN_TAB): per piece of a segment, a polynomial of
 * the arc length over the piece and one of its inverse. Per vector of samples the lanes find their
 * pieces with scalar searches (length at u: within the segment floor(u), usually one or two
 * pieces; u at length: from a uniform grid over the arc length, so sorted and random input alike
 * cost a look-up and a comparison or two), fetch their rows in four-element
 * chunks (fetch4, as the curve kernel fetches coefficients), and the rest is vector arithmetic in
 * one fixed order per lane, so a result does not depend on the lane, the vector width or the
 * neighbouring samples, and the ISAs of one fusedness group agree bit for bit. */

#define T_DP TMK_XCAT(TMK_ARCLEN_DP_, T_SFX)
#define T_DQ TMK_XCAT(TMK_ARCLEN_DQ_, T_SFX)
#define T_NEWTON TMK_XCAT(TMK_ARCLEN_NEWTON_, T_SFX)
#define T_AW TMK_ARCLEN_WIDTH(T_DP, T_DQ)
#define T_OP TMK_ARCLEN_OFF_P(T_DQ)
#define T_OA TMK_ARCLEN_OFF_A(T_DP, T_DQ)
#define T_TAB TMK_ARCLEN(T_SFX)
#define T_CELL TMK_XCAT(tmk_arclen_cell_, T_SFX)
/* The floor under P'(x) in the Newton step: the smallest normal, so that a flat polynomial gives
 * a step of 0 (f = 0) or one that the clamp to the piece stops, never 0/0. */
#define T_TINY_f32 0x1p-126f
#define T_TINY_f64 0x1p-1022
#define T_TINY TMK_XCAT(T_TINY_, T_SFX)

/* The piece of segment seg that holds tau: the last whose start a <= tau (NaN: the first). Two
 * branch-free steps cover the usual one or two pieces a segment (the row after the segment's
 * last is the next segment's first, or the sentinel); a binary search the rest. */
static inline size_t T_FN(arclen_piece_at)(const T_TAB *TMK_RESTRICT tab, size_t seg, T_S tau)
{
    const T_S *a = tab->rows + T_OA;
    size_t p = tab->first[seg], hi = tab->first[seg + 1];
    p += (size_t)(p + 1 < hi) & (size_t)(a[(p + 1) * T_AW] <= tau);
    p += (size_t)(p + 1 < hi) & (size_t)(a[(p + 1) * T_AW] <= tau);
    if (p + 1 < hi && a[(p + 1) * T_AW] <= tau) {
        while (hi - p > 1) {
            const size_t mid = p + (hi - p) / 2;
            if (a[mid * T_AW] <= tau) p = mid;
            else hi = mid;
        }
    }
    return p;
}

/* The row offset of the piece that holds arc length s (in [0, length], not NaN): the last
 * p < npieces whose cum (row element 0; 0 for p = 0) <= s. Grid cell g (computed by the caller)
 * knows its pieces: one load and two comparisons, no branch but for the rare cell where more
 * than two pieces start (then a binary search). */
static inline size_t T_FN(arclen_piece_u)(const T_TAB *TMK_RESTRICT tab, size_t g, T_S s)
{
    const T_CELL *c = tab->grid + g;
    size_t p = (size_t)(c->p & ~TMK_ARCLEN_CELL_SEARCH) + (size_t)(s >= c->c1) + (size_t)(s >= c->c2);
    if (c->p & TMK_ARCLEN_CELL_SEARCH) {
        const T_S *cum = tab->rows;
        size_t lo = 0, hi = tab->npieces;
        while (hi - lo > 1) {
            const size_t mid = lo + (hi - lo) / 2;
            if (cum[mid * T_AW] <= s) lo = mid;
            else hi = mid;
        }
        p = lo;
    }
    return p * T_AW;
}

/* Chunks c0 .. c1 - 1 (four elements each) of each lane's row (off: row offsets), transposed into
 * e[4 c0 ..]. */
static inline void T_FN(arclen_rows)(const T_S *TMK_RESTRICT rows, const size_t off[T_L], size_t c0, size_t c1,
                                     T_V *e)
{
    for (size_t c = c0; c < c1; c++) T_O(fetch4)(rows + 4 * c, off, e + 4 * c);
}

/* P(x) = c_0 + x (c_1 + ... x c_DP) by Horner, and with it P'(x) when d is not NULL. */
static inline T_V T_FN(arclen_poly)(const T_V *e, T_V x, T_V *d)
{
    const T_V *c = e + T_OP; /* c[k] multiplies x^k */
    T_V p = c[T_DP], dp = p;
    for (int k = T_DP - 1; k >= 0; k--) {
        if (d && k < T_DP - 1) dp = T_O(fma)(dp, x, p);
        p = T_O(fma)(p, x, c[k]);
    }
    if (d) *d = dp;
    return p;
}

/* u at arc lengths sv (one vector): clamp s to [0, length] keeping NaN, find the pieces, start
 * from the inverse polynomial at e = 2 (s - cum) / P(1) - 1, clamp to the piece, T_NEWTON Newton
 * steps on the arc-length polynomial, each clamped, then u = seg + (a + h/2 + x h/2) (x h/2 is exact:
 * h is a power of 2). */
/* NV vectors of arc lengths at once (their dependency chains overlap). */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void T_FN(arclen_u_vecs)(const T_TAB *TMK_RESTRICT tab, const T_V *sv, T_V *res, int nv)
{
    const T_V zero = T_O(set1)((T_S)0), one = T_O(set1)((T_S)1), mone = T_O(set1)((T_S)-1);
    T_V e[2][T_AW], y[2], x[2];
    for (int w = 0; w < nv; w++) {
        const T_V sc = T_O(min_sel)(T_O(set1)(tab->length), T_O(max_sel)(zero, sv[w])); /* NaN stays */
        const T_V ss = T_O(max_sel)(sc, zero);                                            /* NaN becomes 0 */
        T_S sb[T_L];
        T_O(storeu)(sb, ss);
        size_t off[T_L];
        /* The grid cells, clamped below ngrid (the scale rounds, and s may be length). */
        T_O(trunc_offsets)(T_O(min_sel)(T_O(mul)(ss, T_O(set1)(tab->grid_scale)), T_O(set1)(tab->grid_last)), 1, off);
        for (size_t l = 0; l < T_L; l++) off[l] = T_FN(arclen_piece_u)(tab, off[l], sb[l]);
        T_FN(arclen_rows)(tab->rows, off, 0, (T_OA + 3) / 4, e[w]);
        y[w] = T_O(sub)(sc, e[w][0]);
    }
    for (int w = 0; w < nv; w++) {
        const T_V en = T_O(fma)(y[w], e[w][1], mone);
        x[w] = e[w][TMK_ARCLEN_OFF_Q + T_DQ];
        for (int k = T_DQ - 1; k >= 0; k--) x[w] = T_O(fma)(x[w], en, e[w][TMK_ARCLEN_OFF_Q + k]);
        x[w] = T_O(min_sel)(one, T_O(max_sel)(mone, x[w]));
    }
    for (int it = 0; it < T_NEWTON; it++)
        for (int w = 0; w < nv; w++) {
            T_V d;
            const T_V f = T_O(sub)(T_FN(arclen_poly)(e[w], x[w], &d), y[w]);
            x[w] = T_O(sub)(x[w], T_O(div)(f, T_O(max_sel)(d, T_O(set1)(T_TINY))));
            x[w] = T_O(min_sel)(one, T_O(max_sel)(mone, x[w]));
        }
    for (int w = 0; w < nv; w++) res[w] = T_O(fma)(x[w], e[w][2], e[w][3]);
}

static TMK_ARCLEN_AT_SIG(T_FN(arclen_at), T_S, T_TAB)
{
    const T_V useg = T_O(set1)(tab->nseg_down), ulast = T_O(set1)(tab->last_down);
    for (size_t i = 0; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        size_t off[T_L];
        /* tau exact as in the curve kernel, and so is tau - a (Sterbenz, or a = 0; a has few
         * bits): L is taken at the u given, but for the rounding of x (2^-24 of the piece in
         * float). */
        const T_V tau = T_FN(spline_t)(T_FN(load_u)(u + i, rem), useg, ulast, 1, off);
        T_S tb[T_L];
        T_O(storeu)(tb, tau);
        for (size_t l = 0; l < T_L; l++) off[l] = T_FN(arclen_piece_at)(tab, off[l], tb[l]) * T_AW;
        T_V e[T_AW];
        T_FN(arclen_rows)(tab->rows, off, 0, 1, e);
        T_FN(arclen_rows)(tab->rows, off, T_OP / 4, T_AW / 4, e);
        const T_V x = T_O(fma)(T_O(sub)(tau, e[T_OA]), e[T_OA + 1], T_O(set1)((T_S)-1));
        const T_V r = T_O(add)(e[0], T_FN(arclen_poly)(e, x, NULL));
        if (rem == T_L) T_O(storeu)(s + i, r);
        else T_O(store_partial)(s + i, r, rem);
    }
}

static TMK_ARCLEN_U_SIG(T_FN(arclen_u), T_S, T_TAB)
{
    size_t i = 0;
    for (; i + 2 * T_L <= n; i += 2 * T_L) {
        const T_V sv[2] = {T_O(loadu)(s + i), T_O(loadu)(s + i + T_L)};
        T_V r[2];
        T_FN(arclen_u_vecs)(tab, sv, r, 2);
        T_O(storeu)(u + i, r[0]);
        T_O(storeu)(u + i + T_L, r[1]);
    }
    for (; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        const T_V sv = T_FN(load_u)(s + i, rem);
        T_V r;
        T_FN(arclen_u_vecs)(tab, &sv, &r, 1);
        if (rem == T_L) T_O(storeu)(u + i, r);
        else T_O(store_partial)(u + i, r, rem);
    }
}

/* Blocks of T_ARCLEN_BLOCK parameters on the stack (a multiple of every T_L), each evaluated by
 * the curve kernel; the first sample is at u = 0 and the last at u = nseg exactly. */
#define T_ARCLEN_BLOCK 256
static TMK_ARCLEN_SAMPLE_SIG(T_FN(arclen_sample), T_S, T_TAB)
{
    T_S ub[T_ARCLEN_BLOCK];
    const T_V step = T_O(set1)(tab->length / (T_S)(nout - 1)), iota = T_O(iota)();
    for (size_t i0 = 0; i0 < nout; i0 += T_ARCLEN_BLOCK) {
        const size_t cnt = nout - i0 < T_ARCLEN_BLOCK ? nout - i0 : T_ARCLEN_BLOCK;
        for (size_t j = 0; j < cnt; j += 2 * T_L) { /* (ub has room: cnt <= T_ARCLEN_BLOCK) */
            const T_V sv[2] = {T_O(mul)(T_O(add)(T_O(set1)((T_S)(i0 + j)), iota), step),
                               T_O(mul)(T_O(add)(T_O(set1)((T_S)(i0 + j + T_L)), iota), step)};
            T_V r[2];
            T_FN(arclen_u_vecs)(tab, sv, r, 2);
            T_O(storeu)(ub + j, r[0]);
            T_O(storeu)(ub + j + T_L, r[1]);
        }
        if (i0 == 0) ub[0] = (T_S)0;
        if (i0 + cnt == nout) ub[cnt - 1] = tab->nseg_down;
        T_S *o[3] = {NULL, NULL, NULL};
        for (int k = 0; k <= nderiv; k++) o[k] = out[k] + i0 * out_stride;
        T_FN(curve)(coeffs, dim, tab->nseg_down, tab->last_down, ub, cnt, nderiv, o, out_stride);
    }
}
#undef T_ARCLEN_BLOCK

#undef T_TINY
#undef T_TINY_f64
#undef T_TINY_f32
#undef T_CELL
#undef T_TAB
#undef T_OA
#undef T_OP
#undef T_AW
#undef T_NEWTON
#undef T_DQ
#undef T_DP
