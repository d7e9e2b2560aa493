/* harness.h -- the one harness of the test programs: failure reports and counts, the ISA loop, seeds and PRNG, guard pages, canaries, long double helpers. */
/*
 * Every program in tests/ (tests/embed too) reports a failed check one way, through TH_CHECK,
 * TH_VALUE, TH_SAME, TH_OK / TH_STATUS, TH_CANARY or TH_FATAL:
 *     FAIL file:line [isa, case] what: got ..., want ... (bound ...)
 * counts it, and ends with th_finish(), whose exit status is the verdict. Accuracy verdicts come
 * from contract.h (TH_VALUE takes its tc_expect); nothing here restates a bound. Only th_fatal
 * may be called from several threads at once (it prints and exits); the rest is single-threaded.
 * Links against the public API only (tmk.h), so the embedding programs can use it too.
 */
#ifndef TMK_TESTS_HARNESS_H
#define TMK_TESTS_HARNESS_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "contract.h"
#include "tmk.h"

#if defined(__GNUC__)
#define TH_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define TH_PRINTF(f, a)
#endif

/* ---- PRNG: xoshiro256** seeded by splitmix64, so a printed 64-bit seed reproduces a run ------- */

typedef struct th_rng { uint64_t s[4]; } th_rng;

static inline uint64_t th_splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static inline void th_rng_seed(th_rng *r, uint64_t seed)
{
    for (int i = 0; i < 4; i++) r->s[i] = th_splitmix(&seed);
}

static inline uint64_t th_next(th_rng *r)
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
static inline uint32_t th_below(th_rng *r, uint32_t n) { return (uint32_t)(th_next(r) >> 32) % n; }
/* Uniform in [0,1) on the float grid 2^-24, so the value is exact in float. */
static inline float th_unit(th_rng *r) { return (float)(th_next(r) >> 40) * 0x1p-24f; }
/* Uniform in [0,1) on the double grid 2^-53. */
static inline double th_unit64(th_rng *r) { return (double)(th_next(r) >> 11) * 0x1p-53; }
static inline float th_sign(th_rng *r) { return (th_next(r) >> 63) ? -1.0f : 1.0f; }
/* +-(1 + u) * 2^e with e uniform in [lo, hi]: magnitudes spread over many binades (float grid). */
static inline float th_mag(th_rng *r, int lo, int hi)
{
    int e = lo + (int)th_below(r, (uint32_t)(hi - lo + 1));
    return th_sign(r) * ldexpf(1.0f + th_unit(r), e);
}
/* The same with every one of double's 53 significand bits random. */
static inline double th_mag64(th_rng *r, int lo, int hi)
{
    const double u = th_unit64(r);
    const int e = lo + (int)th_below(r, (uint32_t)(hi - lo + 1));
    return ((th_next(r) >> 63) ? -1.0 : 1.0) * ldexp(1.0 + u, e);
}
/* A random subnormal float (never zero), either sign. */
static inline float th_subnormal(th_rng *r)
{
    uint32_t bits = 1u + th_below(r, 0x7fffffu);
    bits |= (uint32_t)(th_next(r) >> 63) << 31;
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}
/* A random subnormal double (never zero), either sign. */
static inline double th_subnormal64(th_rng *r)
{
    uint64_t bits = 1u + (th_next(r) >> 12) % 0xfffffffffffffull;
    bits |= th_next(r) & (1ull << 63);
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
}

/* FNV-1a over n bytes, continuing h (TH_HASH_INIT to start): lookup keys, and fingerprints of
 * outputs too large to keep for the bit-for-bit comparisons within a fusedness group. */
#define TH_HASH_INIT 0xcbf29ce484222325ull
static inline uint64_t th_hash(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 0x100000001b3ull;
    return h;
}

static inline uint32_t th_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}
static inline float th_from_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The seed: --seed N on the command line, else TMK_SEED, else time and pid. Printed, and
 * repeated by th_finish when something failed. */
uint64_t th_seed(int argc, char **argv);
/* TMK_TEST_SCALE multiplies the case counts (default 1; e.g. 0.05 under valgrind). */
double th_scale(void);
/* --isa NAME and --seed N, the options of the per-ISA programs; *isa stays NULL without --isa.
 * Returns 0, or 2 after printing usage for anything else. */
int th_args(int argc, char **argv, const char **isa);

