/* errors.c -- every argument error of every entry point, in tmk.h's order, that refusals write nothing, and the bad-input table. */
/* Usage: errors [--table | --check-table FILE]: --table prints docs/bad-inputs.md from the cases run. */
#define _POSIX_C_SOURCE 200809L
#include <limits.h>
#include <stddef.h>
#include <sys/resource.h>
#include <sys/wait.h>
#define TT_WANT_CHECK
#include "testutil.h"

#if defined(__SANITIZE_ADDRESS__)
#define TT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TT_ASAN 1
#endif
#endif

/* Every EXPECT is also a row of the bad-input table (docs/bad-inputs.md): its description, whose
 * first word is the entry point, and the status it must get. */
static void row_add(const char *desc, const char *outcome);
static const char *const status_names[] = {"TMK_OK", "TMK_ERR_NULL", "TMK_ERR_SIZE", "TMK_ERR_OVERLAP",
                                           "TMK_ERR_UNSUPPORTED", "TMK_ERR_NOMEM", "TMK_ERR_DOMAIN"};
#define EXPECT(got, want, ...)                                                              \
    do {                                                                                    \
        const tmk_status g_ = (got), w_ = (want);                                           \
        char d_[256];                                                                       \
        snprintf(d_, sizeof d_, __VA_ARGS__);                                               \
        row_add(d_, (unsigned)w_ < 7 ? status_names[w_] : "?");                             \
        checks++;                                                                           \
        if (g_ != w_) {                                                                     \
            failures++;                                                                     \
            fprintf(stderr, "FAIL %s:%d: status %d (%s), want %d (%s): %s\n", __FILE__, __LINE__, \
                    (int)g_, tmk_status_string(g_), (int)w_, tmk_status_string(w_), d_);    \
        }                                                                                   \
    } while (0)

/* One arena holds every array, so overlaps of any shape are pointers into it; it is filled with
 * canaries before each refused call and must be unchanged afterwards. */
#define N 8
#define ARENA 1024
static float arena[ARENA], snapshot[ARENA];
static double arena64[ARENA], snapshot64[ARENA];
static const size_t BIG = PTRDIFF_MAX / sizeof(float) + 1; /* the first n whose bytes overflow */

static void arm(void)
{
    for (int i = 0; i < ARENA; i++) arena[i] = tt_from_bits(0x7f800001u + (uint32_t)i); /* NaN canaries */
    memcpy(snapshot, arena, sizeof arena);
    for (int i = 0; i < ARENA; i++) {
        const uint64_t b = 0x7ff0000000000001ull + (uint64_t)i;
        memcpy(&arena64[i], &b, sizeof b);
    }
    memcpy(snapshot64, arena64, sizeof arena64);
}
static int untouched(void)
{
    return memcmp(snapshot, arena, sizeof arena) == 0 && memcmp(snapshot64, arena64, sizeof arena64) == 0;
}

/* Inputs that are finite (for the calls that must succeed) in their own regions of the arena. */
static float *T, *K[4], *O, *O2;
static void layout(void)
{
    T = arena + 16;
    for (int j = 0; j < 4; j++) K[j] = arena + 64 + 48 * j;
    O = arena + 512;
    O2 = arena + 600;
}
static void fill_inputs(void)
{
    for (int i = 0; i < 40; i++) {
        T[i] = (float)(i % 9) / 8.0f;
        for (int j = 0; j < 4; j++) K[j][i] = (float)(i + 1) * 0.25f + (float)j;
    }
}
static tmk_knots_f32 knots(void)
{
    tmk_knots_f32 k = {{K[0], K[1], K[2], K[3]}};
    return k;
}

/* The three single-output entry points behind one signature: 0 reference, 1 direct, 2 table. */
static const tmk_basis *g_basis;
static const tmk_lut *g_lut;
static const char *const single_name[3] = {"tmk_eval_reference_f32", "tmk_eval_f32", "tmk_eval_lut_f32"};
static tmk_status single(int which, int null_head, const float *t, tmk_knots_f32 k, float *out, size_t n)
{
    switch (which) {
    case 0: return tmk_eval_reference_f32(null_head ? NULL : g_basis, t, k, out, n);
    case 1: return tmk_eval_f32(null_head ? NULL : g_basis, t, k, out, n);
    default: return tmk_eval_lut_f32(null_head ? NULL : g_lut, t, k, out, n);
    }
}

/* A refused call must return want and leave the whole arena as it was. */
#define REFUSED(call, want, ...)          \
    do {                                  \
        arm();                            \
        EXPECT((call), (want), __VA_ARGS__); \
        CHECK(untouched(), __VA_ARGS__);  \
    } while (0)

