/* reference.c -- the literal t*M*k^T in plain scalar code, the yardstick; never vectorized. */
#include "internal.h"

/* meson compiles this file with -fno-tree-vectorize (GCC); the pragma covers clang. */
#if defined(__clang__)
#define TMK_NO_VECTORIZE _Pragma("clang loop vectorize(disable) interleave(disable)")
#else
#define TMK_NO_VECTORIZE
#endif

/* [t^3 t^2 t 1] built in S, times M (already rounded to S), dotted with the knots, as written. */
#define TMK_REFERENCE(name, S)                                                                 \
    TMK_DIRECT_SIG(name, S)                                                                    \
    {                                                                                          \
        TMK_NO_VECTORIZE                                                                       \
        for (size_t i = 0; i < n; i++) {                                                       \
            const S p[4] = {t[i] * t[i] * t[i], t[i] * t[i], t[i], (S)1};                      \
            const S k[4] = {k0[i], k1[i], k2[i], k3[i]};                                       \
            S w[4];                                                                            \
            for (int j = 0; j < 4; j++)                                                        \
                w[j] = p[0] * mf[j] + p[1] * mf[4 + j] + p[2] * mf[8 + j] + p[3] * mf[12 + j]; \
            out[i] = w[0] * k[0] + w[1] * k[1] + w[2] * k[2] + w[3] * k[3];                    \
        }                                                                                      \
    }

TMK_DIRECT_SIG(tmk_reference_kernel_f32, float);
TMK_DIRECT_SIG(tmk_reference_kernel_f64, double);
TMK_REFERENCE(tmk_reference_kernel_f32, float)
TMK_REFERENCE(tmk_reference_kernel_f64, double)
