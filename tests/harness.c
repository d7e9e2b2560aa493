/* harness.c -- the test harness's reporting, counting, ISA loop, guard pages and canaries (harness.h). */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include "harness.h"

#include <signal.h>
#include <stdarg.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#if defined(__aarch64__) && defined(__linux__)
#include <sys/auxv.h>
#endif

#ifndef TMK_TEST_BUILT
#if defined(__x86_64__) || defined(__i386__)
#define TMK_TEST_BUILT "scalar,sse2,avx2,avx512"
#elif defined(__aarch64__)
#define TMK_TEST_BUILT "scalar,neon"
#else
#define TMK_TEST_BUILT "scalar"
#endif
#endif

enum { TH_MAX_REPORTS = 30 };

static const char *prog = "test";
static char cur_isa[16] = "-", cur_case[160] = "-";
static unsigned long long checks;
static long failures;
static uint64_t the_seed;
static int have_seed;

/* ---- seeds and options ---------------------------------------------------------------------- */

uint64_t th_seed(int argc, char **argv)
{
    uint64_t s = 0;
    int given = 0;
    for (int i = 1; i + 1 < argc && !given; i++)
        if (strcmp(argv[i], "--seed") == 0) s = strtoull(argv[i + 1], NULL, 0), given = 1;
    const char *e = getenv("TMK_SEED");
    if (!given && e && *e) s = strtoull(e, NULL, 0), given = 1;
    if (!given) {
        uint64_t x = (uint64_t)time(NULL) * 1000003u ^ (uint64_t)getpid();
        s = th_splitmix(&x) & 0xffffffffffull; /* short enough to type back in */
    }
    the_seed = s;
    have_seed = 1;
    printf("%s: seed %llu (repeat with --seed %llu or TMK_SEED=%llu)\n", prog, (unsigned long long)s,
           (unsigned long long)s, (unsigned long long)s);
    return s;
}

double th_scale(void)
{
    const char *e = getenv("TMK_TEST_SCALE");
    double s = e && *e ? strtod(e, NULL) : 1.0;
    return s > 0.0 && s < 1000.0 ? s : 1.0;
}

int th_args(int argc, char **argv, const char **isa)
{
    *isa = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--isa") == 0 && i + 1 < argc) {
            *isa = argv[++i];
        } else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            i++;
        } else {
            fprintf(stderr, "usage: %s [--isa scalar|sse2|avx2|avx512|neon] [--seed N]\n", prog);
            return 2;
        }
    }
    return 0;
}

/* ---- reporting ---------------------------------------------------------------------------- */

static void put(const char *s)
{
    if (write(2, s, strlen(s)) < 0) _exit(1);
}

/* A kernel that touches a guard page faults: say where, not just "Segmentation fault". Only
 * async-signal-safe calls. */
static void on_fault(int sig)
{
    char d[3] = {(char)('0' + sig / 10 % 10), (char)('0' + sig % 10), 0};
    put("FAIL: fault (signal ");
    put(d);
    put(") in ");
    put(prog);
    put(" [");
    put(cur_isa);
    put(", ");
    put(cur_case);
    put("]: an access outside the arrays (guard page)\n");
    _exit(1);
}

void th_start(const char *name)
{
    prog = name;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_fault;
    sigaction(SIGSEGV, &sa, NULL);
    sigaction(SIGBUS, &sa, NULL);
}

void th_set_isa(const char *isa) { snprintf(cur_isa, sizeof cur_isa, "%s", isa); }

void th_set_case(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cur_case, sizeof cur_case, fmt, ap);
    va_end(ap);
}

const char *th_case(void) { return cur_case; }

