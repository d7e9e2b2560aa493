/* body_tmpl.h -- every strategy's loop, written once; body.h includes it once per element type. */
/* Parameters (defined by body.h before each inclusion): T_S the element type, T_V its vector
 * type, T_L the lanes, T_O(op) the op name for this type (vf_op or vd_op), T_SFX f32 or f64,
 * T_STREAM whether the ISA has non-temporal stores for this type, T_KNOTS the knots struct,
 * T_BATCH_UNROLL how many vectors of weights the batched loop keeps in registers. */

#define T_CAT3_(a, b, c) tmk_##a##_##b##_##c
#define T_CAT3(a, b, c) T_CAT3_(a, b, c)
#define T_FN(name) T_CAT3(name, T_SFX, TMK_SUFFIX)

/* The basis broadcast once per call. */
typedef struct T_FN(mat) { T_V m[16]; } T_FN(mat);

static inline T_FN(mat) T_FN(load_mat)(const T_S *TMK_RESTRICT mf)
{
    T_FN(mat) r;
    for (int i = 0; i < 16; i++) r.m[i] = T_O(set1)(mf[i]);
    return r;
}

/* Weights w_j = ((M0j t + M1j) t + M2j) t + M3j by Horner: 12 multiply-adds, and Horner's error is
 * bounded by the sum of |terms| the contract is stated in. */
static inline void T_FN(weights)(const T_FN(mat) *M, T_V t, T_V w[4])
{
    for (int j = 0; j < 4; j++)
        w[j] = T_O(fma)(T_O(fma)(T_O(fma)(M->m[j], t, M->m[4 + j]), t, M->m[8 + j]), t, M->m[12 + j]);
}

/* w . k in one fixed order, shared by every strategy so batched equals direct bit for bit. */
static inline T_V T_FN(dot)(const T_V w[4], T_V k0, T_V k1, T_V k2, T_V k3)
{
    return T_O(fma)(w[3], k3, T_O(fma)(w[2], k2, T_O(fma)(w[1], k1, T_O(mul)(w[0], k0))));
}

static inline T_V T_FN(direct1)(const T_FN(mat) *M, T_V t, T_V k0, T_V k1, T_V k2, T_V k3)
{
    T_V w[4];
    T_FN(weights)(M, t, w);
    return T_FN(dot)(w, k0, k1, k2, k3);
}

#define T_DIRECT_AT(i)                                                                        \
    T_FN(direct1)(&M, T_O(loadu)(t + (i)), T_O(loadu)(k0 + (i)), T_O(loadu)(k1 + (i)),         \
                  T_O(loadu)(k2 + (i)), T_O(loadu)(k3 + (i)))

/* The partial vector at the start of the arrays (rem < T_L samples): masked or buffered, never
 * past rem. */
static inline void T_FN(direct_part)(const T_FN(mat) *M, const T_S *t, const T_S *k0,
                                     const T_S *k1, const T_S *k2, const T_S *k3, T_S *out,
                                     size_t rem)
{
    T_V r = T_FN(direct1)(M, T_O(load_partial)(t, rem), T_O(load_partial)(k0, rem),
                          T_O(load_partial)(k1, rem), T_O(load_partial)(k2, rem),
                          T_O(load_partial)(k3, rem));
    T_O(store_partial)(out, r, rem);
}

TMK_DIRECT_SIG(T_FN(direct), T_S)
{
    const T_FN(mat) M = T_FN(load_mat)(mf);
    size_t i = 0;
#if T_STREAM
    /* Far past the last-level cache the output is only written back to memory: non-temporal
     * stores skip the read-for-ownership. They need an aligned address, so peel a head first. */
    if (n >= TMK_STREAM_MIN_N && ((uintptr_t)out % sizeof(T_S)) == 0) {
        const uintptr_t vbytes = T_L * sizeof(T_S);
        size_t head = (size_t)((vbytes - (uintptr_t)out % vbytes) % vbytes) / sizeof(T_S);
        if (head) {
            T_FN(direct_part)(&M, t, k0, k1, k2, k3, out, head);
            i = head;
        }
        for (; i + 2 * T_L <= n; i += 2 * T_L) {
            T_V r0 = T_DIRECT_AT(i), r1 = T_DIRECT_AT(i + T_L);
            T_O(stream)(out + i, r0);
            T_O(stream)(out + i + T_L, r1);
        }
        T_O(stream_fence)();
    }
#endif
    for (; i + 4 * T_L <= n; i += 4 * T_L) {
        T_V r0 = T_DIRECT_AT(i), r1 = T_DIRECT_AT(i + T_L);
        T_V r2 = T_DIRECT_AT(i + 2 * T_L), r3 = T_DIRECT_AT(i + 3 * T_L);
        T_O(storeu)(out + i, r0);
        T_O(storeu)(out + i + T_L, r1);
        T_O(storeu)(out + i + 2 * T_L, r2);
        T_O(storeu)(out + i + 3 * T_L, r3);
    }
    for (; i + T_L <= n; i += T_L) T_O(storeu)(out + i, T_DIRECT_AT(i));
    if (i < n) T_FN(direct_part)(&M, t + i, k0 + i, k1 + i, k2 + i, k3 + i, out + i, n - i);
}
#undef T_DIRECT_AT

