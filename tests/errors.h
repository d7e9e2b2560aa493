/* errors.h -- what the parts of errors share: the status check that is also a row of the bad-input table, and the arena of canaries a refused call must leave alone. */
#ifndef TMK_TESTS_ERRORS_H
#define TMK_TESTS_ERRORS_H

#include <limits.h>
#include <stddef.h>
#include "harness.h"

/* Every EXPECT is also a row of the bad-input table (docs/bad-inputs.md, errors_table.c): its
 * description, whose first word is the entry point, and the status it must get. */
void row_add(const char *desc, const char *outcome);
extern int record_on; /* 0: EXPECT checks without adding rows */
extern const char *const status_names[8];
#define EXPECT(got, want, ...)                                                                        \
    do {                                                                                              \
        const tmk_status g_ = (got), w_ = (want);                                                     \
        char d_[256];                                                                                 \
        snprintf(d_, sizeof d_, __VA_ARGS__);                                                         \
        row_add(d_, (unsigned)w_ < 8 ? status_names[w_] : "?");                                       \
        th_check_at(g_ == w_, __FILE__, __LINE__, "status %d (%s), want %d (%s): %s", (int)g_,        \
                    tmk_status_string(g_), (int)w_, tmk_status_string(w_), d_);                       \
    } while (0)

/* One arena holds every array, so overlaps of any shape are pointers into it; it is filled with
 * canaries before each refused call and must be unchanged afterwards. */
#define N 8
#define ARENA 1024
extern float arena[ARENA], snapshot[ARENA];
extern double arena64[ARENA], snapshot64[ARENA];
void arm(void);
int untouched(void);
/* A refused call must return want and leave the whole arena as it was. */
#define REFUSED(call, want, ...)             \
    do {                                     \
        arm();                               \
        EXPECT((call), (want), __VA_ARGS__); \
        TH_CHECK(untouched(), __VA_ARGS__);  \
    } while (0)

/* The basis and table every evaluation case uses (catmull_rom, 64 entries). */
extern const tmk_basis *g_basis;
extern const tmk_lut *g_lut;

/* errors_calls.c: the argument errors of the evaluation calls, in tmk.h's order. */
void layout(void);
void test_single(int which); /* 0 reference, 1 direct, 2 table (f32) */
void test_batched(void);
void test_splines_f32(void);
void test_splines_f64(void);
void test_direct_f64(void);

/* errors_curve.c: the curve cases (tmk_curve_create/eval), and the run with TMK_ISA unavailable. */
void test_curves(uint64_t seed);
int errors_curve_unsupported(void);

/* An out-of-memory case needs an address-space limit that takes: Linux, and not under ASan (which
 * reserves terabytes of shadow). */
#if defined(__SANITIZE_ADDRESS__)
#define ERR_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ERR_ASAN 1
#endif
#endif
#if defined(__linux__) && !defined(ERR_ASAN)
#define ERR_NOMEM_TESTABLE 1
/* Runs fn(arg) in a child whose address space has 8 MiB left: 0 when fn returned nonzero, 77 when
 * the limit has no effect (qemu-user does not pass RLIMIT_AS on), else 1 or the child's status. */
int under_small_rlimit(int (*fn)(void *), void *arg);
#else
#define ERR_NOMEM_TESTABLE 0
#endif

/* errors_table.c: the table of every row added, as markdown, and its comparison with a file. */
void print_table(FILE *f);
int check_table(const char *path);
int table_rows(void);

#endif /* TMK_TESTS_ERRORS_H */