/* ---- Reporting: one format, one count ----------------------------------------------------------- */

/* The program's name for messages; installs the guard-page fault report (a SIGSEGV or SIGBUS says
 * where it happened instead of just dying). */
void th_start(const char *prog);
/* What runs now, printed with every failure and fault: the ISA and the case (printf-style). */
void th_set_isa(const char *isa);
void th_set_case(const char *fmt, ...) TH_PRINTF(1, 2);
const char *th_case(void);

/* A failed check: reported (the first 30 in full) and counted. */
void th_fail_at(const char *file, int line, const char *fmt, ...) TH_PRINTF(3, 4);
/* Counts a check; reports and counts a failure when !ok. Returns ok. */
int th_check_at(int ok, const char *file, int line, const char *fmt, ...) TH_PRINTF(4, 5);
/* Reports and exits 1: for threads and forked children, where counting cannot reach the verdict. */
#if defined(__GNUC__)
__attribute__((noreturn))
#endif
void th_fatal_at(const char *file, int line, const char *fmt, ...) TH_PRINTF(3, 4);
/* A call's status against the one it must return. */
int th_status_at(tmk_status got, tmk_status want, const char *file, int line, const char *call);

#define TH_FAIL(...) th_fail_at(__FILE__, __LINE__, __VA_ARGS__)
#define TH_CHECK(cond, ...) th_check_at((cond) != 0, __FILE__, __LINE__, __VA_ARGS__)
#define TH_FATAL(...) th_fatal_at(__FILE__, __LINE__, __VA_ARGS__)
#define TH_STATUS(call, want) th_status_at((call), (want), __FILE__, __LINE__, #call)
#define TH_OK(call) TH_STATUS(call, TMK_OK)

/* What a set of values came to against the oracle: how many were held to a bound, how many the
 * contract does not cover (outside its domain, or long double too short here), the worst
 * |err|/bound. */
typedef struct th_stat {
    unsigned long long held, outside, unresolved;
    double worst;
} th_stat;

/* One output against contract.h's verdict x (tc_point): NaN where NaN is due, within the bound
 * where the contract applies and long double resolves p; st (may be NULL) collects the counts.
 * The report gives got, exact, |err|, the bound and the ratio, then the case (printf-style). */
int th_value_at(const char *file, int line, th_stat *st, tc_prec p, long double got, const tc_expect *x,
                const char *fmt, ...) TH_PRINTF(7, 8);
/* Adds from's counts to to's (the worst of both). */
void th_stat_add(th_stat *to, const th_stat *from);
#define TH_VALUE(st, p, got, x, ...) th_value_at(__FILE__, __LINE__, (st), (p), (got), (x), __VA_ARGS__)

/* n elements of elem bytes (4: float, 8: double) equal bit for bit; with nan_any, NaNs of any
 * sign or payload count as equal. Reports the first difference. */
int th_same_at(const char *file, int line, const void *got, const void *want, size_t n, size_t elem,
               int nan_any, const char *fmt, ...) TH_PRINTF(8, 9);
#define TH_SAME(got, want, n, ...) th_same_at(__FILE__, __LINE__, (got), (want), (n), sizeof *(got), 0, __VA_ARGS__)
#define TH_SAME_NAN(got, want, n, ...) \
    th_same_at(__FILE__, __LINE__, (got), (want), (n), sizeof *(got), 1, __VA_ARGS__)
/* How many of n elements differ (NaNs alike), for the programs that count differences. */
size_t th_differences(const void *a, const void *b, size_t n, size_t elem);

unsigned long long th_checks(void);
long th_failures(void);
/* Prints the verdict line ("prog: ok, N checks" or "prog: F failures in N checks (seed S)") and
 * returns the exit status, 0 or 1. */
int th_finish(void);

/* ---- ISAs: names, fusedness, this program's own detection, the loop --------------------------- */

extern const char *const th_isa_names[TMK_ISA_COUNT];
/* TMK_ISA_COUNT for a name that is none of the five. */
tmk_isa th_isa_parse(const char *name);
/* tmk.h's fusedness groups: scalar and sse2 multiply and add separately; avx2, avx512 and neon
 * fuse. ISAs of one group must agree bit for bit. */
