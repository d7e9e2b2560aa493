/* reference.c -- the literal t*M*k^T in plain scalar float, the yardstick; never vectorized. */
#include "internal.h"

/* meson compiles this file with -fno-tree-vectorize (GCC); the pragma covers clang. */
#if defined(__clang__)
#define TMK_NO_VECTORIZE _Pragma("clang loop vectorize(disable) interleave(disable)")
#else
#define TMK_NO_VECTORIZE
#endif

void tmk_reference_kernel(const float *TMK_RESTRICT mf, const float *t, const float *k0,
                          const float *k1, const float *k2, const float *k3, float *out, size_t n)
{
    TMK_NO_VECTORIZE
    for (size_t i = 0; i < n; i++) {
        const float p[4] = {t[i] * t[i] * t[i], t[i] * t[i], t[i], 1.0f};
        const float k[4] = {k0[i], k1[i], k2[i], k3[i]};
        float w[4];
        for (int j = 0; j < 4; j++)
            w[j] = p[0] * mf[j] + p[1] * mf[4 + j] + p[2] * mf[8 + j] + p[3] * mf[12 + j];
        out[i] = w[0] * k[0] + w[1] * k[1] + w[2] * k[2] + w[3] * k[3];
    }
}
