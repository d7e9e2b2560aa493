/* errors.c -- every argument error of every entry point, in tmk.h's order, that refusals write nothing, and the bad-input table. */
/* Usage: errors [--seed N] [--table | --check-table FILE]: --table prints docs/bad-inputs.md from the
 * cases run; errors --curve-unsupported is the curve run with TMK_ISA unavailable. The cases of
 * the evaluation calls are in errors_calls.c (and errors_tmpl.h), those of tmk_curve in
 * errors_curve.c (and errors_curve_eval.h), the table in errors_table.c; here the table's own
 * queries, names, non-finite inputs, TMK_ISA and the out-of-memory child. */
#define _POSIX_C_SOURCE 200809L
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include "errors.h"

#if ERR_NOMEM_TESTABLE
int under_small_rlimit(int (*fn)(void *), void *arg)
{
    fflush(NULL);
    const pid_t pid = fork();
    if (pid == 0) {
        struct rlimit rl;
        long pages = 0;
        FILE *f = fopen("/proc/self/statm", "r");
        if (!f || fscanf(f, "%ld", &pages) != 1) _exit(3);
        fclose(f);
        rl.rlim_cur = rl.rlim_max = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + ((rlim_t)8 << 20);
        if (setrlimit(RLIMIT_AS, &rl) != 0) _exit(3);
        void *probe = malloc((size_t)64 << 20);
        if (probe) _exit(77);
        _exit(fn(arg) ? 0 : 1);
    }
    int status = 0;
    const int waited = pid > 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status);
    return waited ? WEXITSTATUS(status) : 1;
}

static int lut_nomem(void *junk)
{
    const tmk_basis m = tmk_basis_catmull_rom();
    tmk_lut *l = junk;
    const tmk_status st = tmk_lut_create(&m, (size_t)1 << 20, &l);
    return st == TMK_ERR_NOMEM && l == NULL;
}
#endif

static void test_lut_create(void)
{
    const tmk_basis m = tmk_basis_catmull_rom();
    tmk_lut *lut;
    tmk_lut *const junk = (tmk_lut *)(void *)&snapshot[0]; /* "not NULL"; never dereferenced */
    static const size_t bad[] = {0, 1, ((size_t)1 << 20) + 1, SIZE_MAX};
    for (size_t q = 0; q < sizeof bad / sizeof bad[0]; q++) {
        lut = junk;
        EXPECT(tmk_lut_create(&m, bad[q], &lut), TMK_ERR_SIZE, "tmk_lut_create(entries=%zu)", bad[q]);
        TH_CHECK(lut == NULL, "*lut not NULL after failure (entries=%zu)", bad[q]);
    }
    static const size_t good[] = {2, 3, ((size_t)1 << 20)};
    for (size_t q = 0; q < sizeof good / sizeof good[0]; q++) {
        lut = NULL;
        EXPECT(tmk_lut_create(&m, good[q], &lut), TMK_OK, "tmk_lut_create(entries=%zu)", good[q]);
        TH_CHECK(lut != NULL, "no table for %zu entries", good[q]);
        TH_CHECK(tmk_lut_entries(lut) == good[q], "tmk_lut_entries = %zu", tmk_lut_entries(lut));
        const double e = tmk_lut_weight_error(lut);
        TH_CHECK(e >= 0 && isfinite(e), "weight error %g", e);
        tmk_lut_destroy(lut);
    }
    TH_CHECK(TMK_LUT_MAX_ENTRIES == ((size_t)1 << 20), "TMK_LUT_MAX_ENTRIES");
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
                TH_CHECK(lut == NULL, "*lut not NULL after DOMAIN");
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
    TH_CHECK(lut == NULL, "*lut not NULL after NULL basis");
    EXPECT(tmk_lut_create(&m, 16, NULL), TMK_ERR_NULL, "tmk_lut_create(lut NULL)");
    lut = junk;
    EXPECT(tmk_lut_create(NULL, 0, &lut), TMK_ERR_NULL, "tmk_lut_create(NULL basis, 0 entries)");
    TH_CHECK(lut == NULL, "*lut not NULL");
    /* Size and domain errors together: either is a truthful answer, and *lut is NULL. */
    tmk_basis b = m;
    b.m[1][1] = NAN;
    lut = junk;
    const tmk_status s = tmk_lut_create(&b, 1, &lut);
    TH_CHECK(s == TMK_ERR_SIZE || s == TMK_ERR_DOMAIN, "entries 1 and NaN basis: %d", (int)s);
    TH_CHECK(lut == NULL, "*lut not NULL");

    tmk_lut_destroy(NULL);
    TH_CHECK(isnan(tmk_lut_weight_error(NULL)), "tmk_lut_weight_error(NULL) = %g", tmk_lut_weight_error(NULL));
    TH_CHECK(tmk_lut_entries(NULL) == 0, "tmk_lut_entries(NULL)");

#if ERR_NOMEM_TESTABLE
    /* Out of memory: in a child whose address space leaves no room for a 2^20-entry table (32
     * MiB). */
    const int st = under_small_rlimit(lut_nomem, junk);
    if (st == 77)
        printf("errors: RLIMIT_AS has no effect here (emulator?): out-of-memory not tested\n");
    else
        TH_CHECK(st == 0, "tmk_lut_create under a small RLIMIT_AS did not return TMK_ERR_NOMEM with *lut NULL (child status %d)",
                 st);
#endif
}