int th_isa_fused(tmk_isa isa);
/* Whether this CPU and OS can run isa, asked without tmk (the compiler's cpu model, HWCAP). */
int th_cpu_has(tmk_isa isa);
/* Whether isa is in a comma-separated list of names. */
int th_in_list(const char *list, tmk_isa isa);
/* The ISAs meson built in (TMK_TEST_BUILT), else every ISA of this architecture. */
const char *th_built(void);
/* Checks tmk_isa_available against built-in and this program's cpuid, for every ISA: a wrong
 * "unavailable" must fail, never turn into a skip. */
void th_check_available(void);

typedef struct th_isas { int n; tmk_isa isa[TMK_ISA_COUNT]; } th_isas;
/* The ISAs a per-ISA program runs. want NULL: every available one (the others reported as
 * skipped); want named: that ISA, and with group also the other available ISAs of its fusedness
 * group after it. Returns 0 to go on, 2 for an unknown name, 77 (printed SKIP) when the named ISA
 * cannot run here, 1 when it is scalar or an availability check failed. */
int th_isa_plan(const char *want, int group, th_isas *plan);
/* Makes isa active, checking that it took, and names it in reports. */
void th_select(tmk_isa isa);

/* Bit-for-bit agreement within a fusedness group by key: the first ISA of the active ISA's group
 * to record a key stores the bytes, the group's other ISAs must match them. */
void th_group_record(const char *key, const void *data, size_t bytes);
unsigned long long th_group_compared(void);

/* ---- Memory: allocation, guard pages, canaries ------------------------------------------------- */

/* calloc that never returns NULL (exits), also for n == 0. */
void *th_calloc(size_t n, size_t size);
/* bytes (or more) of memory between two inaccessible pages: begin starts right after the first,
 * end is where the second starts. An access outside [begin, end) faults. */
typedef struct th_guard { char *map; size_t len; char *begin, *end; } th_guard;
void th_guard_init(th_guard *g, size_t bytes);
void th_guard_free(th_guard *g);
/* bytes of a reusable guarded region g (zero-initialised before its first use), mapped again when
 * it is too small: the bytes that end at the second guard page, or with TMK_TEST_GUARD=0 bytes
 * away from both. */
void *th_guard_tail(th_guard *g, size_t bytes);
/* 0 when TMK_TEST_GUARD=0: then arrays keep away from the guard pages (qemu 7.2 faults on
 * masked-off lanes of vmaskmovps at a page end, where hardware does not). */
int th_guard_on(void);

/* Canaries: a pattern no kernel produces (a NaN per 32-bit word, different in every word). */
void th_canary_fill(void *buf, size_t bytes);
/* Every byte of buf[0, bytes) outside [lo, hi) still holds its canary; elem is the element size,
 * for saying where a stray write landed relative to lo. */
int th_canary_at(const char *file, int line, const void *buf, size_t bytes, size_t lo, size_t hi, size_t elem,
                 const char *fmt, ...) TH_PRINTF(8, 9);
#define TH_CANARY(buf, bytes, lo, hi, elem, ...) \
    th_canary_at(__FILE__, __LINE__, (buf), (bytes), (lo), (hi), (elem), __VA_ARGS__)
/* The same for outputs that are not one interval (strided, interleaved): every element e of elem
 * bytes with mask[e] == 0 still holds its canary; a stray write is reported relative to element
 * origin (where out[0] starts). */
int th_canary_mask_at(const char *file, int line, const void *buf, size_t bytes, const unsigned char *mask,
                      size_t elem, size_t origin, const char *fmt, ...) TH_PRINTF(8, 9);
#define TH_CANARY_MASK(buf, bytes, mask, elem, origin, ...) \
    th_canary_mask_at(__FILE__, __LINE__, (buf), (bytes), (mask), (elem), (origin), __VA_ARGS__)

/* ---- Long double helpers (for generating inputs; bounds come from contract.h) ----------------- */

/* w_j(t) = sum_r t^(3-r) M_rj and s_j = sum_r |t|^(3-r) |M_rj|. */
void th_weights_ld(const tmk_basis *m, long double t, long double w[4], long double s[4]);
/* sum_r |M_rj|. */
long double th_colabs(const tmk_basis *m, int j);
/* The precision long double really has here: LDBL_EPSILON, unless an emulator computes it with
 * fewer bits (valgrind runs x87 arithmetic in double). */
long double th_ld_epsilon(void);

#endif /* TMK_TESTS_HARNESS_H */