static void test_single(int w)
{
    const char *name = single_name[w];
    tmk_knots_f32 k = knots(), nk = {{NULL, NULL, NULL, NULL}};
    /* 1. n == 0: OK whatever the pointers. */
    EXPECT(single(w, 1, NULL, nk, NULL, 0), TMK_OK, "%s n=0, all NULL", name);
    EXPECT(single(w, 0, T, k, O, 0), TMK_OK, "%s n=0", name);
    EXPECT(single(w, 0, T, k, T + 1, 0), TMK_OK, "%s n=0 with an overlap", name);
    /* 2. NULL in each position. */
    REFUSED(single(w, 1, T, k, O, N), TMK_ERR_NULL, "%s NULL basis/table", name);
    REFUSED(single(w, 0, NULL, k, O, N), TMK_ERR_NULL, "%s NULL t", name);
    REFUSED(single(w, 0, T, k, NULL, N), TMK_ERR_NULL, "%s NULL out", name);
    for (int j = 0; j < 4; j++) {
        tmk_knots_f32 kj = k;
        kj.k[j] = NULL;
        REFUSED(single(w, 0, T, kj, O, N), TMK_ERR_NULL, "%s NULL knot %d", name, j);
    }
    /* NULL comes before SIZE, SIZE before overlap. */
    REFUSED(single(w, 0, NULL, k, O, BIG), TMK_ERR_NULL, "%s NULL t and huge n", name);
    REFUSED(single(w, 0, T, k, T + 1, BIG), TMK_ERR_SIZE, "%s huge n and an overlap", name);
    REFUSED(single(w, 1, T, k, T + 1, N), TMK_ERR_NULL, "%s NULL basis and an overlap", name);
    /* 3. Sizes whose bytes overflow. */
    REFUSED(single(w, 0, T, k, O, BIG), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/4 + 1", name);
    REFUSED(single(w, 0, T, k, O, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX", name);
    /* 4. Overlaps: out partially over t or a knot (by one float either way, at either end). */
    const ptrdiff_t shifts[] = {1, -1, N - 1, -(N - 1), 3};
    for (size_t q = 0; q < sizeof shifts / sizeof shifts[0]; q++) {
        const ptrdiff_t s = shifts[q];
        REFUSED(single(w, 0, T, k, T + s, N), TMK_ERR_OVERLAP, "%s out = t %+td", name, s);
        for (int j = 0; j < 4; j++)
            REFUSED(single(w, 0, T, k, K[j] + s, N), TMK_ERR_OVERLAP, "%s out = k%d %+td", name, j, s);
    }
    /* Adjacent is not an overlap; exactly in place is allowed; inputs may alias each other. */
    fill_inputs();
    float want[N];
    EXPECT(single(w, 0, T, k, O, N), TMK_OK, "%s", name);
    memcpy(want, O, sizeof want);
    memcpy(O2, T, N * sizeof(float));
    memcpy(O2 + N, T, N * sizeof(float));
    EXPECT(single(w, 0, O2 + N, k, O2, N), TMK_OK, "%s out ends where t starts", name);
    CHECK(memcmp(O2, want, sizeof want) == 0, "%s adjacent result", name);
    memcpy(O2, T, N * sizeof(float));
    EXPECT(single(w, 0, O2, k, O2 + N, N), TMK_OK, "%s out starts where t ends", name);
    CHECK(memcmp(O2 + N, want, sizeof want) == 0, "%s adjacent result", name);
    memcpy(O2, T, N * sizeof(float));
    EXPECT(single(w, 0, O2, k, O2, N), TMK_OK, "%s out == t", name);
    CHECK(memcmp(O2, want, sizeof want) == 0, "%s in place over t", name);
    for (int j = 0; j < 4; j++) {
        tmk_knots_f32 kj = k;
        memcpy(O2, K[j], N * sizeof(float));
        kj.k[j] = O2;
        EXPECT(single(w, 0, T, kj, O2, N), TMK_OK, "%s out == k%d", name, j);
        CHECK(memcmp(O2, want, sizeof want) == 0, "%s in place over k%d", name, j);
    }
    tmk_knots_f32 alias = {{T, T, K[2], T}};
    EXPECT(single(w, 0, T, alias, O, N), TMK_OK, "%s inputs aliasing each other", name);
}

static void test_batched(void)
{
    const tmk_basis *m = g_basis;
    tmk_knots_f32 ch[3], nch[3] = {{{NULL}}};
    /* Channel c's knots at K[j] + 8c (K arrays hold 48 floats, so the three channels are apart). */
    for (int c = 0; c < 3; c++)
        for (int j = 0; j < 4; j++) ch[c].k[j] = K[j] + 16 * c;
    float *out[3] = {O, O + 16, O + 32}, *nout[3] = {NULL, NULL, NULL};
    const char *f = "tmk_eval_batched_f32";

    EXPECT(tmk_eval_batched_f32(NULL, NULL, NULL, NULL, 3, 0), TMK_OK, "%s n=0, all NULL", f);
    EXPECT(tmk_eval_batched_f32(NULL, NULL, NULL, NULL, 0, N), TMK_OK, "%s nchannels=0, all NULL", f);
    EXPECT(tmk_eval_batched_f32(m, T, nch, nout, 3, 0), TMK_OK, "%s n=0, NULL channel arrays", f);
    REFUSED(tmk_eval_batched_f32(NULL, T, ch, out, 3, N), TMK_ERR_NULL, "%s NULL basis", f);
    REFUSED(tmk_eval_batched_f32(m, NULL, ch, out, 3, N), TMK_ERR_NULL, "%s NULL t", f);
    REFUSED(tmk_eval_batched_f32(m, T, NULL, out, 3, N), TMK_ERR_NULL, "%s NULL channels", f);
    REFUSED(tmk_eval_batched_f32(m, T, ch, NULL, 3, N), TMK_ERR_NULL, "%s NULL out", f);
    for (int c = 0; c < 3; c++) {
        float *o2[3] = {out[0], out[1], out[2]};
        o2[c] = NULL;
        REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_NULL, "%s NULL out[%d]", f, c);
        for (int j = 0; j < 4; j++) {
            tmk_knots_f32 c2[3] = {ch[0], ch[1], ch[2]};
            c2[c].k[j] = NULL;
            REFUSED(tmk_eval_batched_f32(m, T, c2, out, 3, N), TMK_ERR_NULL, "%s NULL channel %d knot %d", f, c, j);
        }
    }
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, 3, BIG), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/4 + 1", f);
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, 3, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX", f);
    /* nchannels too large: refused before any channel entry is read (these arrays have 3). */
    const size_t bigc = PTRDIFF_MAX / sizeof(tmk_knots_f32) + 1;
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, bigc, N), TMK_ERR_SIZE, "%s nchannels = PTRDIFF_MAX/32 + 1", f);
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, SIZE_MAX, N), TMK_ERR_SIZE, "%s nchannels = SIZE_MAX", f);
    /* The order: the four array pointers before sizes, per-channel pointers after them. */
    REFUSED(tmk_eval_batched_f32(m, NULL, ch, out, bigc, N), TMK_ERR_NULL, "%s NULL t, huge nchannels", f);
    REFUSED(tmk_eval_batched_f32(NULL, T, ch, out, 3, BIG), TMK_ERR_NULL, "%s NULL basis, huge n", f);
    {
        float *o2[3] = {NULL, out[1], out[2]};
        REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, BIG), TMK_ERR_SIZE, "%s NULL out[0], huge n", f);
        REFUSED(tmk_eval_batched_f32(m, T, nch, nout, bigc, N), TMK_ERR_SIZE, "%s NULL channel entries, huge nchannels", f);
        float *o3[3] = {T, out[1], NULL};
        REFUSED(tmk_eval_batched_f32(m, T, ch, o3, 3, N), TMK_ERR_NULL, "%s an overlap and a NULL out[2]", f);
    }
    /* Overlaps. */
    for (int c = 0; c < 3; c++) {
        float *o2[3];
        const ptrdiff_t shifts[] = {0, 1, -1, N - 1, -(N - 1)};
        for (size_t q = 0; q < sizeof shifts / sizeof shifts[0]; q++) {
            const ptrdiff_t s = shifts[q];
            memcpy(o2, out, sizeof o2);
            o2[c] = T + s;
            REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_OVERLAP, "%s out[%d] = t %+td", f, c, s);
            for (int d = 0; d < 3; d++)
                for (int j = 0; j < 4; j++) {
                    if (d == c && s == 0) continue; /* in place: allowed, tested below */
                    memcpy(o2, out, sizeof o2);
                    o2[c] = (float *)ch[d].k[j] + s;
                    REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_OVERLAP,
                            "%s out[%d] = channel %d knot %d %+td", f, c, d, j, s);
                }
            for (int d = 0; d < 3; d++) {
                if (d == c) continue;
                memcpy(o2, out, sizeof o2);
                o2[c] = o2[d] + s;
                REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_OVERLAP,
                        "%s out[%d] = out[%d] %+td", f, c, d, s);
            }
        }
    }
    /* Shared input arrays: out[0] exactly its own knot, but channel 1 reads the same array. */
    {
        tmk_knots_f32 c2[3] = {ch[0], ch[1], ch[2]};
        c2[1].k[2] = c2[0].k[1];
        float *o2[3] = {(float *)c2[0].k[1], out[1], out[2]};
        REFUSED(tmk_eval_batched_f32(m, T, c2, o2, 3, N), TMK_ERR_OVERLAP,
                "%s out[0] = its own knot that channel 1 also reads", f);
    }
    /* In place and adjacent: accepted, results equal to the plain call's. */
    fill_inputs();
    float want[3][N];
    EXPECT(tmk_eval_batched_f32(m, T, ch, out, 3, N), TMK_OK, "%s", f);
    for (int c = 0; c < 3; c++) memcpy(want[c], out[c], sizeof want[c]);
    for (int j = 0; j < 4; j++) {
        tmk_knots_f32 c2[3];
        float *o2[3], copy[3][N];
        for (int c = 0; c < 3; c++) {
            c2[c] = ch[c];
            const int jj = (j + c) % 4;
            memcpy(copy[c], ch[c].k[jj], sizeof copy[c]);
            c2[c].k[jj] = copy[c];
            o2[c] = copy[c];
        }
        EXPECT(tmk_eval_batched_f32(m, T, c2, o2, 3, N), TMK_OK, "%s out[c] == own knot", f);
        for (int c = 0; c < 3; c++) CHECK(memcmp(copy[c], want[c], sizeof want[c]) == 0, "%s in place channel %d", f, c);
    }
    {
        float *o2[3] = {O2, O2 + N, O2 + 2 * N}; /* back to back, no overlap */
        EXPECT(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_OK, "%s adjacent outputs", f);
        for (int c = 0; c < 3; c++) CHECK(memcmp(o2[c], want[c], sizeof want[c]) == 0, "%s adjacent channel %d", f, c);
        tmk_knots_f32 same[3] = {ch[0], ch[0], ch[0]}; /* channels sharing inputs, distinct outputs */
        EXPECT(tmk_eval_batched_f32(m, T, same, o2, 3, N), TMK_OK, "%s channels sharing knots", f);
        for (int c = 0; c < 3; c++) CHECK(memcmp(o2[c], want[0], sizeof want[0]) == 0, "%s shared knots %d", f, c);
    }
}