static void test_names(void)
{
    static const tmk_status known[] = {TMK_OK, TMK_ERR_NULL, TMK_ERR_SIZE, TMK_ERR_OVERLAP,
                                       TMK_ERR_UNSUPPORTED, TMK_ERR_NOMEM, TMK_ERR_DOMAIN, TMK_ERR_INVALID};
    TH_CHECK(TMK_OK == 0 && TMK_ERR_NULL == 1 && TMK_ERR_SIZE == 2 && TMK_ERR_OVERLAP == 3 &&
              TMK_ERR_UNSUPPORTED == 4 && TMK_ERR_NOMEM == 5 && TMK_ERR_DOMAIN == 6 && TMK_ERR_INVALID == 7,
          "status values");
    for (int i = 0; i < 8; i++) {
        const char *s = tmk_status_string(known[i]);
        TH_CHECK(s && *s, "tmk_status_string(%d)", i);
        for (int j = 0; j < i; j++)
            TH_CHECK(s && strcmp(s, tmk_status_string(known[j])) != 0, "statuses %d and %d share a string", i, j);
    }
    static const int unknown[] = {8, -1, 1000, INT_MAX, INT_MIN};
    for (size_t q = 0; q < sizeof unknown / sizeof unknown[0]; q++) {
        const char *s = tmk_status_string((tmk_status)unknown[q]);
        TH_CHECK(s && *s, "tmk_status_string(%d) is NULL or empty", unknown[q]);
        /* every known status has a string of its own, not the unknown ones' */
        for (int i = 0; i < 8; i++)
            TH_CHECK(s && strcmp(s, tmk_status_string(known[i])) != 0, "tmk_status_string(%d) is %s's string",
                     unknown[q], status_names[i]);
    }
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        const char *s = tmk_isa_name((tmk_isa)i);
        TH_CHECK(s && strcmp(s, th_isa_names[i]) == 0, "tmk_isa_name(%d) = %s", i, s ? s : "(null)");
    }
    TH_CHECK(TMK_ISA_SCALAR == 0 && TMK_ISA_SSE2 == 1 && TMK_ISA_AVX2 == 2 && TMK_ISA_AVX512 == 3 &&
              TMK_ISA_NEON == 4 && TMK_ISA_COUNT == 5,
          "isa values");
    static const int bad_isa[] = {TMK_ISA_COUNT, 6, -1, 100, INT_MAX, INT_MIN};
    for (size_t q = 0; q < sizeof bad_isa / sizeof bad_isa[0]; q++) {
        const char *s = tmk_isa_name((tmk_isa)bad_isa[q]);
        TH_CHECK(s && strcmp(s, "unknown") == 0, "tmk_isa_name(%d) = %s", bad_isa[q], s ? s : "(null)");
        TH_CHECK(tmk_isa_available((tmk_isa)bad_isa[q]) == 0, "tmk_isa_available(%d)", bad_isa[q]);
    }
    static const int bad_kind[] = {TMK_KIND_COUNT, -1, 1000, INT_MAX, INT_MIN};
    for (size_t q = 0; q < sizeof bad_kind / sizeof bad_kind[0]; q++) {
        const char *s = tmk_kind_name((tmk_kind)bad_kind[q]);
        TH_CHECK(s && strcmp(s, "unknown") == 0, "tmk_kind_name(%d) = %s", bad_kind[q], s ? s : "(null)");
    }
    row_add("tmk_status_string(8, -1, 1000, INT_MAX, INT_MIN)", "a non-empty string, none of the known statuses'");
    row_add("tmk_isa_name(TMK_ISA_COUNT, 6, -1, 100, INT_MAX, INT_MIN)", "\"unknown\"");
    row_add("tmk_isa_available(TMK_ISA_COUNT, 6, -1, 100, INT_MAX, INT_MIN)", "0");
    row_add("tmk_kind_name(TMK_KIND_COUNT, -1, 1000, INT_MAX, INT_MIN)", "\"unknown\"");
    row_add("tmk_basis_kind(NULL)", "TMK_KIND_GENERAL");
    TH_CHECK(tmk_basis_kind(NULL) == TMK_KIND_GENERAL, "tmk_basis_kind(NULL)");
    row_add("tmk_lut_weight_error(NULL)", "NaN");
    row_add("tmk_lut_entries(NULL)", "0");
    row_add("tmk_lut_destroy(NULL)", "no effect");
    char v[32];
    snprintf(v, sizeof v, "%d.%d.%d", TMK_VERSION_MAJOR, TMK_VERSION_MINOR, TMK_VERSION_PATCH);
    TH_CHECK(tmk_version() && strcmp(tmk_version(), v) == 0, "tmk_version() = %s, header %s", tmk_version(), v);
    TH_CHECK(TMK_VERSION == TMK_VERSION_MAJOR * 10000 + TMK_VERSION_MINOR * 100 + TMK_VERSION_PATCH, "TMK_VERSION");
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
        TH_CHECK(d ? isnan(o64[1]) : isnan(o[1]), "%s NaN t", nm[p]);
        TH_CHECK(d ? isnan(o64[5]) : isnan(o[5]), "%s NaN knot", nm[p]);
        TH_CHECK(d ? isfinite(o64[0]) && isfinite(o64[7]) : isfinite(o[0]) && isfinite(o[7]), "%s finite samples", nm[p]);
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
    TH_CHECK(isnan(so[1]) && memcmp(&so[2], &so[4], 4) == 0 && memcmp(&so[3], &so[0], 4) == 0 &&
              memcmp(&so[5], &so[4], 4) == 0 && memcmp(&so[6], &so[0], 4) == 0, "f32 spline NaN/Inf u");
    EXPECT(tmk_spline_eval_f64(&m, 1, P64, 10, u64, so64, N), TMK_OK, "tmk_spline_eval_f64 u = NaN, +-Inf, +-1e30");
    TH_CHECK(isnan(so64[1]) && memcmp(&so64[2], &so64[4], 8) == 0 && memcmp(&so64[3], &so64[0], 8) == 0 &&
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
        TH_CHECK(uses ? isnan(so[i]) : !isnan(so[i]), "f32 NaN point, segment %d", i);
        TH_CHECK(uses ? isnan(so64[i]) : !isnan(so64[i]), "f64 NaN point, segment %d", i);
    }
    float sm[15];
    double sm64[15];
    EXPECT(tmk_spline_sample_f32(&m, 1, P, 10, 2, sm, 15), TMK_OK, "tmk_spline_sample_f32 points[4] = NaN");
    EXPECT(tmk_spline_sample_f64(&m, 1, P64, 10, 2, sm64, 15), TMK_OK, "tmk_spline_sample_f64 points[4] = NaN");
    for (int i = 0; i < 15; i++) {
        const int s = i == 14 ? 6 : i / 2, uses = s + 3 >= 4 && s <= 4;
        TH_CHECK(uses ? isnan(sm[i]) && isnan(sm64[i]) : !isnan(sm[i]) && !isnan(sm64[i]), "sample NaN point, out[%d]", i);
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
        if (waited && WEXITSTATUS(status) == 3) {
            /* execv failed: qemu-user without binfmt cannot start a foreign binary; isa_env's
             * meson tests check the same values there. */
            if (q == 0) printf("errors: cannot re-run itself here (emulator?): TMK_ISA rows checked by isa_env only\n");
        } else {
            TH_CHECK(waited && WEXITSTATUS(status) == 0,
                     "with %s the dispatched calls did not behave as documented (child status %d)", v[q].desc, status);
        }
        row_add(v[q].desc, v[q].unsupported ? "every dispatched call TMK_ERR_UNSUPPORTED (reference calls TMK_OK), tmk_isa_active() = TMK_ISA_COUNT, until tmk_isa_select succeeds"
                                             : (v[q].value[0] ? "TMK_OK, that ISA" : "TMK_OK, the best ISA"));
    }
}

