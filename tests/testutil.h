/* testutil.h -- what the test programs share: seeded PRNG, ISA names, CPU detection independent of tmk. */
#ifndef TMK_TESTUTIL_H
#define TMK_TESTUTIL_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "tmk.h"

#if defined(__aarch64__) && defined(__linux__)
#include <sys/auxv.h>
#endif

/* ---- PRNG: xoshiro256** seeded by splitmix64, so a printed 64-bit seed reproduces a run. ---- */

typedef struct tt_rng { uint64_t s[4]; } tt_rng;

static inline uint64_t tt_splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static inline void tt_rng_seed(tt_rng *r, uint64_t seed)
{
    for (int i = 0; i < 4; i++) r->s[i] = tt_splitmix(&seed);
}

static inline uint64_t tt_next(tt_rng *r)
{
    uint64_t *s = r->s;
    const uint64_t x = s[1] * 5, result = ((x << 7) | (x >> 57)) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = (s[3] << 45) | (s[3] >> 19);
    return result;
}

/* Uniform integer in [0, n). The modulo bias is irrelevant for test inputs. */
static inline uint32_t tt_below(tt_rng *r, uint32_t n) { return (uint32_t)(tt_next(r) >> 32) % n; }
/* Uniform in [0,1) on the float grid 2^-24, so the value is exact in float. */
static inline float tt_unit(tt_rng *r) { return (float)(tt_next(r) >> 40) * 0x1p-24f; }
static inline float tt_sign(tt_rng *r) { return (tt_next(r) >> 63) ? -1.0f : 1.0f; }
/* +-(1 + u) * 2^e with e uniform in [lo, hi]: magnitudes spread over many binades. */
static inline float tt_mag(tt_rng *r, int lo, int hi)
{
    int e = lo + (int)tt_below(r, (uint32_t)(hi - lo + 1));
    return tt_sign(r) * ldexpf(1.0f + tt_unit(r), e);
}
/* A random subnormal float (never zero), either sign. */
static inline float tt_subnormal(tt_rng *r)
{
    uint32_t bits = 1u + tt_below(r, 0x7fffffu);
    bits |= (uint32_t)(tt_next(r) >> 63) << 31;
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

static inline uint32_t tt_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}
static inline float tt_from_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The seed: --seed N on the command line, else TMK_SEED, else time and pid (printed by callers). */
static inline uint64_t tt_seed(int argc, char **argv)
{
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--seed") == 0) return strtoull(argv[i + 1], NULL, 0);
    const char *e = getenv("TMK_SEED");
    if (e && *e) return strtoull(e, NULL, 0);
    uint64_t x = (uint64_t)time(NULL) * 1000003u ^ (uint64_t)getpid();
    return tt_splitmix(&x) & 0xffffffffffull; /* short enough to type back in */
}

/* TMK_TEST_SCALE multiplies the case counts (default 1; e.g. 0.25 under slow emulation). */
static inline double tt_scale(void)
{
    const char *e = getenv("TMK_TEST_SCALE");
    double s = e && *e ? strtod(e, NULL) : 1.0;
    return s > 0.0 && s < 1000.0 ? s : 1.0;
}

/* The precision long double really has here: LDBL_EPSILON, unless an emulator computes it with
 * fewer bits (valgrind runs x87 arithmetic in double). */
static inline long double tt_ld_epsilon(void)
{
    volatile long double one = 1.0L, x = 1.0L, sum;
    for (;;) {
        sum = one + x / 2;
        if (sum == one) break;
        x /= 2;
    }
    return x > LDBL_EPSILON ? x : LDBL_EPSILON;
}

/* ---- ISAs --------------------------------------------------------------------------------------- */

static const char *const tt_isa_names[TMK_ISA_COUNT] = {"scalar", "sse2", "avx2", "avx512", "neon"};

/* TMK_ISA_COUNT for a name that is none of the five. */
static inline tmk_isa tt_isa_parse(const char *name)
{
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        if (strcmp(name, tt_isa_names[i]) == 0) return (tmk_isa)i;
    return TMK_ISA_COUNT;
}

/* The documented fusedness groups: scalar and sse2 multiply and add separately; avx2, avx512 and
 * neon fuse. ISAs of one group must agree bit for bit. */
static inline int tt_isa_fused(tmk_isa isa)
{
    return isa == TMK_ISA_AVX2 || isa == TMK_ISA_AVX512 || isa == TMK_ISA_NEON;
}

/* Whether this CPU and OS can run isa, asked without tmk: GCC/clang's cpu model (which checks
 * XCR0 for the AVX and AVX-512 register state) on x86, HWCAP on AArch64 Linux. */
