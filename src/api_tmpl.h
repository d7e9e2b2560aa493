/* api_tmpl.h -- the entry points of one element type; api.c includes it for float and for double. */
/* Parameter: T_SFX, f32 or f64; everything else follows from it. */

#define T_CAT_(a, b) a##_##b
#define T_CAT(a, b) T_CAT_(a, b)
#define T_S TMK_ELEM(T_SFX)
#define T_KNOTS TMK_KNOTS(T_SFX)
#define T_API(name) T_CAT(tmk_##name, T_SFX)
#define T_K(name) T_CAT(name, T_SFX)
#define T_PART_TYPE T_CAT(tmk_kernels, T_CAT(T_SFX, part))
#define T_PART(kt) ((kt)->T_SFX)

/* The active ISA's kernels of this element type and the basis rounded into mf, or NULL when
 * TMK_ISA named an ISA that cannot run here (the call then returns TMK_ERR_UNSUPPORTED). */
static const T_PART_TYPE *T_K(ready)(const tmk_basis *m, T_S mf[16])
{
    const tmk_kernels *kt = tmk_active_kernels();
    if (kt->isa == TMK_ISA_COUNT) return NULL;
    T_K(tmk_basis_round)(m, mf);
    return T_PART(kt);
}

tmk_status T_API(eval_reference)(const tmk_basis *m, const T_S *t, T_KNOTS knots, T_S *out,
                                 size_t n)
{
    if (n == 0) return TMK_OK;
    tmk_status s = check_single(m, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n,
                                sizeof(T_S));
    if (s != TMK_OK) return s;
    T_S mf[16];
    T_K(tmk_basis_round)(m, mf);
    T_CAT(tmk_reference_kernel, T_SFX)(mf, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n);
    return TMK_OK;
}

tmk_status T_API(eval)(const tmk_basis *m, const T_S *t, T_KNOTS knots, T_S *out, size_t n)
{
    if (n == 0) return TMK_OK;
    tmk_status s = check_single(m, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n,
                                sizeof(T_S));
    if (s != TMK_OK) return s;
    T_S mf[16];
    const T_PART_TYPE *kp = T_K(ready)(m, mf);
    if (!kp) return TMK_ERR_UNSUPPORTED;
    kp->direct[tmk_call_kind(m, n, 1)](mf, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n);
    return TMK_OK;
}

tmk_status T_API(eval_batched)(const tmk_basis *m, const T_S *t, const T_KNOTS *channels,
                               T_S *const *out, size_t nchannels, size_t n)
{
    if (n == 0 || nchannels == 0) return TMK_OK;
    if (!m || !t || !channels || !out) return TMK_ERR_NULL;
    if (n > PTRDIFF_MAX / sizeof(T_S) || nchannels > PTRDIFF_MAX / sizeof(T_KNOTS))
        return TMK_ERR_SIZE;
    /* The checks cost as much as a few hundred samples if done pair by pair, so take the common
     * layouts fast: the span of all inputs (found while looking for NULLs) lets an output that lies
     * outside it pass in two compares, and outputs in increasing order are disjoint when each
     * starts past the end of the one before. Anything else gets the exact pairwise test. */
    uintptr_t lo = (uintptr_t)t, hi = (uintptr_t)t;
    for (size_t c = 0; c < nchannels; c++) {
        if (!out[c]) return TMK_ERR_NULL;
        for (int j = 0; j < 4; j++) {
            const uintptr_t k = (uintptr_t)channels[c].k[j];
            if (!k) return TMK_ERR_NULL;
            lo = k < lo ? k : lo;
            hi = k > hi ? k : hi;
        }
    }
    const size_t len = n * sizeof(T_S);
    int outs_sorted = 1;
    for (size_t c = 0; c < nchannels; c++) {
        const uintptr_t o = (uintptr_t)out[c];
        if (c > 0 && o < (uintptr_t)out[c - 1] + len) outs_sorted = 0;
        if (o + len <= lo || o >= hi + len) continue; /* apart from every input */
        if (ranges_meet(out[c], t, len)) return TMK_ERR_OVERLAP;
        for (size_t d = 0; d < nchannels; d++)
            for (int j = 0; j < 4; j++) {
                const T_S *k = channels[d].k[j];
                if (d == c ? bad_overlap(out[c], k, len) : ranges_meet(out[c], k, len))
                    return TMK_ERR_OVERLAP;
            }
    }
    if (!outs_sorted)
        for (size_t c = 0; c < nchannels; c++)
            for (size_t d = c + 1; d < nchannels; d++)
                if (ranges_meet(out[c], out[d], len)) return TMK_ERR_OVERLAP;
    T_S mf[16];
    const T_PART_TYPE *kp = T_K(ready)(m, mf);
    if (!kp) return TMK_ERR_UNSUPPORTED;
    kp->batched[tmk_call_kind(m, work(n, nchannels), nchannels)](mf, t, channels, out, nchannels, n);
    return TMK_OK;
}