#define R float
#define SFX f32
#define RK tmk_knots_f32
#define EA arena
#define SAMPLE_MAX ((size_t)1 << 24)
#define E_DIRECT 0
#define E_WRAP 0
#include "errors_tmpl.h"
#undef R
#undef SFX
#undef RK
#undef EA
#undef SAMPLE_MAX
#undef E_DIRECT
#undef E_WRAP
#define R double
#define SFX f64
#define RK tmk_knots_f64
#define EA arena64
#define SAMPLE_MAX ((size_t)1 << 53)
#define E_DIRECT 1
#define E_WRAP 1
#include "errors_tmpl.h"

static void test_lut_create(void)
{
    const tmk_basis m = tmk_basis_catmull_rom();
    tmk_lut *lut;
    tmk_lut *const junk = (tmk_lut *)(void *)&snapshot[0]; /* "not NULL"; never dereferenced */
    static const size_t bad[] = {0, 1, ((size_t)1 << 20) + 1, SIZE_MAX};
    for (size_t q = 0; q < sizeof bad / sizeof bad[0]; q++) {
        lut = junk;
        EXPECT(tmk_lut_create(&m, bad[q], &lut), TMK_ERR_SIZE, "tmk_lut_create(entries=%zu)", bad[q]);
        CHECK(lut == NULL, "*lut not NULL after failure (entries=%zu)", bad[q]);
    }
    static const size_t good[] = {2, 3, ((size_t)1 << 20)};
    for (size_t q = 0; q < sizeof good / sizeof good[0]; q++) {
        lut = NULL;
        EXPECT(tmk_lut_create(&m, good[q], &lut), TMK_OK, "tmk_lut_create(entries=%zu)", good[q]);
        CHECK(lut != NULL, "no table for %zu entries", good[q]);
        CHECK(tmk_lut_entries(lut) == good[q], "tmk_lut_entries = %zu", tmk_lut_entries(lut));
        const double e = tmk_lut_weight_error(lut);
        CHECK(e >= 0 && isfinite(e), "weight error %g", e);
        tmk_lut_destroy(lut);
    }
    CHECK(TMK_LUT_MAX_ENTRIES == ((size_t)1 << 20), "TMK_LUT_MAX_ENTRIES");
    /* A NaN or infinity in any entry: DOMAIN. Finite entries of any size are accepted. */
    const double nonfinite[] = {NAN, -NAN, INFINITY, -INFINITY};
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++)
            for (int q = 0; q < 4; q++) {
                tmk_basis b = m;
                b.m[r][j] = nonfinite[q];
                lut = junk;
                EXPECT(tmk_lut_create(&b, 16, &lut), TMK_ERR_DOMAIN, "tmk_lut_create basis entry [%d][%d] = %s", r, j,
                       q == 0 ? "NaN" : q == 1 ? "-NaN" : q == 2 ? "+Inf" : "-Inf");
                CHECK(lut == NULL, "*lut not NULL after DOMAIN");
            }
    {
        tmk_basis b = m;
        b.m[0][0] = 1e300;
        b.m[3][3] = DBL_MIN / 4; /* subnormal */
        lut = NULL;
        EXPECT(tmk_lut_create(&b, 16, &lut), TMK_OK, "tmk_lut_create huge and subnormal finite basis entries");
        tmk_lut_destroy(lut);
    }
    /* NULLs. */
    lut = junk;
    EXPECT(tmk_lut_create(NULL, 16, &lut), TMK_ERR_NULL, "tmk_lut_create(NULL basis)");
    CHECK(lut == NULL, "*lut not NULL after NULL basis");
    EXPECT(tmk_lut_create(&m, 16, NULL), TMK_ERR_NULL, "tmk_lut_create(lut NULL)");
    lut = junk;
    EXPECT(tmk_lut_create(NULL, 0, &lut), TMK_ERR_NULL, "tmk_lut_create(NULL basis, 0 entries)");
    CHECK(lut == NULL, "*lut not NULL");
    /* Size and domain errors together: either is a truthful answer, and *lut is NULL. */
    tmk_basis b = m;
    b.m[1][1] = NAN;
    lut = junk;
    const tmk_status s = tmk_lut_create(&b, 1, &lut);
    CHECK(s == TMK_ERR_SIZE || s == TMK_ERR_DOMAIN, "entries 1 and NaN basis: %d", (int)s);
    CHECK(lut == NULL, "*lut not NULL");

    tmk_lut_destroy(NULL);
    CHECK(isnan(tmk_lut_weight_error(NULL)), "tmk_lut_weight_error(NULL) = %g", tmk_lut_weight_error(NULL));
    CHECK(tmk_lut_entries(NULL) == 0, "tmk_lut_entries(NULL)");

