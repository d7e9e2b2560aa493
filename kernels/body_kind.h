/* body_kind.h -- the direct, batched and spline loops of one kernel kind; body_tmpl.h includes it once per kind. */
/* Parameters (undefined again at the end of this file): K_NAME the kind's name, K_PREP(M, t, st) the per-sample work every channel shares
 * (weights, or just t), K_APPLY(M, st, k0, k1, k2, k3) the per-channel result, K_LOADK the
 * knots' full-vector load (load1 where each knot feeds one instruction, so it may fold). Direct is
 * K_APPLY(K_PREP(t)), so batched and spline results equal direct ones bit for bit. */

#define K_CAT_(a, b) a##_##b
#define K_CAT(a, b) K_CAT_(a, b)
#define K_FN(name) T_FN(K_CAT(name, K_NAME))

static inline T_V K_FN(one)(const T_FN(mat) *M, T_V t, T_V k0, T_V k1, T_V k2, T_V k3)
{
    T_FN(st) st;
    K_PREP(M, t, &st);
    return K_APPLY(M, &st, k0, k1, k2, k3);
}

#define K_AT(i)                                                                               \
    K_FN(one)(&M, T_O(loadu)(t + (i)), K_LOADK(k0 + (i)), K_LOADK(k1 + (i)), K_LOADK(k2 + (i)), \
              K_LOADK(k3 + (i)))

/* The partial vector at the start of the arrays (rem < T_L samples): masked or buffered, never
 * past rem. */
static inline void K_FN(direct_part)(const T_FN(mat) *M, const T_S *t, const T_S *k0,
                                     const T_S *k1, const T_S *k2, const T_S *k3, T_S *out,
                                     size_t rem)
{
    T_V r = K_FN(one)(M, T_O(load_partial)(t, rem), T_O(load_partial)(k0, rem),
                      T_O(load_partial)(k1, rem), T_O(load_partial)(k2, rem),
                      T_O(load_partial)(k3, rem));
    T_O(store_partial)(out, r, rem);
}

static TMK_DIRECT_SIG(K_FN(direct), T_S)
{
    T_MAT(M, mf);
    size_t i = 0;
#if T_STREAM
    /* Far past the last-level cache the output is only written back to memory: non-temporal
     * stores skip the read-for-ownership. They need an aligned address, so peel a head first. */
    if (n >= TMK_STREAM_MIN_N && ((uintptr_t)out % sizeof(T_S)) == 0) {
        const uintptr_t vbytes = T_L * sizeof(T_S);
        size_t head = (size_t)((vbytes - (uintptr_t)out % vbytes) % vbytes) / sizeof(T_S);
        if (head) {
            K_FN(direct_part)(&M, t, k0, k1, k2, k3, out, head);
            i = head;
        }
        TMK_STATIC_ASSERT(TMK_UNROLL_DIRECT_STREAM == 2, "the streaming loop is written out for 2 vectors");
        for (; i + TMK_UNROLL_DIRECT_STREAM * T_L <= n; i += TMK_UNROLL_DIRECT_STREAM * T_L) {
            T_V r0 = K_AT(i), r1 = K_AT(i + T_L);
            T_O(stream)(out + i, r0);
            T_O(stream)(out + i + T_L, r1);
        }
        T_O(stream_fence)();
    }
#endif
    TMK_STATIC_ASSERT(TMK_UNROLL_DIRECT == 4, "the direct loop is written out for 4 vectors");
    for (; i + TMK_UNROLL_DIRECT * T_L <= n; i += TMK_UNROLL_DIRECT * T_L) {
#if T_PREP_AHEAD /* body.h: the four vectors' shared parts first, then the four results */
        T_FN(st) st[4];
        T_V r[4];
        for (int u = 0; u < 4; u++) K_PREP(&M, T_O(loadu)(t + i + u * T_L), &st[u]);
        for (int u = 0; u < 4; u++) {
            const size_t j = i + u * T_L;
            r[u] = K_APPLY(&M, &st[u], K_LOADK(k0 + j), K_LOADK(k1 + j), K_LOADK(k2 + j), K_LOADK(k3 + j));
        }
        for (int u = 0; u < 4; u++) T_O(storeu)(out + i + u * T_L, r[u]);
#else
        T_V r0 = K_AT(i), r1 = K_AT(i + T_L), r2 = K_AT(i + 2 * T_L), r3 = K_AT(i + 3 * T_L);
        T_O(storeu)(out + i, r0);
        T_O(storeu)(out + i + T_L, r1);
        T_O(storeu)(out + i + 2 * T_L, r2);
        T_O(storeu)(out + i + 3 * T_L, r3);
#endif
    }
    for (; i + T_L <= n; i += T_L) T_O(storeu)(out + i, K_AT(i));
    if (i < n) K_FN(direct_part)(&M, t + i, k0 + i, k1 + i, k2 + i, k3 + i, out + i, n - i);
}
#undef K_AT