static void vreport(const char *file, int line, const char *fmt, va_list ap)
{
    const char *base = strrchr(file, '/');
    fprintf(stderr, "FAIL %s:%d [%s, %s] ", base ? base + 1 : file, line, cur_isa, cur_case);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

static void vfail(const char *file, int line, const char *fmt, va_list ap)
{
    failures++;
    if (failures <= TH_MAX_REPORTS) vreport(file, line, fmt, ap);
    if (failures == TH_MAX_REPORTS) fprintf(stderr, "%s: further failures are counted, not printed\n", prog);
}

void th_fail_at(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfail(file, line, fmt, ap);
    va_end(ap);
}

int th_check_at(int ok, const char *file, int line, const char *fmt, ...)
{
    checks++;
    if (ok) return 1;
    va_list ap;
    va_start(ap, fmt);
    vfail(file, line, fmt, ap);
    va_end(ap);
    return 0;
}

void th_fatal_at(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vreport(file, line, fmt, ap);
    va_end(ap);
    fflush(NULL);
    exit(1);
}

int th_status_at(tmk_status got, tmk_status want, const char *file, int line, const char *call)
{
    return th_check_at(got == want, file, line, "%s returned %d (%s), want %d (%s)", call, (int)got,
                       tmk_status_string(got), (int)want, tmk_status_string(want));
}

/* tc_ld_resolves, asked once per precision (it adds in long double, slow under emulation). */
static int resolves(tc_prec p)
{
    static int known[2] = {-1, -1};
    if (known[p] < 0) known[p] = tc_ld_resolves(p);
    return known[p];
}

/* e < scale * bound in long double, known from their roundings to double alone (ed, bd: 2^-53
 * relative where normal) where e is clearly below: the margin 2^-40 covers those roundings, the
 * product's and long double's own (2^-53 at the least, valgrind's), the floor 2^-1000 keeps every
 * rounding relative, and NaN or Inf anywhere answers 0. th_value_at's shortcut past soft-float
 * work (AArch64's long double), never a verdict of its own: 0 sends it to the long double test. */
static int surely_below(double ed, double bd, double scale)
{
    const double t = scale * bd * (1.0 - 0x1p-40);
    return bd >= DBL_MIN && t >= 0x1p-1000 && t <= DBL_MAX && ed < t;
}

int th_value_at(const char *file, int line, th_stat *st, tc_prec p, long double got, const tc_expect *x,
                const char *fmt, ...)
{
    int ok = 1;
    char what[320];
    if (x->nan) {
        checks++;
        ok = got != got;
        if (ok) return 1;
    } else if (!x->applies) {
        if (st) st->outside++;
        return 1;
    } else if (!resolves(p)) {
        if (st) st->unresolved++;
        return 1;
    } else {
        checks++;
        /* Where long double is software its every operation counts: e below the bound (so below
         * bound + slack, slack >= 0) passes tc_ok, and e below worst x bound cannot be a new worst,
         * both seen in double where that is certain; tc_ok and the long double test otherwise. */
        const long double e = fabsl(got - x->exact);
        const double ed = (double)e, bd = (double)x->bound;
        ok = (surely_below(ed, bd, 1.0) && x->slack >= 0.0L) || tc_ok(got, x);
        if (ok) {
            /* The ratio (a division) only when it can be a new worst. */
            if (st && (st->held++, !surely_below(ed, bd, st->worst) && e > (long double)st->worst * x->bound)) {
                const double r = (double)tc_ratio(got, x);
                if (r > st->worst) st->worst = r;
            }
            return 1;
        }
        if (st) st->held++;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (x->nan)
        th_fail_at(file, line, "%s: got %La, want NaN", what, got);
    else
        th_fail_at(file, line, "%s: got %La, exact %La, |err| %.4Lg > bound %.4Lg (%.3Lg x the bound)", what, got,
                   x->exact, fabsl(got - x->exact), x->bound, tc_ratio(got, x));
    return 0;
}

void th_stat_add(th_stat *to, const th_stat *from)
{
    to->held += from->held;
    to->outside += from->outside;
    to->unresolved += from->unresolved;
    if (from->worst > to->worst) to->worst = from->worst;
}

static int same_elem(const unsigned char *a, const unsigned char *b, size_t elem, int nan_any)
{
    if (memcmp(a, b, elem) == 0) return 1;
    if (!nan_any) return 0;
    if (elem == sizeof(float)) {
        float x, y;
        memcpy(&x, a, sizeof x);
        memcpy(&y, b, sizeof y);
        return x != x && y != y;
    }
    double x, y;
    memcpy(&x, a, sizeof x);
    memcpy(&y, b, sizeof y);
    return x != x && y != y;
}

static double elem_value(const unsigned char *p, size_t elem)
{
    if (elem == sizeof(float)) {
        float x;
        memcpy(&x, p, sizeof x);
        return x;
    }
    double x;
    memcpy(&x, p, sizeof x);
    return x;
}

int th_same_at(const char *file, int line, const void *got, const void *want, size_t n, size_t elem,
               int nan_any, const char *fmt, ...)
{
    const unsigned char *a = got, *b = want;
    checks++;
    if (!nan_any && (n == 0 || memcmp(a, b, n * elem) == 0)) return 1;
    for (size_t i = 0; i < n; i++) {
        if (same_elem(a + i * elem, b + i * elem, elem, nan_any)) continue;
        char what[320];
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(what, sizeof what, fmt, ap);
        va_end(ap);
        th_fail_at(file, line, "%s: element %zu is %a, want %a bit for bit", what, i, elem_value(a + i * elem, elem),
                   elem_value(b + i * elem, elem));
        return 0;
    }
    return 1;
}

size_t th_differences(const void *a, const void *b, size_t n, size_t elem)
{
    size_t d = 0;
    for (size_t i = 0; i < n; i++)
        d += !same_elem((const unsigned char *)a + i * elem, (const unsigned char *)b + i * elem, elem, 1);
    return d;
}

unsigned long long th_checks(void) { return checks; }
long th_failures(void) { return failures; }

int th_finish(void)
{
    if (failures) {
        printf("%s: %ld failures in %llu checks", prog, failures, checks);
        if (have_seed) printf(" (seed %llu)", (unsigned long long)the_seed);
        printf("\n");
        return 1;
    }
    printf("%s: ok, %llu checks\n", prog, checks);
    return 0;
}

/* ---- ISAs ---------------------------------------------------------------------------------------- */

const char *const th_isa_names[TMK_ISA_COUNT] = {"scalar", "sse2", "avx2", "avx512", "neon"};

tmk_isa th_isa_parse(const char *name)
{
    for (int i = 0; i < TMK_ISA_COUNT; i++)
        if (strcmp(name, th_isa_names[i]) == 0) return (tmk_isa)i;
    return TMK_ISA_COUNT;
}

int th_isa_fused(tmk_isa isa) { return isa == TMK_ISA_AVX2 || isa == TMK_ISA_AVX512 || isa == TMK_ISA_NEON; }

int th_cpu_has(tmk_isa isa)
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

int th_in_list(const char *list, tmk_isa isa)
{
    if ((unsigned)isa >= TMK_ISA_COUNT) return 0;
    const char *name = th_isa_names[isa];
    const size_t len = strlen(name);
    for (const char *p = list; p && *p;) {
        const char *end = strchr(p, ',');
        size_t l = end ? (size_t)(end - p) : strlen(p);
        if (l == len && strncmp(p, name, len) == 0) return 1;
        p = end ? end + 1 : NULL;
    }
    return 0;
}

const char *th_built(void) { return TMK_TEST_BUILT; }

void th_check_available(void)
{
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        const int expect = th_in_list(th_built(), (tmk_isa)i) && th_cpu_has((tmk_isa)i);
        TH_CHECK(tmk_isa_available((tmk_isa)i) == expect,
                 "tmk_isa_available(%s) = %d, but built in (%s) and CPU support give %d", th_isa_names[i],
                 tmk_isa_available((tmk_isa)i), th_built(), expect);
    }
}

int th_isa_plan(const char *want, int group, th_isas *plan)
{
    plan->n = 0;
    if (!want) {
        for (int i = 0; i < TMK_ISA_COUNT; i++) {
            if (tmk_isa_available((tmk_isa)i))
                plan->isa[plan->n++] = (tmk_isa)i;
            else if (th_cpu_has((tmk_isa)i) || th_in_list(th_built(), (tmk_isa)i))
                printf("%s: %s skipped: %s\n", prog, th_isa_names[i],
                       th_in_list(th_built(), (tmk_isa)i) ? "this CPU cannot run it" : "not built in");
        }
        return 0;
    }
    const tmk_isa isa = th_isa_parse(want);
    if (isa == TMK_ISA_COUNT) {
        fprintf(stderr, "%s: unknown ISA '%s'\n", prog, want);
        return 2;
    }
    if (!tmk_isa_available(isa)) {
        if (isa == TMK_ISA_SCALAR || failures) {
            fprintf(stderr, "%s: %s is not available: FAIL\n", prog, want);
            return 1;
        }
        printf("%s: %s cannot run on this machine: SKIP\n", prog, want);
        return 77;
    }
    plan->isa[plan->n++] = isa;
    for (int i = 0; group && i < TMK_ISA_COUNT; i++)
        if (i != (int)isa && tmk_isa_available((tmk_isa)i) && th_isa_fused((tmk_isa)i) == th_isa_fused(isa))
            plan->isa[plan->n++] = (tmk_isa)i;
    return 0;
}

static int cur_fused;

void th_select(tmk_isa isa)
{
    th_set_isa(tmk_isa_name(isa));
    cur_fused = th_isa_fused(isa);
    TH_OK(tmk_isa_select(isa));
    TH_CHECK(tmk_isa_active() == isa, "tmk_isa_active() = %d after selecting %d", (int)tmk_isa_active(), (int)isa);
}

typedef struct rec_t { char key[160]; int fused; void *data; size_t bytes; } rec_t;
static rec_t *recs;
static size_t nrecs, caprecs;
/* An open-addressing index of recs by (fused, key): curve_obj records tens of thousands of keys
 * per group, too many for a linear search. Slots hold record index + 1, 0 for empty. */
static size_t *slots, nslots;
static unsigned long long group_compared;

static size_t key_hash(const char *key, int fused)
{
    const uint64_t h = th_hash(TH_HASH_INIT ^ (uint64_t)fused, key, strlen(key));
    return (size_t)(h ^ (h >> 29));
}

static size_t *slot_of(const char *key, int fused)
{
    for (size_t i = key_hash(key, fused) & (nslots - 1);; i = (i + 1) & (nslots - 1)) {
        const size_t r = slots[i];
        if (!r || (recs[r - 1].fused == fused && strcmp(recs[r - 1].key, key) == 0)) return &slots[i];
    }
}

static void index_grow(void)
{
    free(slots);
    nslots = nslots ? 2 * nslots : 1024;
    slots = th_calloc(nslots, sizeof *slots);
    for (size_t i = 0; i < nrecs; i++) *slot_of(recs[i].key, recs[i].fused) = i + 1;
}

void th_group_record(const char *key, const void *data, size_t bytes)
{
    if (strlen(key) >= sizeof recs->key) TH_FATAL("group key too long (%zu bytes): %.60s...", strlen(key), key);
    if (2 * (nrecs + 1) > nslots) index_grow();
    size_t *slot = slot_of(key, cur_fused);
    if (*slot) {
        const rec_t *rec = &recs[*slot - 1];
        TH_CHECK(rec->bytes == bytes && memcmp(rec->data, data, bytes) == 0, "%s: differs from the other %s ISA's bits",
                 key, cur_fused ? "fused" : "unfused");
        group_compared += bytes;
        return;
    }
    if (nrecs == caprecs) {
        caprecs = caprecs ? 2 * caprecs : 256;
        rec_t *grown = realloc(recs, caprecs * sizeof *recs);
        if (!grown) TH_FATAL("out of memory");
        recs = grown;
    }
    rec_t *r = &recs[nrecs++];
    snprintf(r->key, sizeof r->key, "%s", key);
    r->fused = cur_fused;
    r->bytes = bytes;
    r->data = th_calloc(bytes, 1);
    memcpy(r->data, data, bytes);
    *slot = nrecs;
}

unsigned long long th_group_compared(void) { return group_compared; }

/* ---- memory ------------------------------------------------------------------------------------- */

void *th_calloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p) TH_FATAL("out of memory (%zu x %zu bytes)", n, size);
    return p;
}