#if defined(__linux__) && !defined(TT_ASAN)
    /* Out of memory: in a child whose address space leaves no room for a 2^20-entry table (32
     * MiB). (Not under ASan, which reserves terabytes of shadow.) */
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        struct rlimit rl;
        long pages = 0;
        FILE *f = fopen("/proc/self/statm", "r");
        if (!f || fscanf(f, "%ld", &pages) != 1) _exit(3);
        fclose(f);
        rl.rlim_cur = rl.rlim_max = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + ((rlim_t)8 << 20);
        if (setrlimit(RLIMIT_AS, &rl) != 0) _exit(3);
        /* Emulators (qemu-user) do not pass RLIMIT_AS on: then there is nothing to test. */
        void *probe = malloc((size_t)64 << 20);
        if (probe) _exit(77);
        tmk_lut *l = junk;
        const tmk_status st = tmk_lut_create(&m, (size_t)1 << 20, &l);
        _exit(st == TMK_ERR_NOMEM && l == NULL ? 0 : 1);
    }
    int status = 0;
    const int waited = pid > 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status);
    if (waited && WEXITSTATUS(status) == 77)
        printf("errors: RLIMIT_AS has no effect here (emulator?): out-of-memory not tested\n");
    else
        CHECK(waited && WEXITSTATUS(status) == 0,
              "tmk_lut_create under a small RLIMIT_AS did not return TMK_ERR_NOMEM with *lut NULL (child status %d)",
              status);
#endif
}

