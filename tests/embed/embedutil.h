/* embedutil.h -- what the embedding tests share: a seeded generator, inputs, contract.h's verdict on whole arrays, the best ISA. */
#ifndef TMK_EMBEDUTIL_H
#define TMK_EMBEDUTIL_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include "harness.h"
#include "tmk.h"

/* Uniform in [lo, hi), from splitmix64: a fixed stream per seed, so every run and every thread
 * sees the same inputs. */
static inline double eu_uniform(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * (double)(th_splitmix(s) >> 11) * 0x1p-53;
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

/* 1 when out[i] meets contract.h's verdict on path for every sample (E: the table's
 * tmk_lut_weight_error, the table judged at the clamped t); else 0 with the first bad sample in
 * *bad. Only the calling thread's arrays: no harness counts, safe in any thread. */
#define EU_CHECK_DEFINE(S, SFX, PREC)                                                                  \
    static inline int eu_check_##SFX(const tmk_basis *m, tc_path path, double E, const S *t,           \
                                     const S *const k[4], const S *out, size_t n, size_t *bad)         \
    {                                                                                                  \
        if (!tc_ld_resolves(PREC)) return 1; /* valgrind: too few bits for the f64 bound */            \
        for (size_t i = 0; i < n; i++) {                                                               \
            const long double kk[4] = {k[0][i], k[1][i], k[2][i], k[3][i]};                            \
            const long double ti = path == TC_TABLE ? tc_table_t(t[i]) : (long double)t[i];            \
            const tc_expect x = tc_point(PREC, path, m, ti, kk, E);                                    \
            if (!tc_ok(out[i], &x)) {                                                                  \
                if (bad) *bad = i;                                                                     \
                return 0;                                                                              \
            }                                                                                          \
        }                                                                                              \
        return 1;                                                                                      \
    }
EU_CHECK_DEFINE(float, f32, TC_F32)
EU_CHECK_DEFINE(double, f64, TC_F64)
#undef EU_CHECK_DEFINE

/* The best available ISA in tmk's order of preference, asked without resolving the active one. */
static inline tmk_isa eu_best_isa(void)
{
    static const tmk_isa order[] = {TMK_ISA_AVX512, TMK_ISA_AVX2, TMK_ISA_SSE2, TMK_ISA_NEON};
    for (size_t i = 0; i < sizeof order / sizeof order[0]; i++)
        if (tmk_isa_available(order[i])) return order[i];
    return TMK_ISA_SCALAR;
}

#endif /* TMK_EMBEDUTIL_H */
