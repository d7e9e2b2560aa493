/* body.h -- every strategy's loop, written once over the vector ops of one vec_<isa>.h header. */
/* The including file defines TMK_SUFFIX (the ISA's lowercase name) and includes its vec_<isa>.h
 * first; that header names its tmk_isa as VF_ISA. The ops used here are all the ISA headers
 * define: vf, VF_LANES, vf_loadu, vf_storeu,
 * vf_load_partial, vf_store_partial, vf_set1, vf_add, vf_sub, vf_mul, vf_fma (a*b+c, fused
 * exactly when VF_FUSED), vf_max_sel (a > b ? a : b), vf_min_sel (a < b ? a : b), vf_lut_fetch,
 * and VF_HAS_STREAM with vf_stream / vf_stream_fence. The body also compiles as C++, so that the
 * benchmark harness can instantiate it with a counting number type. Tails run the same vector
 * code on a partial vector, so a result never depends on where in the array its sample sits. */

#include "../src/internal.h"

#define TMK_CAT2(a, b) a##_##b
#define TMK_CAT(a, b) TMK_CAT2(a, b)
#define TMK_FN(name) TMK_CAT(tmk_##name, TMK_SUFFIX)

/* The basis broadcast once per call. */
typedef struct TMK_FN(mat) { vf m[16]; } TMK_FN(mat);

static inline TMK_FN(mat) TMK_FN(load_mat)(const float *TMK_RESTRICT mf)
{
    TMK_FN(mat) r;
    for (int i = 0; i < 16; i++) r.m[i] = vf_set1(mf[i]);
    return r;
}

/* Weights w_j = ((M0j t + M1j) t + M2j) t + M3j by Horner: 12 multiply-adds, and Horner's error is
 * bounded by the sum of |terms| the contract is stated in. */
static inline void TMK_FN(weights)(const TMK_FN(mat) *M, vf t, vf w[4])
{
    for (int j = 0; j < 4; j++)
        w[j] = vf_fma(vf_fma(vf_fma(M->m[j], t, M->m[4 + j]), t, M->m[8 + j]), t, M->m[12 + j]);
}

/* w . k in one fixed order, shared by every strategy so batched equals direct bit for bit. */
static inline vf TMK_FN(dot)(const vf w[4], vf k0, vf k1, vf k2, vf k3)
{
    return vf_fma(w[3], k3, vf_fma(w[2], k2, vf_fma(w[1], k1, vf_mul(w[0], k0))));
}

static inline vf TMK_FN(direct1)(const TMK_FN(mat) *M, vf t, vf k0, vf k1, vf k2, vf k3)
{
    vf w[4];
    TMK_FN(weights)(M, t, w);
    return TMK_FN(dot)(w, k0, k1, k2, k3);
}

#define TMK_DIRECT_AT(i)                                                                      \
    TMK_FN(direct1)(&M, vf_loadu(t + (i)), vf_loadu(k0 + (i)), vf_loadu(k1 + (i)),             \
                    vf_loadu(k2 + (i)), vf_loadu(k3 + (i)))

/* The partial vector at i (rem < VF_LANES samples): masked or buffered, never past n. */
static inline void TMK_FN(direct_part)(const TMK_FN(mat) *M, const float *t, const float *k0,
                                       const float *k1, const float *k2, const float *k3,
                                       float *out, size_t rem)
{
    vf r = TMK_FN(direct1)(M, vf_load_partial(t, rem), vf_load_partial(k0, rem),
                           vf_load_partial(k1, rem), vf_load_partial(k2, rem),
                           vf_load_partial(k3, rem));
    vf_store_partial(out, r, rem);
}

TMK_DIRECT_SIG(TMK_FN(direct))
{
    const TMK_FN(mat) M = TMK_FN(load_mat)(mf);
    size_t i = 0;
#if VF_HAS_STREAM
    /* Far past the last-level cache the output is only written back to memory: non-temporal
     * stores skip the read-for-ownership. They need an aligned address, so peel a head first. */
    if (n >= TMK_STREAM_MIN_N && ((uintptr_t)out % sizeof(float)) == 0) {
        const uintptr_t vbytes = VF_LANES * sizeof(float);
        size_t head = (size_t)((vbytes - (uintptr_t)out % vbytes) % vbytes) / sizeof(float);
        if (head) {
            TMK_FN(direct_part)(&M, t, k0, k1, k2, k3, out, head);
            i = head;
        }
        for (; i + 2 * VF_LANES <= n; i += 2 * VF_LANES) {
            vf r0 = TMK_DIRECT_AT(i), r1 = TMK_DIRECT_AT(i + VF_LANES);
            vf_stream(out + i, r0);
            vf_stream(out + i + VF_LANES, r1);
        }
        vf_stream_fence();
    }
#endif
    for (; i + 4 * VF_LANES <= n; i += 4 * VF_LANES) {
        vf r0 = TMK_DIRECT_AT(i), r1 = TMK_DIRECT_AT(i + VF_LANES);
        vf r2 = TMK_DIRECT_AT(i + 2 * VF_LANES), r3 = TMK_DIRECT_AT(i + 3 * VF_LANES);
        vf_storeu(out + i, r0);
        vf_storeu(out + i + VF_LANES, r1);
        vf_storeu(out + i + 2 * VF_LANES, r2);
        vf_storeu(out + i + 3 * VF_LANES, r3);
    }
    for (; i + VF_LANES <= n; i += VF_LANES) vf_storeu(out + i, TMK_DIRECT_AT(i));
    if (i < n) TMK_FN(direct_part)(&M, t + i, k0 + i, k1 + i, k2 + i, k3 + i, out + i, n - i);
}

