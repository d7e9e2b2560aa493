/* body_arclen.h -- the arc-length kernels (length at u, u at length, constant-speed sampling); body_tmpl.h includes it once per element type, after body_curve.h. */
/* In body_tmpl.h's scope (T_S, T_V, T_O, T_L, T_FN, spline_t, load_u) and body_curve.h's curve
 * kernel. The tables are kernel_abi.h's (TMK_ARCLEN_TAB): per piece of a segment, a polynomial of
 * the arc length over the piece and one of its inverse. Per vector of samples the lanes find their
 * pieces (length at u: a grid over each segment's tau, a look-up and one comparison a lane; u at
 * length: a uniform grid over the arc length, so sorted and random input alike cost a look-up
 * and one comparison a lane, in vector code where the ISA header has it), fetch their rows in four-element
 * chunks (fetch4, as the curve kernel fetches coefficients), and the rest is vector arithmetic in
 * one fixed order per lane, so a result does not depend on the lane, the vector width or the
 * neighbouring samples, and the ISAs of one fusedness group agree bit for bit. */

#define T_DP TMK_XCAT(TMK_ARCLEN_DP_, T_SFX)
#define T_DQ TMK_XCAT(TMK_ARCLEN_DQ_, T_SFX)
#define T_NEWTON TMK_XCAT(TMK_ARCLEN_NEWTON_, T_SFX)
#define T_AW TMK_ARCLEN_WIDTH(T_SFX)
#define T_OQ TMK_ARCLEN_OFF_Q(T_SFX)
#define T_OP TMK_ARCLEN_OFF_P(T_SFX)
#define T_OA TMK_ARCLEN_OFF_A(T_SFX)
#define T_TAB TMK_ARCLEN(T_SFX)
#define T_CELL TMK_XCAT(tmk_arclen_cell_, T_SFX)
/* The floor under P'(x) in the Newton step: the smallest normal, so that a flat polynomial gives
 * a step of 0 (f = 0) or one that the clamp to the piece stops, never 0/0. */
#define T_TINY_f32 0x1p-126f
#define T_TINY_f64 0x1p-1022
#define T_TINY TMK_XCAT(T_TINY_, T_SFX)
/* Whether the ISA header looks up grid cells itself (VF_HAS_CELLS / VD_HAS_CELLS: vf_cells, vd_cells:
 * AVX2's loads, AVX-512's gathers). */
#define T_HAS_CELLS TMK_XCAT(T_UV, _HAS_CELLS)

/* The piece of segment seg that holds tau: the last whose start a <= tau (NaN: the first), for the
 * u grid's flagged cells. Two branch-free steps cover one or two pieces (the row after the
 * segment's last is the next segment's first, or the sentinel); a binary search the rest. */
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

/* The piece whose cum (row element 0) is the last <= s, from piece p on (galloping, then binary). */
static inline size_t T_FN(arclen_search_u)(const T_TAB *TMK_RESTRICT tab, size_t p, T_S s)
{
    const T_S *cum = tab->rows;
    size_t step = 1, hi;
    while (p + step < tab->npieces && cum[(p + step) * T_AW] <= s) p += step, step *= 2;
    hi = p + step < tab->npieces ? p + step : tab->npieces;
    while (hi - p > 1) {
        const size_t mid = p + (hi - p) / 2;
        if (cum[mid * T_AW] <= s) p = mid;
        else hi = mid;
    }
    return p;
}

/* The row offsets of the pieces that hold the arc lengths ss (in [0, length], not NaN) of one
 * vector: the last p < npieces whose cum <= s. Grid cell g knows its pieces: one load and one
 * comparison a lane, straight-line code; a cell where more than one piece starts (flagged, rare)
 * is searched after the others, so that the common path has no branch. */