void th_guard_init(th_guard *g, size_t bytes)
{
    const size_t page = (size_t)sysconf(_SC_PAGESIZE), body = (bytes + page - 1) / page * page;
    g->len = body + 2 * page;
    g->map = mmap(NULL, g->len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (g->map == MAP_FAILED || mprotect(g->map, page, PROT_NONE) || mprotect(g->map + page + body, page, PROT_NONE))
        TH_FATAL("mmap/mprotect of %zu guarded bytes failed", bytes);
    g->begin = g->map + page;
    g->end = g->map + page + body;
}

void th_guard_free(th_guard *g) { munmap(g->map, g->len); }

void *th_guard_tail(th_guard *g, size_t bytes)
{
    const int on = th_guard_on();
    const size_t need = bytes + (on ? 0 : 64);
    if (!g->map || (size_t)(g->end - g->begin) < need) {
        if (g->map) th_guard_free(g);
        th_guard_init(g, need);
    }
    return on ? g->end - bytes : g->begin + 64;
}

int th_guard_on(void)
{
    const char *e = getenv("TMK_TEST_GUARD");
    return !(e && strcmp(e, "0") == 0);
}

#define TH_CANARY_WORD 0x7fa5c3e1u /* a NaN no kernel produces, varied by position */

void th_canary_fill(void *buf, size_t bytes)
{
    unsigned char *p = buf;
    size_t i = 0;
    for (; i + 4 <= bytes; i += 4) {
        const uint32_t w = TH_CANARY_WORD ^ (uint32_t)(i / 4);
        memcpy(p + i, &w, 4);
    }
    const uint32_t w = TH_CANARY_WORD ^ (uint32_t)(i / 4);
    memcpy(p + i, &w, bytes - i);
}

/* Whether byte i of a filled region still holds its canary (th_canary_fill's word i / 4). */
static int canary_byte_ok(const unsigned char *p, size_t i)
{
    const uint32_t w = TH_CANARY_WORD ^ (uint32_t)(i / 4);
    unsigned char c;
    memcpy(&c, (const unsigned char *)&w + i % 4, 1);
    return p[i] == c;
}

/* The first byte of p[i, end) that lost its canary, or end: whole words where they fit (the byte
 * loop with a division per byte was a fifth of the checking programs' time, more under qemu and
 * valgrind), bytes at the ends and in a word that differs. */
static size_t canary_run(const unsigned char *p, size_t i, size_t end)
{
    for (; i < end && i % 4; i++)
        if (!canary_byte_ok(p, i)) return i;
    for (; i + 4 <= end; i += 4) {
        const uint32_t w = TH_CANARY_WORD ^ (uint32_t)(i / 4);
        if (memcmp(p + i, &w, 4) != 0) break;
    }
    for (; i < end; i++)
        if (!canary_byte_ok(p, i)) return i;
    return end;
}

/* The first byte of buf[0, bytes) outside the outputs that lost its canary: outputs are [lo, hi),
 * or with mask the elements whose mask byte is nonzero. bytes when there is none. The runs of
 * canary bytes between outputs are checked in turn, lowest first. */
static size_t canary_lost(const unsigned char *p, size_t bytes, size_t lo, size_t hi, const unsigned char *mask,
                          size_t elem)
{
    size_t i = 0;
    while (i < bytes) {
        size_t end;
        if (!mask) {
            if (i >= lo && i < hi) {
                i = hi;
                continue;
            }
            end = i < lo && lo < bytes ? lo : bytes;
        } else {
            size_t e = i / elem;
            if (mask[e]) {
                i = (e + 1) * elem;
                continue;
            }
            while ((e + 1) * elem < bytes && !mask[e + 1]) e++;
            end = (e + 1) * elem < bytes ? (e + 1) * elem : bytes;
        }
        const size_t j = canary_run(p, i, end);
        if (j < end) return j;
        i = end;
    }
    return bytes;
}

static int canary_report(const char *file, int line, size_t i, size_t bytes, size_t lo, size_t elem,
                         const char *outputs, const char *fmt, va_list ap)
{
    checks++;
    if (i == bytes) return 1;
    char what[320];
    vsnprintf(what, sizeof what, fmt, ap);
    const ptrdiff_t d = (ptrdiff_t)i - (ptrdiff_t)lo, e = (ptrdiff_t)elem;
    th_fail_at(file, line, "%s: wrote outside %s: element %td relative to out", what, outputs,
               d >= 0 ? d / e : -((-d + e - 1) / e));
    return 0;
}

int th_canary_at(const char *file, int line, const void *buf, size_t bytes, size_t lo, size_t hi, size_t elem,
                 const char *fmt, ...)
{
    const size_t i = canary_lost(buf, bytes, lo, hi, NULL, elem);
    char outputs[48];
    snprintf(outputs, sizeof outputs, "out[0..%zu)", (hi - lo) / elem);
    va_list ap;
    va_start(ap, fmt);
    const int ok = canary_report(file, line, i, bytes, lo, elem, outputs, fmt, ap);
    va_end(ap);
    return ok;
}

int th_canary_mask_at(const char *file, int line, const void *buf, size_t bytes, const unsigned char *mask,
                      size_t elem, size_t origin, const char *fmt, ...)
{
    const size_t i = canary_lost(buf, bytes, 0, 0, mask, elem);
    va_list ap;
    va_start(ap, fmt);
    const int ok = canary_report(file, line, i, bytes, origin * elem, elem, "the output elements", fmt, ap);
    va_end(ap);
    return ok;
}

/* ---- long double helpers ----------------------------------------------------------------------- */

void th_weights_ld(const tmk_basis *m, long double t, long double w[4], long double s[4])
{
    const long double a = fabsl(t);
    const long double p[4] = {t * t * t, t * t, t, 1.0L}, q[4] = {a * a * a, a * a, a, 1.0L};
    for (int j = 0; j < 4; j++) {
        w[j] = 0.0L;
        s[j] = 0.0L;
        for (int r = 0; r < 4; r++) {
            w[j] += p[r] * (long double)m->m[r][j];
            s[j] += q[r] * fabsl((long double)m->m[r][j]);
        }
    }
}

long double th_colabs(const tmk_basis *m, int j)
{
    long double s = 0.0L;
    for (int r = 0; r < 4; r++) s += fabsl((long double)m->m[r][j]);
    return s;
}

long double th_ld_epsilon(void)
{
    volatile long double one = 1.0L, x = 1.0L, sum;
    for (;;) {
        sum = one + x / 2;
        if (sum == one) break;
        x /= 2;
    }
    return x > LDBL_EPSILON ? x : LDBL_EPSILON;
}