/* Batched: the weights of a block of samples stay in registers while every channel uses them. */
TMK_BATCHED_SIG(TMK_FN(batched))
{
    const TMK_FN(mat) M = TMK_FN(load_mat)(mf);
    size_t i = 0;
    for (; i + 2 * VF_LANES <= n; i += 2 * VF_LANES) {
        vf wa[4], wb[4];
        TMK_FN(weights)(&M, vf_loadu(t + i), wa);
        TMK_FN(weights)(&M, vf_loadu(t + i + VF_LANES), wb);
        for (size_t c = 0; c < nchannels; c++) {
            const float *const *k = channels[c].k;
            const size_t j = i + VF_LANES;
            vf ra = TMK_FN(dot)(wa, vf_loadu(k[0] + i), vf_loadu(k[1] + i), vf_loadu(k[2] + i),
                                vf_loadu(k[3] + i));
            vf rb = TMK_FN(dot)(wb, vf_loadu(k[0] + j), vf_loadu(k[1] + j), vf_loadu(k[2] + j),
                                vf_loadu(k[3] + j));
            vf_storeu(out[c] + i, ra);
            vf_storeu(out[c] + j, rb);
        }
    }
    for (; i < n; i += VF_LANES) {
        const size_t rem = n - i < VF_LANES ? n - i : VF_LANES;
        vf w[4];
        TMK_FN(weights)(&M, vf_load_partial(t + i, rem), w);
        for (size_t c = 0; c < nchannels; c++) {
            const float *const *k = channels[c].k;
            vf r = TMK_FN(dot)(w, vf_load_partial(k[0] + i, rem), vf_load_partial(k[1] + i, rem),
                               vf_load_partial(k[2] + i, rem), vf_load_partial(k[3] + i, rem));
            vf_store_partial(out[c] + i, r, rem);
        }
    }
}

/* Table: clamp t to [0,1] keeping NaN, find the row below, lerp each weight with the stored
 * difference to the next row, dot with the knots. The index is computed from a copy in which NaN
 * became 0, so no t can address outside the table; the fraction keeps NaN, so NaN t gives NaN. */
static inline vf TMK_FN(lut1)(const float *TMK_RESTRICT rows, vf e1, vf e2, vf t, vf k0, vf k1,
                              vf k2, vf k3)
{
    const vf zero = vf_set1(0.0f), one = vf_set1(1.0f);
    vf x = vf_mul(vf_min_sel(one, vf_max_sel(zero, t)), e1); /* NaN stays NaN */
    vf xi = vf_min_sel(vf_max_sel(x, zero), e2);              /* NaN becomes 0 */
    vf r[8];
    vf f = vf_sub(x, vf_lut_fetch(rows, xi, r));
    vf w[4];
    for (int j = 0; j < 4; j++) w[j] = vf_fma(f, r[4 + j], r[j]);
    return TMK_FN(dot)(w, k0, k1, k2, k3);
}

TMK_LUT_SIG(TMK_FN(lut))
{
    /* entries <= 2^20, so both are exact in float. */
    const vf e1 = vf_set1((float)(entries - 1)), e2 = vf_set1((float)(entries - 2));
    size_t i = 0;
    for (; i + 2 * VF_LANES <= n; i += 2 * VF_LANES) {
        const size_t j = i + VF_LANES;
        vf r0 = TMK_FN(lut1)(rows, e1, e2, vf_loadu(t + i), vf_loadu(k0 + i), vf_loadu(k1 + i),
                             vf_loadu(k2 + i), vf_loadu(k3 + i));
        vf r1 = TMK_FN(lut1)(rows, e1, e2, vf_loadu(t + j), vf_loadu(k0 + j), vf_loadu(k1 + j),
                             vf_loadu(k2 + j), vf_loadu(k3 + j));
        vf_storeu(out + i, r0);
        vf_storeu(out + j, r1);
    }
    for (; i < n; i += VF_LANES) {
        const size_t rem = n - i < VF_LANES ? n - i : VF_LANES;
        vf r = TMK_FN(lut1)(rows, e1, e2, vf_load_partial(t + i, rem), vf_load_partial(k0 + i, rem),
                            vf_load_partial(k1 + i, rem), vf_load_partial(k2 + i, rem),
                            vf_load_partial(k3 + i, rem));
        vf_store_partial(out + i, r, rem);
    }
}

#ifndef TMK_BODY_NO_TABLE
const tmk_kernels TMK_CAT(tmk_kernels, TMK_SUFFIX) = {
    VF_ISA,
    TMK_FN(direct),
    TMK_FN(batched),
    TMK_FN(lut),
};
#endif