static inline void T_FN(arclen_pieces_u)(const T_TAB *TMK_RESTRICT tab, T_V ss, size_t off[T_L])
{
    T_S sb[T_L];
    size_t g[T_L];
    /* The grid cells, clamped below ngrid (the scale rounds, and s may be length). */
    const T_V gv = T_O(min_sel)(T_O(mul)(ss, T_O(set1)(tab->grid_scale)), T_O(set1)(tab->grid_last));
    int gathered = 0;
#if T_HAS_CELLS
    /* the ISA's own look-up where it has one (the same integers and comparisons: the same offsets) */
    if (tab->ngrid <= ((size_t)1 << 28)) {
        if (!T_O(cells)(tab->grid, gv, ss, T_AW, off)) return;
        gathered = 1;
    }
#endif
    T_O(storeu)(sb, ss);
    T_O(trunc_offsets)(gv, 1, g);
    if (!gathered) {
        uint32_t any = 0;
        for (size_t l = 0; l < T_L; l++) {
            const T_CELL *c = tab->grid + g[l];
            any |= c->p;
            off[l] = ((size_t)(c->p & ~TMK_ARCLEN_CELL_SEARCH) + (size_t)(sb[l] >= c->c1)) * T_AW;
        }
        if (!(any & TMK_ARCLEN_CELL_SEARCH)) return;
    }
    for (size_t l = 0; l < T_L; l++)
        if (tab->grid[g[l]].p & TMK_ARCLEN_CELL_SEARCH)
            off[l] = T_FN(arclen_search_u)(tab, tab->grid[g[l]].p & ~TMK_ARCLEN_CELL_SEARCH, sb[l]) * T_AW;
}

/* Chunks c0 .. c1 - 1 (four elements each) of each lane's row (off: row offsets), transposed into
 * e[4 c0 ..]. */
static inline void T_FN(arclen_rows)(const T_S *TMK_RESTRICT rows, const size_t off[T_L], size_t c0, size_t c1,
                                     T_V *e)
{
    for (size_t c = c0; c < c1; c++) T_O(fetch4)(rows + 4 * c, off, e + 4 * c);
}

/* P(x[g]) = c_0 + x (c_1 + ... x c_DP) by Horner for the G vectors whose rows are e + g es, and
 * with it P'(x[g]) when d is not NULL; the G chains go step by step together (so that they
 * overlap), each lane's operations in the same order for any G. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void T_FN(arclen_poly)(const T_V *e, size_t es, const T_V *x, T_V *p, T_V *d, int G)
{
    for (int g = 0; g < G; g++) {
        p[g] = e[(size_t)g * es + T_OP + T_DP]; /* c[k] multiplies x^k */
        if (d) d[g] = p[g];
    }
    for (int k = T_DP - 1; k >= 0; k--)
        for (int g = 0; g < G; g++) {
            if (d && k < T_DP - 1) d[g] = T_O(fma)(d[g], x[g], p[g]);
            p[g] = T_O(fma)(p[g], x[g], e[(size_t)g * es + T_OP + (size_t)k]);
        }
}

/* The chunks u at length reads: the inverse's, and P's too where Newton steps follow. */
#define T_UCH (((T_NEWTON ? T_OA : T_OP) + 3) / 4)

/* Arc lengths s in the table's unit (times unit: exact, a power of 2) clamped to [0, length], NaN
 * kept. */
static inline T_V T_FN(arclen_clamp)(const T_TAB *TMK_RESTRICT tab, T_V sv, T_V unit)
{
    return T_O(min_sel)(T_O(set1)(tab->length), T_O(max_sel)(T_O(set1)((T_S)0), T_O(mul)(sv, unit)));
}

/* u at the arc lengths sc[g] (in the table's unit, clamped) of lanes whose rows are e + g es (4
 * T_UCH elements, transposed or broadcast), g < G: the inverse polynomial at e = 2 (s - cum) /
 * P(1) - 1; without Newton steps (float) that is u, clamped to [0, nseg]; with them, x in the
 * piece, clamped to it, then T_NEWTON Newton steps on the arc-length polynomial (each clamped),
 * and u = seg + (a + h/2 + x h/2) (x h/2 is exact: h is a power of 2). The G vectors go through
 * each step together, so that their Horner chains (arclen_poly's P and P', degree T_DP: the
 * steps' latency) overlap; each lane's operations and their order are the same for any G, so
 * every caller gives an arc length the same bits. */
