// limits.cpp -- register-only FMA loops and a streaming kernel, with target attributes, no -m flags.
#include "limits.hpp"
#include <cstdint>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define TB_X86 1
#elif defined(__aarch64__)
#include <arm_neon.h>
#define TB_NEON 1
#endif

namespace tb {
namespace {

// The accumulators converge to 1 (a <- 0.999 a + 0.001): no overflow, no subnormals, whatever
// the number of iterations.
#define TB_FMA_LOOP(VEC, SET1, FMA, ADD, STORE, LANES, CHAINS)                                 \
    VEC a[CHAINS];                                                                           \
    const VEC m = SET1(0.999f), c = SET1(0.001f);                                           \
    for (int k = 0; k < CHAINS; k++) a[k] = SET1(1.0f + (float)k * 0x1p-10f);                \
    for (long i = 0; i < iters; i++) {                                                       \
        _Pragma("GCC unroll 32") for (int k = 0; k < CHAINS; k++) a[k] = FMA(a[k], m, c);    \
    }                                                                                        \
    for (int k = 1; k < CHAINS; k++) a[0] = ADD(a[0], a[k]);                                 \
    float lanes[LANES];                                                                      \
    STORE(lanes, a[0]);                                                                      \
    float s = 0;                                                                             \
    for (int k = 0; k < LANES; k++) s += lanes[k];                                           \
    return s;

#if TB_X86
// 12 chains leave room for the two constants in the 16 ymm registers; Zen 4/5 and recent Intel
// cores need 8 in flight (4-cycle latency, 2 pipes). AVX-512 has 32 registers: 16 chains.
__attribute__((target("avx2,fma"))) float fma256(long iters)
{
    TB_FMA_LOOP(__m256, _mm256_set1_ps, _mm256_fmadd_ps, _mm256_add_ps, _mm256_storeu_ps, 8, 12)
}
__attribute__((target("avx512f"))) float fma512(long iters)
{
    TB_FMA_LOOP(__m512, _mm512_set1_ps, _mm512_fmadd_ps, _mm512_add_ps, _mm512_storeu_ps, 16, 16)
}

// Vector stores may alias anything, so the one-channel loop (the direct call's bytes) keeps its
// six pointers in locals the compiler holds in registers; with more channels each channel's
// pointers are loaded once per block of four vectors, a few L1 hits. No per-call setup beyond that: at
// n = 256 a call takes a few tens of nanoseconds.
#define TB_STREAM_KERNEL(NAME, TARGET, W, VEC, LOAD, ADD, STORE, STREAM)                       \
    template <bool NT>                                                                        \
    TARGET size_t NAME(const float *t, const tmk_knots_f32 *ch, float *const *out, size_t nch, \
                       size_t n)                                                              \
    {                                                                                         \
        size_t i = 0;                                                                         \
        if (nch == 1) {                                                                       \
            const float *k0 = ch[0].k[0], *k1 = ch[0].k[1], *k2 = ch[0].k[2], *k3 = ch[0].k[3]; \
            float *o = out[0];                                                                \
            for (; i + W <= n; i += W) {                                                      \
                const VEC v = ADD(ADD(LOAD(t + i), LOAD(k0 + i)),                             \
                                  ADD(ADD(LOAD(k1 + i), LOAD(k2 + i)), LOAD(k3 + i)));        \
                if (NT)                                                                       \
                    STREAM(o + i, v);                                                         \
                else                                                                          \
                    STORE(o + i, v);                                                          \
            }                                                                                 \
            return i;                                                                         \
        }                                                                                     \
        /* Four vectors a channel per block, as the batched kernel's widest unroll. */         \
        for (; i + 4 * W <= n; i += 4 * W) {                                                  \
            VEC tv[4];                                                                        \
            for (int u = 0; u < 4; u++) tv[u] = LOAD(t + i + u * W);                          \
            for (size_t c = 0; c < nch; c++) {                                                \
                const float *k0 = ch[c].k[0] + i, *k1 = ch[c].k[1] + i, *k2 = ch[c].k[2] + i;   \
                const float *k3 = ch[c].k[3] + i;                                             \
                float *o = out[c] + i;                                                        \
                for (int u = 0; u < 4; u++) {                                                 \
                    const VEC v = ADD(ADD(tv[u], LOAD(k0 + u * W)),                           \
                                      ADD(ADD(LOAD(k1 + u * W), LOAD(k2 + u * W)), LOAD(k3 + u * W))); \
                    if (NT)                                                                   \
                        STREAM(o + u * W, v);                                                 \
                    else                                                                      \
                        STORE(o + u * W, v);                                                  \
                }                                                                             \
            }                                                                                 \
        }                                                                                     \
        return i;                                                                             \
    }
TB_STREAM_KERNEL(stream512, __attribute__((target("avx512f"))), 16, __m512, _mm512_loadu_ps,
                 _mm512_add_ps, _mm512_storeu_ps, _mm512_stream_ps)
TB_STREAM_KERNEL(stream256, __attribute__((target("avx2"))), 8, __m256, _mm256_loadu_ps,
                 _mm256_add_ps, _mm256_storeu_ps, _mm256_stream_ps)
TB_STREAM_KERNEL(stream128, , 4, __m128, _mm_loadu_ps, _mm_add_ps, _mm_storeu_ps, _mm_stream_ps)

// One chunk of stream_arrays: sums in[lo, hi) into four accumulators (four vectors in flight),
// stores the value v into out[lo, hi); returns the sum. Whole vectors wherever they fit, the
// ends (fewer than a vector) element by element, as non-temporal stores need aligned addresses.
#define TB_CHUNK_KERNEL(NAME, TARGET, W, VEC, LOAD, ADD, SET1, STORE, STREAM, ZERO, REDUCE)        \
    template <bool NT> TARGET float NAME##_sum(const float *p, size_t len)                       \
    {                                                                                         \
        VEC a0 = ZERO(), a1 = ZERO(), a2 = ZERO(), a3 = ZERO();                                \
        size_t i = 0;                                                                         \
        for (; i + 4 * W <= len; i += 4 * W) {                                                \
            a0 = ADD(a0, LOAD(p + i)), a1 = ADD(a1, LOAD(p + i + W));                          \
            a2 = ADD(a2, LOAD(p + i + 2 * W)), a3 = ADD(a3, LOAD(p + i + 3 * W));              \
        }                                                                                     \
        for (; i + W <= len; i += W) a0 = ADD(a0, LOAD(p + i));                                \
        float s = REDUCE(ADD(ADD(a0, a1), ADD(a2, a3)));                                      \
        for (; i < len; i++) s += p[i];                                                       \
        return s;                                                                             \
    }                                                                                         \
    template <bool NT> TARGET void NAME##_fill(float *p, size_t len, float x)                 \
    {                                                                                         \
        const VEC v = SET1(x);                                                                \
        size_t i = 0;                                                                         \
        for (; i < len && ((uintptr_t)(p + i) % (W * 4)) != 0; i++) p[i] = x;                 \
        for (; i + W <= len; i += W) {                                                        \
            if (NT)                                                                           \
                STREAM(p + i, v);                                                             \
            else                                                                              \
                STORE(p + i, v);                                                              \
        }                                                                                     \
        for (; i < len; i++) p[i] = x;                                                        \
    }
__attribute__((target("avx512f"))) inline float reduce512(__m512 v)
{
    float l[16];
    _mm512_storeu_ps(l, v);
    float s = 0;
    for (int i = 0; i < 16; i++) s += l[i];
    return s;
}
__attribute__((target("avx2"))) inline float reduce256(__m256 v)
{
    const __m128 h = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
    float l[4];
    _mm_storeu_ps(l, h);
    return (l[0] + l[1]) + (l[2] + l[3]);
}
inline float reduce128(__m128 v)
{
    float l[4];
    _mm_storeu_ps(l, v);
    return (l[0] + l[1]) + (l[2] + l[3]);
}
TB_CHUNK_KERNEL(chunk512, __attribute__((target("avx512f"))), 16, __m512, _mm512_loadu_ps, _mm512_add_ps,
                _mm512_set1_ps, _mm512_storeu_ps, _mm512_stream_ps, _mm512_setzero_ps, reduce512)
TB_CHUNK_KERNEL(chunk256, __attribute__((target("avx2"))), 8, __m256, _mm256_loadu_ps, _mm256_add_ps,
                _mm256_set1_ps, _mm256_storeu_ps, _mm256_stream_ps, _mm256_setzero_ps, reduce256)
TB_CHUNK_KERNEL(chunk128, , 4, __m128, _mm_loadu_ps, _mm_add_ps, _mm_set1_ps, _mm_storeu_ps, _mm_stream_ps,
                _mm_setzero_ps, reduce128)

typedef size_t (*stream_fn)(const float *, const tmk_knots_f32 *, float *const *, size_t, size_t);
// The widest the CPU has, decided once.
stream_fn widest(bool nt)
{
    static const int w = tmk_isa_available(TMK_ISA_AVX512) ? 2 : tmk_isa_available(TMK_ISA_AVX2) ? 1 : 0;
    static const stream_fn fns[2][3] = {{stream128<false>, stream256<false>, stream512<false>},
                                        {stream128<true>, stream256<true>, stream512<true>}};
    return fns[nt][w];
}

// The chunk loops of the widest ISA the CPU has, decided once.
struct ChunkFns {
    float (*sum)(const float *, size_t);
    void (*fill)(float *, size_t, float);
};
ChunkFns chunk_fns(bool nt)
{
    static const int w = tmk_isa_available(TMK_ISA_AVX512) ? 2 : tmk_isa_available(TMK_ISA_AVX2) ? 1 : 0;
    static const ChunkFns fns[2][3] = {
        {{chunk128_sum<false>, chunk128_fill<false>}, {chunk256_sum<false>, chunk256_fill<false>},
         {chunk512_sum<false>, chunk512_fill<false>}},
        {{chunk128_sum<true>, chunk128_fill<true>}, {chunk256_sum<true>, chunk256_fill<true>},
         {chunk512_sum<true>, chunk512_fill<true>}}};
    return fns[nt][w];
}
#else
// Elsewhere the compiler vectorizes these (non-temporal stores are x86's only).
struct ChunkFns {
    float (*sum)(const float *, size_t);
    void (*fill)(float *, size_t, float);
};
float plain_sum(const float *p, size_t len)
{
    float s[4] = {0, 0, 0, 0};
    size_t i = 0;
    for (; i + 4 <= len; i += 4)
        for (int k = 0; k < 4; k++) s[k] += p[i + (size_t)k];
    for (; i < len; i++) s[0] += p[i];
    return (s[0] + s[1]) + (s[2] + s[3]);
}
void plain_fill(float *p, size_t len, float x)
{
    for (size_t i = 0; i < len; i++) p[i] = x;
}
ChunkFns chunk_fns(bool) { return {plain_sum, plain_fill}; }
#endif

#if TB_NEON
// a * m + c, in the operand order of the x86 intrinsics (vfmaq_f32 takes the addend first).
inline float32x4_t fma_neon(float32x4_t a, float32x4_t m, float32x4_t c) { return vfmaq_f32(c, a, m); }
// 24 chains: wide Arm cores run four 128-bit FMA pipes of 4-cycle latency.
float fma128(long iters)
{
    TB_FMA_LOOP(float32x4_t, vdupq_n_f32, fma_neon, vaddq_f32, vst1q_f32, 4, 24)
}
#endif

} // namespace

std::vector<FmaPeak> available_fma_peaks()
{
    std::vector<FmaPeak> v;
#if TB_X86
    if (tmk_isa_available(TMK_ISA_AVX2)) v.push_back({"fma256", 256, 8, 12, TMK_ISA_AVX2, fma256});
    if (tmk_isa_available(TMK_ISA_AVX512)) v.push_back({"fma512", 512, 16, 16, TMK_ISA_AVX512, fma512});
#elif TB_NEON
    if (tmk_isa_available(TMK_ISA_NEON)) v.push_back({"fma128", 128, 4, 24, TMK_ISA_NEON, fma128});
#endif
    return v;
}

void stream_channels(const float *t, const tmk_knots_f32 *ch, float *const *out, size_t nch,
                     size_t n, bool nontemporal)
{
    size_t i = 0;
#if TB_X86
    i = widest(nontemporal)(t, ch, out, nch, n);
    if (nontemporal) _mm_sfence();
#else
    (void)nontemporal;
#endif
    // The tail, and everything where no vector code is written here (the compiler vectorizes it).
    for (; i < n; i++)
        for (size_t c = 0; c < nch; c++) {
            const float *const *k = ch[c].k;
            out[c][i] = (t[i] + k[0][i]) + ((k[1][i] + k[2][i]) + k[3][i]);
        }
}

float stream_arrays(const float *const *in, const size_t *in_len, size_t nin, float *const *out,
                    const size_t *out_len, size_t nout, bool nontemporal)
{
    const ChunkFns f = chunk_fns(nontemporal);
    size_t total = 0;
    for (size_t o = 0; o < nout; o++) total += out_len[o];
    const size_t chunks = total / 4096 + 1;
    float carry = 0, all = 0;
    // Chunk c covers [c * len / chunks, (c + 1) * len / chunks) of every array.
    auto at = [chunks](size_t len, size_t c) { return (size_t)((unsigned __int128)len * c / chunks); };
    for (size_t c = 0; c < chunks; c++) {
        float s = 0;
        for (size_t j = 0; j < nin; j++) s += f.sum(in[j] + at(in_len[j], c), at(in_len[j], c + 1) - at(in_len[j], c));
        for (size_t o = 0; o < nout; o++) f.fill(out[o] + at(out_len[o], c), at(out_len[o], c + 1) - at(out_len[o], c), carry);
        carry = s * 0x1p-30f;
        all += s;
    }
#if TB_X86
    if (nontemporal) _mm_sfence();
#endif
    return all;
}

bool stream_nontemporal_supported()
{
#if TB_X86
    return true;
#else
    return false;
#endif
}

const char *stream_isa_name()
{
#if TB_X86
    return tmk_isa_available(TMK_ISA_AVX512) ? "avx512" : tmk_isa_available(TMK_ISA_AVX2) ? "avx2" : "sse2";
#elif TB_NEON
    return "neon";
#else
    return "scalar";
#endif
}

} // namespace tb
