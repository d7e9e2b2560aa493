// yardstick.cpp -- plain intrinsics kernels of the library's formulas, written the obvious way: what the library must not lose to.
// Built once per x86 ISA (bench/meson.build: -DTMK_YARD_AVX512 with -mavx512f -mfma, or -mavx2
// -mfma), each defining its own functions; issue 14 holds every library kernel within 5 % of them.
#include <immintrin.h>
#include <cstddef>
#include "yardstick.hpp"

#if defined(TMK_YARD_AVX512)
#define Y_V __m512
#define Y_L 16
#define Y_LOAD _mm512_loadu_ps
#define Y_STORE _mm512_storeu_ps
#define Y_SET1 _mm512_set1_ps
#define Y_FMA _mm512_fmadd_ps
#define Y_MUL _mm512_mul_ps
#define Y_ADD _mm512_add_ps
#define Y_SUB _mm512_sub_ps
#define Y_NAME(x) tmk_yard_##x##_avx512
#else
#define Y_V __m256
#define Y_L 8
#define Y_LOAD _mm256_loadu_ps
#define Y_STORE _mm256_storeu_ps
#define Y_SET1 _mm256_set1_ps
#define Y_FMA _mm256_fmadd_ps
#define Y_MUL _mm256_mul_ps
#define Y_ADD _mm256_add_ps
#define Y_SUB _mm256_sub_ps
#define Y_NAME(x) tmk_yard_##x##_avx2
#endif

// The remainder (n not a multiple of the vector) in plain C with the same formula: the yardsticks
// are timed at n = 1024, a multiple of every width.
static inline float tail_general(const float *mf, float t, float k0, float k1, float k2, float k3)
{
    float w[4];
    for (int j = 0; j < 4; j++) w[j] = ((mf[j] * t + mf[4 + j]) * t + mf[8 + j]) * t + mf[12 + j];
    return w[0] * k0 + w[1] * k1 + w[2] * k2 + w[3] * k3;
}

// General: weights by Horner in t, then the dot with the knots (16 FMA-class ops).
void Y_NAME(general)(const float *mf, const float *t, const float *k0, const float *k1, const float *k2,
                     const float *k3, float *out, size_t n)
{
    Y_V m[16];
    for (int i = 0; i < 16; i++) m[i] = Y_SET1(mf[i]);
    size_t i = 0;
    for (; i + Y_L <= n; i += Y_L) {
        const Y_V x = Y_LOAD(t + i);
        Y_V w[4];
        for (int j = 0; j < 4; j++) w[j] = Y_FMA(Y_FMA(Y_FMA(m[j], x, m[4 + j]), x, m[8 + j]), x, m[12 + j]);
        Y_V r = Y_MUL(w[0], Y_LOAD(k0 + i));
        r = Y_FMA(w[1], Y_LOAD(k1 + i), r);
        r = Y_FMA(w[2], Y_LOAD(k2 + i), r);
        r = Y_FMA(w[3], Y_LOAD(k3 + i), r);
        Y_STORE(out + i, r);
    }
    for (; i < n; i++) out[i] = tail_general(mf, t[i], k0[i], k1[i], k2[i], k3[i]);
}

// Catmull-Rom in coefficient form: c1 = (k2-k0)/2, c2 = k0 - 2.5 k1 + 2 k2 - k3/2,
// c3 = 1.5 (k1-k2) + (k3-k0)/2, value = ((c3 t + c2) t + c1) t + k1 (12 FP ops).
void Y_NAME(catmull_rom)(const float *t, const float *k0, const float *k1, const float *k2, const float *k3,
                         float *out, size_t n)
{
    const Y_V half = Y_SET1(0.5f), m25 = Y_SET1(-2.5f), two = Y_SET1(2.0f), m05 = Y_SET1(-0.5f), c15 = Y_SET1(1.5f);
    size_t i = 0;
    for (; i + Y_L <= n; i += Y_L) {
        const Y_V x = Y_LOAD(t + i), a = Y_LOAD(k0 + i), b = Y_LOAD(k1 + i), c = Y_LOAD(k2 + i), d = Y_LOAD(k3 + i);
        const Y_V c1 = Y_MUL(half, Y_SUB(c, a));
        const Y_V c2 = Y_FMA(m05, d, Y_FMA(two, c, Y_FMA(m25, b, a)));
        const Y_V c3 = Y_FMA(c15, Y_SUB(b, c), Y_MUL(half, Y_SUB(d, a)));
        Y_STORE(out + i, Y_FMA(Y_FMA(Y_FMA(c3, x, c2), x, c1), x, b));
    }
    for (; i < n; i++) {
        const float x = t[i], a = k0[i], b = k1[i], c = k2[i], d = k3[i];
        const float c1 = 0.5f * (c - a), c2 = a - 2.5f * b + 2.0f * c - 0.5f * d, c3 = 1.5f * (b - c) + 0.5f * (d - a);
        out[i] = ((c3 * x + c2) * x + c1) * x + b;
    }
}

// Batched, 4 channels: the weights once a vector of samples, then 4 FMA-class ops a channel.
void Y_NAME(batched4)(const float *mf, const float *t, const float *const k[4][4], float *const out[4], size_t n)
{
    Y_V m[16];
    for (int i = 0; i < 16; i++) m[i] = Y_SET1(mf[i]);
    size_t i = 0;
    for (; i + Y_L <= n; i += Y_L) {
        const Y_V x = Y_LOAD(t + i);
        Y_V w[4];
        for (int j = 0; j < 4; j++) w[j] = Y_FMA(Y_FMA(Y_FMA(m[j], x, m[4 + j]), x, m[8 + j]), x, m[12 + j]);
        for (int c = 0; c < 4; c++) {
            Y_V r = Y_MUL(w[0], Y_LOAD(k[c][0] + i));
            r = Y_FMA(w[1], Y_LOAD(k[c][1] + i), r);
            r = Y_FMA(w[2], Y_LOAD(k[c][2] + i), r);
            r = Y_FMA(w[3], Y_LOAD(k[c][3] + i), r);
            Y_STORE(out[c] + i, r);
        }
    }
    for (; i < n; i++)
        for (int c = 0; c < 4; c++) out[c][i] = tail_general(mf, t[i], k[c][0][i], k[c][1][i], k[c][2][i], k[c][3][i]);
}