#define T_UG 4 /* vectors a group, where Newton steps follow */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void T_FN(arclen_u_of_n)(const T_TAB *TMK_RESTRICT tab, const T_V *e, size_t es, const T_V *sc,
                                       T_V *r, int G)
{
    const T_V zero = T_O(set1)((T_S)0), one = T_O(set1)((T_S)1), mone = T_O(set1)((T_S)-1);
    T_V y[T_UG], x[T_UG];
    for (int g = 0; g < G; g++) {
        const T_V *eg = e + (size_t)g * es;
        y[g] = T_O(sub)(sc[g], eg[0]);
        const T_V en = T_O(fma)(y[g], eg[1], mone);
#if T_DQ == 5
        { /* Estrin: a shorter chain than Horner's, where the chain is what the loop waits for */
            const T_V e2 = T_O(mul)(en, en), *w = eg + T_OQ;
            const T_V lo = T_O(fma)(w[1], en, w[0]), mi = T_O(fma)(w[3], en, w[2]), hi = T_O(fma)(w[5], en, w[4]);
            x[g] = T_O(fma)(e2, T_O(fma)(e2, hi, mi), lo);
        }
#else
        x[g] = eg[T_OQ + T_DQ];
        for (int k = T_DQ - 1; k >= 0; k--) x[g] = T_O(fma)(x[g], en, eg[T_OQ + k]);
#endif
    }
    if (T_NEWTON == 0) { /* x is u already: clamped to the curve */
        for (int g = 0; g < G; g++) r[g] = T_O(min_sel)(T_O(set1)(tab->nseg_down), T_O(max_sel)(zero, x[g]));
        return;
    }
    for (int g = 0; g < G; g++) x[g] = T_O(min_sel)(one, T_O(max_sel)(mone, x[g]));
    for (int it = 0; it < T_NEWTON; it++) {
        T_V p[T_UG], d[T_UG];
        T_FN(arclen_poly)(e, es, x, p, d, G);
        for (int g = 0; g < G; g++) {
            const T_V f = T_O(sub)(p[g], y[g]);
            x[g] = T_O(sub)(x[g], T_O(div)(f, T_O(max_sel)(d[g], T_O(set1)(T_TINY))));
            x[g] = T_O(min_sel)(one, T_O(max_sel)(mone, x[g]));
        }
    }
    for (int g = 0; g < G; g++) r[g] = T_O(fma)(x[g], e[(size_t)g * es + 2], e[(size_t)g * es + 3]);
}
static inline T_V T_FN(arclen_u_of)(const T_TAB *TMK_RESTRICT tab, const T_V *e, T_V sc)
{
    T_V r;
    T_FN(arclen_u_of_n)(tab, e, 0, &sc, &r, 1);
    return r;
}

/* u at the n <= T_ARCLEN_BLOCK arc lengths s, in two passes: the pieces' row offsets of the whole
 * block first, then per vector (with Newton steps, per group of T_UG) the rows and arclen_u_of.
 * Apart, each pass's vectors are independent short chains the core overlaps; together (grid cell,
 * row, polynomial) one vector's chain was longer than the out-of-order window holds. u may be s
 * (each vector reads its s before it writes its u). */
#define T_ARCLEN_BLOCK 256
static inline void T_FN(arclen_u_block)(const T_TAB *TMK_RESTRICT tab, const T_S *s, T_S *u, size_t n, T_V unit)
{
    const T_V zero = T_O(set1)((T_S)0);
    size_t off[T_ARCLEN_BLOCK];
    for (size_t i = 0; i < n; i += T_L) /* NaN: as 0 */
        T_FN(arclen_pieces_u)(tab, T_O(max_sel)(T_FN(arclen_clamp)(tab, T_FN(load_u)(s + i, n - i < T_L ? n - i : T_L), unit), zero),
                              off + i);
    size_t i = 0;
    if (T_NEWTON) /* whole groups of T_UG vectors (each reads its s before it writes its u) */
        for (; i + T_UG * T_L <= n; i += T_UG * T_L) {
            T_V e[T_UG][4 * T_UCH], sc[T_UG], r[T_UG];
            for (int g = 0; g < T_UG; g++) {
                sc[g] = T_FN(arclen_clamp)(tab, T_O(loadu)(s + i + (size_t)g * T_L), unit);
                T_FN(arclen_rows)(tab->rows, off + i + (size_t)g * T_L, 0, T_UCH, e[g]);
            }
            T_FN(arclen_u_of_n)(tab, e[0], 4 * T_UCH, sc, r, T_UG);
            for (int g = 0; g < T_UG; g++) T_O(storeu)(u + i + (size_t)g * T_L, r[g]);
        }
    for (; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        const T_V sc = T_FN(arclen_clamp)(tab, T_FN(load_u)(s + i, rem), unit);
        T_V e[4 * T_UCH];
        T_FN(arclen_rows)(tab->rows, off + i, 0, T_UCH, e);
        const T_V r = T_FN(arclen_u_of)(tab, e, sc);
        if (rem == T_L) T_O(storeu)(u + i, r);
        else T_O(store_partial)(u + i, r, rem);
    }
}

