/* vec_model.h -- body.h's ops for one lane with C's fmaf/fma: the model the fused ISAs must equal bit for bit. */
#ifndef TMK_VEC_MODEL_H
#define TMK_VEC_MODEL_H
#include <math.h>
#include <stddef.h>
#include <stdint.h>

typedef float vf;
typedef double vd;
#define VF_LANES 1
#define VD_LANES 1
#define VF_FUSED 1
#define VF_HAS_STREAM 0
#define VD_HAS_STREAM 0
#define VF_ISA TMK_ISA_COUNT

#define TMK_MODEL_OPS(V, S, P, FMA)                                                            \
    static inline V P##loadu(const S *p) { return *p; }                                         \
    static inline V P##load1(const S *p) { return *p; }                                         \
    static inline void P##storeu(S *p, V v) { *p = v; }                                         \
    static inline V P##load_partial(const S *p, size_t n) { return n ? *p : (S)0; }             \
    static inline void P##store_partial(S *p, V v, size_t n) { if (n) *p = v; }                 \
    static inline V P##set1(S x) { return x; }                                                  \
    static inline V P##add(V a, V b) { return a + b; }                                          \
    static inline V P##sub(V a, V b) { return a - b; }                                          \
    static inline V P##mul(V a, V b) { return a * b; }                                          \
    static inline V P##div(V a, V b) { return a / b; }                                          \
    static inline V P##fma(V a, V b, V c) { return FMA(a, b, c); }                              \
    static inline V P##fnma(V a, V b, V c) { return FMA(-a, b, c); }                            \
    static inline V P##max_sel(V a, V b) { return a > b ? a : b; }                              \
    static inline V P##min_sel(V a, V b) { return a < b ? a : b; }                              \
    static inline V P##lut_fetch(const S *rows, V xf, V r[8])                                   \
    {                                                                                           \
        const int32_t i = (int32_t)xf;                                                          \
        for (int j = 0; j < 8; j++) r[j] = rows[(size_t)i * 8 + (size_t)j];                     \
        return (S)i;                                                                            \
    }                                                                                           \
    static inline V P##iota(void) { return (S)0; }                                              \
    static inline V P##trunc_offsets(V x, size_t step, size_t off[1])                           \
    {                                                                                           \
        const int32_t i = (int32_t)x;                                                           \
        off[0] = (size_t)i * step;                                                              \
        return (S)i;                                                                            \
    }                                                                                           \
    static inline void P##fetch4(const S *base, const size_t off[1], V k[4])                    \
    {                                                                                           \
        for (int j = 0; j < 4; j++) k[j] = base[off[0] + (size_t)j];                            \
    }

TMK_MODEL_OPS(vf, float, vf_, fmaf)
TMK_MODEL_OPS(vd, double, vd_, fma)

/* Quads of the curve kernels: four lanes of the same model. */
#define TMK_MODEL_QUAD(Q, S, P, FMA)                                                             \
    typedef struct Q { S v[4]; } Q;                                                              \
    static inline Q P##loadu(const S *p) { Q r; for (int i = 0; i < 4; i++) r.v[i] = p[i]; return r; } \
    static inline void P##storeu(S *p, Q a) { for (int i = 0; i < 4; i++) p[i] = a.v[i]; }      \
    static inline void P##store_n(S *p, Q a, size_t n) { for (size_t i = 0; i < n; i++) p[i] = a.v[i]; } \
    static inline Q P##set1(S x) { Q r; for (int i = 0; i < 4; i++) r.v[i] = x; return r; }    \
    static inline Q P##mul(Q a, Q b) { Q r; for (int i = 0; i < 4; i++) r.v[i] = a.v[i] * b.v[i]; return r; } \
    static inline Q P##fma(Q a, Q b, Q c) { Q r; for (int i = 0; i < 4; i++) r.v[i] = FMA(a.v[i], b.v[i], c.v[i]); return r; }
TMK_MODEL_QUAD(qf, float, qf_, fmaf)
TMK_MODEL_QUAD(qd, double, qd_, fma)

#endif