static void test_names(void)
{
    static const tmk_status known[] = {TMK_OK, TMK_ERR_NULL, TMK_ERR_SIZE, TMK_ERR_OVERLAP,
                                       TMK_ERR_UNSUPPORTED, TMK_ERR_NOMEM, TMK_ERR_DOMAIN};
    CHECK(TMK_OK == 0 && TMK_ERR_NULL == 1 && TMK_ERR_SIZE == 2 && TMK_ERR_OVERLAP == 3 &&
              TMK_ERR_UNSUPPORTED == 4 && TMK_ERR_NOMEM == 5 && TMK_ERR_DOMAIN == 6,
          "status values");
    for (int i = 0; i < 7; i++) {
        const char *s = tmk_status_string(known[i]);
        CHECK(s && *s, "tmk_status_string(%d)", i);
        for (int j = 0; j < i; j++)
            CHECK(s && strcmp(s, tmk_status_string(known[j])) != 0, "statuses %d and %d share a string", i, j);
    }
    static const int unknown[] = {7, 8, -1, 1000, INT_MAX, INT_MIN};
    for (size_t q = 0; q < sizeof unknown / sizeof unknown[0]; q++) {
        const char *s = tmk_status_string((tmk_status)unknown[q]);
        CHECK(s && *s, "tmk_status_string(%d) is NULL or empty", unknown[q]);
    }
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        const char *s = tmk_isa_name((tmk_isa)i);
        CHECK(s && strcmp(s, tt_isa_names[i]) == 0, "tmk_isa_name(%d) = %s", i, s ? s : "(null)");
    }
    CHECK(TMK_ISA_SCALAR == 0 && TMK_ISA_SSE2 == 1 && TMK_ISA_AVX2 == 2 && TMK_ISA_AVX512 == 3 &&
              TMK_ISA_NEON == 4 && TMK_ISA_COUNT == 5,
          "isa values");
    static const int bad_isa[] = {TMK_ISA_COUNT, 6, -1, 100, INT_MAX, INT_MIN};
    for (size_t q = 0; q < sizeof bad_isa / sizeof bad_isa[0]; q++) {
        const char *s = tmk_isa_name((tmk_isa)bad_isa[q]);
        CHECK(s && strcmp(s, "unknown") == 0, "tmk_isa_name(%d) = %s", bad_isa[q], s ? s : "(null)");
        CHECK(tmk_isa_available((tmk_isa)bad_isa[q]) == 0, "tmk_isa_available(%d)", bad_isa[q]);
    }
    static const int bad_kind[] = {TMK_KIND_COUNT, -1, 1000, INT_MAX, INT_MIN};
    for (size_t q = 0; q < sizeof bad_kind / sizeof bad_kind[0]; q++) {
        const char *s = tmk_kind_name((tmk_kind)bad_kind[q]);
        CHECK(s && strcmp(s, "unknown") == 0, "tmk_kind_name(%d) = %s", bad_kind[q], s ? s : "(null)");
    }
    row_add("tmk_status_string(7, 8, -1, 1000, INT_MAX, INT_MIN)", "a non-empty string");
    row_add("tmk_isa_name(TMK_ISA_COUNT, 6, -1, 100, INT_MAX, INT_MIN)", "\"unknown\"");
    row_add("tmk_isa_available(TMK_ISA_COUNT, 6, -1, 100, INT_MAX, INT_MIN)", "0");
    row_add("tmk_kind_name(TMK_KIND_COUNT, -1, 1000, INT_MAX, INT_MIN)", "\"unknown\"");
    row_add("tmk_basis_kind(NULL)", "TMK_KIND_GENERAL");
    CHECK(tmk_basis_kind(NULL) == TMK_KIND_GENERAL, "tmk_basis_kind(NULL)");
    row_add("tmk_lut_weight_error(NULL)", "NaN");
    row_add("tmk_lut_entries(NULL)", "0");
    row_add("tmk_lut_destroy(NULL)", "no effect");
    char v[32];
    snprintf(v, sizeof v, "%d.%d.%d", TMK_VERSION_MAJOR, TMK_VERSION_MINOR, TMK_VERSION_PATCH);
    CHECK(tmk_version() && strcmp(tmk_version(), v) == 0, "tmk_version() = %s, header %s", tmk_version(), v);
    CHECK(TMK_VERSION == TMK_VERSION_MAJOR * 10000 + TMK_VERSION_MINOR * 100 + TMK_VERSION_PATCH, "TMK_VERSION");
}

/* ---- the bad-input table ------------------------------------------------------------------- */

#define MAXROWS 4096
static struct { char desc[256], outcome[200]; } rows[MAXROWS];
static int nrows, record_on = 1;
static void row_add(const char *desc, const char *outcome)
{
    if (!record_on) return;
    for (int i = 0; i < nrows; i++)
        if (strcmp(rows[i].desc, desc) == 0 && strcmp(rows[i].outcome, outcome) == 0) return;
    if (nrows == MAXROWS) {
        fprintf(stderr, "errors: more than %d table rows\n", MAXROWS);
        exit(1);
    }
    snprintf(rows[nrows].desc, sizeof rows[nrows].desc, "%s", desc);
    snprintf(rows[nrows].outcome, sizeof rows[nrows].outcome, "%s", outcome);
    nrows++;
}

/* The markdown of docs/bad-inputs.md: one row per case, in the order the tests try them. */
static void print_table(FILE *f)
{
    fprintf(f, "# Bad inputs and what tmk returns\n\n"
               "<!-- GENERATED by tests/errors.c: `errors --table > docs/bad-inputs.md`; the meson test\n"
               "     `bad-inputs-table` fails when this file and the suite drift apart. Do not edit. -->\n\n"
               "Every row is a case the test suite runs (tests/errors.c; the non-finite rows mirror what\n"
               "tests/check.c and tests/curves.c check at scale on every ISA, and the TMK_ISA rows run\n"
               "errors itself with that environment, as tests/isa_env.c does per value). Sizes are\n"
               "symbolic: `sizeof` is the element size (4 for f32, 8 for f64); a refused call writes\n"
               "nothing (checked on canaries around every array). `N` = 8 samples, points = 10.\n\n"
               "| Entry point | Input | Result |\n|---|---|---|\n");
    for (int i = 0; i < nrows; i++) {
        const char *d = rows[i].desc, *sp = strchr(d, ' ');
        size_t ep = sp ? (size_t)(sp - d) : strlen(d);
        const char *paren = memchr(d, '(', ep);
        if (paren) ep = (size_t)(paren - d);
        const int has_ep = strncmp(d, "tmk_", 4) == 0 || strncmp(d, "TMK_ISA", 7) == 0;
        const char *rest = has_ep ? d + ep : d;
        while (*rest == ' ') rest++;
        fprintf(f, "| %.*s | ", has_ep ? (int)ep : 1, has_ep ? d : "-");
        for (const char *c = *rest ? rest : "valid arguments"; *c; c++) fputs(*c == '|' ? "\\|" : (char[2]){*c, 0}, f);
        fprintf(f, " | %s |\n", rows[i].outcome);
    }
}

