/* embedutil.h -- what the embedding tests share: a seeded generator, inputs, and the long double reference with the accuracy bound of tmk.h. */
#ifndef TMK_EMBEDUTIL_H
#define TMK_EMBEDUTIL_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include "tmk.h"

#define EU_FAIL(...)                                                                               \
    do {                                                                                           \
        fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                                       \
        fprintf(stderr, __VA_ARGS__);                                                              \
        fprintf(stderr, "\n");                                                                     \
        exit(1);                                                                                   \
    } while (0)

/* splitmix64: a fixed stream per seed, so every run and every thread sees the same inputs. */
static inline uint64_t eu_next(uint64_t *s)
{
    uint64_t z = (*s += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

/* Uniform in [lo, hi). */
static inline double eu_uniform(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * (double)(eu_next(s) >> 11) * 0x1p-53;
}

/* t in [-0.5, 1.5] (extrapolating a little), knots in [-100, 100]. */
static inline void eu_fill_f32(uint64_t seed, float *t, float *k[4], size_t n)
{
    for (size_t i = 0; i < n; i++) {
        t[i] = (float)eu_uniform(&seed, -0.5, 1.5);
        for (int j = 0; j < 4; j++) k[j][i] = (float)eu_uniform(&seed, -100.0, 100.0);
    }
}

static inline void eu_fill_f64(uint64_t seed, double *t, double *k[4], size_t n)
{
    for (size_t i = 0; i < n; i++) {
        t[i] = eu_uniform(&seed, -0.5, 1.5);
        for (int j = 0; j < 4; j++) k[j][i] = eu_uniform(&seed, -100.0, 100.0);
    }
}

/* The exact value in long double and the bound of tmk.h for it: eps * sum_j |k_j| sum_r
 * |t|^(3-r) |M_rj| + tiny (eps 2^-20 and tiny 2^-140 for float, 2^-49 and 2^-1060 for double),
 * plus a hair for long double's own rounding. */
static inline long double eu_exact(const tmk_basis *m, long double t, const long double k[4],
                                   long double eps, long double tiny, long double *bound)
{
    const long double p[4] = {t * t * t, t * t, t, 1.0L};
    long double v = 0.0L, s = 0.0L;
    for (int j = 0; j < 4; j++) {
        long double w = 0.0L, aw = 0.0L;
        for (int r = 0; r < 4; r++) {
            w += p[r] * m->m[r][j];
            aw += fabsl(p[r]) * fabsl(m->m[r][j]);
        }
        v += w * k[j];
        s += aw * fabsl(k[j]);
    }
    *bound = eps * s + tiny + 0x1p-56L * s;
    return v;
}

/* 1 when out[i] meets the float contract for every sample. */
static inline int eu_check_f32(const tmk_basis *m, const float *t, const float *const k[4],
                               const float *out, size_t n, size_t *bad)
{
    for (size_t i = 0; i < n; i++) {
        const long double kk[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};
        long double bound;
        const long double v = eu_exact(m, t[i], kk, 0x1p-20L, 0x1p-140L, &bound);
        if (!(fabsl((long double)out[i] - v) <= bound)) {
            if (bad) *bad = i;
            return 0;
        }
    }
    return 1;
}

static inline int eu_check_f64(const tmk_basis *m, const double *t, const double *const k[4],
                               const double *out, size_t n, size_t *bad)
{
    for (size_t i = 0; i < n; i++) {
        const long double kk[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};
        long double bound;
        const long double v = eu_exact(m, t[i], kk, 0x1p-49L, 0x1p-1060L, &bound);
        if (!(fabsl((long double)out[i] - v) <= bound)) {
            if (bad) *bad = i;
            return 0;
        }
    }
    return 1;
}

/* The best available ISA in tmk's order of preference, asked without resolving the active one. */
static inline tmk_isa eu_best_isa(void)
{
    static const tmk_isa order[] = {TMK_ISA_AVX512, TMK_ISA_AVX2, TMK_ISA_SSE2, TMK_ISA_NEON};
    for (size_t i = 0; i < sizeof order / sizeof order[0]; i++)
        if (tmk_isa_available(order[i])) return order[i];
    return TMK_ISA_SCALAR;
}

#endif /* TMK_EMBEDUTIL_H */