/* Batched: the weights of T_BATCH_UNROLL vectors of samples stay in registers while every
 * channel uses them (the ISA header picks the unroll its register file affords). */
TMK_BATCHED_SIG(T_FN(batched), T_S, T_KNOTS)
{
    enum { U = T_BATCH_UNROLL };
    const T_FN(mat) M = T_FN(load_mat)(mf);
    size_t i = 0;
    for (; i + U * T_L <= n; i += U * T_L) {
        T_V w[U][4];
        for (int u = 0; u < U; u++) T_FN(weights)(&M, T_O(loadu)(t + i + u * T_L), w[u]);
        for (size_t c = 0; c < nchannels; c++) {
            const T_S *const *k = channels[c].k;
            T_S *o = out[c];
            T_V r[U];
            for (int u = 0; u < U; u++) {
                const size_t j = i + u * T_L;
                r[u] = T_FN(dot)(w[u], T_O(loadu)(k[0] + j), T_O(loadu)(k[1] + j),
                                 T_O(loadu)(k[2] + j), T_O(loadu)(k[3] + j));
            }
            for (int u = 0; u < U; u++) T_O(storeu)(o + i + u * T_L, r[u]);
        }
    }
    for (; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        T_V w[4];
        T_FN(weights)(&M, T_O(load_partial)(t + i, rem), w);
        for (size_t c = 0; c < nchannels; c++) {
            const T_S *const *k = channels[c].k;
            T_V r = T_FN(dot)(w, T_O(load_partial)(k[0] + i, rem), T_O(load_partial)(k[1] + i, rem),
                              T_O(load_partial)(k[2] + i, rem), T_O(load_partial)(k[3] + i, rem));
            T_O(store_partial)(out[c] + i, r, rem);
        }
    }
}

/* Table: clamp t to [0,1] keeping NaN, find the row below, lerp each weight with the stored
 * difference to the next row, dot with the knots. The index is computed from a copy in which NaN
 * became 0, so no t can address outside the table; the fraction keeps NaN, so NaN t gives NaN. */
static inline T_V T_FN(lut1)(const T_S *TMK_RESTRICT rows, T_V e1, T_V e2, T_V t, T_V k0, T_V k1,
                             T_V k2, T_V k3)
{
    const T_V zero = T_O(set1)(0), one = T_O(set1)(1);
    T_V x = T_O(mul)(T_O(min_sel)(one, T_O(max_sel)(zero, t)), e1); /* NaN stays NaN */
    T_V xi = T_O(min_sel)(T_O(max_sel)(x, zero), e2);               /* NaN becomes 0 */
    T_V r[8];
    T_V f = T_O(sub)(x, T_O(lut_fetch)(rows, xi, r));
    T_V w[4];
    for (int j = 0; j < 4; j++) w[j] = T_O(fma)(f, r[4 + j], r[j]);
    return T_FN(dot)(w, k0, k1, k2, k3);
}

TMK_LUT_SIG(T_FN(lut), T_S)
{
    /* entries <= 2^20, so both are exact in either type. */
    const T_V e1 = T_O(set1)((T_S)(entries - 1)), e2 = T_O(set1)((T_S)(entries - 2));
    size_t i = 0;
    for (; i + 2 * T_L <= n; i += 2 * T_L) {
        const size_t j = i + T_L;
        T_V r0 = T_FN(lut1)(rows, e1, e2, T_O(loadu)(t + i), T_O(loadu)(k0 + i),
                            T_O(loadu)(k1 + i), T_O(loadu)(k2 + i), T_O(loadu)(k3 + i));
        T_V r1 = T_FN(lut1)(rows, e1, e2, T_O(loadu)(t + j), T_O(loadu)(k0 + j),
                            T_O(loadu)(k1 + j), T_O(loadu)(k2 + j), T_O(loadu)(k3 + j));
        T_O(storeu)(out + i, r0);
        T_O(storeu)(out + j, r1);
    }
    for (; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        T_V r = T_FN(lut1)(rows, e1, e2, T_O(load_partial)(t + i, rem),
                           T_O(load_partial)(k0 + i, rem), T_O(load_partial)(k1 + i, rem),
                           T_O(load_partial)(k2 + i, rem), T_O(load_partial)(k3 + i, rem));
        T_O(store_partial)(out + i, r, rem);
    }
}