/* Length at u's pieces for one vector of u: their tau (exact, as in the curve kernel) and row
 * offsets, from the u grid (cell j = tau 2^ulog, below 2^ulog at tau = 1; NaN: 0, the first piece)
 * with a flagged cell's by the search: the same piece either way. */
static inline T_V T_FN(arclen_at_pieces)(const T_TAB *TMK_RESTRICT tab, T_V uv, size_t off[T_L])
{
    const T_V tau = T_FN(spline_t)(uv, T_O(set1)(tab->nseg_down), T_O(set1)(tab->last_down), 1, off);
    const T_V ucells = T_O(set1)(tab->ucells), ujmax = T_O(set1)(tab->ucells - (T_S)1);
    T_S tb[T_L];
    T_O(storeu)(tb, tau);
    size_t col[T_L], seg[T_L];
    T_O(trunc_offsets)(T_O(min_sel)(ujmax, T_O(max_sel)(T_O(mul)(tau, ucells), T_O(set1)((T_S)0))), 1, col);
    uint32_t cw[T_L], any = 0;
    for (size_t l = 0; l < T_L; l++) { /* (row p + 1 exists: the sentinel follows the last piece) */
        const uint32_t c = cw[l] = tab->ugrid[(off[l] << tab->ulog) + col[l]];
        const size_t p = c & TMK_ARCLEN_UCELL_P;
        any |= c, seg[l] = off[l];
        const size_t nx = (size_t)(c >> 30) & (size_t)(tb[l] >= tab->rows[(p + 1) * T_AW + T_OA]); /* (bit 30) */
        off[l] = (p + nx) * T_AW;
    }
    if (any & TMK_ARCLEN_CELL_SEARCH)
        for (size_t l = 0; l < T_L; l++)
            if (cw[l] & TMK_ARCLEN_CELL_SEARCH) off[l] = T_FN(arclen_piece_at)(tab, seg[l], tb[l]) * T_AW;
    return tau;
}

/* L is taken at the u given, but for the rounding of x (2^-24 of the piece in float): tau - a is
 * exact (Sterbenz, or a = 0; a has few bits). (Double's Horner chains four vectors at a time, as
 * u at length's Newton steps go, took the same time: the core overlaps them already.) */
static TMK_ARCLEN_AT_SIG(T_FN(arclen_at), T_S, T_TAB)
{
    const T_V mone = T_O(set1)((T_S)-1), uinv = T_O(set1)(tab->unit_inv);
    for (size_t i = 0; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        size_t off[T_L];
        const T_V tau = T_FN(arclen_at_pieces)(tab, T_FN(load_u)(u + i, rem), off);
        T_V e[T_AW];
        T_FN(arclen_rows)(tab->rows, off, 0, 1, e);
        T_FN(arclen_rows)(tab->rows, off, T_OP / 4, T_AW / 4, e);
        const T_V x = T_O(fma)(T_O(sub)(tau, e[T_OA]), e[T_OA + 1], mone);
        T_V pv;
        T_FN(arclen_poly)(e, 0, &x, &pv, NULL, 1);
        const T_V r = T_O(mul)(T_O(add)(e[0], pv), uinv);
        if (rem == T_L) T_O(storeu)(s + i, r);
        else T_O(store_partial)(s + i, r, rem);
    }
}

static TMK_ARCLEN_U_SIG(T_FN(arclen_u), T_S, T_TAB)
{
    for (size_t i = 0; i < n; i += T_ARCLEN_BLOCK)
        T_FN(arclen_u_block)(tab, s + i, u + i, n - i < T_ARCLEN_BLOCK ? n - i : T_ARCLEN_BLOCK, T_O(set1)(tab->unit));
}