tmk_status T_API(eval_lut)(const tmk_lut *lut, const T_S *t, T_KNOTS knots, T_S *out, size_t n)
{
    if (n == 0) return TMK_OK;
    tmk_status s = check_single(lut, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n,
                                sizeof(T_S));
    if (s != TMK_OK) return s;
    const tmk_kernels *kt = tmk_active_kernels();
    if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;
    T_PART(kt)->lut(T_K(tmk_lut_rows)(lut), lut->entries, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3],
                 out, n);
    return TMK_OK;
}

tmk_status T_API(spline_eval)(const tmk_basis *m, size_t step, const T_S *points, size_t npoints,
                              const T_S *u, T_S *out, size_t n)
{
    if (n == 0) return TMK_OK;
    if (!m || !points || !u || !out) return TMK_ERR_NULL;
    size_t nseg;
    tmk_status s = spline_shape(npoints, step, sizeof(T_S), &nseg);
    if (s != TMK_OK) return s;
    if (n > PTRDIFF_MAX / sizeof(T_S)) return TMK_ERR_SIZE;
    const size_t len = n * sizeof(T_S);
    if (bad_overlap(out, u, len) || spans_meet(out, len, points, npoints * sizeof(T_S)))
        return TMK_ERR_OVERLAP;
    T_S mf[16];
    const T_PART_TYPE *kp = T_K(ready)(m, mf);
    if (!kp) return TMK_ERR_UNSUPPORTED;
    kp->spline[tmk_call_kind(m, n, 1)](mf, step, points, T_K(tmk_round_down)(nseg), T_K(tmk_round_down)(nseg - 1), u, out, n);
    return TMK_OK;
}

tmk_status T_API(spline_eval_batched)(const tmk_basis *m, size_t step, const T_S *const *points,
                                      size_t npoints, const T_S *u, T_S *const *out,
                                      size_t nchannels, size_t n)
{
    if (n == 0 || nchannels == 0) return TMK_OK;
    if (!m || !points || !u || !out) return TMK_ERR_NULL;
    size_t nseg;
    tmk_status s = spline_shape(npoints, step, sizeof(T_S), &nseg);
    if (s != TMK_OK) return s;
    if (n > PTRDIFF_MAX / sizeof(T_S) || nchannels > PTRDIFF_MAX / sizeof(T_S *)) return TMK_ERR_SIZE;
    for (size_t c = 0; c < nchannels; c++)
        if (!points[c] || !out[c]) return TMK_ERR_NULL;
    const size_t len = n * sizeof(T_S), plen = npoints * sizeof(T_S);
    for (size_t c = 0; c < nchannels; c++) {
        if (ranges_meet(out[c], u, len)) return TMK_ERR_OVERLAP;
        for (size_t d = 0; d < nchannels; d++) {
            if (spans_meet(out[c], len, points[d], plen)) return TMK_ERR_OVERLAP;
            if (d > c && ranges_meet(out[c], out[d], len)) return TMK_ERR_OVERLAP;
        }
    }
    T_S mf[16];
    const T_PART_TYPE *kp = T_K(ready)(m, mf);
    if (!kp) return TMK_ERR_UNSUPPORTED;
    kp->spline_batched[tmk_call_kind(m, work(n, nchannels), nchannels)](mf, step, points, T_K(tmk_round_down)(nseg), T_K(tmk_round_down)(nseg - 1), u,
                            out, nchannels, n);
    return TMK_OK;
}

tmk_status T_API(spline_sample)(const tmk_basis *m, size_t step, const T_S *points, size_t npoints,
                                size_t per_segment, T_S *out, size_t nout)
{
    if (nout == 0) return TMK_OK;
    if (!m || !points || !out) return TMK_ERR_NULL;
    size_t nseg;
    tmk_status s = spline_shape(npoints, step, sizeof(T_S), &nseg);
    if (s != TMK_OK) return s;
    /* per_segment is bounded so that j stays exact in T_S (t = j * (1/per_segment)). */
    if (per_segment == 0 || per_segment > T_CAT(TMK_SAMPLE_MAX, T_SFX) || nseg > (SIZE_MAX - 1) / per_segment ||
        nout != nseg * per_segment + 1 || nout > PTRDIFF_MAX / sizeof(T_S))
        return TMK_ERR_SIZE;
    if (spans_meet(out, nout * sizeof(T_S), points, npoints * sizeof(T_S))) return TMK_ERR_OVERLAP;
    T_S mf[16];
    const T_PART_TYPE *kp = T_K(ready)(m, mf);
    if (!kp) return TMK_ERR_UNSUPPORTED;
    kp->sample(mf, step, points, nseg, per_segment, out);
    return TMK_OK;
}

#undef T_K
#undef T_PART
#undef T_PART_TYPE
#undef T_API
#undef T_KNOTS
#undef T_S
#undef T_CAT
#undef T_CAT_