/* Compares the generated table with the file; prints the first differences and how to fix. */
static int check_table(const char *path)
{
    char *gen = NULL;
    size_t glen = 0;
    FILE *m = open_memstream(&gen, &glen);
    if (!m) return 1;
    print_table(m);
    fclose(m);
    FILE *f = fopen(path, "r");
    char *doc = NULL;
    size_t dlen = 0;
    if (f) {
        fseek(f, 0, SEEK_END);
        long l = ftell(f);
        fseek(f, 0, SEEK_SET);
        doc = calloc((size_t)(l > 0 ? l : 0) + 1, 1);
        dlen = doc ? fread(doc, 1, (size_t)l, f) : 0;
        fclose(f);
    }
    int ok = doc && dlen == glen && memcmp(doc, gen, glen) == 0;
    if (!ok) {
        fprintf(stderr, "FAIL: %s differs from the table the suite generates (%d rows).\n", path, nrows);
        /* first differing lines */
        const char *a = doc ? doc : "", *b = gen;
        int line = 1, shown = 0;
        while ((*a || *b) && shown < 5) {
            const char *ea = strchr(a, '\n'), *eb = strchr(b, '\n');
            size_t la = ea ? (size_t)(ea - a) : strlen(a), lb = eb ? (size_t)(eb - b) : strlen(b);
            if (la != lb || memcmp(a, b, la) != 0) {
                fprintf(stderr, "  line %d:\n  - %.*s\n  + %.*s\n", line, (int)la, a, (int)lb, b);
                shown++;
            }
            a = ea ? ea + 1 : a + la;
            b = eb ? eb + 1 : b + lb;
            line++;
        }
        fprintf(stderr, "Regenerate it with: <builddir>/tests/errors --table > docs/bad-inputs.md\n");
    }
    free(doc);
    free(gen);
    return ok ? 0 : 1;
}

/* ---- non-finite inputs: NaN gives NaN, +-Inf never crashes; rows for the table --------------- */