/* Sampling's arc length of sample i, i step clamped to the length, as a lane forms it (i + l
 * exact: T_RUNS_MAX; through int64_t, a signed conversion, the ISAs' one instruction). */
static inline T_S T_FN(arclen_sample_s)(const T_TAB *TMK_RESTRICT tab, size_t i, T_S step)
{
    const T_S s = (T_S)(int64_t)i * step;
    return s < tab->length ? s : tab->length;
}
/* The same for samples i .. i + T_L - 1, unclamped (iota: 0, 1, ...; vstep: step): each lane's
 * (i + l) step, i converted as above. */
static inline T_V T_FN(arclen_sample_sv)(size_t i, T_V iota, T_V vstep)
{
    return T_O(mul)(T_O(add)(T_O(set1)((T_S)(int64_t)i), iota), vstep);
}

/* The first sample i in [lo, n] whose arc length is >= c (n if none; lo <= n), without a
 * branch: the answer is floor(r) or floor(r) + 1, r = c / step (the step exceeds the rounding of
 * i step: n < 2^24 in float, T_RUNS_MAX), and q, r rounded to double, has floor(r) <= floor(q) <=
 * floor(r) + 1 (the integers below T_RUNS_MAX are doubles), so the answer lies in (w, w + 3]
 * for w = floor(q) - 2 (or at lo), where counting the samples below c finds it. The search after
 * the count is a guard: it runs only if that argument fails. */
static inline size_t T_FN(arclen_first_at)(const T_TAB *TMK_RESTRICT tab, T_S c, T_S step, size_t lo, size_t n)
{
    const double q = (double)c / (double)step;
    const size_t top = !(q > 0.0) ? 0 : q >= (double)n ? n : (size_t)q, w = top >= lo + 2 ? top - 2 : lo;
    size_t cnt = 0;
    for (size_t j = 0; j < 4; j++) cnt += (size_t)((w + j < n) & (T_FN(arclen_sample_s)(tab, w + j, step) < c));
    size_t k = w + cnt;
    if (!((cnt > 0 || w == lo) && cnt < 4)) {
        while (k > lo && T_FN(arclen_sample_s)(tab, k - 1, step) >= c) k--;
        while (k < n && T_FN(arclen_sample_s)(tab, k, step) < c) k++;
    }
    return k;
}

/* Sampling with many samples a piece, piece by piece (instead of a grid look-up and a transpose
 * a vector): a piece's samples are a run of consecutive i (the arc lengths grow with i), its row
 * is broadcast to every lane, and a vector covers T_L of its samples. The lanes past the run,
 * and the one vector of an empty run, store into the next samples' slots (ub has T_L to spare),
 * which the next pieces overwrite: no branch on a run's length. A sample gets the same bits as
 * through arclen_u_block (arclen_u_of on the same piece, the one whose cum is the last <= s, and
 * the same arc length). *pp, *pf and *pg carry piece p, its first sample and the next piece's
 * from block to block. */
static inline void T_FN(arclen_u_runs)(const T_TAB *TMK_RESTRICT tab, T_S step, size_t nout, size_t i0,
                                       size_t cnt, T_S *ub, size_t *pp, size_t *pf, size_t *pg)
{
    const T_V vstep = T_O(set1)(step), iota = T_O(iota)(), one = T_O(set1)((T_S)1);
    const size_t iend = i0 + cnt;
    size_t p = *pp, f = *pf, g = *pg;
    for (;;) {
        const T_S *row = tab->rows + p * T_AW;
        T_V e[4 * T_UCH];
        for (size_t k = 0; k < 4 * T_UCH; k++) e[k] = T_O(set1)(row[k]);
        const size_t b = g < iend ? g : iend;
        size_t i = f > i0 ? f : i0;
        do {
            if (T_NEWTON && i + T_UG * T_L <= b) { /* a group of T_UG vectors on this row (es = 0) */
                T_V sc[T_UG], r[T_UG];
                for (int v = 0; v < T_UG; v++)
                    sc[v] = T_FN(arclen_clamp)(tab, T_FN(arclen_sample_sv)(i + (size_t)v * T_L, iota, vstep), one);
                T_FN(arclen_u_of_n)(tab, e, 0, sc, r, T_UG);
                for (int v = 0; v < T_UG; v++) T_O(storeu)(ub + (i - i0) + (size_t)v * T_L, r[v]);
                i += T_UG * T_L;
                continue;
            }
            const T_V sc = T_FN(arclen_clamp)(tab, T_FN(arclen_sample_sv)(i, iota, vstep), one);
            T_O(storeu)(ub + (i - i0), T_FN(arclen_u_of)(tab, e, sc));
            i += T_L;
        } while (i < b);
        if (g >= iend || p + 1 >= tab->npieces) break;
        p++, f = g;
        g = p + 1 < tab->npieces ? T_FN(arclen_first_at)(tab, tab->rows[(p + 1) * T_AW], step, f, nout) : nout;
    }
    *pp = p, *pf = f, *pg = g;
}