static void test_select(void)
{
    TH_CHECK(tmk_isa_available(TMK_ISA_SCALAR) == 1, "scalar not available");
    const tmk_isa before = tmk_isa_active();
    TH_CHECK((unsigned)before < TMK_ISA_COUNT && tmk_isa_available(before), "active ISA %d", (int)before);
    static const int bad[] = {TMK_ISA_COUNT, 6, -1, 1000, INT_MIN};
    for (size_t q = 0; q < sizeof bad / sizeof bad[0]; q++) {
        EXPECT(tmk_isa_select((tmk_isa)bad[q]), TMK_ERR_UNSUPPORTED, "tmk_isa_select(%d)", bad[q]);
        TH_CHECK(tmk_isa_active() == before, "tmk_isa_select(%d) changed the active ISA", bad[q]);
    }
    int unavailable = 0;
    record_on = 0; /* which ISAs exist is the machine's, not the table's */
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        if (tmk_isa_available((tmk_isa)i)) continue;
        unavailable++;
        EXPECT(tmk_isa_select((tmk_isa)i), TMK_ERR_UNSUPPORTED, "tmk_isa_select(%s), unavailable", th_isa_names[i]);
        TH_CHECK(tmk_isa_active() == before, "selecting unavailable %s changed the active ISA", th_isa_names[i]);
    }
    /* Every machine lacks at least one of the five (x86 has no neon, ARM no avx2). */
    TH_CHECK(unavailable > 0, "every ISA claims to be available");
    for (int i = 0; i < TMK_ISA_COUNT; i++) {
        if (!tmk_isa_available((tmk_isa)i)) continue;
        EXPECT(tmk_isa_select((tmk_isa)i), TMK_OK, "tmk_isa_select(%s)", th_isa_names[i]);
        TH_CHECK(tmk_isa_active() == (tmk_isa)i, "active %d after selecting %s", (int)tmk_isa_active(), th_isa_names[i]);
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
    th_start("errors");
    if (argc == 3 && strcmp(argv[1], "--isa-child") == 0) return isa_child(atoi(argv[2]));
    if (argc == 2 && strcmp(argv[1], "--curve-unsupported") == 0) return errors_curve_unsupported();
    int table = 0, bad = 0;
    const char *check_path = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--table") == 0) table = 1;
        else if (strcmp(argv[i], "--check-table") == 0 && i + 1 < argc) check_path = argv[++i];
        else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) i++;
        else bad = 1;
    }
    if (bad || (table && check_path)) {
        fprintf(stderr, "usage: errors [--seed N] [--table | --check-table docs/bad-inputs.md]\n"
                        "       errors --curve-unsupported   (with TMK_ISA naming an unavailable ISA)\n");
        return 2;
    }
    /* Only the curves' random layouts use the seed, and they add one row for all: --table prints
     * nothing but the table (no seed line), whatever the seed. */
    const uint64_t seed = table ? 1 : th_seed(argc, argv);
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
    test_curves(seed);
    tmk_lut_destroy(lut);
    /* --table prints nothing but the table: it is redirected into docs/bad-inputs.md. */
    if (th_failures() || (!table && !check_path)) {
        if (!th_failures()) printf("errors: %d table rows\n", table_rows());
        return th_finish();
    }
    if (table) {
        print_table(stdout);
        return 0;
    }
    check_table(check_path);
    return th_finish();
}