static void test_nonfinite(void)
{
    const tmk_basis m = tmk_basis_catmull_rom();
    float t[N], k[4][N], o[N], ob[N];
    double t64[N], k64[4][N], o64[N], ob64[N];
    for (int i = 0; i < N; i++) {
        t[i] = (float)i / 8;
        t64[i] = (double)i / 8;
        for (int j = 0; j < 4; j++) k[j][i] = k64[j][i] = (float)(i + j);
    }
    t[1] = NAN, t[2] = INFINITY, t[3] = -INFINITY;
    t64[1] = NAN, t64[2] = INFINITY, t64[3] = -INFINITY;
    k[2][5] = NAN, k64[2][5] = NAN;
    k[0][6] = INFINITY, k64[0][6] = INFINITY;
    tmk_knots_f32 kk = {{k[0], k[1], k[2], k[3]}};
    tmk_knots_f64 kk64 = {{k64[0], k64[1], k64[2], k64[3]}};
    float *bo[1] = {ob};
    double *bo64[1] = {ob64};
    for (int p = 0; p < 8; p++) {
        static const char *const nm[8] = {"tmk_eval_reference_f32", "tmk_eval_f32", "tmk_eval_batched_f32", "tmk_eval_lut_f32",
                                          "tmk_eval_reference_f64", "tmk_eval_f64", "tmk_eval_batched_f64", "tmk_eval_lut_f64"};
        tmk_status st;
        switch (p) {
        case 0: st = tmk_eval_reference_f32(&m, t, kk, o, N); break;
        case 1: st = tmk_eval_f32(&m, t, kk, o, N); break;
        case 2: st = tmk_eval_batched_f32(&m, t, &kk, bo, 1, N); memcpy(o, ob, sizeof o); break;
        case 3: st = tmk_eval_lut_f32(g_lut, t, kk, o, N); break;
        case 4: st = tmk_eval_reference_f64(&m, t64, kk64, o64, N); break;
        case 5: st = tmk_eval_f64(&m, t64, kk64, o64, N); break;
        case 6: st = tmk_eval_batched_f64(&m, t64, &kk64, bo64, 1, N); memcpy(o64, ob64, sizeof o64); break;
        default: st = tmk_eval_lut_f64(g_lut, t64, kk64, o64, N); break;
        }
        const int d = p >= 4;
        EXPECT(st, TMK_OK, "%s t = NaN, +Inf, -Inf; a NaN and an Inf knot (catmull_rom)", nm[p]);
        CHECK(d ? isnan(o64[1]) : isnan(o[1]), "%s NaN t", nm[p]);
        CHECK(d ? isnan(o64[5]) : isnan(o[5]), "%s NaN knot", nm[p]);
        CHECK(d ? isfinite(o64[0]) && isfinite(o64[7]) : isfinite(o[0]) && isfinite(o[7]), "%s finite samples", nm[p]);
        char r1[160];
        snprintf(r1, sizeof r1, "%s t[i] = NaN", nm[p]);
        row_add(r1, "TMK_OK, out[i] NaN");
        snprintf(r1, sizeof r1, "%s knot k_j[i] = NaN, column j of M not all zero", nm[p]);
        row_add(r1, "TMK_OK, out[i] NaN");
        snprintf(r1, sizeof r1, "%s t[i] = +-Inf or knot = +-Inf", nm[p]);
        row_add(r1, p % 4 == 3 ? "TMK_OK, t clamps to [0,1]; any value for an Inf knot; others unchanged" : "TMK_OK, any value at i (no trap, no stray access); others unchanged");
    }
    /* splines: NaN u gives NaN, +-Inf u clamps to the ends, a NaN point poisons its segments */
    float P[10], u[N], so[N];
    double P64[10], u64[N], so64[N];
    for (int i = 0; i < 10; i++) P[i] = P64[i] = (float)(i * i) / 4;
    const float uu[N] = {0, NAN, INFINITY, -INFINITY, 7, 1e30f, -1e30f, 2.5f};
    for (int i = 0; i < N; i++) u[i] = u64[i] = uu[i];
    EXPECT(tmk_spline_eval_f32(&m, 1, P, 10, u, so, N), TMK_OK, "tmk_spline_eval_f32 u = NaN, +-Inf, +-1e30");
    CHECK(isnan(so[1]) && memcmp(&so[2], &so[4], 4) == 0 && memcmp(&so[3], &so[0], 4) == 0 &&
              memcmp(&so[5], &so[4], 4) == 0 && memcmp(&so[6], &so[0], 4) == 0, "f32 spline NaN/Inf u");
    EXPECT(tmk_spline_eval_f64(&m, 1, P64, 10, u64, so64, N), TMK_OK, "tmk_spline_eval_f64 u = NaN, +-Inf, +-1e30");
    CHECK(isnan(so64[1]) && memcmp(&so64[2], &so64[4], 8) == 0 && memcmp(&so64[3], &so64[0], 8) == 0 &&
              memcmp(&so64[5], &so64[4], 8) == 0 && memcmp(&so64[6], &so64[0], 8) == 0, "f64 spline NaN/Inf u");
    for (int d = 0; d < 2; d++) {
        const char *nm = d ? "tmk_spline_eval_f64" : "tmk_spline_eval_f32", *nb = d ? "tmk_spline_eval_batched_f64" : "tmk_spline_eval_batched_f32";
        char r1[160];
        snprintf(r1, sizeof r1, "%s u = NaN", nm);
        row_add(r1, "TMK_OK, NaN (points never indexed with it)");
        snprintf(r1, sizeof r1, "%s u = +Inf, u > nseg / u = -Inf, u < 0", nm);
        row_add(r1, "TMK_OK, the value at u = nseg / u = 0, bit for bit");
        snprintf(r1, sizeof r1, "%s u = NaN / +-Inf", nb);
        row_add(r1, "TMK_OK, as the single-channel call (curves.c checks bit equality)");
    }
    P[4] = NAN, P64[4] = NAN;
    const float u2[N] = {0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f, 6.5f, 7};
    for (int i = 0; i < N; i++) u[i] = u64[i] = u2[i];
    EXPECT(tmk_spline_eval_f32(&m, 1, P, 10, u, so, N), TMK_OK, "tmk_spline_eval_f32 points[4] = NaN");
    EXPECT(tmk_spline_eval_f64(&m, 1, P64, 10, u64, so64, N), TMK_OK, "tmk_spline_eval_f64 points[4] = NaN");
    for (int i = 0; i < N; i++) {
        const int uses = i + 3 >= 4 && i <= 4; /* segment s reads points s..s+3 */
        CHECK(uses ? isnan(so[i]) : !isnan(so[i]), "f32 NaN point, segment %d", i);
        CHECK(uses ? isnan(so64[i]) : !isnan(so64[i]), "f64 NaN point, segment %d", i);
    }
    float sm[15];
    double sm64[15];
    EXPECT(tmk_spline_sample_f32(&m, 1, P, 10, 2, sm, 15), TMK_OK, "tmk_spline_sample_f32 points[4] = NaN");
    EXPECT(tmk_spline_sample_f64(&m, 1, P64, 10, 2, sm64, 15), TMK_OK, "tmk_spline_sample_f64 points[4] = NaN");
    for (int i = 0; i < 15; i++) {
        const int s = i == 14 ? 6 : i / 2, uses = s + 3 >= 4 && s <= 4;
        CHECK(uses ? isnan(sm[i]) && isnan(sm64[i]) : !isnan(sm[i]) && !isnan(sm64[i]), "sample NaN point, out[%d]", i);
    }
    row_add("tmk_spline_eval_* / tmk_spline_sample_* a NaN point (catmull_rom: every column nonzero)",
            "TMK_OK, NaN exactly for the segments that read it");
}

/* ---- TMK_ISA junk: errors runs itself with the variable set ----------------------------------- */

static int isa_child(int want_unsupported)
{
    const tmk_basis m = tmk_basis_catmull_rom();
    float t[N] = {0}, o[N], P[10] = {0};
    double t64[N] = {0}, o64[N], P64[10] = {0};
    tmk_knots_f32 k = {{t, t, t, t}};
    tmk_knots_f64 k64 = {{t64, t64, t64, t64}};
    const tmk_status want = want_unsupported ? TMK_ERR_UNSUPPORTED : TMK_OK;
    int bad = 0;
    bad |= tmk_eval_f32(&m, t, k, o, N) != want;
    bad |= tmk_eval_f64(&m, t64, k64, o64, N) != want;
    bad |= tmk_spline_eval_f32(&m, 1, P, 10, t, o, N) != want;
    bad |= tmk_spline_sample_f64(&m, 1, P64, 10, 1, o64, 8) != want;
    bad |= tmk_eval_reference_f64(&m, t64, k64, o64, N) != TMK_OK;
    bad |= (tmk_isa_active() == TMK_ISA_COUNT) != want_unsupported;
    bad |= tmk_isa_select(TMK_ISA_SCALAR) != TMK_OK;
    bad |= tmk_eval_f64(&m, t64, k64, o64, N) != TMK_OK;
    return bad;
}