/* Blocks of T_ARCLEN_BLOCK arc lengths on the stack (a multiple of every T_L), their u, then the
 * curve kernel at those; the first sample is at u = 0 and the last at u = nseg exactly. The u
 * come piece by piece (arclen_u_runs) where there are at least T_RUNS_PER samples a piece (fewer,
 * and the pieces' own cost is more than the grid's), else by the grid (arclen_u_block). */
#define T_RUNS_PER 8
#define T_RUNS_MAX_f32 ((uint64_t)1 << 24)
#define T_RUNS_MAX_f64 ((uint64_t)1 << 32)
#define T_RUNS_MAX TMK_XCAT(T_RUNS_MAX_, T_SFX)
static TMK_ARCLEN_SAMPLE_SIG(T_FN(arclen_sample), T_S, T_TAB)
{
    T_S ub[T_ARCLEN_BLOCK + T_L];
    const T_S step = tab->length / (T_S)(nout - 1);
    const T_V vstep = T_O(set1)(step), iota = T_O(iota)();
    const int runs = tab->npieces > 0 && nout / T_RUNS_PER >= tab->npieces && (uint64_t)nout + T_L <= T_RUNS_MAX &&
                     step > (T_S)0 && step - step == (T_S)0;
    size_t p = 0, f = 0, g = runs && tab->npieces > 1 ? T_FN(arclen_first_at)(tab, tab->rows[T_AW], step, 0, nout) : nout;
    for (size_t i0 = 0; i0 < nout; i0 += T_ARCLEN_BLOCK) {
        const size_t cnt = nout - i0 < T_ARCLEN_BLOCK ? nout - i0 : T_ARCLEN_BLOCK;
        if (runs) {
            T_FN(arclen_u_runs)(tab, step, nout, i0, cnt, ub, &p, &f, &g);
        } else {
            for (size_t j = 0; j < cnt; j += T_L) /* (ub has room: cnt <= T_ARCLEN_BLOCK) */
                T_O(storeu)(ub + j, T_FN(arclen_sample_sv)(i0 + j, iota, vstep));
            T_FN(arclen_u_block)(tab, ub, ub, cnt, T_O(set1)((T_S)1)); /* (ub: in the table's unit) */
        }
        if (i0 == 0) ub[0] = (T_S)0;
        if (i0 + cnt == nout) ub[cnt - 1] = tab->nseg_down;
        T_S *o[3] = {NULL, NULL, NULL};
        for (int k = 0; k <= nderiv; k++) o[k] = out[k] + i0 * out_stride;
        T_FN(curve)(coeffs, dim, tab->nseg_down, tab->last_down, ub, cnt, nderiv, o, out_stride);
    }
}
#undef T_RUNS_MAX
#undef T_RUNS_MAX_f64
#undef T_RUNS_MAX_f32
#undef T_RUNS_PER
#undef T_ARCLEN_BLOCK

#undef T_UG
#undef T_UCH
#undef T_HAS_CELLS
#undef T_TINY
#undef T_TINY_f64
#undef T_TINY_f32
#undef T_CELL
#undef T_TAB
#undef T_OA
#undef T_OQ
#undef T_OP
#undef T_AW
#undef T_NEWTON
#undef T_DQ
#undef T_DP