/* Splines: u is clamped to [0, nseg] keeping NaN; the segment s = min(trunc(u), nseg - 1) comes
 * from a copy in which NaN became 0 (so no u can address outside points), and t = u - s is exact
 * because u and s are close. useg = nseg and ulast = nseg - 1, both rounded down to T_S by the
 * caller. */
static inline T_V T_FN(spline_t)(T_V u, T_V useg, T_V ulast, size_t step, size_t off[T_L])
{
    const T_V zero = T_O(set1)(0);
    T_V uc = T_O(min_sel)(useg, T_O(max_sel)(zero, u));  /* NaN stays NaN */
    T_V us = T_O(min_sel)(T_O(max_sel)(uc, zero), ulast); /* NaN becomes 0 */
    return T_O(sub)(uc, T_O(trunc_offsets)(us, step, off));
}

TMK_SPLINE_SIG(T_FN(spline), T_S)
{
    const T_FN(mat) M = T_FN(load_mat)(mf);
    const T_V useg = T_O(set1)(nseg_down), ulast = T_O(set1)(last_down);
    for (size_t i = 0; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        size_t off[T_L];
        T_V t = T_FN(spline_t)(T_O(load_partial)(u + i, rem), useg, ulast, step, off);
        T_V k[4];
        T_O(fetch4)(points, off, k);
        T_V r = T_FN(direct1)(&M, t, k[0], k[1], k[2], k[3]);
        if (rem == T_L) T_O(storeu)(out + i, r);
        else T_O(store_partial)(out + i, r, rem);
    }
}

TMK_SPLINE_BATCHED_SIG(T_FN(spline_batched), T_S)
{
    const T_FN(mat) M = T_FN(load_mat)(mf);
    const T_V useg = T_O(set1)(nseg_down), ulast = T_O(set1)(last_down);
    for (size_t i = 0; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        size_t off[T_L];
        T_V w[4];
        T_FN(weights)(&M, T_FN(spline_t)(T_O(load_partial)(u + i, rem), useg, ulast, step, off), w);
        for (size_t c = 0; c < nchannels; c++) {
            T_V k[4];
            T_O(fetch4)(points[c], off, k);
            T_V r = T_FN(dot)(w, k[0], k[1], k[2], k[3]);
            if (rem == T_L) T_O(storeu)(out[c] + i, r);
            else T_O(store_partial)(out[c] + i, r, rem);
        }
    }
}

/* Uniform sampling: per segment the power-basis coefficients c_r = sum_j M_rj k_j once, then three
 * FMAs of Horner an output. t = j * (1/per_segment), with j exact (per_segment <= 2^24 in float). */
static inline void T_FN(coeffs)(const T_FN(mat) *M, const T_S *p, T_V c[4])
{
    const T_V k0 = T_O(set1)(p[0]), k1 = T_O(set1)(p[1]), k2 = T_O(set1)(p[2]), k3 = T_O(set1)(p[3]);
    for (int r = 0; r < 4; r++)
        c[r] = T_O(fma)(M->m[4 * r + 3], k3,
                        T_O(fma)(M->m[4 * r + 2], k2, T_O(fma)(M->m[4 * r + 1], k1, T_O(mul)(M->m[4 * r], k0))));
}

static inline T_V T_FN(horner)(const T_V c[4], T_V t)
{
    return T_O(fma)(T_O(fma)(T_O(fma)(c[0], t, c[1]), t, c[2]), t, c[3]);
}

TMK_SAMPLE_SIG(T_FN(sample), T_S)
{
    const T_FN(mat) M = T_FN(load_mat)(mf);
    const T_V inv = T_O(set1)((T_S)1 / (T_S)per_segment), iota = T_O(iota)();
    T_V c[4];
    for (size_t s = 0; s < nseg; s++) {
        T_FN(coeffs)(&M, points + s * step, c);
        T_S *o = out + s * per_segment;
        size_t j = 0;
        for (; j + T_L <= per_segment; j += T_L)
            T_O(storeu)(o + j, T_FN(horner)(c, T_O(mul)(T_O(add)(T_O(set1)((T_S)j), iota), inv)));
        if (j < per_segment)
            T_O(store_partial)(o + j, T_FN(horner)(c, T_O(mul)(T_O(add)(T_O(set1)((T_S)j), iota), inv)),
                               per_segment - j);
    }
    /* The curve's end, u = nseg: the last segment (nseg >= 1) at t = 1. */
    T_FN(coeffs)(&M, points + (nseg - 1) * step, c);
    T_O(store_partial)(out + nseg * per_segment, T_FN(horner)(c, T_O(set1)(1)), 1);
}

#undef T_FN
#undef T_CAT3
#undef T_CAT3_