static void test_isa_env(const char *self)
{
    const char *lacking = tmk_isa_available(TMK_ISA_NEON) ? "avx2" : "neon";
    struct { const char *value, *desc; int unsupported; } v[] = {
        {"bogus", "TMK_ISA = \"bogus\"", 1}, {"AVX2", "TMK_ISA = \"AVX2\" (case matters)", 1},
        {"avx2 ", "TMK_ISA = \"avx2 \" (trailing space)", 1}, {" sse2", "TMK_ISA = \" sse2\" (leading space)", 1},
        {"avx", "TMK_ISA = \"avx\" (a prefix)", 1}, {"unknown", "TMK_ISA = \"unknown\"", 1},
        {lacking, "TMK_ISA names an ISA this machine lacks (x86: neon, aarch64: avx2)", 1},
        {"scalar", "TMK_ISA = \"scalar\"", 0}, {"", "TMK_ISA = \"\" (empty)", 0}};
    for (size_t q = 0; q < sizeof v / sizeof v[0]; q++) {
        fflush(NULL);
        pid_t pid = fork();
        if (pid == 0) {
            setenv("TMK_ISA", v[q].value, 1);
            char *args[] = {(char *)self, (char *)"--isa-child", (char *)(v[q].unsupported ? "1" : "0"), NULL};
            execv(self, args);
            _exit(3);
        }
        int status = 0;
        const int waited = pid > 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status);
        const int ok = waited && WEXITSTATUS(status) == 0;
        if (waited && WEXITSTATUS(status) == 3) {
            /* execv failed: qemu-user without binfmt cannot start a foreign binary; isa_env's
             * meson tests check the same values there. */
            if (q == 0) printf("errors: cannot re-run itself here (emulator?): TMK_ISA rows checked by isa_env only\n");
        } else {
            checks++;
        }
        if (!ok && !(waited && WEXITSTATUS(status) == 3)) {
            failures++;
            fprintf(stderr, "FAIL: with %s the dispatched calls did not behave as documented (child status %d)\n", v[q].desc, status);
        }
        row_add(v[q].desc, v[q].unsupported ? "every dispatched call TMK_ERR_UNSUPPORTED (reference calls TMK_OK), tmk_isa_active() = TMK_ISA_COUNT, until tmk_isa_select succeeds"
                                             : (v[q].value[0] ? "TMK_OK, that ISA" : "TMK_OK, the best ISA"));
    }
}

static void test_select(void)
{
    CHECK(tmk_isa_available(TMK_ISA_SCALAR) == 1, "scalar not available");
    const tmk_isa before = tmk_isa_active();
    CHECK((unsigned)before < TMK_ISA_COUNT && tmk_isa_available(before), "active ISA %d", (int)before);
    static const int bad[] = {TMK_ISA_COUNT, 6, -1, 1000, INT_MIN};
    for (size_t q = 0; q < sizeof bad / sizeof bad[0]; q++) {
        EXPECT(tmk_isa_select((tmk_isa)bad[q]), TMK_ERR_UNSUPPORTED, "tmk_isa_select(%d)", bad[q]);
        CHECK(tmk_isa_active() == before, "tmk_isa_select(%d) changed the active ISA", bad[q]);
    }
    int unavailable = 0;
    record_on = 0; /* which ISAs exist is the machine's, not the table's */
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        if (tmk_isa_available((tmk_isa)i)) continue;
        unavailable++;
        EXPECT(tmk_isa_select((tmk_isa)i), TMK_ERR_UNSUPPORTED, "tmk_isa_select(%s), unavailable", tt_isa_names[i]);
        CHECK(tmk_isa_active() == before, "selecting unavailable %s changed the active ISA", tt_isa_names[i]);
    }
    /* Every machine lacks at least one of the five (x86 has no neon, ARM no avx2). */
    CHECK(unavailable > 0, "every ISA claims to be available");
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        if (!tmk_isa_available((tmk_isa)i)) continue;
        EXPECT(tmk_isa_select((tmk_isa)i), TMK_OK, "tmk_isa_select(%s)", tt_isa_names[i]);
        CHECK(tmk_isa_active() == (tmk_isa)i, "active %d after selecting %s", (int)tmk_isa_active(), tt_isa_names[i]);
        /* The error checks hold on every ISA. */
        test_single(1);
        test_single(2);
        test_batched();
        test_splines_f32();
        test_splines_f64();
        test_direct_f64();
    }
    EXPECT(tmk_isa_select(before), TMK_OK, "restoring");
    record_on = 1;
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--isa-child") == 0) return isa_child(atoi(argv[2]));
    const int table = argc == 2 && strcmp(argv[1], "--table") == 0;
    const char *check_path = argc == 3 && strcmp(argv[1], "--check-table") == 0 ? argv[2] : NULL;
    if (argc > 1 && !table && !check_path) {
        fprintf(stderr, "usage: errors [--table | --check-table docs/bad-inputs.md]\n");
        return 2;
    }
    layout();
    const tmk_basis m = tmk_basis_catmull_rom();
    tmk_lut *lut = NULL;
    if (tmk_lut_create(&m, 64, &lut) != TMK_OK) {
        fprintf(stderr, "errors: tmk_lut_create failed\n");
        return 1;
    }
    g_basis = &m;
    g_lut = lut;
    for (int w = 0; w < 3; w++) test_single(w);
    test_batched();
    test_splines_f32();
    test_splines_f64();
    test_direct_f64();
    test_lut_create();
    row_add("tmk_lut_create(entries = 2^20) with too little address space (RLIMIT_AS; Linux, not under ASan or qemu)",
            "TMK_ERR_NOMEM, *lut = NULL");
    test_names();
    test_nonfinite();
    test_select();
    test_isa_env(argv[0]);
    tmk_lut_destroy(lut);
    if (failures) {
        printf("errors: %d of %d checks failed\n", failures, checks);
        return 1;
    }
    if (table) {
        print_table(stdout);
        return 0;
    }
    if (check_path) return check_table(check_path);
    printf("errors: all %d checks passed (%d table rows)\n", checks, nrows);
    return 0;
}
