/* check.h -- what check.c (the driver) and check_prec.c (its per-precision part, built for f32 and for f64) share. */
#ifndef TMK_TESTS_CHECK_H
#define TMK_TESTS_CHECK_H

#include "harness.h"

#define MAXCH 8   /* knot sets per case: direct runs each, batched up to all */
#define NCHSETS 6 /* batched channel counts */
extern const size_t chsets[NCHSETS];
#define NENT 6 /* table entry counts */
extern const size_t lut_sizes[NENT];
enum { E_1000 = 3, E_4096 = 4, E_BIG = 5 }; /* entries 0..3 for every basis; 4096 and 2^20 for some */

/* The input generators of a case (check_values_tmpl.h), per_gen samples each, then CASE_TAIL more
 * of the last, so that no case is a multiple of any vector width. */
enum { G_UNIT, G_MIXED, G_CANCEL, G_SPECIAL, G_OUTSIDE, G_DENORM, G_HUGE, G_ONEHOT, NGEN };
#define CASE_TAIL 13

typedef struct basis_case {
    char name[40];
    tmk_basis b;
    int lut_4096, lut_big; /* whether this basis also gets the 4096 and 2^20 entry tables */
} basis_case;

/* What the values came to, per precision: [isa][specialisation off/on][strategy], the table per
 * entry count, and how many values equalled the other ISAs of their fusedness bit for bit. */
enum { S_REF, S_DIRECT, S_BATCHED, S_TABLE, NSTRAT };
typedef struct check_stats {
    th_stat s[TMK_ISA_COUNT][2][NSTRAT];
    th_stat table[TMK_ISA_COUNT][NENT];
    unsigned long long bitwise[TMK_ISA_COUNT];
} check_stats;
extern check_stats check_stats_of[2]; /* [0] f32, [1] f64 */

/* One precision's part (check_prec.c): a case of per_gen samples per generator for basis m (its
 * inputs and their contract values), every check of basis bc (number b of nbases) on every ISA of
 * the plan, and freeing the case. */
#define CHECK_PREC_DECLARE(SFX)                                                                      \
    struct case_##SFX;                                                                                \
    struct case_##SFX *case_new_##SFX(const tmk_basis *m, th_rng *r, size_t per_gen);                 \
    void check_isas_##SFX(struct case_##SFX *cs, const basis_case *bc, int b, int nbases,             \
                          tmk_lut *const luts[NENT], const th_isas *plan, th_rng *r);                  \
    void case_free_##SFX(struct case_##SFX *cs);
CHECK_PREC_DECLARE(f32)
CHECK_PREC_DECLARE(f64)

#endif /* TMK_TESTS_CHECK_H */