static inline int tt_cpu_has(tmk_isa isa)
{
    if (isa == TMK_ISA_SCALAR) return 1;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    switch (isa) {
    case TMK_ISA_SSE2: return __builtin_cpu_supports("sse2") != 0;
    case TMK_ISA_AVX2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case TMK_ISA_AVX512:
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
               __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx2") &&
               __builtin_cpu_supports("fma");
    default: return 0;
    }
#elif defined(__aarch64__) && defined(__linux__)
    return isa == TMK_ISA_NEON && (getauxval(AT_HWCAP) & (1ul << 1)) != 0; /* HWCAP_ASIMD */
#elif defined(__aarch64__)
    return isa == TMK_ISA_NEON;
#else
    return 0;
#endif
}

/* Whether isa is in a comma-separated list of names (the ISAs meson built in). */
static inline int tt_in_list(const char *list, tmk_isa isa)
{
    if ((unsigned)isa >= TMK_ISA_COUNT) return 0;
    const char *name = tt_isa_names[isa];
    const size_t len = strlen(name);
    for (const char *p = list; p && *p;) {
        const char *end = strchr(p, ',');
        size_t l = end ? (size_t)(end - p) : strlen(p);
        if (l == len && strncmp(p, name, len) == 0) return 1;
        p = end ? end + 1 : NULL;
    }
    return 0;
}

/* The ISAs a per-ISA test program runs: with want (its --isa argument), that one and then the
 * other available ISAs of its fusedness group, else every available one. Returns -1 to go on,
 * else the exit status: 2 for an unknown name, 77 (skip) when want cannot run here, 1 when
 * even scalar cannot. */
static inline int tt_isa_group(const char *prog, const char *want, tmk_isa run[TMK_ISA_COUNT], int *nrun)
{
    *nrun = 0;
    if (!want) {
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (tmk_isa_available((tmk_isa)i)) run[(*nrun)++] = (tmk_isa)i;
        return -1;
    }
    const tmk_isa isa = tt_isa_parse(want);
    if (isa == TMK_ISA_COUNT) {
        fprintf(stderr, "%s: unknown ISA '%s'\n", prog, want);
        return 2;
    }
    if (!tmk_isa_available(isa)) {
        if (isa == TMK_ISA_SCALAR) return 1;
        printf("%s: %s cannot run on this machine: SKIP\n", prog, want);
        return 77;
    }
    run[(*nrun)++] = isa;
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        if (i != (int)isa && tmk_isa_available((tmk_isa)i) && tt_isa_fused((tmk_isa)i) == tt_isa_fused(isa))
            run[(*nrun)++] = (tmk_isa)i;
    return -1;
}

/* ---- fail and on_fault for programs that define TT_WANT_FAIL: count and print a failure (the
 * first 40, all with TMK_TEST_VERBOSE set), tagged with the ISA under test; say where a guard page
 * was hit (install on_fault for SIGSEGV and SIGBUS) rather than just dying. */
#ifdef TT_WANT_FAIL
#include <signal.h>
#include <stdarg.h>
static long failures;
static const char *cur_isa = "-";

static void fail(const char *fmt, ...)
{
    failures++;
    if (failures > 40 && !getenv("TMK_TEST_VERBOSE")) return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL [%s] ", cur_isa);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void on_fault(int sig)
{
    static const char msg[] = "FAIL: fault (an access outside the arrays: guard page) on ";
    (void)sig;
    if (write(2, msg, sizeof msg - 1) < 0 || write(2, cur_isa, strlen(cur_isa)) < 0 || write(2, "\n", 1) < 0) _exit(1);
    _exit(1);
}

/* The per-ISA programs' command line, [--isa NAME] [--seed N]: *isa gets NAME or NULL; 0, or 2
 * after printing the usage. Installs on_fault, and says whether guard pages are on
 * (TMK_TEST_GUARD=0 turns them off for emulators). */
static int tt_isa_args(int argc, char **argv, const char *prog, const char **isa, int *guard)
{
    *isa = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--isa") == 0 && i + 1 < argc) *isa = argv[++i];
        else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) i++;
        else {
            fprintf(stderr, "usage: %s [--isa scalar|sse2|avx2|avx512|neon] [--seed N]\n", prog);
            return 2;
        }
    }
    const char *ge = getenv("TMK_TEST_GUARD");
    *guard = !(ge && strcmp(ge, "0") == 0);
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fault;
    sigaction(SIGSEGV, &sa, NULL);
    sigaction(SIGBUS, &sa, NULL);
    return 0;
}
#endif

/* ---- CHECK: count a check, and print and count a failure (for programs that define TT_WANT_CHECK) */
#ifdef TT_WANT_CHECK
static int failures, checks;
#define CHECK(cond, ...)                                                                       \
    do {                                                                                       \
        checks++;                                                                              \
        if (!(cond)) {                                                                         \
            failures++;                                                                        \
            fprintf(stderr, "FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);                    \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fputc('\n', stderr);                                                               \
        }                                                                                      \
    } while (0)
#endif

#endif /* TMK_TESTUTIL_H */