/* Batched: the shared work of T_BATCH_UNROLL vectors of samples stays in registers while every
 * channel uses it (the ISA header picks the unroll its register file affords). One pass covers
 * samples i .. i + U T_L; `nt` (a constant where inlined) picks non-temporal stores. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void K_FN(batched_pass)(const T_FN(mat) *M, const T_S *t, const T_KNOTS *channels,
                                      T_S *const *out, size_t nchannels, size_t i, int nt)
{
    enum { U = T_BATCH_UNROLL };
    T_FN(st) st[U];
    for (int u = 0; u < U; u++) K_PREP(M, T_O(loadu)(t + i + u * T_L), &st[u]);
    for (size_t c = 0; c < nchannels; c++) {
        const T_S *const *k = channels[c].k;
        T_S *o = out[c];
        T_V r[U];
        for (int u = 0; u < U; u++) {
            const size_t j = i + u * T_L;
            r[u] = K_APPLY(M, &st[u], K_LOADK(k[0] + j), K_LOADK(k[1] + j), K_LOADK(k[2] + j),
                           K_LOADK(k[3] + j));
        }
#if T_STREAM
        if (nt) {
            for (int u = 0; u < U; u++) T_O(stream)(o + i + u * T_L, r[u]);
            continue;
        }
#endif
        for (int u = 0; u < U; u++) T_O(storeu)(o + i + u * T_L, r[u]);
    }
    (void)nt;
}

/* Samples i .. i + rem (rem <= T_L) of every channel, never touching memory past them. */
static inline void K_FN(batched_part)(const T_FN(mat) *M, const T_S *t, const T_KNOTS *channels,
                                      T_S *const *out, size_t nchannels, size_t i, size_t rem)
{
    T_FN(st) st;
    K_PREP(M, T_O(load_partial)(t + i, rem), &st);
    for (size_t c = 0; c < nchannels; c++) {
        const T_S *const *k = channels[c].k;
        T_V r = K_APPLY(M, &st, T_O(load_partial)(k[0] + i, rem), T_O(load_partial)(k[1] + i, rem),
                        T_O(load_partial)(k[2] + i, rem), T_O(load_partial)(k[3] + i, rem));
        T_O(store_partial)(out[c] + i, r, rem);
    }
}

static TMK_BATCHED_SIG(K_FN(batched), T_S, T_KNOTS)
{
    enum { U = T_BATCH_UNROLL };
    T_MAT(M, mf);
    size_t i = 0;
#if T_STREAM
    /* As in direct: far past the last-level cache, non-temporal stores skip the read-for-ownership
     * of every output line. The passes share one head, so every out[c] must sit at the same
     * distance from a vector boundary (arrays from one allocator usually do); else plain stores. */
    if (n >= U * T_L && n * nchannels >= TMK_STREAM_MIN_N) {
        const uintptr_t vbytes = T_L * sizeof(T_S), mis = (uintptr_t)out[0] % vbytes;
        int same = mis % sizeof(T_S) == 0;
        for (size_t c = 1; c < nchannels && same; c++) same = (uintptr_t)out[c] % vbytes == mis;
        if (same) {
            const size_t head = (size_t)((vbytes - mis) % vbytes) / sizeof(T_S);
            if (head) K_FN(batched_part)(&M, t, channels, out, nchannels, 0, head);
            for (i = head; i + U * T_L <= n; i += U * T_L)
                K_FN(batched_pass)(&M, t, channels, out, nchannels, i, 1);
            T_O(stream_fence)();
        }
    }
#endif
    for (; i + U * T_L <= n; i += U * T_L) K_FN(batched_pass)(&M, t, channels, out, nchannels, i, 0);
    for (; i < n; i += T_L) K_FN(batched_part)(&M, t, channels, out, nchannels, i, n - i < T_L ? n - i : T_L);
}

static TMK_SPLINE_SIG(K_FN(spline), T_S)
{
    T_MAT(M, mf);
    const T_V useg = T_O(set1)(nseg_down), ulast = T_O(set1)(last_down);
    for (size_t i = 0; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        size_t off[T_L];
        T_V t = T_FN(spline_t)(T_FN(load_u)(u + i, rem), useg, ulast, step, off);
        T_V k[4];
        T_O(fetch4)(points, off, k);
        T_V r = K_FN(one)(&M, t, k[0], k[1], k[2], k[3]);
        if (rem == T_L) T_O(storeu)(out + i, r);
        else T_O(store_partial)(out + i, r, rem);
    }
}

static TMK_SPLINE_BATCHED_SIG(K_FN(spline_batched), T_S)
{
    T_MAT(M, mf);
    const T_V useg = T_O(set1)(nseg_down), ulast = T_O(set1)(last_down);
    for (size_t i = 0; i < n; i += T_L) {
        const size_t rem = n - i < T_L ? n - i : T_L;
        size_t off[T_L];
        T_FN(st) st;
        K_PREP(&M, T_FN(spline_t_shared)(T_FN(load_u)(u + i, rem), useg, ulast, step, off), &st);
        for (size_t c = 0; c < nchannels; c++) {
            T_V k[4];
            T_O(fetch4)(points[c], off, k);
            T_V r = K_APPLY(&M, &st, k[0], k[1], k[2], k[3]);
            if (rem == T_L) T_O(storeu)(out[c] + i, r);
            else T_O(store_partial)(out[c] + i, r, rem);
        }
    }
}

#undef K_FN
#undef K_CAT
#undef K_CAT_
#undef K_NAME
#undef K_LOADK
#undef K_PREP
#undef K_APPLY
